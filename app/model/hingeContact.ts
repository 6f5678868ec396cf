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
/** A skipped crease's budget spends this share of its margin to the barrier; the rest keeps limit's room wide. */
const SKIP_SHARE = 0.5;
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
  /**
   * Per crease, its edge vectors a = i − j, e = k − j, b = k − l when it was last classified, and the squared budget
   * on how far each may have moved since with its barrier still provably 0 (0: never skipped). See classify.
   */
  private readonly snap: Float64Array;
  private readonly budget2: Float64Array;
  /** Per crease, a lower bound on its room while within its budget; whether it was skipped by the last addForces. */
  private readonly farRoomOf: Float64Array;
  private readonly stale: Uint8Array;
  /** The smallest farRoomOf among the creases the last addForces skipped. */
  private farRoom = Infinity;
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
    this.snap = new Float64Array(9 * n);
    this.budget2 = new Float64Array(n);
    this.farRoomOf = new Float64Array(n);
    this.stale = new Uint8Array(n);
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
   * A crease still within the budget of its last classify is skipped: its barrier is provably 0 (classify).
   */
  addForces(x: Float64Array, f: Float64Array): number {
    const { creases, creaseCount } = this.model;
    const watchStep = this.watchStep, snap = this.snap, budget2 = this.budget2, stale = this.stale;
    let energy = 0, active = 0, nWatch = 0, evaluated = 0, farRoom = Infinity;
    for (let c = 0; c < creaseCount; c++) {
      const b2 = budget2[c];
      if (b2 > 0) {
        // Skipped while its edge vectors are each within the budget of the ones it was classified at.
        const i3 = 3 * creases[4 * c], j3 = 3 * creases[4 * c + 1], k3 = 3 * creases[4 * c + 2], l3 = 3 * creases[4 * c + 3];
        const xk = x[k3], yk = x[k3 + 1], zk = x[k3 + 2], s = 9 * c;
        const dax = x[i3] - x[j3] - snap[s], day = x[i3 + 1] - x[j3 + 1] - snap[s + 1], daz = x[i3 + 2] - x[j3 + 2] - snap[s + 2];
        const dex = xk - x[j3] - snap[s + 3], dey = yk - x[j3 + 1] - snap[s + 4], dez = zk - x[j3 + 2] - snap[s + 5];
        const dbx = xk - x[l3] - snap[s + 6], dby = yk - x[l3 + 1] - snap[s + 7], dbz = zk - x[l3 + 2] - snap[s + 8];
        if (dax * dax + day * day + daz * daz <= b2 && dex * dex + dey * dey + dez * dez <= b2 && dbx * dbx + dby * dby + dbz * dbz <= b2) {
          stale[c] = 1;
          if (this.farRoomOf[c] < farRoom) farRoom = this.farRoomOf[c];
          continue;
        }
      }
      stale[c] = 0;
      evaluated++;
      const rho = this.measure(x, c);
      if (this.room[c] < watchStep) this.watch[nWatch++] = c;
      this.classify(x, c);
      const h = this.height[c], g = h * this.psi[c];
      if (g >= this.t || g <= 0) continue;
      active++;
      energy += this.force(x, f, c, rho);
    }
    this.farRoom = farRoom;
    this.farStale = evaluated < creaseCount;
    this.evaluated = evaluated;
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
   * After measuring crease c at x, the budget D within which its barrier provably stays 0, and its edge vectors.
   * |ρ| is the angle between the faces' normals m = a×e and n = b×e (m×n ∥ e), so ψ changes by at most the angle
   * each normal turns. With a, e, b each changed by ≤ D, |m' − m| ≤ r_m = D(|a| + |e|) + D², and while r_m < |m| the
   * normal turns by ≤ asin(r_m/|m|) ≤ (π/2) r_m/|m|. D spends SKIP_SHARE of the margin ψ − t/h (g = hψ ≥ t).
   */
  private classify(x: Float64Array, c: number): void {
    const psi = this.psi[c], margin = psi - (this.t / this.height[c]) * (1 + SLACK);
    this.budget2[c] = 0;
    if (!(margin > 0)) return;
    const creases = this.model.creases, sn = this.snap, s = 9 * c;
    const i3 = 3 * creases[4 * c], j3 = 3 * creases[4 * c + 1], k3 = 3 * creases[4 * c + 2], l3 = 3 * creases[4 * c + 3];
    const ax = x[i3] - x[j3], ay = x[i3 + 1] - x[j3 + 1], az = x[i3 + 2] - x[j3 + 2];
    const ex = x[k3] - x[j3], ey = x[k3 + 1] - x[j3 + 1], ez = x[k3 + 2] - x[j3 + 2];
    const bx = x[k3] - x[l3], by = x[k3 + 1] - x[l3 + 1], bz = x[k3 + 2] - x[l3 + 2];
    const a = norm(ax, ay, az), e = norm(ex, ey, ez), b = norm(bx, by, bz);
    const m = norm(ay * ez - az * ey, az * ex - ax * ez, ax * ey - ay * ex);
    const n = norm(by * ez - bz * ey, bz * ex - bx * ez, bx * ey - by * ex);
    if (!(m > 0 && n > 0 && e > 0)) return;
    // (π/2)(A D + B D²) = SKIP_SHARE·margin, then D capped so that r_m ≤ |m|/2, r_n ≤ |n|/2 and D ≤ |e|/2.
    const A = (a + e) / m + (b + e) / n, B = 1 / m + 1 / n, q = (2 / Math.PI) * SKIP_SHARE * margin;
    let D = (2 * q) / (A + Math.sqrt(A * A + 4 * B * q));
    D = Math.min(D, (0.25 * m) / (a + e), (0.25 * n) / (b + e), 0.5 * e);
    const rm = D * (a + e) + D * D, rn = D * (b + e) + D * D;
    const psiLow = psi - (Math.PI / 2) * (rm / m + rn / n);
    // Within D: |∇_i ρ| ≤ |e'|/|m'| ≤ (|e| + D)/(|m| − r_m), |a'·e'|/|e'|² ≤ (|a| + D)/(|e| − D), and the four weights
    // sum to at most (2 + 2|a'·e'|/|e'|²)|∇_i ρ| + (the same for l): no cap while that times the step ≤ 0.9 ψ'.
    const gi = (e + D) / (m - rm), gl = (e + D) / (n - rn);
    const w = (2 + (2 * (a + D)) / (e - D)) * gi + (2 + (2 * (b + D)) / (e - D)) * gl;
    this.farRoomOf[c] = ((CLOSE_SHARE * psiLow) / w) * (1 - SLACK);
    this.budget2[c] = D * D * (1 - SLACK);
    sn[s] = ax; sn[s + 1] = ay; sn[s + 2] = az; sn[s + 3] = ex; sn[s + 4] = ey; sn[s + 5] = ez;
    sn[s + 6] = bx; sn[s + 7] = by; sn[s + 8] = bz;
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
    const stale = this.stale;
    if (this.farStale && L > this.farRoom) {
      for (let c = 0; c < creaseCount; c++) if (stale[c]) { this.measure(x, c); stale[c] = 0; }
      this.farStale = false;
      all = true;
    }
    // A long step visits every crease measured at x (the skipped ones cannot need a cap, see above).
    const count = all ? creaseCount : this.nWatch;
    const wt = this.weight, skipStale = this.farStale;
    for (let q = 0; q < count; q++) {
      const c = all ? q : this.watch[q];
      if (this.room[c] >= L || (skipStale && stale[c])) continue;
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

function norm(x: number, y: number, z: number): number {
  return Math.sqrt(x * x + y * y + z * z);
}

function addScaled(f: Float64Array, v: number, g: Float64Array, off: number, s: number): void {
  f[3 * v] += s * g[off];
  f[3 * v + 1] += s * g[off + 1];
  f[3 * v + 2] += s * g[off + 2];
}
