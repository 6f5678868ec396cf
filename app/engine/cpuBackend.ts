// The main-thread float64 backend: a CPU solver (app/model) behind the engine's backend interface. Its positions
// are drawn straight from the solver's array and its rest sample read from its velocity and force arrays.
import { CpuSolver } from '../model/cpuSolver';
import type { SettleMethod } from '../model/settlePolicy';
import { SettleSolver } from '../model/settleSolver';
import type { OrigamiModel, Solver } from '../model/types';
import type { BackendFactory, SolverBackend } from './backend';
import { cpuRestSample, type RestSample } from './sleep';
import type { CpuMethod } from './solvers';

/** The main-thread float64 implementation of each method the registry runs on the CPU. */
const CPU_SOLVERS: Record<CpuMethod, () => Solver> = {
  explicit: () => new CpuSolver(),
  settle: () => new SettleSolver(),
};

export function createCpuSolver(method: CpuMethod): Solver {
  return CPU_SOLVERS[method]();
}

/** What the CPU solvers expose beyond Solver: their state arrays (read in place, never copied). */
type SolverArrays = { positions?: unknown; velocities?: unknown; forces?: unknown; method?: SettleMethod };

/**
 * Any main-thread Solver as a backend (used for the CPU; the GPU adapter wraps its solver the same way). Methods
 * without a CPU implementation here run the explicit one, as the registry's fallback.
 */
export class SolverAdapter implements SolverBackend {
  readonly float32: boolean = false;
  readonly textures: object | null = null;
  private model: OrigamiModel | null = null;

  constructor(
    readonly solver: Solver,
    readonly backend: SolverBackend['backend'] = 'cpu',
  ) {}

  get name(): string {
    return this.solver.name;
  }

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

/** The engine's `cpu` backend factory. */
export const cpuBackend: BackendFactory = (method) =>
  new SolverAdapter(createCpuSolver(method in CPU_SOLVERS ? (method as CpuMethod) : 'explicit'));
