// Small 2D predicates shared by the cleaning stages. Points are passed as scalars so hot loops allocate nothing.

/** Twice the signed area of triangle abc: > 0 when a, b, c turn counter-clockwise. */
export function orient2d(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

/** Squared distance from p to the segment ab. */
export function pointSegmentDist2(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const l2 = dx * dx + dy * dy;
  let t = l2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0;
  if (t < 0) t = 0;
  else if (t > 1) t = 1;
  const qx = ax + t * dx - px;
  const qy = ay + t * dy - py;
  return qx * qx + qy * qy;
}

/** Parameter of the orthogonal projection of p onto the line through ab (0 at a, 1 at b). */
export function projectParam(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const l2 = dx * dx + dy * dy;
  return l2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0;
}

/**
 * Parameters (s on ab, t on cd) of the crossing of two segments, written into `out`; false when they are
 * parallel or the crossing lies outside either segment. Touching at ends counts (callers filter by s, t).
 */
export function segmentCrossing(
  ax: number, ay: number, bx: number, by: number,
  cx: number, cy: number, dx: number, dy: number,
  out: Float64Array,
): boolean {
  const rx = bx - ax;
  const ry = by - ay;
  const qx = dx - cx;
  const qy = dy - cy;
  const den = rx * qy - ry * qx;
  const scale = Math.sqrt((rx * rx + ry * ry) * (qx * qx + qy * qy));
  // Relative test: nearly parallel lines have no well-defined single crossing; overlaps are T-junctions.
  if (Math.abs(den) <= 1e-12 * scale) return false;
  const wx = cx - ax;
  const wy = cy - ay;
  const s = (wx * qy - wy * qx) / den;
  const t = (wx * ry - wy * rx) / den;
  if (s < 0 || s > 1 || t < 0 || t > 1) return false;
  out[0] = s;
  out[1] = t;
  return true;
}

/** Signed area of a polygon given by vertex indices into flat xy coordinates (positive when CCW). */
export function polygonArea(ring: readonly number[], xy: ArrayLike<number>): number {
  let a = 0;
  const n = ring.length;
  for (let i = 0; i < n; i++) {
    const p = ring[i];
    const q = ring[(i + 1) % n];
    a += xy[2 * p] * xy[2 * q + 1] - xy[2 * q] * xy[2 * p + 1];
  }
  return a / 2;
}

/** Smallest interior angle (radians) of triangle abc; 0 for a degenerate one. */
export function triangleMinAngle(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  const la = Math.hypot(bx - cx, by - cy);
  const lb = Math.hypot(ax - cx, ay - cy);
  const lc = Math.hypot(ax - bx, ay - by);
  if (la === 0 || lb === 0 || lc === 0) return 0;
  const area2 = Math.abs(orient2d(ax, ay, bx, by, cx, cy));
  // The smallest angle is opposite the shortest side: sin(A) = 2·area / (b·c), and it is acute.
  if (la <= lb && la <= lc) return Math.asin(Math.min(1, area2 / (lb * lc)));
  if (lb <= lc) return Math.asin(Math.min(1, area2 / (la * lc)));
  return Math.asin(Math.min(1, area2 / (la * lb)));
}
