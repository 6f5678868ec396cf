// The contact barrier and the helpers both contact terms share (node/edge pairs in contact.ts, hinges in
// hingeContact.ts); its own module so that neither of those imports the other.

/** Pairs nearer than this many thicknesses in the rest state are neighbours: never in contact. */
export const REST_NEIGHBOUR_THICKNESSES = 1.5;

/**
 * Barrier b(d) = −κ (d − t)² ln(d / t) for 0 < d < t, 0 beyond (C² at t, unbounded as d → 0, as in IPC).
 * Returns b and writes −b'(d) (the repulsion, ≥ 0) into out[0].
 */
export function barrier(d: number, t: number, kappa: number, out: Float64Array): number {
  if (d >= t) {
    out[0] = 0;
    return 0;
  }
  const g = d - t, l = Math.log(d / t);
  out[0] = kappa * (2 * g * l + (g * g) / d);
  return -kappa * g * g * l;
}

/** Length of node i's step in `delta` (xyz per node). */
export function stepLength(delta: Float64Array, i: number): number {
  const o = 3 * i;
  return Math.sqrt(delta[o] * delta[o] + delta[o + 1] * delta[o + 1] + delta[o + 2] * delta[o + 2]);
}
