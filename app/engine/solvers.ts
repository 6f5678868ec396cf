// The one registry of solver choices: each is a backend (where it runs) × a method (how it steps). The store's
// SolverChoice, the menu, the API, the start rule, the worker's kinds and the bench's ids all derive from it.
// Pure data: the implementations are picked by backend and method where they are built (app/engine/cpuBackend.ts, app/gpgpu/gpuBackend.ts, app/worker/workerBackend.ts).

/** gpu: float32 WebGL2 (app/gpgpu); cpu: float64 on the main thread; worker: float64 in a Web Worker (app/worker). */
export type Backend = 'gpu' | 'cpu' | 'worker';
/**
 * explicit: the paper's damped dynamics; fire / heavyBall: static relaxations; settle: explicit while the input
 * moves, FIRE once it is still (app/model/settlePolicy.ts); newton: the CLI's static solve.
 */
export type Method = 'explicit' | 'fire' | 'heavyBall' | 'settle' | 'newton';

/** What each backend means for the host: its default steps per frame, and whether frame time limits it. */
export const BACKENDS = {
  // Explicit steps are cheap on the GPU and costly on the CPU; these defaults keep ~60 fps on a laptop.
  gpu: { stepsPerFrame: 200, stepsFollowFrameTime: true },
  cpu: { stepsPerFrame: 50, stepsFollowFrameTime: true },
  // A worker's steps per frame is a cap per 60 Hz period, not a cost per frame: its chunks are cut to a ~12 ms time
  // slice (app/worker/README.md), so frame time does not depend on it and a high cap means "as fast as its core allows".
  worker: { stepsPerFrame: 1000, stepsFollowFrameTime: false },
} as const satisfies Record<Backend, { stepsPerFrame: number; stepsFollowFrameTime: boolean }>;

const METHOD_SUFFIX = { explicit: '', fire: '-fire', heavyBall: '-heavy-ball', settle: '-settle', newton: '-newton' } as const satisfies Record<Method, string>;

/** The id naming rule: 'gpu-fire', 'cpu', 'cpu-fire-worker' (a worker runs the CPU code, so its ids start 'cpu'). */
export type SolverIdOf<B extends Backend, M extends Method> = B extends 'worker'
  ? `cpu${(typeof METHOD_SUFFIX)[M]}-worker`
  : `${B}${(typeof METHOD_SUFFIX)[M]}`;

export function solverId<B extends Backend, M extends Method>(backend: B, method: M): SolverIdOf<B, M> {
  const suffix = METHOD_SUFFIX[method];
  return (backend === 'worker' ? `cpu${suffix}-worker` : `${backend}${suffix}`) as SolverIdOf<B, M>;
}

interface EntryOf<B extends Backend, M extends Method> {
  readonly id: SolverIdOf<B, M>;
  readonly backend: B;
  readonly method: M;
  /** What the panel's menu shows. */
  readonly label: string;
  /** The start rule (defaultSolver.ts): the choice on a real GPU ('hardware') or on a software rasterizer. */
  readonly start?: 'hardware' | 'software';
}

function entry<B extends Backend, M extends Method>(
  backend: B,
  method: M,
  label: string,
  more: Pick<EntryOf<B, M>, 'start'> = {},
): EntryOf<B, M> {
  return { id: solverId(backend, method), backend, method, label, ...more };
}

/** Every solver the app can run, in menu order. Adding one is one entry here. */
export const SOLVERS = [
  entry('gpu', 'explicit', 'GPU explicit (paper)'),
  entry('gpu', 'fire', 'GPU FIRE (static, fast)'),
  entry('gpu', 'heavyBall', 'GPU heavy ball (static)'),
  entry('gpu', 'settle', 'GPU settle (explicit, then FIRE)', { start: 'hardware' }),
  entry('cpu', 'explicit', 'CPU explicit (float64)'),
  entry('cpu', 'settle', 'CPU settle (float64)'),
  entry('worker', 'explicit', 'CPU explicit, worker (float64)'),
  entry('worker', 'fire', 'CPU FIRE, worker (static, fast)'),
  entry('worker', 'settle', 'CPU settle, worker (float64, Newton finish)', { start: 'software' }),
] as const;

export type SolverEntry = (typeof SOLVERS)[number];
/** The store's solver choice: one of the registry's ids. */
export type SolverId = SolverEntry['id'];
/** The methods the worker runs (app/worker/protocol.ts WorkerKind). */
export type WorkerMethod = Extract<SolverEntry, { backend: 'worker' }>['method'];
/** The methods with a GPU or a main-thread CPU implementation (app/engine/cpuBackend.ts, app/gpgpu/gpuBackend.ts build them). */
export type GpuMethod = Extract<SolverEntry, { backend: 'gpu' }>['method'];
export type CpuMethod = Extract<SolverEntry, { backend: 'cpu' }>['method'];

export const SOLVER_IDS: readonly SolverId[] = SOLVERS.map((e) => e.id);

/** The registry entry for `id`; throws naming the known ids when there is none. */
export function solverEntry(id: string): SolverEntry {
  const hit = SOLVERS.find((e) => e.id === id);
  if (!hit) throw new Error(`unknown solver "${id}"; known: ${SOLVER_IDS.join(', ')}`);
  return hit;
}

export function isSolverId(id: unknown): id is SolverId {
  return SOLVERS.some((e) => e.id === id);
}

function startChoice(rule: 'hardware' | 'software'): SolverId {
  const hits = SOLVERS.filter((e) => e.start === rule);
  if (hits.length !== 1) throw new Error(`solver registry: exactly one entry must have start '${rule}', found ${hits.length}`);
  return hits[0].id;
}

/** The choice on a machine with a real GPU (also the store's initial one) and on a software rasterizer. */
export const HARDWARE_DEFAULT: SolverId = startChoice('hardware');
export const SOFTWARE_DEFAULT: SolverId = startChoice('software');

/** Default steps per frame of each choice: its backend's. */
export const DEFAULT_STEPS_PER_FRAME = Object.fromEntries(
  SOLVERS.map((e) => [e.id, BACKENDS[e.backend].stepsPerFrame]),
) as Readonly<Record<SolverId, number>>;

/** The CLI's --solver names (float64, main thread, no app choice): the method each runs. */
export const CLI_SOLVERS = { explicit: 'explicit', static: 'newton' } as const satisfies Record<string, Method>;
export type CliSolver = keyof typeof CLI_SOLVERS;

export function isCliSolver(name: string): name is CliSolver {
  return Object.hasOwn(CLI_SOLVERS, name);
}

/** The solver lab's ids (tests/browser/lab/page.ts, bench/gpu.ts): each method on the GPU and the main-thread CPU. */
export type LabSolverId = SolverIdOf<'gpu' | 'cpu', 'explicit' | 'fire' | 'heavyBall'>;
