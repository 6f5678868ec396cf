// The main-thread float64 backend: a CPU solver (app/model) by method, as an engine backend. Methods without a
// main-thread implementation run the explicit one (the registry's fallback for a GPU or worker that cannot start).
import { CpuSolver } from '../model/cpuSolver.ts';
import { SettleSolver } from '../model/settleSolver.ts';
import type { Solver } from '../model/types.ts';
import type { BackendFactory } from './backend.ts';
import { SolverAdapter } from './solverAdapter.ts';
import type { CpuMethod } from './solvers.ts';

/** The main-thread float64 implementation of each method the registry runs on the CPU. */
const CPU_SOLVERS: Record<CpuMethod, () => Solver> = {
  explicit: () => new CpuSolver(),
  settle: () => new SettleSolver(),
};

export function createCpuSolver(method: CpuMethod): Solver {
  return CPU_SOLVERS[method]();
}

/** The engine's `cpu` backend factory. */
export const cpuBackend: BackendFactory = (method) =>
  new SolverAdapter(createCpuSolver(method in CPU_SOLVERS ? (method as CpuMethod) : 'explicit'));
