// The GPU backend: a WebGL2 solver of each method behind the engine's backend interface. It draws from its own
// textures, samples rest asynchronously (its rest listener) and rolls back blow-ups itself (its health monitor).
import type { WebGLRenderer } from 'three';
import type { BackendFactory, BackendHealth, BackendHooks } from '../engine/backend.ts';
import { SolverAdapter } from '../engine/solverAdapter.ts';
import type { GpuMethod } from '../engine/solvers.ts';
import type { OrigamiModel } from '../model/types.ts';
import { GpuFireSolver } from './GpuFireSolver.ts';
import { GpuHeavyBallSolver } from './GpuHeavyBallSolver.ts';
import { GpuSettleSolver } from './GpuSettleSolver.ts';
import { GpuSolver } from './GpuSolver.ts';

/** The GPU implementation of each method the registry runs on the GPU (app/engine/solvers.ts SOLVERS). */
const GPU_SOLVERS: Record<GpuMethod, new (renderer: WebGLRenderer) => GpuSolver> = {
  explicit: GpuSolver,
  fire: GpuFireSolver,
  heavyBall: GpuHeavyBallSolver,
  settle: GpuSettleSolver,
};

/** A GPU solver of `method`; throws where the GPU lacks what it needs (float render targets). */
export function createGpuSolver(method: GpuMethod, renderer: WebGLRenderer): GpuSolver {
  return new GPU_SOLVERS[method](renderer);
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
    return { health: { ...this.solver.health }, gpuReadback: this.solver.readback.snapshot() };
  }
}

/** The engine's `gpu` backend factory, on the renderer `renderer()` gives when a backend is built. */
export function gpuBackend(renderer: () => WebGLRenderer): BackendFactory {
  return (method, hooks) => new GpuBackend(createGpuSolver(method as GpuMethod, renderer()), hooks);
}
