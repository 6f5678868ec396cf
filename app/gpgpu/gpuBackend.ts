// The GPU backend: the WebGL2 host (GpuSolver) running a method object behind the engine's backend interface. It
// draws from its own textures, samples rest asynchronously (its rest listener) and rolls back blow-ups itself.
import type { WebGLRenderer } from 'three';
import type { BackendFactory, BackendHealth, BackendHooks } from '../engine/backend.ts';
import { SolverAdapter } from '../engine/solverAdapter.ts';
import type { GpuMethod as GpuMethodId } from '../engine/solvers.ts';
import type { SettleMethod as SettlePhase } from '../model/settlePolicy.ts';
import type { OrigamiModel } from '../model/types.ts';
import { GpuSolver } from './GpuSolver.ts';
import type { GpuMethod } from './methods/method.ts';
import { ExplicitMethod } from './methods/explicit.ts';
import { FireMethod } from './methods/fire.ts';
import { HeavyBallMethod } from './methods/heavyBall.ts';
import { SettleMethod } from './methods/settle.ts';
import { WorkerFinisher } from '../worker/finishClient.ts';

/** How the app's GPU solvers are built. */
export interface GpuBackendOptions {
  /**
   * The settle method's float64 finish in a worker (default true, where there are workers). The page turns it off
   * with `?finish=0` (app/main.tsx): the benchmark's with-and-without rows and the tests' FIRE-only reference.
   */
  finish?: boolean;
}

/** The GPU method object of `method` (app/engine/solvers.ts SOLVERS: the methods the registry runs on the GPU). */
function gpuMethod(method: GpuMethodId, options: GpuBackendOptions): GpuMethod {
  switch (method) {
    case 'explicit': return new ExplicitMethod();
    case 'fire': return new FireMethod();
    case 'heavyBall': return new HeavyBallMethod();
    case 'settle': {
      const finish = (options.finish ?? true) && typeof Worker !== 'undefined';
      return new SettleMethod({ finisher: finish ? new WorkerFinisher() : null });
    }
  }
}

/** The GPU host running `method`; throws where the GPU lacks what it needs (float render targets). */
export function createGpuSolver(method: GpuMethodId, renderer: WebGLRenderer, options: GpuBackendOptions = {}): GpuSolver {
  return new GpuSolver(renderer, {}, gpuMethod(method, options));
}

export class GpuBackend extends SolverAdapter {
  override readonly float32 = true;
  declare readonly solver: GpuSolver;

  constructor(solver: GpuSolver, hooks: BackendHooks) {
    super(solver, 'gpu');
    solver.restListener = { tag: hooks.epoch, sample: (k, r, tag) => void hooks.rest(k, r, tag) };
  }

  /** The solver is its own PositionSource (app/gpgpu/types.ts). */
  override get textures(): object {
    return this.solver;
  }

  /**
   * Before the solver drops its model (load, dispose): reset() makes its health monitor forget the flag read in
   * flight. Disposing alone left that read pending forever, and settleHealth() then awaited the same settled
   * promise in a loop: microtasks only, so the page never ran a task again (tests/browser/loadWhileBusy.test.ts).
   */
  override load(model: OrigamiModel): void {
    this.solver.reset();
    super.load(model);
  }
  override dispose(): void {
    this.solver.reset();
    super.dispose();
  }

  override setStrain(on: boolean): void {
    this.solver.setStrainEnabled(on);
  }
  /** No CPU copy: positions come from readPositions() only. */
  override positions(): null {
    return null;
  }
  override restSample(): boolean {
    return false;
  }
  /** The settle method's phase (the host's `method` is an object, not SolverAdapter's phase string). */
  override get settleMethod(): SettlePhase | null {
    const m = this.solver.method;
    return m instanceof SettleMethod ? m.phase : null;
  }
  get health(): BackendHealth {
    return this.solver.health;
  }
  settleHealth(): Promise<void> {
    return this.solver.settleHealth();
  }
  maxStrain(): Promise<number> {
    return this.solver.readMaxStrain();
  }
  diagnostics(): Record<string, unknown> {
    const m = this.solver.method;
    return {
      health: { ...this.solver.health },
      gpuReadback: this.solver.readback.snapshot(),
      // The timeline's entries are reused by the method: copied, so that a report kept stays as it was.
      ...(m instanceof SettleMethod && m.finisher ? { gpuFinish: { ...m.report, timeline: m.report.timeline.map((e) => ({ ...e })) } } : {}),
    };
  }
}

/** The engine's `gpu` backend factory, on the renderer `renderer()` gives when a backend is built. */
export function gpuBackend(renderer: () => WebGLRenderer, options: GpuBackendOptions = {}): BackendFactory {
  return (method, hooks) => new GpuBackend(createGpuSolver(method as GpuMethodId, renderer(), options), hooks);
}
