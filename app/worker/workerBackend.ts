// The worker backend: the float64 CPU solver in a Web Worker (workerSolver.ts) behind the engine's backend
// interface. It steps on its own core; its frames report steps and rest samples through the hooks, and the newest
// positions are kept as a copy, so strain and re-uploads need no worker round trip.
import type { BackendFactory, BackendHooks, SolverBackend } from '../engine/backend.ts';
import type { ContactOptions } from '../model/contact.ts';
import type { PlasticityOptions } from '../model/plasticity.ts';
import type { SettleMethod } from '../model/settlePolicy.ts';
import type { OrigamiModel, Pin, SolverParams } from '../model/types.ts';
import type { WorkerFrame, WorkerKind } from './protocol.ts';
import { WorkerSolver } from './workerSolver.ts';

export class WorkerBackend implements SolverBackend {
  readonly backend = 'worker' as const;
  readonly float32 = false;
  readonly textures = null;
  readonly worker: WorkerSolver;
  /** The positions last drawn (a copy of the newest frame's). */
  private copy = new Float64Array(0);
  private model: OrigamiModel | null = null;

  constructor(
    private readonly hooks: BackendHooks,
    kind: WorkerKind,
    worker?: Worker,
  ) {
    this.worker = new WorkerSolver(
      { onFrame: (f, current) => this.onFrame(f, current), onFailure: (message) => hooks.failed(message) },
      worker,
      kind,
    );
  }

  /** A frame arrived: count its steps, judge its rest sample, and have the engine draw it. No allocation. */
  private onFrame(f: WorkerFrame, current: boolean): void {
    if (f.steps > 0) this.hooks.stepped(f.steps, f.ms, !f.explicit);
    if (!current) return;
    // At rest: the engine stops the worker now rather than at the next frame.
    if (f.steps > 0) this.hooks.rest(f.kinetic, f.residual, f.epoch);
    if (f.buf) this.hooks.arrived(!f.explicit);
  }

  load(model: OrigamiModel): void {
    this.worker.load(model);
    this.model = model;
    this.copy = Float64Array.from(model.restPositions);
  }
  setParams(params: SolverParams): void {
    this.worker.setParams(params);
  }
  setFoldPercent(percent: number): void {
    this.worker.setFoldPercent(percent);
  }
  setPins(pins: readonly Pin[]): void {
    this.worker.setPins(pins);
  }
  setContact(options: ContactOptions | null): void {
    this.worker.setContact(options);
  }
  setPlasticity(options: PlasticityOptions): void {
    this.worker.setPlasticity(options);
  }
  setStrain(): void {}
  step(n: number): void {
    this.worker.step(n);
  }
  stepAsync(n: number): Promise<void> {
    return this.worker.stepAndWait(n);
  }
  run(on: boolean, maxSteps: number, epoch: number): void {
    this.worker.setRunning(on, maxSteps, epoch);
  }
  /** The worker posts its reset state; until it lands, draw the rest shape rather than the state before. */
  reset(): void {
    this.worker.reset();
    if (this.model) this.copy.set(this.model.restPositions);
  }
  setState(positions: Float64Array): void {
    this.worker.setState(positions);
    this.copy.set(positions);
  }
  readPositions(): Promise<Float64Array> {
    return this.worker.readPositions();
  }
  positions(): Float64Array {
    return this.copy;
  }
  /** The newest positions (if any arrived) into the copy; the buffer goes back to the worker at once. */
  takeArrived(): Float64Array | null {
    const f = this.worker.take();
    if (!f) return null;
    const p = f.buf;
    if (p && p.length === this.copy.length) this.copy.set(p);
    this.worker.recycle(f);
    return this.copy;
  }
  get contactStats(): SolverBackend['contactStats'] {
    return this.worker.contactStats;
  }
  get settleMethod(): SettleMethod | null {
    return this.worker.settleMethod;
  }
  /** On its answer to a read (it handles messages in order): every frame posted before has arrived. */
  async settled(): Promise<void> {
    await this.worker.readPositions().catch(() => undefined);
  }
  dispose(): void {
    this.worker.dispose();
  }
}

/** The engine's `worker` backend factory; absent where there are no module workers (node). */
export const workerBackend: BackendFactory | undefined =
  typeof Worker === 'undefined' ? undefined : (method, hooks) => new WorkerBackend(hooks, method as WorkerKind);
