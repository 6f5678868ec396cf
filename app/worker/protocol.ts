// The typed messages between the main thread (WorkerSolver) and the solver worker (cpuSolver.worker.ts). Pure types
// and guards: no three.js, React or DOM, so node tests check them. Messages are handled strictly in the order sent,
// which is what makes positions() "the state after every command sent before it".
import type { ContactOptions } from '../model/contact.ts';
import type { OrigamiModel, Pin, SolverParams } from '../model/types.ts';
import type { PlasticityOptions } from '../model/plasticity.ts';
import type { WorkerMethod } from '../engine/solvers.ts';
import type { SettleMethod } from '../model/settlePolicy.ts';

/** Which float64 solver the worker hosts: the methods of the registry's worker entries (app/engine/solvers.ts). */
export type WorkerKind = WorkerMethod;

/** Main thread → worker. `gen` numbers a load or reset: frames of an older gen are stale and dropped. */
export type ToWorker =
  /** The solver to host: the first message WorkerSolver sends (before it, the worker hosts CpuSolver). */
  | { type: 'solver'; kind: WorkerKind }
  | { type: 'load'; gen: number; model: OrigamiModel }
  | { type: 'params'; params: Partial<SolverParams> }
  | { type: 'fold'; percent: number }
  /** Plastic creases (app/model/plasticity.ts), checked on the main side; null: off. */
  | { type: 'plasticity'; options: PlasticityOptions | null }
  | { type: 'pins'; pins: Pin[] }
  /** Self-contact on (options) or off (null). */
  | { type: 'contact'; options: ContactOptions | null }
  | { type: 'reset'; gen: number }
  /** Start from these positions (internal frame) with zero velocity: undo's restore; a new gen as for reset. */
  | { type: 'state'; gen: number; positions: Float64Array }
  /** Free-running on/off; at most `maxSteps` steps a frame period; `epoch` tags the rest samples (SleepController). */
  | { type: 'run'; on: boolean; maxSteps: number; epoch: number }
  /** n steps now (paused or not); answered by 'done' with the same id once they are taken. */
  | { type: 'step'; id: number; n: number }
  /** Answered by 'positions' with the same id. */
  | { type: 'read'; id: number }
  /** A position buffer of an earlier 'frame' handed back for reuse (transferred). */
  | { type: 'buffer'; buf: Float64Array };

/** Worker → main thread. */
export type FromWorker =
  | WorkerFrame
  | { type: 'done'; id: number }
  | { type: 'positions'; id: number; gen: number; positions: Float64Array }
  /** The worker hit an exception: plain words for the error banner. */
  | { type: 'error'; message: string };

/**
 * Posted after each chunk of steps and after a command that moved nodes (load, reset, fixed pins). `buf` is one of
 * the worker's recycled buffers (transferred; xyz per node, internal frame), or null when none was free (the main
 * thread still holds them: it takes only the newest anyway).
 */
export interface WorkerFrame {
  type: 'frame';
  gen: number;
  epoch: number;
  buf: Float64Array | null;
  /** Steps in this chunk (0: a command moved nodes, no step taken). */
  steps: number;
  /** The chunk ran for a 'step' command (not free-running): stats().stepsPerSecond counts only free-running. */
  explicit: boolean;
  /** Rest sample of the chunk's last step (app/engine/sleep.ts cpuRestSample); NaN when steps is 0. */
  kinetic: number;
  residual: number;
  /** Worker ms spent stepping in this chunk. */
  ms: number;
  /** With contact on: pairs within the thickness and the smallest gap (internal units) at the last step; else NaN. */
  contacts: number;
  minGap: number;
  /** The settle solver's method at the chunk's end; absent for the other kinds. */
  method?: SettleMethod;
}

const TO_WORKER_TYPES: ReadonlySet<string> = new Set(['solver', 'load', 'params', 'fold', 'plasticity', 'pins', 'contact', 'reset', 'state', 'run', 'step', 'read', 'buffer']);

/** Whether `d` looks like a ToWorker message (its type is one of ours); the fields are trusted: we send them. */
export function isToWorker(d: unknown): d is ToWorker {
  return typeof d === 'object' && d !== null && TO_WORKER_TYPES.has((d as { type?: unknown }).type as string);
}

/** Commands that only set state: they commute with each other, so a newer pin set may jump over them. */
const SETTERS: ReadonlySet<string> = new Set(['params', 'fold', 'plasticity', 'pins', 'contact', 'run']);

/**
 * Appends `m` to the worker's queue of unhandled commands, coalescing what only matters as its newest value: a pin set
 * replaces an older one not yet applied, a run state the one right before it (XR drags and mouse pulls send a pin set
 * every frame; only the last counts). Never across a load, reset, step or read, so those still see exactly the
 * commands sent before them.
 */
export function enqueue(queue: ToWorker[], m: ToWorker): void {
  if (m.type === 'pins' || m.type === 'run') {
    for (let i = queue.length - 1; i >= 0 && SETTERS.has(queue[i].type); i--) {
      if (queue[i].type === m.type) {
        queue.splice(i, 1);
        break;
      }
    }
  }
  queue.push(m);
}
