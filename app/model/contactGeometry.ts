// Closest points for the contact term: point–triangle and segment–segment, in float64 on flat xyz arrays, with
// no allocation. Each returns the squared distance and writes the closest point's weights, so a caller can spread a
// force along the closest feature (its gradient: ∂d/∂x_i = ±w_i·n̂, by the envelope theorem).

/** Weights (wa, wb, wc) of the point of triangle abc closest to p, into `w`; returns |p − q|². */
export function pointTriangle(x: Float64Array, p: number, a: number, b: number, c: number, w: Float64Array): number {
  const px = x[3 * p], py = x[3 * p + 1], pz = x[3 * p + 2];
  const ax = x[3 * a], ay = x[3 * a + 1], az = x[3 * a + 2];
  const abx = x[3 * b] - ax, aby = x[3 * b + 1] - ay, abz = x[3 * b + 2] - az;
  const acx = x[3 * c] - ax, acy = x[3 * c + 1] - ay, acz = x[3 * c + 2] - az;
  const apx = px - ax, apy = py - ay, apz = pz - az;
  // Voronoi regions of the triangle, tested in turn: vertices, edges, then the face.
  const d1 = abx * apx + aby * apy + abz * apz;
  const d2 = acx * apx + acy * apy + acz * apz;
  let wa: number, wb: number, wc: number;
  if (d1 <= 0 && d2 <= 0) {
    wa = 1; wb = 0; wc = 0;
  } else {
    const bpx = px - x[3 * b], bpy = py - x[3 * b + 1], bpz = pz - x[3 * b + 2];
    const d3 = abx * bpx + aby * bpy + abz * bpz;
    const d4 = acx * bpx + acy * bpy + acz * bpz;
    const cpx = px - x[3 * c], cpy = py - x[3 * c + 1], cpz = pz - x[3 * c + 2];
    const d5 = abx * cpx + aby * cpy + abz * cpz;
    const d6 = acx * cpx + acy * cpy + acz * cpz;
    const vc = d1 * d4 - d3 * d2;
    const vb = d5 * d2 - d1 * d6;
    const va = d3 * d6 - d5 * d4;
    if (d3 >= 0 && d4 <= d3) {
      wa = 0; wb = 1; wc = 0;
    } else if (d6 >= 0 && d5 <= d6) {
      wa = 0; wb = 0; wc = 1;
    } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
      const t = d1 / (d1 - d3);
      wa = 1 - t; wb = t; wc = 0;
    } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
      const t = d2 / (d2 - d6);
      wa = 1 - t; wb = 0; wc = t;
    } else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
      const t = (d4 - d3) / (d4 - d3 + (d5 - d6));
      wa = 0; wb = 1 - t; wc = t;
    } else {
      const s = 1 / (va + vb + vc);
      wb = vb * s; wc = vc * s; wa = 1 - wb - wc;
    }
  }
  w[0] = wa; w[1] = wb; w[2] = wc;
  const qx = ax + wb * abx + wc * acx, qy = ay + wb * aby + wc * acy, qz = az + wb * abz + wc * acz;
  const dx = px - qx, dy = py - qy, dz = pz - qz;
  return dx * dx + dy * dy + dz * dz;
}

/**
 * Parameters (s, t) ∈ [0, 1]² of the closest points p0 + s(p1 − p0) and q0 + t(q1 − q0), into `w` (w[0] = s,
 * w[1] = t); returns their squared distance. Parallel segments take s from the clamped projection.
 */
export function segmentSegment(x: Float64Array, p0: number, p1: number, q0: number, q1: number, w: Float64Array): number {
  const ox = x[3 * p0], oy = x[3 * p0 + 1], oz = x[3 * p0 + 2];
  const qx = x[3 * q0], qy = x[3 * q0 + 1], qz = x[3 * q0 + 2];
  const ux = x[3 * p1] - ox, uy = x[3 * p1 + 1] - oy, uz = x[3 * p1 + 2] - oz;
  const vx = x[3 * q1] - qx, vy = x[3 * q1 + 1] - qy, vz = x[3 * q1 + 2] - qz;
  const rx = ox - qx, ry = oy - qy, rz = oz - qz;
  const a = ux * ux + uy * uy + uz * uz;
  const e = vx * vx + vy * vy + vz * vz;
  const f = vx * rx + vy * ry + vz * rz;
  const c = ux * rx + uy * ry + uz * rz;
  const b = ux * vx + uy * vy + uz * vz;
  const denom = a * e - b * b;
  let s = denom > 1e-14 * a * e ? clamp01((b * f - c * e) / denom) : 0;
  let t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = clamp01(-c / a);
  } else if (t > 1) {
    t = 1;
    s = clamp01((b - c) / a);
  }
  w[0] = s; w[1] = t;
  const dx = rx + s * ux - t * vx, dy = ry + s * uy - t * vy, dz = rz + s * uz - t * vz;
  return dx * dx + dy * dy + dz * dz;
}

function clamp01(v: number): number {
  return v < 0 ? 0 : v > 1 ? 1 : v;
}
