// Completes an M/V assignment by backtracking: each crease tries its drawn assignment first, so the result keeps
// as many as it can; the order is fixed, so the result is deterministic. Goal: every interior vertex flat-foldable
// on its own (Maekawa, Kawasaki, big-little-big). Used where the author could not settle every crease by hand
// (the frog base). Local flat-foldability only: a global layer order is not checked.
import type { Assignment, FoldFile } from '../../app/fold/types.ts';
import { flatFoldProblems } from './flatFoldable.ts';

export function completeAssignment(fold: FoldFile, maxSteps = 1_000_000): FoldFile {
  const xy = fold.vertices_coords!, ev = fold.edges_vertices!, ea = fold.edges_assignment!;
  const inc: number[][] = xy.map(() => []);
  const boundary = new Set<number>();
  ev.forEach(([a, b], e) => {
    if (ea[e] === 'B' || ea[e] === 'C') boundary.add(a).add(b);
    if (ea[e] === 'M' || ea[e] === 'V') inc[a].push(e), inc[b].push(e);
  });
  const cur: (Assignment | null)[] = ea.map((a) => (a === 'M' || a === 'V' ? null : a));
  const order = ev.map((_, e) => e).filter((e) => cur[e] === null);
  const vertexOk = (v: number): boolean => {
    if (boundary.has(v) || inc[v].some((e) => cur[e] === null)) return true;
    const sub: FoldFile = {
      vertices_coords: xy,
      edges_vertices: inc[v].map((e) => ev[e]),
      edges_assignment: inc[v].map((e) => cur[e]!),
    };
    return flatFoldProblems(sub).every((p) => p.vertex !== v);
  };
  let steps = 0;
  const rec = (k: number): boolean => {
    if (k === order.length) return true;
    if (++steps > maxSteps) throw new Error('completeAssignment: search budget exhausted');
    const e = order[k];
    for (const c of ea[e] === 'M' ? (['M', 'V'] as const) : (['V', 'M'] as const)) {
      cur[e] = c;
      if (vertexOk(ev[e][0]) && vertexOk(ev[e][1]) && rec(k + 1)) return true;
    }
    cur[e] = null;
    return false;
  };
  if (!rec(0)) throw new Error('completeAssignment: no flat-foldable assignment');
  const edges_assignment = cur as Assignment[];
  const angles = fold.edges_foldAngle ?? [];
  const edges_foldAngle = edges_assignment.map((a, e) =>
    a === 'M' || a === 'V' ? (a === 'M' ? -1 : 1) * Math.abs(angles[e] ?? 180) : (angles[e] ?? 0),
  );
  return { ...fold, edges_assignment, edges_foldAngle };
}
