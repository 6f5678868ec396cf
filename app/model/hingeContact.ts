// The contact term's hinge part: the two triangles of a crease share an edge, so the pair lists leave them out (rest
// neighbours), and a flap driven past ±180° about its own hinge would pass through its neighbour. Each hinge instead
// gets a barrier on its fold angle: gap g = h·(π − |ρ|), the arc its far node still has to go to lie flat on the
// other face (h: the smaller rest height of the two flap nodes, at least 1.5 t), the same barrier as the pairs'.
// docs/decisions/hinge-contact.md.
import { barrier, REST_NEIGHBOUR_THICKNESSES, stepLength } from './contactBarrier.ts';
import { foldAngle, MIN_FLAP_HEIGHT } from './creaseForces.ts';
import type { OrigamiModel } from './types.ts';

/** A step may close at most this share of a hinge's remaining angle (as the pairs' CLOSE_SHARE). */
const CLOSE_SHARE = 0.9;
/** Nodes may move this many thicknesses from the last full pass before the next: the skip list's budget. */
const SKIP_BUDGET_THICKNESSES = 1;
/** Relative slack on the skip tests, far above the rounding of ψ (a few ulps of π) and of the bounds themselves. */
const SLACK = 1e-6;

export class HingeBarrier {
  /** Hinges within the barrier (g < t) at the last evaluation. */
  active = 0;
  private readonly model: OrigamiModel;
  private readonly t: number;
  private readonly kappa: number;
  /** Far-edge height h per crease (rest, floored at 1.5 t). */
  readonly height: Float64Array;
  /** Remaining angle π − |ρ| per crease at the last evaluation. */
  private readonly psi: Float64Array;
  /** Per crease, bounds on |∇ρ| at nodes i, j, k, l at the last evaluation (the step bound's weights). */
  private readonly weight: Float64Array;
  /** Per crease, the longest node step that cannot close CLOSE_SHARE of its remaining angle (to first order). */
  private readonly room: Float64Array;
  /** Creases whose room was below `watchStep` at the last evaluation: the only ones limit must visit. */
  private readonly watch: Int32Array;
  private nWatch = 0;
  /** The step length the watch list covers: twice the last step's longest (Infinity until a step was seen). */
  private watchStep = Infinity;
  /** The watchStep the current watch list was made with. */
  private watchMade = Infinity;
  private readonly grad = new Float64Array(12);
  private readonly rep = new Float64Array(1);
  /** Positions at the last full pass; every node within `budget` of them keeps the skipped creases' barriers 0. */
  private readonly x0: Float64Array;
  private readonly budget: number;
  private haveFull = false;
  /** Creases evaluated between full passes (`near`) and those skipped (`far`), from the last full pass. */
  private readonly near: Int32Array;
  private nNear = 0;
  private readonly far: Int32Array;
  private nFar = 0;
  /** A step no longer than this cannot cap a skipped crease while nodes stay within `budget` (see limit). */
  private farRoom = Infinity;
  /** Whether the far creases' psi, weight and room are older than the last addForces. */
  private farStale = false;
  /** Creases evaluated by the last addForces (for tests: the skip must never change a result). */
  evaluated = 0;

  constructor(model: OrigamiModel, thickness: number, kappa: number) {
    this.model = model;
    this.t = thickness;
    this.kappa = kappa;
    const n = model.creaseCount;
    this.height = new Float64Array(n);
    this.psi = new Float64Array(n).fill(Math.PI);
    this.weight = new Float64Array(4 * n);
    this.room = new Float64Array(n).fill(Infinity);
    this.watch = new Int32Array(n);
    this.near = new Int32Array(n);
    this.far = new Int32Array(n);
    this.x0 = new Float64Array(3 * model.nodeCount);
    this.budget = SKIP_BUDGET_THICKNESSES * thickness;
    const r = model.restPositions;
    for (let c = 0; c < n; c++) {
      const [i, j, k, l] = [0, 1, 2, 3].map((s) => model.creases[4 * c + s]);
      const h = Math.min(distToLine(r, i, j, k), distToLine(r, l, j, k));
      this.height[c] = Math.max(h, REST_NEIGHBOUR_THICKNESSES * thickness);
    }
  }

  /**
   * Barrier energy of all hinges at x, its forces (the exact negative gradient) added into f. One pass per crease:
   * the fold angle (as foldAngle) and bounds on its gradient's norms for limit; the gradient itself only where active.
   * Between full passes only the `near` creases are visited: the others' barriers are provably 0 (skipBounds).
   */
  addForces(x: Float64Array, f: Float64Array): number {
    const full = !this.haveFull || this.displacement(x) > this.budget;
    const count = full ? this.model.creaseCount : this.nNear;
    const watchStep = this.watchStep;
    let energy = 0, active = 0, nWatch = 0;
    if (full) { this.nNear = 0; this.nFar = 0; this.farRoom = Infinity; }
    for (let q = 0; q < count; q++) {
      const c = full ? q : this.near[q];
      const rho = this.measure(x, c);
      if (this.room[c] < watchStep) this.watch[nWatch++] = c;
      if (full) this.classify(x, c);
      const h = this.height[c], g = h * this.psi[c];
      if (g >= this.t || g <= 0) continue;
      active++;
      energy += this.force(x, f, c, rho);
    }
    if (full) { this.x0.set(x); this.haveFull = true; }
    this.farStale = !full;
    this.evaluated = count;
    this.active = active;
    this.nWatch = nWatch;
    this.watchMade = watchStep;
    return energy;
  }

  /** Crease c's barrier energy at x (active: 0 < g < t), its forces added into f. */
  private force(x: Float64Array, f: Float64Array, c: number, rho: number): number {
    const { creases } = this.model, grad = this.grad;
    const i = creases[4 * c], j = creases[4 * c + 1], k = creases[4 * c + 2], l = creases[4 * c + 3];
    const h = this.height[c];
    const energy = barrier(h * this.psi[c], this.t, this.kappa, this.rep);
    foldAngle(x, i, j, k, l, grad);
    // f = −b'(g) ∂g/∂x, ∂g/∂x = −h sign(ρ) ∂ρ/∂x: pushes |ρ| back from π.
    const s = -this.rep[0] * h * Math.sign(rho);
    addScaled(f, i, grad, 0, s);
    addScaled(f, j, grad, 3, s);
    addScaled(f, k, grad, 6, s);
    addScaled(f, l, grad, 9, s);
    return energy;
  }

  /** Crease c's fold angle ρ at x (returned), its remaining angle, gradient-norm bounds and room (stored). */
  private measure(x: Float64Array, c: number): number {
    const creases = this.model.creases, wt = this.weight;
    const i = creases[4 * c], j = creases[4 * c + 1], k = creases[4 * c + 2], l = creases[4 * c + 3];
    const i3 = 3 * i, j3 = 3 * j, k3 = 3 * k, l3 = 3 * l;
    const xj = x[j3], yj = x[j3 + 1], zj = x[j3 + 2], xk = x[k3], yk = x[k3 + 1], zk = x[k3 + 2];
    const aix = x[i3] - xj, aiy = x[i3 + 1] - yj, aiz = x[i3 + 2] - zj;
    const ex = xk - xj, ey = yk - yj, ez = zk - zj;
    const blx = xk - x[l3], bly = yk - x[l3 + 1], blz = zk - x[l3 + 2];
    const mx = aiy * ez - aiz * ey, my = aiz * ex - aix * ez, mz = aix * ey - aiy * ex;
    const nx = bly * ez - blz * ey, ny = blz * ex - blx * ez, nz = blx * ey - bly * ex;
    const e2 = ex * ex + ey * ey + ez * ez, e = Math.sqrt(e2);
    const cx = my * nz - mz * ny, cy = mz * nx - mx * nz, cz = mx * ny - my * nx;
    const rho = Math.atan2(e > 0 ? (cx * ex + cy * ey + cz * ez) / e : 0, mx * nx + my * ny + mz * nz);
    const psi = Math.PI - Math.abs(rho);
    this.psi[c] = psi;
    // |∇_i ρ| = |e||m|/|m|², |∇_l ρ| likewise (|m|² floored as in foldAngle); ∇_j = (a−1)∇_i − b∇_l and
    // ∇_k = (b−1)∇_l − a∇_i bound the hinge nodes' by the triangle inequality.
    const floor = MIN_FLAP_HEIGHT * e2 * (MIN_FLAP_HEIGHT * e2);
    const mm = mx * mx + my * my + mz * mz, nn = nx * nx + ny * ny + nz * nz;
    const gi = e2 > 0 ? (e * Math.sqrt(mm)) / Math.max(mm, floor) : 0, gl = e2 > 0 ? (e * Math.sqrt(nn)) / Math.max(nn, floor) : 0;
    const a = e2 > 0 ? (aix * ex + aiy * ey + aiz * ez) / e2 : 0, b = e2 > 0 ? (blx * ex + bly * ey + blz * ez) / e2 : 0;
    const wj = Math.abs(a - 1) * gi + Math.abs(b) * gl, wk = Math.abs(b - 1) * gl + Math.abs(a) * gi;
    wt[4 * c] = gi; wt[4 * c + 1] = wj; wt[4 * c + 2] = wk; wt[4 * c + 3] = gl;
    const sum = gi + wj + wk + gl;
    this.room[c] = sum > 0 ? (CLOSE_SHARE * psi) / sum : Infinity;
    return rho;
  }

  /**
   * At a full pass, puts crease c on the far list when no node moving up to `budget` (D) from x can make its barrier
   * non-zero, else on the near list. |ρ| is the angle between the faces' normals m = a×e and n = b×e (m×n ∥ e), so
   * ψ changes by at most the angle each normal turns. With every node moved ≤ D, a, b and e change by ≤ 2D, so
   * |m' − m| ≤ r_m = 2D(|a| + |e|) + 4D², and while r_m < |m| the normal turns by ≤ asin(r_m/|m|) ≤ (π/2) r_m/|m|.
   * Far needs ψ − (π/2)(r_m/|m| + r_n/|n|) ≥ t/h (g ≥ t); it also bounds the room limit may rely on (farRoom).
   */
  private classify(x: Float64Array, c: number): void {
    const creases = this.model.creases, D = this.budget;
    const i = creases[4 * c], j = creases[4 * c + 1], k = creases[4 * c + 2], l = creases[4 * c + 3];
    const e = dist(x, k, j), a = dist(x, i, j), b = dist(x, k, l);
    const m = e * distToLine(x, i, j, k), n = e * distToLine(x, l, j, k);
    const rm = 2 * D * (a + e) + 4 * D * D, rn = 2 * D * (b + e) + 4 * D * D;
    const psiLow = this.psi[c] - (Math.PI / 2) * (rm / m + rn / n);
    const far = e > 2 * D && rm < m && rn < n && psiLow * this.height[c] >= this.t * (1 + SLACK);
    if (!far) { this.near[this.nNear++] = c; return; }
    this.far[this.nFar++] = c;
    // At x' within D: |∇_i ρ| ≤ |e'|/|m'| ≤ (e + 2D)/(m − r_m), |a'| ≤ (a + 2D)/(e − 2D) (a' = a'·e'/e'²), and
    // the four weights sum to at most (2 + 2|a'|)|∇_i ρ| + (2 + 2|b'|)|∇_l ρ|: no cap while that times L ≤ 0.9 ψ'.
    const gi = (e + 2 * D) / (m - rm), gl = (e + 2 * D) / (n - rn);
    const w = (2 + 2 * (a + 2 * D) / (e - 2 * D)) * gi + (2 + 2 * (b + 2 * D) / (e - 2 * D)) * gl;
    const room = ((CLOSE_SHARE * psiLow) / w) * (1 - SLACK);
    if (room < this.farRoom) this.farRoom = room;
  }

  /** The largest node displacement from the last full pass's positions. */
  private displacement(x: Float64Array): number {
    const x0 = this.x0;
    let most = 0;
    for (let v = 0; v < x0.length; v += 3) {
      const dx = x[v] - x0[v], dy = x[v + 1] - x0[v + 1], dz = x[v + 2] - x0[v + 2];
      const d2 = dx * dx + dy * dy + dz * dz;
      if (d2 > most) most = d2;
    }
    return Math.sqrt(most);
  }

  /**
   * Caps alpha (per-node step factors, see ContactTerm.limit) so that no hinge's |ρ| grows by more than CLOSE_SHARE of
   * its remaining angle: to first order, |Δρ| ≤ Σ_v |∇_v ρ| |δ_v|. Call after addForces at the same x. `len` (the
   * nodes' step lengths) and `longest` (their maximum) may be given; a crease whose room is at least `longest` cannot
   * need a cap, so only the watch list is visited when the step is no longer than it covers.
   */
  limit(x: Float64Array, delta: Float64Array, alpha: Float64Array, len?: Float64Array, longest?: number): void {
    const { creases, creaseCount } = this.model;
    let L = longest ?? 0;
    if (longest === undefined) for (let v = 0; v < this.model.nodeCount; v++) L = Math.max(L, stepLength(delta, v));
    let all = L > this.watchMade;
    // A skipped crease can need a cap only for a step longer than farRoom: then measure them all at x first.
    if (this.farStale && L > this.farRoom) {
      for (let q = 0; q < this.nFar; q++) this.measure(x, this.far[q]);
      this.farStale = false;
      all = true;
    }
    // A long step visits every crease measured at x: all of them, or the near list while the far ones are stale.
    const list = !all ? this.watch : this.farStale ? this.near : null;
    const count = !all ? this.nWatch : this.farStale ? this.nNear : creaseCount;
    const wt = this.weight;
    for (let q = 0; q < count; q++) {
      const c = list ? list[q] : q;
      if (this.room[c] >= L) continue;
      const i = creases[4 * c], j = creases[4 * c + 1], k = creases[4 * c + 2], l = creases[4 * c + 3];
      const li = len ? len[i] : stepLength(delta, i), lj = len ? len[j] : stepLength(delta, j);
      const lk = len ? len[k] : stepLength(delta, k), ll = len ? len[l] : stepLength(delta, l);
      const reach = wt[4 * c] * li + wt[4 * c + 1] * lj + wt[4 * c + 2] * lk + wt[4 * c + 3] * ll;
      const room = CLOSE_SHARE * this.psi[c];
      if (reach <= room) continue;
      const s = room / reach;
      if (s < alpha[i]) alpha[i] = s;
      if (s < alpha[j]) alpha[j] = s;
      if (s < alpha[k]) alpha[k] = s;
      if (s < alpha[l]) alpha[l] = s;
    }
    // The next evaluation lists the creases a step twice as long as this one could need to cap.
    this.watchStep = 2 * L;
  }
}

/** Distance of node p from the line through nodes a and b. */
function distToLine(x: ArrayLike<number>, p: number, a: number, b: number): number {
  const ex = x[3 * b] - x[3 * a], ey = x[3 * b + 1] - x[3 * a + 1], ez = x[3 * b + 2] - x[3 * a + 2];
  const px = x[3 * p] - x[3 * a], py = x[3 * p + 1] - x[3 * a + 1], pz = x[3 * p + 2] - x[3 * a + 2];
  const cx = py * ez - pz * ey, cy = pz * ex - px * ez, cz = px * ey - py * ex;
  return Math.sqrt(cx * cx + cy * cy + cz * cz) / Math.sqrt(ex * ex + ey * ey + ez * ez);
}

function dist(x: ArrayLike<number>, p: number, q: number): number {
  return Math.hypot(x[3 * p] - x[3 * q], x[3 * p + 1] - x[3 * q + 1], x[3 * p + 2] - x[3 * q + 2]);
}

function addScaled(f: Float64Array, v: number, g: Float64Array, off: number, s: number): void {
  f[3 * v] += s * g[off];
  f[3 * v + 1] += s * g[off + 1];
  f[3 * v + 2] += s * g[off + 2];
}
