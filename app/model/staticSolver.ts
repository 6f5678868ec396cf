// Converged reference: damped (Levenberg–Marquardt) Newton with Armijo line search on the same energy as the
// explicit solver. Hessian: bars analytic; creases and face angles k∇θ∇θᵀ analytic plus k(θ − θ*)∇²θ with ∇²θ
// from central differences of the analytic gradient (per element, 12×12 / 9×9). The rigid-body modes and the
// indefinite flat state are handled by the λI shift, which shrinks as steps succeed. Linear solve (`linear`): nested-
// dissection order + supernodal sparse Cholesky (sparseCholesky.ts), or truncated preconditioned CG (newtonKrylov.ts).
import type { OrigamiModel, Pin, SolverParams } from './types.ts';
import { createEvalState, evaluate, type EvalState } from './forces.ts';
import { EnvelopeMatrix, reverseCuthillMcKee } from './envelope.ts';
import { HessianAssembler, nodeGraph } from './hessian.ts';
import { KrylovSystem, type LinearOutcome, type StaticLinearSystem } from './newtonKrylov.ts';
import { SparseSystem } from './sparseCholesky.ts';
import { residual } from './metrics.ts';

export interface StaticOptions {
  /**
   * Relative residual to stop at (metrics.ts `residual`). Default 1e-9: float64 round-off puts a floor near 1e-10
   * at stiff material (EA 1e5) on a stress-free state.
   */
  tol?: number;
  maxIter?: number;
  /** Start, xyz per node, internal frame (default: the rest positions). */
  initial?: Float64Array;
  /** Unwrapped fold angles that go with `initial` (default: unwrapped from the rest angles). */
  initialAngles?: Float64Array;
  pins?: readonly Pin[];
  /** Constant external force per node (xyz, internal frame): energy −Σ F·x. */
  loads?: Float64Array;
  /** Largest node move per Newton step, internal units (default: the mean bar length): keeps to the fold branch. */
  maxStep?: number;
  /**
   * Newton step solve: 'cholesky' (sparse Cholesky, exact; default) or 'cg' (Newton–Krylov: truncated,
   * block-Jacobi preconditioned CG with an Eisenstat–Walker forcing term; scales better on thousands of nodes).
   */
  linear?: 'cholesky' | 'cg';
}

export interface StaticResult {
  positions: Float64Array;
  iterations: number;
  /** Relative residual at the end. */
  residual: number;
  converged: boolean;
  energy: number;
  /** Energy after each accepted step (index 0: the start), pulls included. */
  energies: number[];
  /** Unwrapped fold angle per crease at the end. */
  creaseAngles: Float64Array;
  /** CG iterations over all Newton steps (linear 'cg' only; 0 for 'cholesky'). */
  linearIterations: number;
}

export function solveStatic(
  model: OrigamiModel,
  params: SolverParams,
  foldPercent: number,
  opts: StaticOptions = {},
): StaticResult {
  const tol = opts.tol ?? 1e-9;
  const maxIter = opts.maxIter ?? 2000;
  const ff = foldPercent / 100;
  const n = model.nodeCount, ndof = 3 * n;
  const pins = opts.pins ?? [];
  const loads = opts.loads;
  let meanBar = 0;
  for (let b = 0; b < model.beamCount; b++) meanBar += model.beamRestLength[b] / model.beamCount;
  const maxStep = opts.maxStep ?? meanBar;

  const x = Float64Array.from(opts.initial ?? model.restPositions);
  const fixed = new Uint8Array(n);
  const pulls: Pin[] = [];
  for (const p of pins) {
    if (Number.isFinite(p.stiffness ?? Infinity)) pulls.push(p);
    else { fixed[p.node] = 1; x[3 * p.node] = p.x; x[3 * p.node + 1] = p.y; x[3 * p.node + 2] = p.z; }
  }
  const state: EvalState = createEvalState(model);
  if (opts.initialAngles) state.creaseAngle.set(opts.initialAngles);
  else evaluate(model, params, ff, x, null, state); // unwrap the start against the rest angles

  const assembler = new HessianAssembler(model, params, ff, pulls, fixed);
  const linear = opts.linear ?? 'cholesky';
  if (linear !== 'cholesky' && linear !== 'cg') throw new Error(`solveStatic: linear must be 'cholesky' or 'cg', got "${String(linear)}"`);
  const sys: StaticLinearSystem = linear === 'cg' ? new KrylovSystem(model) : new SparseSystem(model);
  const force = new Float64Array(ndof);
  const rhs = new Float64Array(ndof);
  const dx = new Float64Array(ndof);
  const trial = new Float64Array(ndof);
  const trialState: EvalState = { creaseAngle: new Float64Array(model.creaseCount) };

  const total = (pos: Float64Array, st: EvalState, out: Float64Array | null) => {
    let e = evaluate(model, params, ff, pos, out, st);
    for (const p of pulls) {
      const k = p.stiffness as number, o = 3 * p.node;
      const ux = p.x - pos[o], uy = p.y - pos[o + 1], uz = p.z - pos[o + 2];
      e += 0.5 * k * (ux * ux + uy * uy + uz * uz);
      if (out) { out[o] += k * ux; out[o + 1] += k * uy; out[o + 2] += k * uz; }
    }
    if (loads) {
      for (let d = 0; d < ndof; d++) e -= loads[d] * pos[d];
      if (out) for (let d = 0; d < ndof; d++) out[d] += loads[d];
    }
    if (out) for (let v = 0; v < n; v++) if (fixed[v]) out[3 * v] = out[3 * v + 1] = out[3 * v + 2] = 0;
    return e;
  };

  let energy = total(x, state, force);
  const energies = [energy];
  let lambda = 1e-8;
  const lambdaMin = 1e-12;
  let it = 0;
  let res = residual(model, params, ff, x, { state, pins, loads });
  let rel = res.relative;
  // Stop when, already within 100× of tol, the residual has stopped falling (a round-off floor above tol).
  let best = rel, bestAt = 0;
  while (rel > tol && it < maxIter && !(rel < 100 * tol && it - bestAt >= 20)) {
    it++;
    assembler.assemble(x, state, sys);
    const diagScale = sys.maxDiagonal() || 1;
    let accepted = false;
    let outcome: LinearOutcome = 'ok';
    for (let attempt = 0; attempt < 40 && !accepted; attempt++) {
      for (let t = 0; t < ndof; t++) rhs[t] = force[t]; // −∇E
      outcome = sys.solve(lambda * diagScale, rhs, dx, tol * res.scale);
      if (outcome === 'fail') { lambda = Math.max(lambda * 10, 1e-10); continue; }
      // Cap the largest node move.
      let big = 0;
      for (let v = 0; v < n; v++) big = Math.max(big, Math.hypot(dx[3 * v], dx[3 * v + 1], dx[3 * v + 2]));
      let t = big > maxStep ? maxStep / big : 1;
      let slope = 0;
      for (let d = 0; d < ndof; d++) slope -= force[d] * dx[d]; // ∇E·dx < 0 for a descent direction
      if (!(slope < 0)) { lambda *= 10; continue; }
      for (let half = 0; half < 30; half++, t *= 0.5) {
        for (let d = 0; d < ndof; d++) trial[d] = x[d] + t * dx[d];
        trialState.creaseAngle.set(state.creaseAngle);
        const e = total(trial, trialState, null);
        // Armijo with a round-off allowance: near the minimum, E changes by less than its own rounding error.
        if (e <= energy + 1e-4 * t * slope || (e - energy <= 1e-14 * Math.abs(energy) && t === 1)) {
          x.set(trial);
          state.creaseAngle.set(trialState.creaseAngle);
          energy = total(x, state, force);
          energies.push(energy);
          accepted = true;
          break;
        }
      }
      // Negative curvature (CG): the Hessian is indefinite here, so the shift grows as a failed factor would make it.
      if (!accepted) lambda *= 10;
      else if (outcome === 'ok') lambda = Math.max(lambda / 10, lambdaMin);
      else lambda = Math.max(lambda * 10, 1e-10);
    }
    res = residual(model, params, ff, x, { state, pins, loads });
    rel = res.relative;
    if (rel < 0.5 * best) { best = rel; bestAt = it; }
    if (!accepted) break;
  }
  return {
    positions: x,
    iterations: it,
    residual: rel,
    converged: rel <= tol,
    energy,
    energies,
    creaseAngles: Float64Array.from(state.creaseAngle),
    linearIterations: sys.linearIterations,
  };
}

/** The Hessian in RCM order, its envelope and factor: the direct backend before sparseCholesky.ts (kept as its baseline). */
export class EnvelopeSystem implements StaticLinearSystem {
  readonly linearIterations = 0;
  /** perm[node] = its place in the envelope order. */
  readonly perm: Int32Array;
  readonly H: EnvelopeMatrix;
  readonly L: EnvelopeMatrix;
  private readonly tmp: Float64Array;

  constructor(model: OrigamiModel) {
    const n = model.nodeCount;
    const { start, adj } = nodeGraph(model);
    this.perm = reverseCuthillMcKee(start, adj);
    const firstCol = new Int32Array(3 * n);
    for (let v = 0; v < n; v++) {
      let lo = this.perm[v];
      for (let t = start[v]; t < start[v + 1]; t++) lo = Math.min(lo, this.perm[adj[t]]);
      for (let d = 0; d < 3; d++) firstCol[3 * this.perm[v] + d] = 3 * lo;
    }
    this.H = new EnvelopeMatrix(firstCol);
    this.L = new EnvelopeMatrix(firstCol);
    this.tmp = new Float64Array(3 * n);
  }

  clear(): void {
    this.H.values.fill(0);
  }

  maxDiagonal(): number {
    let m = 0;
    for (let r = 0; r < this.H.n; r++) m = Math.max(m, Math.abs(this.H.get(r, r)));
    return m;
  }

  addBlock(nodes: ArrayLike<number>, count: number, B: Float64Array): void {
    const s = 3 * count;
    for (let p = 0; p < count; p++) {
      const rp = 3 * this.perm[nodes[p]];
      for (let q = 0; q <= p; q++) {
        const rq = 3 * this.perm[nodes[q]];
        for (let a = 0; a < 3; a++) {
          for (let b = 0; b < 3; b++) {
            if (p === q && b > a) continue;
            const v = 0.5 * (B[(3 * p + a) * s + 3 * q + b] + B[(3 * q + b) * s + 3 * p + a]);
            if (v !== 0) this.H.add(rp + a, rq + b, v);
          }
        }
      }
    }
  }

  addNodeDiagonal(node: number, v: number): void {
    const r = 3 * this.perm[node];
    for (let d = 0; d < 3; d++) this.H.add(r + d, r + d, v);
  }

  fixNode(node: number): void {
    const H = this.H, r = 3 * this.perm[node];
    for (let d = 0; d < 3; d++) {
      const row = r + d;
      const fc = H.firstCol[row];
      for (let c = fc; c <= row; c++) H.values[H.rowStart[row] + c - fc] = 0;
      for (let rr = row + 1; rr < H.n; rr++) {
        if (H.firstCol[rr] <= row) H.values[H.rowStart[rr] + row - H.firstCol[rr]] = 0;
      }
      H.values[H.rowStart[row] + row - fc] = 1;
    }
  }

  /** Solves (H + shift) dx = rhs in original node order; 'fail' when H + shift is not positive definite. */
  solve(shift: number, rhs: Float64Array, out: Float64Array): LinearOutcome {
    const H = this.H;
    if (shift !== 0) for (let r = 0; r < H.n; r++) H.values[H.rowStart[r] + r - H.firstCol[r]] += shift;
    const ok = H.factorInto(this.L);
    if (shift !== 0) for (let r = 0; r < H.n; r++) H.values[H.rowStart[r] + r - H.firstCol[r]] -= shift;
    if (!ok) return 'fail';
    const n = this.perm.length, t = this.tmp;
    for (let v = 0; v < n; v++) for (let d = 0; d < 3; d++) t[3 * this.perm[v] + d] = rhs[3 * v + d];
    this.L.solveFactored(t, t);
    for (let v = 0; v < n; v++) for (let d = 0; d < 3; d++) out[3 * v + d] = t[3 * this.perm[v] + d];
    return 'ok';
  }
}
