// The contact term's hinge part: the two triangles of a crease share an edge, so the pair lists leave them out (rest
// neighbours), and a flap driven past ±180° about its own hinge would pass through its neighbour. Each hinge instead
// gets a barrier on its fold angle: gap g = h·(π − |ρ|), the arc its far node still has to go to lie flat on the
// other face (h: the smaller rest height of the two flap nodes, at least 1.5 t), the same barrier as the pairs'.
// docs/decisions/hinge-contact.md.
import { barrier, REST_NEIGHBOUR_THICKNESSES, stepLength } from './contactBarrier.ts';
import { foldAngle } from './creaseForces.ts';
import type { OrigamiModel } from './types.ts';

/** A step may close at most this share of a hinge's remaining angle (as the pairs' CLOSE_SHARE). */
const CLOSE_SHARE = 0.9;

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
  private readonly grad = new Float64Array(12);
  private readonly rep = new Float64Array(1);

  constructor(model: OrigamiModel, thickness: number, kappa: number) {
    this.model = model;
    this.t = thickness;
    this.kappa = kappa;
    const n = model.creaseCount;
    this.height = new Float64Array(n);
    this.psi = new Float64Array(n).fill(Math.PI);
    const r = model.restPositions;
    for (let c = 0; c < n; c++) {
      const [i, j, k, l] = [0, 1, 2, 3].map((s) => model.creases[4 * c + s]);
      const h = Math.min(heightAbove(r, i, j, k), heightAbove(r, l, j, k));
      this.height[c] = Math.max(h, REST_NEIGHBOUR_THICKNESSES * thickness);
    }
  }

  /** Barrier energy of all hinges at x, its forces (the exact negative gradient) added into f. */
  addForces(x: Float64Array, f: Float64Array): number {
    const { creases, creaseCount } = this.model;
    const grad = this.grad, t = this.t;
    let energy = 0, active = 0;
    for (let c = 0; c < creaseCount; c++) {
      const i = creases[4 * c], j = creases[4 * c + 1], k = creases[4 * c + 2], l = creases[4 * c + 3];
      const rho = foldAngle(x, i, j, k, l);
      const psi = Math.PI - Math.abs(rho);
      this.psi[c] = psi;
      const h = this.height[c], g = h * psi;
      if (g >= t || g <= 0) continue;
      active++;
      energy += barrier(g, t, this.kappa, this.rep);
      foldAngle(x, i, j, k, l, grad);
      // f = −b'(g) ∂g/∂x, ∂g/∂x = −h sign(ρ) ∂ρ/∂x: pushes |ρ| back from π.
      const s = -this.rep[0] * h * Math.sign(rho);
      addScaled(f, i, grad, 0, s);
      addScaled(f, j, grad, 3, s);
      addScaled(f, k, grad, 6, s);
      addScaled(f, l, grad, 9, s);
    }
    this.active = active;
    return energy;
  }

  /**
   * Caps alpha (per-node step factors, see ContactTerm.limit) so that no hinge's |ρ| grows by more than CLOSE_SHARE of
   * its remaining angle: to first order, |Δρ| ≤ Σ_v |∇_v ρ| |δ_v|. Call after addForces at the same x.
   */
  limit(x: Float64Array, delta: Float64Array, alpha: Float64Array): void {
    const { creases, creaseCount } = this.model;
    const grad = this.grad;
    for (let c = 0; c < creaseCount; c++) {
      const i = creases[4 * c], j = creases[4 * c + 1], k = creases[4 * c + 2], l = creases[4 * c + 3];
      foldAngle(x, i, j, k, l, grad);
      const reach = norm3(grad, 0) * stepLength(delta, i) + norm3(grad, 3) * stepLength(delta, j) + norm3(grad, 6) * stepLength(delta, k) + norm3(grad, 9) * stepLength(delta, l);
      const room = CLOSE_SHARE * this.psi[c];
      if (reach <= room) continue;
      const s = room / reach;
      if (s < alpha[i]) alpha[i] = s;
      if (s < alpha[j]) alpha[j] = s;
      if (s < alpha[k]) alpha[k] = s;
      if (s < alpha[l]) alpha[l] = s;
    }
  }
}

/** Distance of node p from the line through nodes a and b. */
function heightAbove(x: ArrayLike<number>, p: number, a: number, b: number): number {
  const ex = x[3 * b] - x[3 * a], ey = x[3 * b + 1] - x[3 * a + 1], ez = x[3 * b + 2] - x[3 * a + 2];
  const px = x[3 * p] - x[3 * a], py = x[3 * p + 1] - x[3 * a + 1], pz = x[3 * p + 2] - x[3 * a + 2];
  const cx = py * ez - pz * ey, cy = pz * ex - px * ez, cz = px * ey - py * ex;
  return Math.sqrt(cx * cx + cy * cy + cz * cz) / Math.sqrt(ex * ex + ey * ey + ez * ez);
}

function addScaled(f: Float64Array, v: number, g: Float64Array, off: number, s: number): void {
  f[3 * v] += s * g[off];
  f[3 * v + 1] += s * g[off + 1];
  f[3 * v + 2] += s * g[off + 2];
}

function norm3(g: Float64Array, off: number): number {
  return Math.sqrt(g[off] * g[off] + g[off + 1] * g[off + 1] + g[off + 2] * g[off + 2]);
}
