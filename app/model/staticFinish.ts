// The float64 finish of a float32 relaxation (the GPU settle's polish, app/gpgpu/methods/settle.ts): from positions
// read back near rest, a static solve on the same model, fold and pins, kept only when it stays on the branch the
// relaxation was on. Newton (staticSolver.ts) below FINISH_MIN_NODES, L-BFGS (lbfgs.ts, public API) from there, the
// size rule of the CPU settle (settleSolver.ts); the acceptance rule is its Newton finish's (finishRefusal). No
// contact, no plasticity.
import type { OrigamiModel, Pin, SolverParams } from './types.ts';
import { solveStatic } from './staticSolver.ts';
import { LbfgsSolver } from './lbfgs.ts';
import { maxNodeMove, residual, sheetDiagonal } from './metrics.ts';
import { FINISH_CG_NODES, FINISH_MIN_NODES, finishRefusal, LBFGS_REFRESH_EVERY, LBFGS_SETTLE_TOL } from './settleSolver.ts';

export interface FinishInput {
  params: SolverParams;
  foldPercent: number;
  pins: readonly Pin[];
  /** xyz per node, internal frame (a float32 state widened). */
  positions: Float64Array;
  /**
   * Unwrapped fold angle per crease that goes with `positions` (the relaxation's own). Without them the angles are
   * unwrapped from the rest angles, which puts a crease folded past ±180° on the other branch (an angle 2π off).
   */
  angles?: Float64Array;
}

export interface FinishOutcome {
  /** On the start's branch, energy not raised, residual lowered: the caller may show it. */
  accepted: boolean;
  /** Why not, in words ('' when accepted). */
  reason: string;
  method: 'newton' | 'lbfgs';
  positions: Float64Array;
  /** Largest node move from the start over the sheet diagonal. */
  move: number;
  residualBefore: number;
  residualAfter: number;
  iterations: number;
  /** Hessian factors the L-BFGS path made (its H₀, as the CPU settle's polish; 0 on the Newton path). */
  factorizations: number;
  ms: number;
}

/**
 * Relative residual (metrics.ts) the Newton finish solves to: 1e-9, staticSolver's default, so that the result is
 * the reference to round-off (its distance from the converged shape is far below float32's 2⁻²⁴ of the extent).
 * L-BFGS stops at the CPU settle's LBFGS_SETTLE_TOL (1e-7: ~1e-5 of the diagonal on the box pleat, lbfgs-polish.md):
 * its last decades cost thousands of iterations there.
 */
export const STATIC_FINISH_TOL = 1e-9;
/** L-BFGS iterations before a finish from 1,000 nodes gives up where it is (then not accepted unless it improved). */
export const STATIC_FINISH_LBFGS_ITERATIONS = 20_000;

/**
 * The finish of `input` on `model` (throws on positions of the wrong length). `lbfgsFromNodes`: the size from which
 * it is L-BFGS (FINISH_MIN_NODES; a test lowers it to reach that path on a small sheet).
 */
export function staticFinish(model: OrigamiModel, input: FinishInput, lbfgsFromNodes = FINISH_MIN_NODES): FinishOutcome {
  const n = model.nodeCount;
  if (input.positions.length !== 3 * n) {
    throw new Error(`staticFinish: expected ${3 * n} coordinates (xyz for each of ${n} nodes), got ${input.positions.length}`);
  }
  const t0 = performance.now();
  if (input.angles && input.angles.length !== model.creaseCount) {
    throw new Error(`staticFinish: expected ${model.creaseCount} crease angles, got ${input.angles.length}`);
  }
  const start = input.positions, angles = input.angles;
  const ff = input.foldPercent / 100;
  const before = residual(model, input.params, ff, start, { pins: input.pins, state: angles ? { creaseAngle: angles } : undefined }).relative;
  const method = n >= lbfgsFromNodes ? 'lbfgs' : 'newton';
  let x: Float64Array, after: number, energyBefore: number, energyAfter: number, iterations: number, factorizations = 0;
  if (method === 'newton') {
    const r = solveStatic(model, input.params, input.foldPercent, {
      initial: start, initialAngles: angles, pins: input.pins, tol: STATIC_FINISH_TOL, maxIter: 60, linear: n >= FINISH_CG_NODES ? 'cg' : 'cholesky',
    });
    x = r.positions;
    after = r.residual;
    energyBefore = r.energies[0];
    energyAfter = r.energy;
    iterations = r.iterations;
  } else {
    // The CPU settle's polish: H₀ a Hessian factor, remade every LBFGS_REFRESH_EVERY iterations (lbfgs-polish.md).
    const l = new LbfgsSolver(model, input.params, input.foldPercent, {
      initial: start, initialAngles: angles, pins: input.pins, tol: LBFGS_SETTLE_TOL, preconditioner: 'hessian', refreshEvery: LBFGS_REFRESH_EVERY,
    });
    energyBefore = l.progress.energy;
    l.iterate({ iterations: STATIC_FINISH_LBFGS_ITERATIONS });
    const p = l.progress;
    x = Float64Array.from(l.positions);
    after = residual(model, input.params, ff, x, { pins: input.pins, state: { creaseAngle: l.creaseAngles } }).relative;
    energyAfter = p.energy;
    iterations = p.iterations;
    factorizations = p.factorizations;
  }
  const move = maxNodeMove(start, x) / (sheetDiagonal(model.restPositions) || 1);
  const reason = finishRefusal(x, move, energyBefore, energyAfter, before, after);
  return {
    accepted: reason === '', reason, method, positions: x, move,
    residualBefore: before, residualAfter: after, iterations, factorizations, ms: performance.now() - t0,
  };
}
