// Small hand-built crease patterns for the model tests (no importer involved).
import type { Assignment, CreasePattern } from '../../../app/fold/types.ts';

/** Builds a CreasePattern from triangles; every side becomes an edge, B unless listed in `creases`. */
export function fromTriangles(
  coords: number[][],
  faces: number[][],
  creases: Record<string, { assignment: Assignment; angle: number | null }> = {},
): CreasePattern {
  const edges: [number, number][] = [];
  const seen = new Map<string, number>();
  for (const f of faces) {
    for (let c = 0; c < 3; c++) {
      const a = f[c], b = f[(c + 1) % 3];
      const key = `${Math.min(a, b)}-${Math.max(a, b)}`;
      if (!seen.has(key)) { seen.set(key, edges.length); edges.push([a, b]); }
    }
  }
  const edges_assignment: Assignment[] = edges.map(([a, b]) => creases[`${Math.min(a, b)}-${Math.max(a, b)}`]?.assignment ?? 'B');
  const edges_foldAngle = edges.map(([a, b]) => {
    const c = creases[`${Math.min(a, b)}-${Math.max(a, b)}`];
    return c ? c.angle : 0;
  });
  return { vertices_coords: coords, edges_vertices: edges, edges_assignment, edges_foldAngle, faces_vertices: faces };
}

/**
 * Two triangles on the hinge 0–1 along x: node 2 (the flap) at height h above it, node 3 at 1 below.
 * Hinge from (0,0) to (len,0).
 */
export function singleCrease(assignment: Assignment, angle: number | null, h = 1, len = 1): CreasePattern {
  return fromTriangles(
    [[0, 0], [len, 0], [len / 2, h], [len / 2, -1]],
    [[0, 1, 2], [1, 0, 3]],
    { '0-1': { assignment, angle } },
  );
}
