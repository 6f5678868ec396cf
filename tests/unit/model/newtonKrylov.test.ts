// Newton–Krylov (solveStatic linear 'cg'): the truncated CG on known matrices, the forcing term, and the same
// equilibria as the envelope-Cholesky Newton on a single crease (closed form), a Miura sheet and the crane.
//
// Tolerance for equilibria: both solves stop at a relative residual ≤ 1e-9; the position error at residual r is
// about r·‖F‖/λ_min, measured ~3e-9 on a Miura for FIRE against Newton (fireConvergence.test.ts), so 1e-6 after
// rigid alignment leaves ≥ 300× margin while a different fold branch or an unconverged solve is ≥ 0.05 away.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { forcingTerm, TruncatedCg, type LinearOperator } from '../../../app/model/newtonKrylov.ts';
import { foldAngle } from '../../../app/model/creaseForces.ts';
import { alignedError } from '../../../app/model/metrics.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../../../app/model/types.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { singleCrease } from './patterns.ts';
import { rng } from './rng.ts';

const LIBRARY = join(dirname(fileURLToPath(import.meta.url)), '../../../patterns/library');
const POS_TOL = 1e-6;

/** A dense symmetric matrix as a LinearOperator. */
function dense(rows: number[][]): LinearOperator {
  const n = rows.length;
  return {
    n,
    apply(x, y) {
      for (let r = 0; r < n; r++) { let s = 0; for (let c = 0; c < n; c++) s += rows[r][c] * x[c]; y[r] = s; }
    },
  };
}
const identity = (r: Float64Array, z: Float64Array) => z.set(r);

function agree(model: OrigamiModel, percent: number) {
  const chol = solveStatic(model, DEFAULT_PARAMS, percent, { linear: 'cholesky' });
  const cg = solveStatic(model, DEFAULT_PARAMS, percent, { linear: 'cg' });
  expect(chol.converged).toBe(true);
  expect(cg.converged).toBe(true);
  expect(cg.residual).toBeLessThanOrEqual(1e-9);
  expect(cg.linearIterations).toBeGreaterThan(0); // really went through CG
  expect(alignedError(model.restPositions, chol.positions).max).toBeGreaterThan(0.05); // far from flat
  expect(alignedError(cg.positions, chol.positions).max).toBeLessThan(POS_TOL);
}

describe('truncated CG', () => {
  it('solves an SPD system (random QᵀQ + I, 30×30) to its tolerance', () => {
    const n = 30, rand = rng(7);
    const q = Array.from({ length: n }, () => Array.from({ length: n }, () => rand() - 0.5));
    const a = Array.from({ length: n }, (_, r) => Array.from({ length: n }, (_, c) => {
      let s = r === c ? 1 : 0;
      for (let k = 0; k < n; k++) s += q[k][r] * q[k][c];
      return s;
    }));
    const xTrue = Float64Array.from({ length: n }, () => rand() - 0.5);
    const A = dense(a), b = new Float64Array(n), x = new Float64Array(n), ax = new Float64Array(n);
    A.apply(xTrue, b);
    const res = new TruncatedCg(n).solve(A, identity, b, 1e-10, 10 * n, x);
    expect(res.negativeCurvature).toBe(false);
    // Residual recomputed from x, not the recurrence.
    A.apply(x, ax);
    let r2 = 0, b2 = 0, e = 0;
    for (let t = 0; t < n; t++) { r2 += (b[t] - ax[t]) ** 2; b2 += b[t] ** 2; e = Math.max(e, Math.abs(x[t] - xTrue[t])); }
    expect(Math.sqrt(r2 / b2)).toBeLessThan(2e-10);
    expect(e).toBeLessThan(1e-6);
  });

  it('stops early at a loose tolerance, with the residual below it', () => {
    // Tridiagonal (4, −1), condition number < 3: the error falls by ≥ (√3 − 1)/(√3 + 1) ≈ 0.27 a step.
    const n = 200;
    const A: LinearOperator = {
      n,
      apply(x, y) { for (let t = 0; t < n; t++) y[t] = 4 * x[t] - (t > 0 ? x[t - 1] : 0) - (t < n - 1 ? x[t + 1] : 0); },
    };
    const b = new Float64Array(n).fill(1), x = new Float64Array(n);
    const loose = new TruncatedCg(n).solve(A, identity, b, 1e-1, 10 * n, x);
    const tight = new TruncatedCg(n).solve(A, identity, b, 1e-10, 10 * n, new Float64Array(n));
    expect(loose.relativeResidual).toBeLessThanOrEqual(1e-1);
    expect(loose.iterations).toBeLessThan(tight.iterations);
  });

  it('detects negative curvature on an indefinite matrix and returns a descent direction', () => {
    const A = dense([[1, 0, 0], [0, 2, 0], [0, 0, -1]]);
    // Along the negative eigenvector alone: caught at the first step, x is that direction.
    const x = new Float64Array(3);
    const first = new TruncatedCg(3).solve(A, identity, Float64Array.of(0, 0, 1), 1e-12, 10, x);
    expect(first.negativeCurvature).toBe(true);
    expect(first.iterations).toBe(1);
    expect([...x]).toEqual([0, 0, 1]);
    // Mixed: the first direction has positive curvature (1 + 2 − 1), a later one does not.
    const y = new Float64Array(3), b = Float64Array.of(1, 1, 1);
    const later = new TruncatedCg(3).solve(A, identity, b, 1e-12, 10, y);
    expect(later.negativeCurvature).toBe(true);
    expect(later.iterations).toBeGreaterThan(1);
    expect(b[0] * y[0] + b[1] * y[1] + b[2] * y[2]).toBeGreaterThan(0); // −∇·step > 0: descent for ½xᵀAx − bᵀx
  });

  it('rejects mismatched sizes by name', () => {
    expect(() => new TruncatedCg(3).solve(dense([[1]]), identity, new Float64Array(3), 1e-6, 3, new Float64Array(3))).toThrow(/operator 1/);
  });
});

describe('Eisenstat–Walker forcing term', () => {
  it('starts at etaMax, follows γ(‖F‖/‖F₋‖)² with the safeguard, and keeps the target floor', () => {
    expect(forcingTerm(1, null, 0.5)).toBe(0.5);
    // Safeguard: γ·0.5² = 0.225 > 0.1 beats γ·0.1² = 0.009.
    expect(forcingTerm(0.1, 1, 0.5)).toBeCloseTo(0.225, 12);
    // Without the safeguard (previous η small): γ·(0.1)².
    expect(forcingTerm(0.1, 1, 0.01)).toBeCloseTo(0.009, 12);
    // Target floor: reaching ‖F‖ 1e-3 from 1e-2 needs only η 0.05.
    expect(forcingTerm(1e-2, 1, 0.01, 1e-3)).toBeCloseTo(0.05, 12);
    expect(() => forcingTerm(Number.NaN, 1, 0.5)).toThrow(/force norms/);
  });
});

describe('Newton–Krylov reaches the envelope Newton equilibrium', () => {
  it('single crease: the flap at its 90° target (closed form), hinge and lower flap pinned', () => {
    const model = compileModel(singleCrease('V', 90), { scale: 1 });
    const pins = [0, 1, 3].map((node) => ({ node, x: model.restPositions[3 * node], y: model.restPositions[3 * node + 1], z: model.restPositions[3 * node + 2] }));
    const r = solveStatic(model, DEFAULT_PARAMS, 100, { pins, linear: 'cg' });
    expect(r.converged).toBe(true);
    const c = model.creases;
    // Stress-free target: residual 1e-9 on stiffness O(1) leaves ~1e-9 rad.
    expect(Math.abs(foldAngle(r.positions, c[0], c[1], c[2], c[3]) - Math.PI / 2)).toBeLessThan(1e-8);
    for (const p of pins) expect(r.positions[3 * p.node + 2]).toBe(p.z); // fixed rows really fixed
  });

  it('Miura-ori 5×5 at 50 %', () => {
    agree(compileModel(miuraOri({ cellsX: 5, cellsY: 5, a: 1, b: 1, gamma: Math.PI / 3 }).pattern), 50);
  });

  it('crane at 50 %', () => {
    agree(compileModel(importPattern(readFileSync(join(LIBRARY, 'crane.fold'), 'utf8'), { format: 'fold' }).fold), 50);
  });

  it('names a bad linear option', () => {
    const model = compileModel(singleCrease('V', 90), { scale: 1 });
    expect(() => solveStatic(model, DEFAULT_PARAMS, 50, { linear: 'lu' as 'cg' })).toThrow(/linear must be 'cholesky' or 'cg', got "lu"/);
  });
});
