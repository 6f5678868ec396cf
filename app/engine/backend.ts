// The one interface between the engine and where a solver runs. The GPU (app/gpgpu/gpuBackend.ts), main-thread
// CPU (cpuBackend.ts) and worker (app/worker/workerBackend.ts) adapters implement it; node tests use a fake one.
import type { ContactOptions, ContactStats } from '../model/contact.ts';
import type { PlasticityOptions } from '../model/plasticity.ts';
import type { SettleMethod } from '../model/settlePolicy.ts';
import type { OrigamiModel, Pin, SolverParams } from '../model/types.ts';
import type { RestSample } from './sleep.ts';
import type { Backend, Method } from './solvers.ts';

/** What a backend tells the engine, as it happens (the engine drops calls from a backend it has replaced). */
export interface BackendHooks {
  /** The sleep epoch now: rest samples are tagged with the epoch they were taken in. */
  epoch(): number;
  /** A rest sample of the current state; returns whether the model is now at rest. */
  rest(kinetic: number, residual: number, epoch: number): boolean;
  /** Off-thread backends: `n` steps taken in `ms`; `loop`: free-running (not a step(n) call). */
  stepped(n: number, ms: number, loop: boolean): void;
  /** Off-thread backends: new positions arrived (`loop`: from free-running); the engine has them drawn. */
  arrived(loop: boolean): void;
  /** The backend failed after it started: the engine falls back to the main-thread CPU. */
  failed(message: string): void;
}

/** Health counters of a backend that rolls back blow-ups itself (the GPU's, app/gpgpu/HealthMonitor.ts). */
export interface BackendHealth {
  readonly recoveries: number;
  readonly halts: number;
}

export interface SolverBackend {
  /** Where it runs (app/engine/solvers.ts). */
  readonly backend: Backend;
  /** float32 arithmetic: the rest thresholds are looser (app/engine/sleep.ts restThresholds). */
  readonly float32: boolean;
  /** The textures the display draws from when the backend has its own (GPU); null: the engine uploads positions. */
  readonly textures: object | null;

  /** Takes a model, from rest; throws (leaving the backend usable for another load) when it cannot. */
  load(model: OrigamiModel): void;
  setParams(params: SolverParams): void;
  setFoldPercent(percent: number): void;
  setPins(pins: readonly Pin[]): void;
  setContact(options: ContactOptions | null): void;
  setPlasticity(options: PlasticityOptions): void;
  /** Strain colouring on or off (backends with their own textures compute it). */
  setStrain(on: boolean): void;

  /** Main-thread backends: n steps now. */
  step(n: number): void;
  /** Off-thread backends: n steps, resolved once taken. Absent: step() is synchronous. */
  stepAsync?(n: number): Promise<void>;
  /** Off-thread backends: free-running on or off at up to `maxSteps` a frame period, samples tagged `epoch`. */
  run?(on: boolean, maxSteps: number, epoch: number): void;
  /** Back to rest, zero velocity. */
  reset(): void;
  /** Starts from these positions (internal frame) with zero velocity; absent: not supported. */
  setState?(positions: Float64Array): void;

  /** xyz per node, internal frame, a fresh array. */
  readPositions(): Promise<Float64Array>;
  /**
   * The positions to draw, without waiting: the solver's own array (main thread) or the newest arrived copy (worker);
   * null when there are none (GPU) or only readPositions() has them.
   */
  positions(): Float64Array | null;
  /** Off-thread backends: positions that arrived since the last call (then handed back), else null. */
  takeArrived?(): Float64Array | null;
  /** A rest sample of the current state into `out` (main-thread CPU: its arrays); false when it has none now. */
  restSample?(fixed: Uint8Array, out: RestSample): boolean;

  /** Contact counts of the newest state; null while contact is off. */
  readonly contactStats: Readonly<ContactStats> | null;
  /** Settle solvers: the method now running; null for the others. */
  readonly settleMethod: SettleMethod | null;
  /** Backends that roll back blow-ups themselves: their counters, and the reset that forgets reads in flight. */
  readonly health?: BackendHealth;
  /** Resolves once the health checks in flight have landed. */
  settleHealth?(): Promise<void>;
  /** The max beam strain now, without reading positions back (GPU); absent elsewhere. */
  maxStrain?(): Promise<number>;
  /** Resolves once the backend has handled every call made so far (off-thread: a round trip). */
  settled?(): Promise<void>;
  /** Backend-specific figures for stats() (the GPU's health and readback counts). */
  diagnostics?(): Record<string, unknown>;
  dispose(): void;
}

/** Builds a backend of one method; throws when it cannot start here (no float render targets, no Worker). */
export type BackendFactory<M extends Method = Method> = (method: M, hooks: BackendHooks) => SolverBackend;

/** The factories the app provides; a backend left out is unavailable (its choices run on the main-thread CPU). */
export interface BackendFactories {
  cpu: BackendFactory;
  gpu?: BackendFactory;
  worker?: BackendFactory;
}
