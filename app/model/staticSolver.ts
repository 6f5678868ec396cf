// Converged reference: damped (Levenberg–Marquardt) Newton with Armijo line search on the same energy as the
// explicit solver. Hessian: bars analytic; creases and face angles k∇θ∇θᵀ analytic plus k(θ − θ*)∇²θ with ∇²θ
// from central differences of the analytic gradient (per element, 12×12 / 9×9). The rigid-body modes and the
// indefinite flat state are handled by the λI shift, which shrinks as steps succeed. Linear solve: RCM order +
// envelope Cholesky.
import { CREASE_FREE, type OrigamiModel, type Pin, type SolverParams } from './types.ts';
import { foldAngle } from './creaseForces.ts';
import { faceStiffness } from './creaseConstants.ts';
import { cornerAngle } from './faceForces.ts';
import { createEvalState, creaseStiffness, creaseTarget, evaluate, type EvalState } from './forces.ts';
import { EnvelopeMatrix, reverseCuthillMcKee } from './envelope.ts';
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

  const sys = new HessianSystem(model, params, ff, pulls, fixed);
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
  let rel = residual(model, params, ff, x, { state, pins, loads }).relative;
  // Stop when, already within 100× of tol, the residual has stopped falling (a round-off floor above tol).
  let best = rel, bestAt = 0;
  while (rel > tol && it < maxIter && !(rel < 100 * tol && it - bestAt >= 20)) {
    it++;
    sys.assemble(x, state);
    const diagScale = sys.maxDiagonal() || 1;
    let accepted = false;
    for (let attempt = 0; attempt < 40 && !accepted; attempt++) {
      if (!sys.factor(lambda * diagScale)) { lambda = Math.max(lambda * 10, 1e-10); continue; }
      for (let t = 0; t < ndof; t++) rhs[t] = force[t]; // −∇E
      sys.solve(rhs, dx);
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
      if (accepted) lambda = Math.max(lambda / 10, lambdaMin);
      else lambda *= 10;
    }
    rel = residual(model, params, ff, x, { state, pins, loads }).relative;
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
  };
}

const localFoldAngle = (pos: Float64Array, out: Float64Array) => foldAngle(pos, 0, 1, 2, 3, out);
const localCornerAngle = (pos: Float64Array, out: Float64Array) => cornerAngle(pos, 0, 1, 2, out);

/** The Hessian in RCM order, its envelope and factor. */
class HessianSystem {
  private readonly perm: Int32Array;
  private readonly H: EnvelopeMatrix;
  private readonly L: EnvelopeMatrix;
  private readonly local = new Float64Array(12);
  private readonly g = new Float64Array(12);
  private readonly gp = new Float64Array(12);
  private readonly gm = new Float64Array(12);
  private readonly block = new Float64Array(144);
  private readonly tmp: Float64Array;

  constructor(
    private readonly model: OrigamiModel,
    private readonly params: SolverParams,
    private readonly ff: number,
    private readonly pulls: readonly Pin[],
    private readonly fixed: Uint8Array,
  ) {
    const n = model.nodeCount;
    // Node graph from all elements.
    const nbr: Set<number>[] = Array.from({ length: n }, () => new Set<number>());
    const link = (list: Uint32Array, stride: number) => {
      for (let e = 0; e < list.length; e += stride) {
        for (let p = 0; p < stride; p++) for (let q = 0; q < stride; q++) if (p !== q) nbr[list[e + p]].add(list[e + q]);
      }
    };
    link(model.beams, 2);
    link(model.creases, 4);
    link(model.faces, 3);
    const start = new Int32Array(n + 1);
    for (let v = 0; v < n; v++) start[v + 1] = start[v] + nbr[v].size;
    const adj = new Int32Array(start[n]);
    for (let v = 0; v < n; v++) adj.set([...nbr[v]], start[v]);
    this.perm = reverseCuthillMcKee(start, adj);
    const firstCol = new Int32Array(3 * n);
    for (let v = 0; v < n; v++) {
      let lo = this.perm[v];
      for (const w of nbr[v]) lo = Math.min(lo, this.perm[w]);
      for (let d = 0; d < 3; d++) firstCol[3 * this.perm[v] + d] = 3 * lo;
    }
    this.H = new EnvelopeMatrix(firstCol);
    this.L = new EnvelopeMatrix(firstCol);
    this.tmp = new Float64Array(3 * n);
  }

  maxDiagonal(): number {
    let m = 0;
    for (let r = 0; r < this.H.n; r++) m = Math.max(m, Math.abs(this.H.get(r, r)));
    return m;
  }

  /** Adds the symmetric block B (size s×s, s = 3·nodes.length) for the given nodes. */
  private addBlock(nodes: ArrayLike<number>, count: number, B: Float64Array): void {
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

  assemble(x: Float64Array, state: EvalState): void {
    const { model, params } = this;
    this.H.values.fill(0);
    const B = this.block, nodes = new Int32Array(4);
    // Bars: k(ê êᵀ) + k (l − l0)/l (I − ê êᵀ), exact.
    for (let b = 0; b < model.beamCount; b++) {
      const p = model.beams[2 * b], q = model.beams[2 * b + 1];
      const d = this.g; // scratch: the bar vector
      d[0] = x[3 * p] - x[3 * q]; d[1] = x[3 * p + 1] - x[3 * q + 1]; d[2] = x[3 * p + 2] - x[3 * q + 2];
      const l = Math.hypot(d[0], d[1], d[2]), l0 = model.beamRestLength[b], k = params.EA / l0;
      const geo = l > 0 ? (k * (l - l0)) / l : 0;
      B.fill(0, 0, 36);
      for (let r = 0; r < 3; r++) {
        for (let c = 0; c < 3; c++) {
          const er = d[r] / l, ec = d[c] / l;
          const v = k * er * ec + geo * ((r === c ? 1 : 0) - er * ec);
          B[r * 6 + c] = v; B[(r + 3) * 6 + c + 3] = v; B[r * 6 + c + 3] = -v; B[(r + 3) * 6 + c] = -v;
        }
      }
      nodes[0] = p; nodes[1] = q;
      this.addBlock(nodes, 2, B);
    }
    // Creases: k ∇θ∇θᵀ + k(θ − θ*) ∇²θ.
    for (let c = 0; c < model.creaseCount; c++) {
      if (model.creaseKind[c] === CREASE_FREE) continue;
      const k = creaseStiffness(model, params, c);
      if (k === 0) continue;
      for (let t = 0; t < 4; t++) nodes[t] = model.creases[4 * c + t];
      const stress = k * (state.creaseAngle[c] - creaseTarget(model, this.ff, c));
      this.secondOrder(x, nodes, 4, model.creaseRestLength[c], k, stress, localFoldAngle);
      this.addBlock(nodes, 4, B);
    }
    // Face-angle springs.
    const kFace = faceStiffness(model, params);
    if (kFace !== 0) {
      for (let f = 0; f < model.faceCount; f++) {
        for (let corner = 0; corner < 3; corner++) {
          nodes[0] = model.faces[3 * f + corner];
          nodes[1] = model.faces[3 * f + ((corner + 1) % 3)];
          nodes[2] = model.faces[3 * f + ((corner + 2) % 3)];
          const alpha = cornerAngle(x, nodes[0], nodes[1], nodes[2]);
          const stress = kFace * (alpha - model.faceRestAngles[3 * f + corner]);
          let lmin = Infinity;
          for (let a = 0; a < 3; a++) {
            const u = nodes[a], v = nodes[(a + 1) % 3];
            lmin = Math.min(lmin, Math.hypot(x[3 * u] - x[3 * v], x[3 * u + 1] - x[3 * v + 1], x[3 * u + 2] - x[3 * v + 2]));
          }
          this.secondOrder(x, nodes, 3, lmin, kFace, stress, localCornerAngle);
          this.addBlock(nodes, 3, B);
        }
      }
    }
    for (const p of this.pulls) {
      const r = 3 * this.perm[p.node];
      for (let d = 0; d < 3; d++) this.H.add(r + d, r + d, p.stiffness as number);
    }
    // Fixed nodes: identity rows (their step is zero).
    for (let v = 0; v < model.nodeCount; v++) {
      if (!this.fixed[v]) continue;
      const r = 3 * this.perm[v];
      for (let d = 0; d < 3; d++) {
        const row = r + d;
        const fc = this.H.firstCol[row];
        for (let c = fc; c <= row; c++) this.H.values[this.H.rowStart[row] + c - fc] = 0;
        for (let rr = row + 1; rr < this.H.n; rr++) {
          if (this.H.firstCol[rr] <= row) this.H.values[this.H.rowStart[rr] + row - this.H.firstCol[rr]] = 0;
        }
        this.H.values[this.H.rowStart[row] + row - fc] = 1;
      }
    }
  }

  /**
   * Fills this.block with k ∇φ∇φᵀ + stress·∇²φ for a scalar φ of `count` nodes. ∇²φ by central differences of the
   * analytic gradient with step 1e-5 × `length`: truncation ~1e-10, round-off ~1e-11 relative.
   */
  private secondOrder(
    x: Float64Array,
    nodes: Int32Array,
    count: number,
    length: number,
    k: number,
    stress: number,
    phi: (pos: Float64Array, out: Float64Array) => number,
  ): void {
    const s = 3 * count, B = this.block, loc = this.local, g = this.g;
    for (let t = 0; t < count; t++) for (let d = 0; d < 3; d++) loc[3 * t + d] = x[3 * nodes[t] + d];
    phi(loc, g);
    for (let r = 0; r < s; r++) for (let c = 0; c < s; c++) B[r * s + c] = k * g[r] * g[c];
    if (stress === 0) return;
    const h = 1e-5 * length;
    for (let c = 0; c < s; c++) {
      const x0 = loc[c];
      loc[c] = x0 + h; phi(loc, this.gp);
      loc[c] = x0 - h; phi(loc, this.gm);
      loc[c] = x0;
      for (let r = 0; r < s; r++) B[r * s + c] += (stress * (this.gp[r] - this.gm[r])) / (2 * h);
    }
  }

  factor(shift: number): boolean {
    const H = this.H;
    if (shift !== 0) for (let r = 0; r < H.n; r++) H.values[H.rowStart[r] + r - H.firstCol[r]] += shift;
    const ok = H.factorInto(this.L);
    if (shift !== 0) for (let r = 0; r < H.n; r++) H.values[H.rowStart[r] + r - H.firstCol[r]] -= shift;
    return ok;
  }

  /** Solves (H + shift) dx = rhs in original node order. */
  solve(rhs: Float64Array, out: Float64Array): void {
    const n = this.model.nodeCount, t = this.tmp;
    for (let v = 0; v < n; v++) for (let d = 0; d < 3; d++) t[3 * this.perm[v] + d] = rhs[3 * v + d];
    this.L.solveFactored(t, t);
    for (let v = 0; v < n; v++) for (let d = 0; d < 3; d++) out[3 * v + d] = t[3 * this.perm[v] + d];
  }
}
