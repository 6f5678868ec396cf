// The float64 finish of a float32 relaxation (app/model/staticFinish.ts), on a Miura sheet at 50 %: from a state near
// the Newton reference (rounded to float32 and perturbed, as FIRE near rest leaves it) it lands on the reference and
// is accepted; from the flat sheet (another shape entirely) the move check refuses it. Newton path (< 1,000 nodes).
//
// Tolerance: the finish and the reference both stop at a relative residual ≤ 1e-9; the position error at that
// residual was measured ~3e-9 of the sheet (lbfgs.test.ts), so 1e-7 of the diagonal after rigid alignment leaves
// 30× margin, while the start is ≥ 1e-4 away (asserted), so returning the start fails the test.
import { describe, expect, test } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { staticFinish } from '../../../app/model/staticFinish.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { alignedError, sheetDiagonal } from '../../../app/model/metrics.ts';
import { FINISH_MAX_MOVE, finishRefusal } from '../../../app/model/settleSolver.ts';
import { DEFAULT_PARAMS } from '../../../app/model/types.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { rng } from './rng.ts';
import { singleCrease } from './patterns.ts';

const model = compileModel(miuraOri({ cellsX: 3, cellsY: 3, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
const params = { ...DEFAULT_PARAMS };
const diag = sheetDiagonal(model.restPositions);

describe('staticFinish', () => {
  const ref = solveStatic(model, params, 50);

  test('from a float32 state near rest it lands on the Newton reference and is accepted', () => {
    expect(ref.converged).toBe(true);
    const rand = rng(3);
    const start = Float64Array.from(ref.positions, (v) => Math.fround(v + (rand() - 0.5) * 2e-3 * diag));
    expect(alignedError(start, ref.positions).max / diag).toBeGreaterThan(1e-4);
    const o = staticFinish(model, { params, foldPercent: 50, pins: [], positions: start });
    expect(o.reason).toBe('');
    expect(o.accepted).toBe(true);
    expect(o.method).toBe('newton');
    expect(o.residualAfter).toBeLessThanOrEqual(1e-9);
    expect(o.residualAfter).toBeLessThan(o.residualBefore);
    expect(alignedError(o.positions, ref.positions).max / diag).toBeLessThan(1e-7);
    expect(o.move).toBeLessThan(2e-3);
  });

  test('from the flat sheet the result is another shape: refused by the move check, with the move named', () => {
    const o = staticFinish(model, { params, foldPercent: 50, pins: [], positions: Float64Array.from(model.restPositions) });
    expect(o.move).toBeGreaterThan(FINISH_MAX_MOVE);
    expect(o.accepted).toBe(false);
    expect(o.reason).toMatch(/moved .* of the diagonal \(another branch\)/);
  });

  // The L-BFGS path (from FINISH_MIN_NODES; reached here with the size rule lowered to 0): the CPU settle's polish,
  // its H₀ a Hessian factor. It stops at LBFGS_SETTLE_TOL (1e-7), where the 3×3 polish was measured within 1e-6 of
  // Newton (lbfgs.test.ts), so 1e-5 of the diagonal has margin while the start is ≥ 1e-4 away.
  test('from 1,000 nodes it is L-BFGS with a Hessian-factor H0, and lands on the reference', () => {
    const rand = rng(5);
    const start = Float64Array.from(ref.positions, (v) => Math.fround(v + (rand() - 0.5) * 2e-3 * diag));
    expect(alignedError(start, ref.positions).max / diag).toBeGreaterThan(1e-4);
    const o = staticFinish(model, { params, foldPercent: 50, pins: [], positions: start }, 0);
    expect(o.method).toBe('lbfgs');
    expect(o.factorizations).toBeGreaterThanOrEqual(1);
    expect(o.accepted).toBe(true);
    expect(alignedError(o.positions, ref.positions).max / diag).toBeLessThan(1e-5);
  });

  // A crease folded past 180° (the GPU's relaxation overshoots there): its unwrapped angle is π + δ, but measured
  // from the positions alone it reads −π + δ, 2π off. With the GPU's angles the finish starts on the GPU's branch and
  // lands on the reference (θ = π); without them Newton turns the flap the long way round, through flat, onto θ = π
  // from the other side: half the diagonal away, which the branch check refuses. Start 0.5° past: 9e-4 of the diagonal.
  test('a crease past 180°: with the unwrapped angles it lands on the reference, without them it is refused', () => {
    const one = compileModel(singleCrease('V', 180, 0.8), { scale: 1 });
    const ref1 = solveStatic(one, params, 100);
    expect(ref1.converged).toBe(true);
    expect(Math.abs(ref1.creaseAngles[0])).toBeCloseTo(Math.PI, 9); // folded flat: the closed form
    // Node 2 (the flap) turned on past the reference about the hinge (nodes 0 and 1 on the x axis).
    const d = (0.5 * Math.PI) / 180, x = Float64Array.from(ref1.positions);
    const y = x[7], z = x[8];
    x[7] = y * Math.cos(d) - z * Math.sin(d);
    x[8] = y * Math.sin(d) + z * Math.cos(d);
    const past = Float64Array.from(ref1.creaseAngles, (a) => a + Math.sign(a) * d);
    const input = { params, foldPercent: 100, pins: [], positions: x };
    const diag1 = sheetDiagonal(one.restPositions);
    const start = alignedError(x, ref1.positions).max / diag1;
    expect(start).toBeGreaterThan(5e-4);
    const withAngles = staticFinish(one, { ...input, angles: past });
    expect(withAngles.reason).toBe('');
    expect(withAngles.accepted).toBe(true);
    expect(alignedError(withAngles.positions, ref1.positions).max / diag1).toBeLessThan(1e-7);
    const without = staticFinish(one, input);
    expect(without.residualBefore).toBeGreaterThan(0.5); // the start reads far from rest: θ 2π from its target
    expect(without.accepted).toBe(false);
    expect(without.reason).toMatch(/another branch/);
    expect(() => staticFinish(one, { ...input, angles: new Float64Array(2) })).toThrow(/expected 1 crease angles, got 2/);
  });

  test('positions of the wrong length are refused by name', () => {
    expect(() => staticFinish(model, { params, foldPercent: 50, pins: [], positions: new Float64Array(6) })).toThrow(
      new RegExp(`expected ${3 * model.nodeCount} coordinates`),
    );
  });

  // The one acceptance rule of both finishes (the CPU settle's Newton finish calls it too): each condition alone refuses.
  test('finishRefusal: finite, on the branch, energy not raised, residual lowered; each alone refuses', () => {
    const ok = new Float64Array([0, 1, 2]);
    expect(finishRefusal(ok, FINISH_MAX_MOVE, 2, 2, 1e-4, 1e-9)).toBe('');
    expect(finishRefusal(new Float64Array([0, NaN, 2]), 0, 2, 1, 1e-4, 1e-9)).toBe('not finite');
    expect(finishRefusal(ok, 1.01 * FINISH_MAX_MOVE, 2, 1, 1e-4, 1e-9)).toMatch(/^moved 1\.01e-1 of the diagonal/);
    expect(finishRefusal(ok, NaN, 2, 1, 1e-4, 1e-9)).toMatch(/^moved NaN/);
    expect(finishRefusal(ok, 0, 2, 2 + 1e-12, 1e-4, 1e-9)).toBe('energy rose');
    expect(finishRefusal(ok, 0, 2, 1, 1e-4, 1e-4)).toBe('residual did not fall');
  });
});
