// The independent checker itself: hand-made meshes whose verdict is known by hand.
import { describe, expect, it } from 'vitest';
import type { Assignment, CreasePattern } from '../../../app/fold/types.ts';
import { boundaryLoops, checkPattern } from './cleanCheck.ts';

function mesh(V: number[][], F: number[][]): CreasePattern {
  // Edges from the triangles: B on one triangle, F on two.
  const n = V.length;
  const count = new Map<number, number>();
  for (const f of F) for (let s = 0; s < 3; s++) {
    const u = f[s], v = f[(s + 1) % 3], k = Math.min(u, v) * n + Math.max(u, v);
    count.set(k, (count.get(k) ?? 0) + 1);
  }
  const E: [number, number][] = [];
  const A: Assignment[] = [];
  for (const [k, c] of count) {
    E.push([Math.floor(k / n), k % n]);
    A.push(c === 1 ? 'B' : 'F');
  }
  return { vertices_coords: V, edges_vertices: E, edges_assignment: A, edges_foldAngle: E.map(() => 0), faces_vertices: F };
}

describe('cleanCheck', () => {
  it('two triangles touching at one vertex: one outer cycle through it twice, V − E + F = 1, no problem', () => {
    const cp = mesh([[0, 0], [1, -1], [1, 1], [-1, 1], [-1, -1]], [[0, 1, 2], [0, 3, 4]]);
    expect(boundaryLoops(cp)).toHaveLength(1);
    expect(boundaryLoops(cp)[0]).toHaveLength(6);
    expect(checkPattern(cp)).toEqual([]);
  });

  it('a square with a triangular hole touching its edge at a vertex: two cycles, V − E + F = 0, no problem', () => {
    // Square (0,0)–(4,4), hole (0,2), (2,1), (2,3) with its corner (0,2) on the left edge.
    const V = [[0, 0], [4, 0], [4, 4], [0, 4], [0, 2], [2, 1], [2, 3]];
    const F = [[0, 1, 5], [0, 5, 4], [1, 2, 5], [5, 2, 6], [2, 3, 6], [6, 3, 4]];
    const cp = mesh(V, F);
    expect(V.length - cp.edges_vertices.length + F.length).toBe(0);
    const loops = boundaryLoops(cp);
    expect(loops.map((l) => l.length).sort()).toEqual([3, 5]);
    expect(checkPattern(cp)).toEqual([]);
  });

  it('flags a vertex lying inside another edge (a T-junction without a crossing)', () => {
    const cp = mesh([[0, 0], [2, 0], [0, 2], [1, 0], [2, -1], [1, -1]], [[0, 1, 2], [3, 5, 4]]);
    // (1, 0) is an end of both edges of the second triangle that leave it: each pair is reported.
    const p = checkPattern(cp);
    expect(p.length).toBeGreaterThan(0);
    for (const m of p) expect(m).toMatch(/overlap/);
  });

  it('flags a missing triangle (area and edge counts)', () => {
    const V = [[0, 0], [4, 0], [4, 4], [0, 4], [0, 2], [2, 1], [2, 3]];
    const F = [[0, 1, 5], [0, 5, 4], [1, 2, 5], [5, 2, 6], [2, 3, 6], [6, 3, 4]];
    const cp = mesh(V, F);
    cp.faces_vertices = F.slice(1);
    expect(checkPattern(cp).join('\n')).toMatch(/edge .* is on 0 triangles/);
  });
});
