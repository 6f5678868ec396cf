// The solver menu, from the one list of solvers the app can run (app/engine/solvers.ts SOLVERS): adding a solver
// there adds it here.
import { SOLVERS } from '../engine/solvers.ts';

export function solverOptions(): { id: string; label: string }[] {
  return SOLVERS.map((s) => ({ id: s.id, label: s.label }));
}
