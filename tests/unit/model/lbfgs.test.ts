// L-BFGS (app/model/lbfgs.ts): the core on a quadratic with a known minimiser, the model solver against the Newton
// reference (staticSolver.ts) on a Miura sheet, with pins and pulls, the branch it ends on for a bistable strip, and
// the sliced `iterate` (the worker's use) reaching the very same iterate as one call.
//
// Tolerance for equilibria: both solves stop at a relative residual ≤ 1e-9. At a residual r the position error is
// about r·‖F‖/λ_min, measured ~3e-9 for FIRE against Newton on a Miura (fireConvergence.test.ts), so 1e-6 after
// rigid alignment leaves ≥ 300× margin, while another branch or an unconverged solve is ≥ 0.05 away (asserted).
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { Lbfgs, LbfgsSolver, type LbfgsObjective } from '../../../app/model/lbfgs.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { SparseSystem } from '../../../app/model/sparseCholesky.ts';
import { alignedError } from '../../../app/model/metrics.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type Pin, type SolverParams } from '../../../app/model/types.ts';
import type { Assignment } from '../../../app/fold/types.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { fromTriangles } from './patterns.ts';
import { rng } from './rng.ts';

const POS_TOL = 1e-6;

function miura(cells: number): OrigamiModel {
  return compileModel(miuraOri({ cellsX: cells, cellsY: cells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
}

/** E = ½xᵀAx − bᵀx over 10 "nodes" (30 unknowns), A = QᵀQ + shift·I (SPD, not diagonal): minimiser A⁻¹b. */
function quadratic(seed: number, shift = 1) {
  const n = 30, rand = rng(seed);
  const q = Array.from({ length: n }, () => Array.from({ length: n }, () => rand() - 0.5));
  const A = Array.from({ length: n }, (_, r) => Array.from({ length: n }, (_, c) => {
    let s = r === c ? shift : 0;
    for (let k = 0; k < n; k++) s += q[k][r] * q[k][c];
    return s;
  }));
  const xStar = Float64Array.from({ length: n }, () => 4 * (rand() - 0.5));
  const b = new Float64Array(n);
  for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) b[r] += A[r][c] * xStar[c];
  let commits = 0;
  const objective: LbfgsObjective = {
    evaluate(x, force) {
      let e = 0;
      for (let r = 0; r < n; r++) {
        let ax = 0;
        for (let c = 0; c < n; c++) ax += A[r][c] * x[c];
        force[r] = b[r] - ax;
        e += 0.5 * x[r] * ax - b[r] * x[r];
      }
      return e;
    },
    commit() { commits++; },
  };
  // Jacobi (the diagonal's inverse), as the model solver's Gershgorin masses are a diagonal bound.
  const invDiag = Float64Array.from({ length: n }, (_, r) => 1 / A[r][r]);
  return { n, A, xStar, objective, invDiag, commits: () => commits };
}

describe('L-BFGS core', () => {
  it('finds the minimiser of a quadratic, never raising the energy and never moving a node past the cap', () => {
    const { n, xStar, objective, invDiag, commits } = quadratic(3);
    const maxMove = 0.5;
    const l = new Lbfgs(objective, new Float64Array(n), invDiag, { maxMove, converged: (norm) => norm <= 1e-10 });
    let prevE = l.energy, prevX = Float64Array.from(l.x), capped = 0;
    for (let k = 0; k < 500 && !l.done; k++) {
      l.step();
      // Armijo, up to the search's round-off allowance (a unit step may raise E by ≤ 1e-14·|E|).
      expect(l.energy).toBeLessThanOrEqual(prevE + 1e-14 * Math.abs(prevE));
      for (let o = 0; o < n; o += 3) {
        const move = Math.hypot(l.x[o] - prevX[o], l.x[o + 1] - prevX[o + 1], l.x[o + 2] - prevX[o + 2]);
        expect(move).toBeLessThanOrEqual(maxMove * (1 + 1e-12));
        if (move > 0.99 * maxMove) capped++;
      }
      prevE = l.energy; prevX = Float64Array.from(l.x);
    }
    expect(l.converged).toBe(true);
    expect(capped).toBeGreaterThan(0); // the start is ~2 from x*: the cap really acted
    expect(commits()).toBe(l.iterations + 1); // every accepted point (and the start) committed, no trial
    // ‖x − x*‖ ≤ ‖A⁻¹‖·‖∇E‖ ≤ 1e-10 (λ_min(A) ≥ 1): 1e-8 is loose by 100×.
    let err = 0;
    for (let i = 0; i < n; i++) err = Math.max(err, Math.abs(l.x[i] - xStar[i]));
    expect(err).toBeLessThan(1e-8);
  });

  it('needs fewer iterations than the preconditioned gradient alone (memory 1 vs 8 on the same quadratic)', () => {
    // With memory the curvature pairs do work: a wrong recursion (signs, order) loses this or diverges. Shift 1e-3:
    // κ ~ 1e4, where the diagonal alone is slow.
    const run = (memory: number) => {
      const { n, objective, invDiag } = quadratic(5, 1e-3);
      const l = new Lbfgs(objective, new Float64Array(n), invDiag, { memory, maxMove: 1e9, converged: (norm) => norm <= 1e-9 });
      for (let k = 0; k < 5000 && !l.done; k++) l.step();
      expect(l.converged).toBe(true);
      return l.iterations;
    };
    expect(run(8)).toBeLessThan(0.7 * run(1));
  });

  it('with H₀ an operator: A⁻¹ gives Newton\'s step, with or without pairs in memory', () => {
    const { n, A, xStar, objective, invDiag } = quadratic(5, 1e-3);
    // A⁻¹ by Gauss–Jordan (30×30, SPD: no pivoting needed).
    const m = A.map((r) => [...r]), inv = A.map((_, r) => A.map((__, c) => (r === c ? 1 : 0)));
    for (let c = 0; c < n; c++) {
      const d = m[c][c];
      for (let k = 0; k < n; k++) { m[c][k] /= d; inv[c][k] /= d; }
      for (let r = 0; r < n; r++) {
        if (r === c) continue;
        const f = m[r][c];
        for (let k = 0; k < n; k++) { m[r][k] -= f * m[c][k]; inv[r][k] -= f * inv[c][k]; }
      }
    }
    const exact = new Lbfgs(objective, new Float64Array(n), invDiag, { maxMove: 1e9, converged: (norm) => norm <= 1e-8 });
    exact.setPreconditioner((r, z) => { for (let i = 0; i < n; i++) { let s = 0; for (let k = 0; k < n; k++) s += inv[i][k] * r[k]; z[i] = s; } });
    exact.step();
    expect(exact.converged).toBe(true);
    expect(exact.iterations).toBe(1);
    // κ(A) ~ 1e4 with λ_min ≥ 1e-3: ‖x − x*‖ ≤ 1e-8 / 1e-3 = 1e-5.
    for (let i = 0; i < n; i++) expect(Math.abs(exact.x[i] - xStar[i])).toBeLessThan(1e-5);
    // With pairs in memory: on a quadratic every pair has y = A s, and the BFGS update of A⁻¹ by such a pair is A⁻¹
    // again, so after diagonal steps the operator A⁻¹ with all its pairs still gives Newton's step. A sign or order
    // slip in either loop of the recursion breaks that (the fallback to the plain gradient hides it elsewhere).
    const q = quadratic(5, 1e-3);
    const l = new Lbfgs(q.objective, new Float64Array(n), q.invDiag, { maxMove: 1e9, converged: (norm) => norm <= 1e-8 });
    for (let k = 0; k < 6; k++) l.step();
    expect(l.converged).toBe(false);
    const at = l.iterations;
    l.setPreconditioner((r, z) => { for (let i = 0; i < n; i++) { let s = 0; for (let k = 0; k < n; k++) s += inv[i][k] * r[k]; z[i] = s; } });
    l.step();
    expect(l.iterations).toBe(at + 1);
    expect(l.converged).toBe(true);
  });

  it('refuses bad options with the option named', () => {
    const { n, objective, invDiag } = quadratic(1);
    expect(() => new Lbfgs(objective, new Float64Array(n), invDiag, { memory: 0, maxMove: 1, converged: () => false })).toThrow(/memory/);
    expect(() => new Lbfgs(objective, new Float64Array(n), invDiag, { maxMove: 0, converged: () => false })).toThrow(/maxMove/);
    expect(() => new Lbfgs(objective, new Float64Array(n), new Float64Array(3), { maxMove: 1, converged: () => false })).toThrow(/invDiag/);
  });
});

describe('L-BFGS on the model energy converges to the Newton reference', () => {
  it('Miura 3×3 at 50 % from flat', () => {
    const model = miura(3);
    const ref = solveStatic(model, DEFAULT_PARAMS, 50);
    expect(ref.converged).toBe(true);
    const l = new LbfgsSolver(model, DEFAULT_PARAMS, 50);
    const p = l.iterate({ iterations: 20_000 });
    expect(p.converged).toBe(true);
    expect(p.residual).toBeLessThanOrEqual(1e-9);
    expect(alignedError(model.restPositions, ref.positions).max).toBeGreaterThan(0.05);
    expect(alignedError(l.positions, ref.positions).max).toBeLessThan(POS_TOL);
    expect(Math.abs(p.energy - ref.energy)).toBeLessThan(1e-9 * Math.max(1, Math.abs(ref.energy)));
  });

  it('with a fixed pin and a pull (a spring): the pin stays put, the shape is Newton\'s with the same pins', () => {
    const model = miura(2);
    const x0 = model.restPositions;
    const pins: Pin[] = [
      { node: 0, x: x0[0], y: x0[1], z: x0[2] },
      { node: model.nodeCount - 1, x: x0[3 * (model.nodeCount - 1)], y: x0[3 * (model.nodeCount - 1) + 1], z: x0[3 * (model.nodeCount - 1) + 2] + 0.2, stiffness: 5 },
    ];
    const ref = solveStatic(model, DEFAULT_PARAMS, 40, { pins });
    expect(ref.converged).toBe(true);
    const l = new LbfgsSolver(model, DEFAULT_PARAMS, 40, { pins });
    expect(l.iterate({ iterations: 20_000 }).converged).toBe(true);
    expect([l.positions[0], l.positions[1], l.positions[2]]).toEqual([x0[0], x0[1], x0[2]]);
    // One pin and one pull leave the turn about the line through them free: compare after alignment.
    expect(alignedError(model.restPositions, ref.positions).max).toBeGreaterThan(0.05);
    expect(alignedError(l.positions, ref.positions).max).toBeLessThan(POS_TOL);
  });

  it('sliced by iterations or by ms it reaches the same iterate as one call (the worker runs it in slices)', () => {
    const model = miura(3);
    const whole = new LbfgsSolver(model, DEFAULT_PARAMS, 50);
    whole.iterate({ iterations: 300 });
    const sliced = new LbfgsSolver(model, DEFAULT_PARAMS, 50);
    for (let k = 0; k < 30; k++) expect(sliced.iterate({ iterations: 10 }).iterations).toBe(Math.min(10 * (k + 1), whole.progress.iterations));
    expect(Array.from(sliced.positions)).toEqual(Array.from(whole.positions));
    // A 0 ms budget still takes one step (the check follows the step): progress every slice.
    const timed = new LbfgsSolver(model, DEFAULT_PARAMS, 50);
    expect(timed.iterate({ budgetMs: 0 }).iterations).toBe(1);
  });

  it('preconditioned by the Hessian factor (refreshed): the same reference, in a fraction of the iterations', () => {
    const model = miura(3);
    const ref = solveStatic(model, DEFAULT_PARAMS, 50);
    const diagonal = new LbfgsSolver(model, DEFAULT_PARAMS, 50);
    expect(diagonal.iterate({ iterations: 20_000 }).converged).toBe(true);
    const l = new LbfgsSolver(model, DEFAULT_PARAMS, 50, { preconditioner: 'hessian', refreshEvery: 10 });
    const p = l.iterate({ iterations: 20_000 });
    expect(p.converged).toBe(true);
    expect(p.factorizations).toBeGreaterThan(1); // refreshed, not only the start's
    expect(alignedError(l.positions, ref.positions).max).toBeLessThan(POS_TOL);
    // The curvature of the soft modes is in the factor, not in the diagonal: a factor that did nothing (or a solve
    // that returned the wrong vector) would not halve the iterations.
    expect(p.iterations).toBeLessThan(0.5 * diagonal.progress.iterations);
  });

  it('with the Hessian factor, sliced by a 0 ms factor budget it reaches the same iterate as one call', () => {
    const model = miura(2);
    const opts = { preconditioner: 'hessian', refreshEvery: 7 } as const;
    const whole = new LbfgsSolver(model, DEFAULT_PARAMS, 50, opts);
    whole.iterate({ iterations: 60 });
    const sliced = new LbfgsSolver(model, DEFAULT_PARAMS, 50, opts);
    let calls = 0;
    while (sliced.progress.iterations < 60 && !sliced.done) { sliced.iterate({ iterations: 1, factorBudgetMs: 0 }); calls++; }
    expect(calls).toBeGreaterThan(60 + new SparseSystem(model).chol.superCount); // every factor slice took a call of its own
    expect(sliced.progress.factorizations).toBe(whole.progress.factorizations);
    expect(Array.from(sliced.positions)).toEqual(Array.from(whole.positions));
  });

  it('names what is wrong with bad input', () => {
    const model = miura(1);
    expect(() => new LbfgsSolver(model, DEFAULT_PARAMS, 50, { pins: [{ node: 999, x: 0, y: 0, z: 0 }] })).toThrow(/pin node 999/);
    expect(() => new LbfgsSolver(model, DEFAULT_PARAMS, 50, { initial: new Float64Array(3) })).toThrow(/initial has 3 values/);
    expect(() => new LbfgsSolver(model, DEFAULT_PARAMS, 50, { tol: 0 })).toThrow(/tol/);
    expect(() => new LbfgsSolver(model, DEFAULT_PARAMS, 50).iterate({ iterations: -1 })).toThrow(/iterations/);
    expect(() => new LbfgsSolver(model, DEFAULT_PARAMS, 50, { preconditioner: 'newton' as 'hessian' })).toThrow(/preconditioner/);
    expect(() => new LbfgsSolver(model, DEFAULT_PARAMS, 50, { refreshEvery: -1 })).toThrow(/refreshEvery/);
  });
});

/**
 * A strip of 8 squares (two triangles each, flat facet creases across), its end pairs pinned 20 % closer together
 * than the rest length: the bars are compressed and it buckles up or down, two mirror-image equilibria.
 */
function bistableStrip() {
  const N = 8;
  const coords: number[][] = [], faces: number[][] = [];
  const creases: Record<string, { assignment: Assignment; angle: number | null }> = {};
  for (let i = 0; i <= N; i++) coords.push([i, 0], [i, 1]);
  for (let i = 0; i < N; i++) {
    const a = 2 * i, b = a + 1, c = a + 2, d = a + 3;
    faces.push([a, c, d], [a, d, b]);
    creases[`${a}-${d}`] = { assignment: 'F', angle: 0 };
    if (i > 0) creases[`${a}-${b}`] = { assignment: 'F', angle: 0 };
  }
  const model = compileModel(fromTriangles(coords, faces, creases));
  const rest = model.restPositions, shrink = 0.8, x0 = rest[0];
  const pins: Pin[] = [0, 1, 2 * N, 2 * N + 1].map((v) => ({
    node: v, x: v > 1 ? x0 + shrink * (rest[3 * v] - x0) : rest[3 * v], y: rest[3 * v + 1], z: rest[3 * v + 2],
  }));
  const cell = rest[6] - rest[0];
  /** The flat strip shortened to the pins, bowed by `amp` cells (sign: up or down). */
  const bowed = (amp: number) => {
    const x = Float64Array.from(rest);
    for (let v = 0; v < model.nodeCount; v++) {
      x[3 * v] = x0 + shrink * (x[3 * v] - x0);
      x[3 * v + 2] += amp * cell * Math.sin((Math.PI * Math.floor(v / 2)) / N);
    }
    return x;
  };
  // Soft facets, so that buckling beats compressing the bars.
  const params: SolverParams = { ...DEFAULT_PARAMS, kFacet: 0.05 };
  return { model, pins, bowed, params };
}

describe('L-BFGS stays on the branch it starts on', () => {
  it('a bistable strip started slightly up ends up, slightly down ends down (mirror images)', () => {
    const { model, pins, bowed, params } = bistableStrip();
    const up = solveStatic(model, params, 0, { pins, initial: bowed(0.3) });
    const down = solveStatic(model, params, 0, { pins, initial: bowed(-0.3) });
    expect(up.converged && down.converged).toBe(true);
    // The two really are distinct mirror images (z → −z), so "the near one" means something.
    for (let i = 2; i < up.positions.length; i += 3) expect(up.positions[i]).toBeCloseTo(-down.positions[i], 9);
    expect(alignedError(up.positions, down.positions).max).toBeGreaterThan(0.05);
    for (const [amp, near, far, preconditioner] of [[0.06, up, down, 'gershgorin'], [-0.06, down, up, 'gershgorin'], [0.06, up, down, 'hessian'], [-0.06, down, up, 'hessian']] as const) {
      // A bow of 0.06 cells: a fifth of the buckled height, nearer to one state than to the other. With the Hessian
      // factor too: its σ-shifted Newton-like steps still only descend under the per-node cap.
      const l = new LbfgsSolver(model, params, 0, { pins, initial: bowed(amp), preconditioner, refreshEvery: 10 });
      expect(l.iterate({ iterations: 20_000 }).converged).toBe(true);
      expect(alignedError(l.positions, near.positions).max).toBeLessThan(POS_TOL);
      expect(alignedError(l.positions, far.positions).max).toBeGreaterThan(0.05);
    }
  });
});
