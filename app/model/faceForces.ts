// Interior angle of a triangle corner and its gradient, for the face-angle springs E = ½ kFace (α − α0)².

/**
 * Angle at corner p0 of triangle (p0, p1, p2) in radians (atan2 form, exact near 0 and π).
 * When `grad` is given writes ∂α/∂(p0, p1, p2) into grad[off … off+8]. A zero-area corner gets a zero gradient.
 */
export function cornerAngle(
  pos: ArrayLike<number>,
  p0: number,
  p1: number,
  p2: number,
  grad?: Float64Array,
  off = 0,
): number {
  const o = 3 * p0, b = 3 * p1, c = 3 * p2;
  const ux = pos[b] - pos[o], uy = pos[b + 1] - pos[o + 1], uz = pos[b + 2] - pos[o + 2];
  const vx = pos[c] - pos[o], vy = pos[c + 1] - pos[o + 1], vz = pos[c + 2] - pos[o + 2];
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const nl = Math.sqrt(nx * nx + ny * ny + nz * nz);
  const dot = ux * vx + uy * vy + uz * vz;
  const alpha = Math.atan2(nl, dot);
  if (grad) {
    const u2 = ux * ux + uy * uy + uz * uz, v2 = vx * vx + vy * vy + vz * vz;
    // Guard |u × v| > ε·l² (docs/NUMERICS.md §Degenerate corners): a degenerate corner has no direction to move in.
    if (nl <= 1e-14 * Math.sqrt(u2 * v2) || u2 === 0 || v2 === 0) {
      for (let t = 0; t < 9; t++) grad[off + t] = 0;
      return alpha;
    }
    // ∂α/∂p1 = −(N × u)/(|N| |u|²), ∂α/∂p2 = (N × v)/(|N| |v|²), ∂α/∂p0 = −(sum).
    const su = -1 / (nl * u2), sv = 1 / (nl * v2);
    const g1x = su * (ny * uz - nz * uy), g1y = su * (nz * ux - nx * uz), g1z = su * (nx * uy - ny * ux);
    const g2x = sv * (ny * vz - nz * vy), g2y = sv * (nz * vx - nx * vz), g2z = sv * (nx * vy - ny * vx);
    grad[off] = -g1x - g2x; grad[off + 1] = -g1y - g2y; grad[off + 2] = -g1z - g2z;
    grad[off + 3] = g1x; grad[off + 4] = g1y; grad[off + 5] = g1z;
    grad[off + 6] = g2x; grad[off + 7] = g2y; grad[off + 8] = g2z;
  }
  return alpha;
}
