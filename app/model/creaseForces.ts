// Fold angle of a hinge (i, j, k, l) and its gradient: the atan2 form of docs/NUMERICS.md §Fold angle, well
// conditioned at 0 and ±π.
// Hinge j–k, flap nodes i and l. Node order from compile.ts: face (i, k, j) is CCW, so a valley (flaps toward the
// +z side of a flat CCW sheet) gives a positive angle.

/** Smallest flap height, as a fraction of the hinge length, used in the gradient (a floor, not a switch-off). */
export const MIN_FLAP_HEIGHT = 1e-8;

/**
 * Wrapped fold angle in (−π, π] of the hinge whose node indices are i, j, k, l in `pos` (xyz per node).
 * When `grad` is given, writes ∂ρ/∂(x_i, x_j, x_k, x_l) into grad[off … off+11].
 */
export function foldAngle(
  pos: ArrayLike<number>,
  i: number,
  j: number,
  k: number,
  l: number,
  grad?: Float64Array,
  off = 0,
): number {
  const i3 = 3 * i, j3 = 3 * j, k3 = 3 * k, l3 = 3 * l;
  const xj = pos[j3], yj = pos[j3 + 1], zj = pos[j3 + 2];
  const xk = pos[k3], yk = pos[k3 + 1], zk = pos[k3 + 2];
  // r_ij = x_i − x_j, r_kj = x_k − x_j, r_kl = x_k − x_l
  const aix = pos[i3] - xj, aiy = pos[i3 + 1] - yj, aiz = pos[i3 + 2] - zj;
  const ex = xk - xj, ey = yk - yj, ez = zk - zj;
  const blx = xk - pos[l3], bly = yk - pos[l3 + 1], blz = zk - pos[l3 + 2];
  // m = r_ij × r_kj, n = r_kl × r_kj: both point the same way when the hinge is flat.
  const mx = aiy * ez - aiz * ey, my = aiz * ex - aix * ez, mz = aix * ey - aiy * ex;
  const nx = bly * ez - blz * ey, ny = blz * ex - blx * ez, nz = blx * ey - bly * ex;
  const e2 = ex * ex + ey * ey + ez * ez;
  const e = Math.sqrt(e2);
  const cx = my * nz - mz * ny, cy = mz * nx - mx * nz, cz = mx * ny - my * nx;
  const sinPart = e > 0 ? (cx * ex + cy * ey + cz * ez) / e : 0;
  const cosPart = mx * nx + my * ny + mz * nz;
  const rho = Math.atan2(sinPart, cosPart);
  if (grad) {
    const floor = MIN_FLAP_HEIGHT * e2 * (MIN_FLAP_HEIGHT * e2);
    const m2 = Math.max(mx * mx + my * my + mz * mz, floor);
    const n2 = Math.max(nx * nx + ny * ny + nz * nz, floor);
    // ∇_i ρ = |e| m/|m|², ∇_l ρ = |e| n/|n|² (n here is −n of Liu & Paulino); |∇_i ρ| = 1/h_i.
    const si = e2 > 0 ? e / m2 : 0, sl = e2 > 0 ? e / n2 : 0;
    const gix = si * mx, giy = si * my, giz = si * mz;
    const glx = sl * nx, gly = sl * ny, glz = sl * nz;
    const a = e2 > 0 ? (aix * ex + aiy * ey + aiz * ez) / e2 : 0;
    const b = e2 > 0 ? (blx * ex + bly * ey + blz * ez) / e2 : 0;
    grad[off] = gix; grad[off + 1] = giy; grad[off + 2] = giz;
    grad[off + 3] = (a - 1) * gix - b * glx;
    grad[off + 4] = (a - 1) * giy - b * gly;
    grad[off + 5] = (a - 1) * giz - b * glz;
    grad[off + 6] = (b - 1) * glx - a * gix;
    grad[off + 7] = (b - 1) * gly - a * giy;
    grad[off + 8] = (b - 1) * glz - a * giz;
    grad[off + 9] = glx; grad[off + 10] = gly; grad[off + 11] = glz;
  }
  return rho;
}

const TWO_PI = 2 * Math.PI;

/** The branch of `rho` (any branch) closest to `previous`: keeps a fold angle continuous through ±π. */
export function unwrapAngle(rho: number, previous: number): number {
  let d = (rho - previous) % TWO_PI;
  if (d > Math.PI) d -= TWO_PI;
  else if (d <= -Math.PI) d += TWO_PI;
  return previous + d;
}
