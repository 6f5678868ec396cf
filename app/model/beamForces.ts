// Axial bar between two nodes: E = ½ k (l − l0)², k = EA / l0 (the paper's eq. 1).

/** Length of beam (a, b); when `grad` is given writes ∂l/∂x_a into grad[0..2] (∂l/∂x_b is its negative). */
export function beamLength(pos: ArrayLike<number>, a: number, b: number, grad?: Float64Array): number {
  const dx = pos[3 * a] - pos[3 * b];
  const dy = pos[3 * a + 1] - pos[3 * b + 1];
  const dz = pos[3 * a + 2] - pos[3 * b + 2];
  const l = Math.sqrt(dx * dx + dy * dy + dz * dz);
  if (grad) {
    const s = l > 0 ? 1 / l : 0;
    grad[0] = dx * s; grad[1] = dy * s; grad[2] = dz * s;
  }
  return l;
}
