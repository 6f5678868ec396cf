// A fake Worker for node tests of the solver worker's script (app/worker/cpuSolver.worker.ts) and its main side
// (WorkerSolver): messages go through MessagePorts with the same transfer lists a browser uses (a transferred buffer
// is detached on the sender, so a reuse bug shows). One per test file: the script is a module, imported once.
import type { WorkerFrame } from '../../../app/worker/protocol.ts';
import type { WorkerSolverHooks } from '../../../app/worker/workerSolver.ts';

type Handler = ((ev: { data: unknown }) => void) | null;

export interface FakeWorkerRig {
  /** The Worker object the main side holds (cast to Worker where WorkerSolver takes one). */
  fake: {
    onmessage: Handler;
    onerror: ((ev: { message: string; preventDefault(): void }) => void) | null;
    onmessageerror: (() => void) | null;
    postMessage(m: unknown, t?: Transferable[]): void;
    terminate(): void;
  };
  /** Every frame the hooks saw (copied), and every failure message. */
  frames: { f: WorkerFrame; current: boolean }[];
  failures: string[];
  hooks: WorkerSolverHooks;
  /** Resolves on the next frame from the worker (not a timer: in node a busy MessagePort loop starves timers). */
  nextFrame(): Promise<void>;
}

/**
 * Installs the worker global (self) and imports the worker script into this test file's module graph. Both sides
 * deliver through a MessageChannel, as a browser does: one task per message, the same kind of task as the worker's
 * own zero-delay yield (a MessageChannel too), so commands get in between its chunks as they do in Chromium.
 */
export async function startFakeWorker(): Promise<FakeWorkerRig> {
  const toMain = new MessageChannel();
  const toWorker = new MessageChannel();
  const scope: { onmessage: Handler; postMessage(m: unknown, t?: Transferable[]): void } = {
    onmessage: null,
    postMessage(m, t = []) {
      toMain.port2.postMessage(m, t);
    },
  };
  let terminated = false;
  const fake: FakeWorkerRig['fake'] = {
    onmessage: null,
    onerror: null,
    onmessageerror: null,
    postMessage(m, t = []) {
      if (!terminated) toWorker.port2.postMessage(m, t);
    },
    terminate() {
      terminated = true;
    },
  };
  toMain.port1.onmessage = (ev) => fake.onmessage?.({ data: ev.data });
  toWorker.port1.onmessage = (ev) => scope.onmessage?.({ data: ev.data });
  let onNext: (() => void) | null = null;
  const frames: FakeWorkerRig['frames'] = [];
  const failures: string[] = [];
  const hooks: WorkerSolverHooks = {
    onFrame: (f, current) => {
      frames.push({ f: { ...f }, current });
      onNext?.();
    },
    onFailure: (m) => failures.push(m),
  };
  (globalThis as { self?: unknown }).self = scope;
  await import('../../../app/worker/cpuSolver.worker.ts');
  const nextFrame = () => new Promise<void>((res) => (onNext = () => ((onNext = null), res())));
  return { fake, frames, failures, hooks, nextFrame };
}
