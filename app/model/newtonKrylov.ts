// Newton–Krylov step solve for the static solver (staticSolver.ts, linear 'cg'): the Hessian in 3×3 block sparse
// rows (the same element blocks as the envelope Cholesky, hessian.ts), truncated preconditioned CG in the
// Steihaug manner (stop on negative curvature and keep the last descent direction), a block-Jacobi
// preconditioner and the Eisenstat–Walker forcing term. On the 2,704-node box pleat at 50 % this lands where FIRE
// (the dynamics) goes, while the envelope Newton's LM steps from flat reach another equilibrium
// (docs/BENCHMARKS.md §Static solvers at scale). Memory and work per CG step grow as the node count,
// where the envelope factor grows as nodes × bandwidth².
import type { OrigamiModel } from './types.ts';
import { nodeGraph, type BlockSink } from './hessian.ts';

/** 'ok': a step; 'indefinite': a descent step, but negative curvature was met; 'fail': no step (raise the shift). */
export type LinearOutcome = 'ok' | 'indefinite' | 'fail';

/** A Hessian store that solves (H + shift·I) dx = rhs. */
export interface StaticLinearSystem extends BlockSink {
  /** CG iterations so far (0 for a direct solve). */
  readonly linearIterations: number;
  maxDiagonal(): number;
  /** `target`: the force norm the Newton loop stops at (lets an inexact solve stop early near the end). */
  solve(shift: number, rhs: Float64Array, out: Float64Array, target?: number): LinearOutcome;
}

/** y = A·x for a symmetric A. */
export interface LinearOperator {
  readonly n: number;
  apply(x: Float64Array, y: Float64Array): void;
}

export interface CgResult {
  iterations: number;
  /** A direction d with dᵀAd ≤ 0 was met (then x is the last iterate, or that direction if it came first). */
  negativeCurvature: boolean;
  /** ‖b − A x‖ / ‖b‖ at the end (recurrence value). */
  relativeResidual: number;
}

/** Preconditioned CG from x = 0, truncated on negative curvature. Scratch is allocated once per size. */
export class TruncatedCg {
  private readonly r: Float64Array;
  private readonly z: Float64Array;
  private readonly d: Float64Array;
  private readonly ad: Float64Array;

  constructor(readonly n: number) {
    this.r = new Float64Array(n);
    this.z = new Float64Array(n);
    this.d = new Float64Array(n);
    this.ad = new Float64Array(n);
  }

  /** Solves A x = b to ‖r‖ ≤ tol·‖b‖ or maxIter steps; `precond(r, z)` writes z = M⁻¹r (M symmetric positive definite). */
  solve(
    A: LinearOperator,
    precond: (r: Float64Array, z: Float64Array) => void,
    b: Float64Array,
    tol: number,
    maxIter: number,
    x: Float64Array,
  ): CgResult {
    const { n, r, z, d, ad } = this;
    if (A.n !== n || b.length !== n || x.length !== n) throw new Error(`TruncatedCg: sizes differ (solver ${n}, operator ${A.n}, b ${b.length}, x ${x.length})`);
    x.fill(0);
    r.set(b);
    const bNorm = Math.sqrt(dot(b, b));
    if (bNorm === 0) return { iterations: 0, negativeCurvature: false, relativeResidual: 0 };
    precond(r, z);
    d.set(z);
    let rz = dot(r, z);
    let rNorm = bNorm;
    for (let k = 0; k < maxIter; k++) {
      A.apply(d, ad);
      const curv = dot(d, ad);
      if (!(curv > 0)) {
        // Steihaug: keep the last iterate; at the first step that is zero, so take the preconditioned gradient.
        if (k === 0) x.set(d);
        return { iterations: k + 1, negativeCurvature: true, relativeResidual: rNorm / bNorm };
      }
      const alpha = rz / curv;
      for (let t = 0; t < n; t++) { x[t] += alpha * d[t]; r[t] -= alpha * ad[t]; }
      rNorm = Math.sqrt(dot(r, r));
      if (rNorm <= tol * bNorm) return { iterations: k + 1, negativeCurvature: false, relativeResidual: rNorm / bNorm };
      precond(r, z);
      const rzNext = dot(r, z);
      const beta = rzNext / rz;
      rz = rzNext;
      for (let t = 0; t < n; t++) d[t] = z[t] + beta * d[t];
    }
    return { iterations: maxIter, negativeCurvature: false, relativeResidual: rNorm / bNorm };
  }
}

function dot(a: Float64Array, b: Float64Array): number {
  let s = 0;
  for (let t = 0; t < a.length; t++) s += a[t] * b[t];
  return s;
}

/**
 * Eisenstat–Walker forcing term, their choice 2 (γ 0.9, exponent 2) with the safeguard against dropping too fast,
 * capped at etaMax, and not below what is needed to reach `target` from ‖F‖ (Kelley's 0.5·target/‖F‖).
 */
export function forcingTerm(norm: number, previousNorm: number | null, previousEta: number, target = 0, etaMax = 0.5): number {
  if (!(norm >= 0) || (previousNorm !== null && !(previousNorm > 0))) {
    throw new Error(`forcingTerm: force norms must be ≥ 0 (and the previous > 0), got ${norm} and ${previousNorm}`);
  }
  const gamma = 0.9;
  let eta = etaMax;
  if (previousNorm !== null) {
    eta = gamma * (norm / previousNorm) ** 2;
    const guard = gamma * previousEta ** 2;
    if (guard > 0.1) eta = Math.max(eta, guard);
    eta = Math.min(eta, etaMax);
  }
  if (norm > 0) eta = Math.max(eta, Math.min(etaMax, (0.5 * target) / norm));
  return Math.max(eta, 1e-12);
}

/** Symmetric matrix in 3×3 block sparse rows over the node graph (both triangles stored), with a shift. */
export class BlockSparseMatrix implements BlockSink, LinearOperator {
  readonly n: number;
  shift = 0;
  private readonly rowStart: Int32Array;
  private readonly col: Int32Array;
  /** Index of each node's own block. */
  private readonly diag: Int32Array;
  readonly values: Float64Array;

  constructor(model: OrigamiModel) {
    const nodes = model.nodeCount;
    const { start, adj } = nodeGraph(model);
    this.n = 3 * nodes;
    this.rowStart = new Int32Array(nodes + 1);
    for (let v = 0; v < nodes; v++) this.rowStart[v + 1] = this.rowStart[v] + start[v + 1] - start[v] + 1;
    this.col = new Int32Array(this.rowStart[nodes]);
    this.diag = new Int32Array(nodes);
    for (let v = 0; v < nodes; v++) {
      const o = this.rowStart[v];
      this.col[o] = v;
      this.diag[v] = o;
      this.col.set(adj.subarray(start[v], start[v + 1]), o + 1);
    }
    this.values = new Float64Array(9 * this.col.length);
  }

  private blockOf(v: number, w: number): number {
    for (let t = this.rowStart[v]; t < this.rowStart[v + 1]; t++) if (this.col[t] === w) return t;
    throw new Error(`BlockSparseMatrix: nodes ${v} and ${w} share no element`);
  }

  clear(): void {
    this.values.fill(0);
  }

  addBlock(nodes: ArrayLike<number>, count: number, B: Float64Array): void {
    const s = 3 * count, val = this.values;
    for (let p = 0; p < count; p++) {
      for (let q = 0; q < count; q++) {
        const o = 9 * this.blockOf(nodes[p], nodes[q]);
        for (let a = 0; a < 3; a++) {
          for (let b = 0; b < 3; b++) val[o + 3 * a + b] += 0.5 * (B[(3 * p + a) * s + 3 * q + b] + B[(3 * q + b) * s + 3 * p + a]);
        }
      }
    }
  }

  addNodeDiagonal(node: number, v: number): void {
    const o = 9 * this.diag[node];
    this.values[o] += v; this.values[o + 4] += v; this.values[o + 8] += v;
  }

  fixNode(node: number): void {
    const val = this.values;
    for (let t = this.rowStart[node]; t < this.rowStart[node + 1]; t++) {
      val.fill(0, 9 * t, 9 * t + 9);
      const w = this.col[t];
      if (w !== node) { const o = 9 * this.blockOf(w, node); val.fill(0, o, o + 9); }
    }
    this.addNodeDiagonal(node, 1);
  }

  maxDiagonal(): number {
    let m = 0;
    for (let v = 0; v < this.diag.length; v++) {
      const o = 9 * this.diag[v];
      m = Math.max(m, Math.abs(this.values[o]), Math.abs(this.values[o + 4]), Math.abs(this.values[o + 8]));
    }
    return m;
  }

  /** y = (H + shift·I) x. */
  apply(x: Float64Array, y: Float64Array): void {
    const { rowStart, col, values: val, shift } = this;
    for (let v = 0; v < this.diag.length; v++) {
      let y0 = shift * x[3 * v], y1 = shift * x[3 * v + 1], y2 = shift * x[3 * v + 2];
      for (let t = rowStart[v]; t < rowStart[v + 1]; t++) {
        const w = 3 * col[t], o = 9 * t;
        const x0 = x[w], x1 = x[w + 1], x2 = x[w + 2];
        y0 += val[o] * x0 + val[o + 1] * x1 + val[o + 2] * x2;
        y1 += val[o + 3] * x0 + val[o + 4] * x1 + val[o + 5] * x2;
        y2 += val[o + 6] * x0 + val[o + 7] * x1 + val[o + 8] * x2;
      }
      y[3 * v] = y0; y[3 * v + 1] = y1; y[3 * v + 2] = y2;
    }
  }

  /**
   * Block-Jacobi preconditioner of H + shift·I into `inv` (9 per node): the inverse of each node's 3×3 block
   * where that block is positive definite, else the reciprocal of its absolute diagonal.
   */
  blockJacobi(inv: Float64Array): void {
    const val = this.values, s = this.shift;
    for (let v = 0; v < this.diag.length; v++) {
      const o = 9 * this.diag[v], q = 9 * v;
      const a = val[o] + s, b = 0.5 * (val[o + 1] + val[o + 3]), c = 0.5 * (val[o + 2] + val[o + 6]);
      const e = val[o + 4] + s, f = 0.5 * (val[o + 5] + val[o + 7]), i = val[o + 8] + s;
      // Cofactors of the symmetric block [a b c; b e f; c f i].
      const A = e * i - f * f, B = c * f - b * i, C = b * f - c * e;
      const det = a * A + b * B + c * C;
      inv.fill(0, q, q + 9);
      if (a > 0 && a * e - b * b > 0 && det > 0) {
        inv[q] = A / det; inv[q + 1] = inv[q + 3] = B / det; inv[q + 2] = inv[q + 6] = C / det;
        inv[q + 4] = (a * i - c * c) / det; inv[q + 5] = inv[q + 7] = (b * c - a * f) / det;
        inv[q + 8] = (a * e - b * b) / det;
      } else {
        inv[q] = 1 / (Math.abs(a) || 1); inv[q + 4] = 1 / (Math.abs(e) || 1); inv[q + 8] = 1 / (Math.abs(i) || 1);
      }
    }
  }
}

/** The 'cg' backend of solveStatic. */
export class KrylovSystem extends BlockSparseMatrix implements StaticLinearSystem {
  linearIterations = 0;
  private readonly cg: TruncatedCg;
  private readonly inv: Float64Array;
  private readonly precond: (r: Float64Array, z: Float64Array) => void;
  private norm = -1;
  private eta = 0.5;

  constructor(model: OrigamiModel) {
    super(model);
    this.cg = new TruncatedCg(this.n);
    this.inv = new Float64Array(3 * this.n);
    const inv = this.inv;
    this.precond = (r, z) => {
      for (let v = 0, q = 0; v < r.length; v += 3, q += 9) {
        const r0 = r[v], r1 = r[v + 1], r2 = r[v + 2];
        z[v] = inv[q] * r0 + inv[q + 1] * r1 + inv[q + 2] * r2;
        z[v + 1] = inv[q + 3] * r0 + inv[q + 4] * r1 + inv[q + 5] * r2;
        z[v + 2] = inv[q + 6] * r0 + inv[q + 7] * r1 + inv[q + 8] * r2;
      }
    };
  }

  solve(shift: number, rhs: Float64Array, out: Float64Array, target = 0): LinearOutcome {
    const norm = Math.sqrt(dot(rhs, rhs));
    if (norm !== this.norm) {
      // A new Newton step (retries at a larger shift keep the same force and forcing term).
      this.eta = forcingTerm(norm, this.norm > 0 ? this.norm : null, this.eta, target);
      this.norm = norm;
    }
    this.shift = shift;
    this.blockJacobi(this.inv);
    const r = this.cg.solve(this, this.precond, rhs, this.eta, Math.max(100, this.n), out);
    this.linearIterations += r.iterations;
    return r.negativeCurvature ? 'indefinite' : 'ok';
  }
}
