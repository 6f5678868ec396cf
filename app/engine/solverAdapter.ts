// Any main-thread Solver (app/model/types.ts) behind the engine's backend interface: the CPU backend as it is, and
// the base of the GPU one (app/gpgpu/gpuBackend.ts). Positions are drawn from the solver's own array when it has one.
import type { SettleMethod } from '../model/settlePolicy.ts';
import type { OrigamiModel, Solver } from '../model/types.ts';
import type { SolverBackend } from './backend.ts';
import { cpuRestSample, type RestSample } from './sleep.ts';

/** What the CPU solvers expose beyond Solver: their state arrays (read in place, never copied). */
type SolverArrays = { positions?: unknown; velocities?: unknown; forces?: unknown; method?: SettleMethod };

export class SolverAdapter implements SolverBackend {
  readonly float32: boolean = false;
  /** Drawn from uploads of positions(); the GPU adapter has its own textures. */
  get textures(): object | null {
    return null;
  }
  private model: OrigamiModel | null = null;

  constructor(
    readonly solver: Solver,
    readonly backend: SolverBackend['backend'] = 'cpu',
  ) {}

  load(model: OrigamiModel): void {
    this.solver.load(model);
    this.model = model;
  }
  setParams: SolverBackend['setParams'] = (p) => this.solver.setParams(p);
  setFoldPercent: SolverBackend['setFoldPercent'] = (p) => this.solver.setFoldPercent(p);
  setPins: SolverBackend['setPins'] = (pins) => this.solver.setPins(pins);
  setContact: SolverBackend['setContact'] = (o) => this.solver.setContact?.(o);
  setPlasticity: SolverBackend['setPlasticity'] = (o) => this.solver.setPlasticity?.(o);
  setStrain(_on: boolean): void {}
  step(n: number): void {
    this.solver.step(n);
  }
  reset(): void {
    this.solver.reset();
  }
  get setState(): ((p: Float64Array) => void) | undefined {
    const s = this.solver;
    return s.setState ? (p) => s.setState!(p) : undefined;
  }
  readPositions(): Promise<Float64Array> {
    return this.solver.readPositions();
  }
  positions(): Float64Array | null {
    const p = (this.solver as SolverArrays).positions;
    return p instanceof Float64Array ? p : null;
  }
  restSample(fixed: Uint8Array, out: RestSample): boolean {
    const { velocities: v, forces: f } = this.solver as SolverArrays;
    if (!this.model || !(v instanceof Float64Array) || !(f instanceof Float64Array)) return false;
    cpuRestSample(this.model.nodeMass, v, f, fixed, out);
    return true;
  }
  get contactStats(): SolverBackend['contactStats'] {
    return this.solver.contactStats ?? null;
  }
  get settleMethod(): SettleMethod | null {
    return (this.solver as SolverArrays).method ?? null;
  }
  dispose(): void {
    this.solver.dispose();
  }
}
