// The sparse Cholesky (app/model/sparseCholesky.ts): its orders are permutations; its factor against a dense
// Cholesky of the same permuted matrix (random SPD matrices with a model's node-graph pattern, and a model's H + σD),
// entry by entry, with the dense factor's entries outside the symbolic pattern exactly zero; the solve's residual at
// float64 round-off and its error within the condition number's bound; the counted multiply-adds against the
// symbolic count; a matrix that is not positive definite reported; a work-sliced HessianFactor bit for bit one call.
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { HessianAssembler, nodeGraph } from '../../../app/model/hessian.ts';
import { HessianFactor } from '../../../app/model/hessianFactor.ts';
import { LbfgsSolver } from '../../../app/model/lbfgs.ts';
import { gershgorinMasses } from '../../../app/model/nodeMasses.ts';
import { reverseCuthillMcKee } from '../../../app/model/envelope.ts';
import { flatCoordinates, minimumDegree, nestedDissection, SparseCholesky, SparseSystem } from '../../../app/model/sparseCholesky.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../../../app/model/types.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { rng } from './rng.ts';

const EPS = 2 ** -52;

function miura(cells: number): OrigamiModel {
  return compileModel(miuraOri({ cellsX: cells, cellsY: cells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
}

const isPermutation = (p: Int32Array) => {
  const seen = new Uint8Array(p.length);
  for (const v of p) { if (!(v >= 0 && v < p.length) || seen[v]) return false; seen[v] = 1; }
  return true;
};

/** The matrix a SparseSystem holds, densely in the model's order: the system's own sums applied to unit vectors. */
function denseOf(sys: SparseSystem, n: number, shiftDiag?: (r: number) => number): Float64Array {
  // Factor-free read-out: load L's copy of H and read it through the pattern (lower triangle, factor order).
  sys.load();
  const a = new Float64Array(n * n);
  const chol = sys.chol, perm = sys.perm;
  for (let u = 0; u < n / 3; u++) {
    for (let w = 0; w < n / 3; w++) {
      for (let da = 0; da < 3; da++) {
        for (let db = 0; db < 3; db++) {
          const r = 3 * perm[u] + da, c = 3 * perm[w] + db;
          const p = r >= c ? chol.position(r, c) : chol.position(c, r);
          a[(3 * u + da) * n + 3 * w + db] = p >= 0 ? chol.values[p] : 0;
        }
      }
    }
  }
  if (shiftDiag) for (let r = 0; r < n; r++) a[r * (n + 1)] += shiftDiag(r);
  return a;
}

/** Dense Cholesky (lower, row-major) of a (n×n); null when a pivot is not positive. */
function denseCholesky(a: Float64Array, n: number): Float64Array | null {
  const l = new Float64Array(n * n);
  for (let i = 0; i < n; i++) {
    for (let j = 0; j <= i; j++) {
      let s = a[i * n + j];
      for (let k = 0; k < j; k++) s -= l[i * n + k] * l[j * n + k];
      if (i === j) { if (!(s > 0)) return null; l[i * n + i] = Math.sqrt(s); } else l[i * n + j] = s / l[j * n + j];
    }
  }
  return l;
}

/** A random SPD matrix with the model's node-graph pattern: random 3×3 couplings, diagonally dominant diagonal. */
function randomSystem(model: OrigamiModel, seed: number, order: 'nd' | 'md' | 'rcm' = 'nd') {
  const sys = new SparseSystem(model, order);
  const rand = rng(seed), n = model.nodeCount;
  const { start, adj } = nodeGraph(model);
  const rowSum = new Float64Array(3 * n);
  const B = new Float64Array(36);
  sys.clear();
  for (let u = 0; u < n; u++) {
    for (let t = start[u]; t < start[u + 1]; t++) {
      const w = adj[t];
      if (w < u) continue;
      B.fill(0);
      for (let a = 0; a < 3; a++) {
        for (let b = 0; b < 3; b++) {
          const v = 2 * rand() - 1;
          B[a * 6 + 3 + b] = v; B[(3 + b) * 6 + a] = v;
          rowSum[3 * u + a] += Math.abs(v); rowSum[3 * w + b] += Math.abs(v);
        }
      }
      sys.addBlock([u, w], 2, B);
    }
  }
  const D = new Float64Array(9);
  for (let u = 0; u < n; u++) {
    D.fill(0);
    for (let a = 0; a < 3; a++) D[a * 4] = rowSum[3 * u + a] + 0.1 + rand();
    sys.addBlock([u], 1, D);
  }
  return sys;
}

/** ‖b − A x‖∞ / (‖A‖∞ ‖x‖∞) and the dense solve's vector. */
function residualOf(a: Float64Array, n: number, x: Float64Array, b: Float64Array) {
  let r = 0, an = 0, xn = 0;
  for (let i = 0; i < n; i++) {
    let s = b[i], row = 0;
    for (let j = 0; j < n; j++) { s -= a[i * n + j] * x[j]; row += Math.abs(a[i * n + j]); }
    r = Math.max(r, Math.abs(s)); an = Math.max(an, row); xn = Math.max(xn, Math.abs(x[i]));
  }
  return r / (an * xn);
}

/** The factor against the dense Cholesky of P A Pᵀ: inside the pattern to round-off, outside it exactly zero. */
function expectFactorMatchesDense(sys: SparseSystem, a: Float64Array, n: number) {
  const perm = sys.perm, pa = new Float64Array(n * n);
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      const pi = 3 * perm[Math.floor(i / 3)] + (i % 3), pj = 3 * perm[Math.floor(j / 3)] + (j % 3);
      pa[pi * n + pj] = a[i * n + j];
    }
  }
  const l = denseCholesky(pa, n);
  expect(l).not.toBeNull();
  const dense = l as Float64Array;
  let lmax = 0;
  for (const v of dense) lmax = Math.max(lmax, Math.abs(v));
  let worst = 0, outside = 0;
  for (let r = 0; r < n; r++) {
    for (let c = 0; c <= r; c++) {
      const p = sys.chol.position(r, c);
      if (p < 0) outside = Math.max(outside, Math.abs(dense[r * n + c]));
      else worst = Math.max(worst, Math.abs(sys.chol.values[p] - dense[r * n + c]));
    }
  }
  // Same operations in a different order: each entry's sum of ≤ n products differs by ~n·ε·max|L|².
  expect(worst).toBeLessThan(n * EPS * Math.max(1, lmax * lmax) * 10);
  // Outside the symbolic pattern every product in the dense recurrence has a zero factor: exactly 0.
  expect(outside).toBe(0);
}

describe('sparse Cholesky', () => {
  it('its node orders are permutations, the factor order too, and nested dissection fills less than RCM', () => {
    const model = miura(10);
    const { start, adj } = nodeGraph(model);
    const nd = nestedDissection(start, adj, flatCoordinates(model));
    const md = minimumDegree(start, adj);
    expect(isPermutation(nd)).toBe(true);
    expect(isPermutation(md)).toBe(true);
    expect(isPermutation(new SparseSystem(model).perm)).toBe(true);
    const nnz = (o: Int32Array) => new SparseCholesky(start, adj, o).nnz;
    // Measured 106k (ND) and 100k (MD) against 129k (RCM) at 441 nodes (bench/experiments/sparseOrder.ts).
    expect(nnz(nd)).toBeLessThan(0.9 * nnz(reverseCuthillMcKee(start, adj)));
    expect(nnz(md)).toBeLessThan(0.9 * nnz(reverseCuthillMcKee(start, adj)));
  });

  for (const order of ['nd', 'md', 'rcm'] as const) {
    it(`factors random SPD matrices with a model's pattern as a dense Cholesky does (${order})`, () => {
      const model = miura(3);
      const n = 3 * model.nodeCount;
      for (const seed of [1, 2]) {
        const sys = randomSystem(model, seed, order);
        const a = denseOf(sys, n);
        sys.load();
        let counted = 0;
        sys.chol.begin();
        while (!sys.chol.done) { const w = sys.chol.factorNext(); expect(w).toBeGreaterThanOrEqual(0); counted += w; }
        expect(counted).toBe(sys.chol.flops);
        expectFactorMatchesDense(sys, a, n);
      }
    });
  }

  it("solves a model's H + σD to round-off, within the condition number's error bound", () => {
    const model = miura(3);
    const l = new LbfgsSolver(model, DEFAULT_PARAMS, 50);
    l.iterate({ iterations: 15 });
    const x = Float64Array.from(l.positions), state = { creaseAngle: Float64Array.from(l.creaseAngles) };
    const n = 3 * model.nodeCount, fixed = new Uint8Array(model.nodeCount);
    const sys = new SparseSystem(model);
    new HessianAssembler(model, DEFAULT_PARAMS, 0.5, [], fixed).assemble(x, state, sys);
    const mass = gershgorinMasses(model, DEFAULT_PARAMS, x);
    const sigma = 1e-2; // H is indefinite off equilibrium; 1e-2 makes H + σD positive definite here
    const a = denseOf(sys, n, (r) => sigma * mass[Math.floor(r / 3)]);
    const b = Float64Array.from({ length: n }, (_, i) => Math.cos(3 * i));
    const z = new Float64Array(n);
    // solve() takes a uniform shift; the σD shift goes through load / addDiagonal as HessianFactor does it.
    sys.load();
    for (let v = 0; v < model.nodeCount; v++) for (let d = 0; d < 3; d++) sys.addDiagonal(v, d, sigma * mass[v]);
    expect(sys.chol.factor()).toBe(true);
    expectFactorMatchesDense(sys, a, n);
    sys.solveFactored(b, z);
    // Cholesky is backward stable: (A + ΔA) z = b with |ΔA| ≤ γ(n+1)|L||Lᵀ|, so ‖b − Az‖ ≤ ~n·ε·‖A‖‖z‖.
    expect(residualOf(a, n, z, b)).toBeLessThan(n * EPS);
    // The error against the dense solve is then bounded by κ(A) times that.
    const lDense = denseCholesky(a, n) as Float64Array;
    const y = Float64Array.from(b);
    for (let i = 0; i < n; i++) { let s = y[i]; for (let k = 0; k < i; k++) s -= lDense[i * n + k] * y[k]; y[i] = s / lDense[i * n + i]; }
    for (let i = n - 1; i >= 0; i--) { let s = y[i]; for (let k = i + 1; k < n; k++) s -= lDense[k * n + i] * y[k]; y[i] = s / lDense[i * n + i]; }
    let an = 0, ainv = 0, err = 0, yn = 0;
    for (let i = 0; i < n; i++) { let s = 0; for (let j = 0; j < n; j++) s += Math.abs(a[i * n + j]); an = Math.max(an, s); }
    // ‖A⁻¹‖∞ from the dense factor's columns of A⁻¹.
    const e = new Float64Array(n);
    const inv = new Float64Array(n * n);
    for (let c = 0; c < n; c++) {
      e.fill(0); e[c] = 1;
      for (let i = 0; i < n; i++) { let s = e[i]; for (let k = 0; k < i; k++) s -= lDense[i * n + k] * e[k]; e[i] = s / lDense[i * n + i]; }
      for (let i = n - 1; i >= 0; i--) { let s = e[i]; for (let k = i + 1; k < n; k++) s -= lDense[k * n + i] * e[k]; e[i] = s / lDense[i * n + i]; }
      for (let i = 0; i < n; i++) inv[i * n + c] = e[i];
    }
    for (let i = 0; i < n; i++) { let s = 0; for (let j = 0; j < n; j++) s += Math.abs(inv[i * n + j]); ainv = Math.max(ainv, s); }
    for (let i = 0; i < n; i++) { err = Math.max(err, Math.abs(z[i] - y[i])); yn = Math.max(yn, Math.abs(y[i])); }
    const kappa = an * ainv;
    expect(kappa).toBeGreaterThan(10); // not a trivially conditioned matrix
    expect(err / yn).toBeLessThan(2 * n * EPS * kappa);
  });

  it('reports a matrix that is not positive definite', () => {
    const model = miura(2);
    const n = 3 * model.nodeCount;
    const sys = randomSystem(model, 3);
    sys.addNodeDiagonal(model.nodeCount - 1, -1e6); // one very negative diagonal: an eigenvalue below zero
    const out = new Float64Array(n);
    expect(sys.solve(0, new Float64Array(n).fill(1), out)).toBe('fail');
    sys.load();
    expect(sys.chol.factor()).toBe(false);
    // A shift large enough makes it positive definite again.
    expect(sys.solve(2e6, new Float64Array(n).fill(1), out)).toBe('ok');
  });

  it('a HessianFactor sliced by a work budget of one multiply-add is bit for bit the one-call factor', () => {
    const model = miura(4);
    const l = new LbfgsSolver(model, DEFAULT_PARAMS, 50);
    l.iterate({ iterations: 10 });
    const x = Float64Array.from(l.positions), state = { creaseAngle: Float64Array.from(l.creaseAngles) };
    const fixed = new Uint8Array(model.nodeCount);
    const whole = new HessianFactor(model, DEFAULT_PARAMS, 0.5, [], fixed);
    whole.begin(x, state);
    expect(whole.advance()).toBe(true);
    const sliced = new HessianFactor(model, DEFAULT_PARAMS, 0.5, [], fixed);
    sliced.begin(x, state);
    let calls = 0;
    while (!sliced.advance(Infinity, 1)) calls++;
    expect(calls).toBeGreaterThanOrEqual(sliced.slices);
    expect(sliced.ready && whole.ready).toBe(true);
    expect(sliced.sigma).toBe(whole.sigma);
    expect(Array.from(sliced.values)).toEqual(Array.from(whole.values));
  });

  it("a second system on the same model reuses the symbolic analysis but not the first one's values", () => {
    const model = miura(3);
    const first = randomSystem(model, 5), second = randomSystem(model, 5);
    expect(second.perm).toBe(first.perm); // the cached analysis
    expect(second.chol.values).not.toBe(first.chol.values);
    first.load(); second.load();
    expect(first.chol.factor() && second.chol.factor()).toBe(true);
    expect(Array.from(second.chol.values)).toEqual(Array.from(first.chol.values));
    const other = randomSystem(model, 6);
    other.load();
    expect(other.chol.factor()).toBe(true);
    expect(Array.from(first.chol.values)).toEqual(Array.from(second.chol.values)); // untouched by the third
    const b = Float64Array.from({ length: 3 * model.nodeCount }, (_, i) => Math.sin(i)), z1 = new Float64Array(b.length), z2 = new Float64Array(b.length);
    first.solveFactored(b, z1); second.solveFactored(b, z2);
    expect(Array.from(z2)).toEqual(Array.from(z1));
  });

  it('names a wrong-sized order', () => {
    expect(() => new SparseSystem(miura(1), new Int32Array(2))).toThrow(/order has 2 entries/);
  });
});
