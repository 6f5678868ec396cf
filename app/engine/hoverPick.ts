// The vertex or edge nearest a pointer, from points already in the pointer's units (screen px for the 3D view,
// pattern units for the 2D one): a vertex within `vertexRadius` wins, else an edge within `edgeRadius`.
// Allocation-free: it runs on pointer moves.

export interface Picked {
  kind: 'edge' | 'vertex';
  index: number;
}

/** `xy`: x, y per vertex (only the first 2·`count` entries are read). Returns null when nothing is close enough. */
export function pickNearest(
  xy: ArrayLike<number>,
  count: number,
  edges: readonly (readonly number[])[],
  px: number,
  py: number,
  vertexRadius: number,
  edgeRadius: number,
): Picked | null {
  let best = -1;
  let bestD = vertexRadius;
  for (let i = 0; i < count; i++) {
    const d = Math.hypot(xy[2 * i] - px, xy[2 * i + 1] - py);
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  }
  if (best >= 0) return { kind: 'vertex', index: best };
  bestD = edgeRadius;
  for (let e = 0; e < edges.length; e++) {
    const a = edges[e][0], b = edges[e][1];
    if (a >= count || b >= count) continue;
    const d = segmentDistance(xy[2 * a], xy[2 * a + 1], xy[2 * b], xy[2 * b + 1], px, py);
    if (d < bestD) {
      bestD = d;
      best = e;
    }
  }
  return best >= 0 ? { kind: 'edge', index: best } : null;
}

/** Distance from (px, py) to the segment (ax, ay)–(bx, by). */
export function segmentDistance(ax: number, ay: number, bx: number, by: number, px: number, py: number): number {
  const dx = bx - ax, dy = by - ay;
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2)) : 0;
  return Math.hypot(ax + t * dx - px, ay + t * dy - py);
}
