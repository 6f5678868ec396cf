// Stage 3: cut (C) edges become two boundary (B) edges. Around each vertex the face corners are grouped by the
// non-cut edges they share; every group after the first gets its own copy of the vertex (appended at the end, so
// original indices survive). A cut ending inside the sheet leaves its end shared (one group); a vertex in the
// middle of a cut line, or where a cut meets the boundary, splits. Vertices on no cut never split.

import type { Assignment } from './types.ts';
import { FoldError } from './types.ts';
import { DisjointSets } from './disjointSets.ts';

export interface CutInput {
  coords: number[][];
  ev: number[];
  assignment: Assignment[];
  foldAngle: (number | null)[];
  faces: number[][];
}

export function applyCuts(m: CutInput): { duplicated: number; cutEdges: number; closedSlits: number } {
  const ne = m.ev.length / 2;
  let anyCut = false;
  for (let e = 0; e < ne; e++) if (m.assignment[e] === 'C') anyCut = true;
  if (!anyCut) return { duplicated: 0, cutEdges: 0, closedSlits: 0 };

  const nv = m.coords.length;
  const edgeOf = new Map<number, number>();
  for (let e = 0; e < ne; e++) {
    const u = m.ev[2 * e], v = m.ev[2 * e + 1];
    edgeOf.set(Math.min(u, v) * nv + Math.max(u, v), e);
  }
  // Corner k of face f has global id base[f] + k and sits at faces[f][k].
  const base: number[] = [];
  let nc = 0;
  for (const f of m.faces) {
    base.push(nc);
    nc += f.length;
  }
  const corners = new DisjointSets(nc);
  // sides[e] = list of (face, side k) with side k running faces[f][k] → faces[f][k+1].
  const sides: number[][] = Array.from({ length: ne }, () => []);
  m.faces.forEach((f, fi) => {
    for (let k = 0; k < f.length; k++) {
      const u = f[k], v = f[(k + 1) % f.length];
      const e = edgeOf.get(Math.min(u, v) * nv + Math.max(u, v));
      if (e === undefined) throw new FoldError(`faces_vertices[${fi}]`, `side ${u}–${v} has no edge`);
      sides[e].push(fi, k);
    }
  });
  for (let e = 0; e < ne; e++) {
    const s = sides[e];
    if (m.assignment[e] === 'C' || s.length < 4) continue;
    // Two faces on this edge: side (f1, k1) runs a→b, side (f2, k2) runs b→a.
    const f1 = s[0], k1 = s[1], f2 = s[2], k2 = s[3];
    const n1 = m.faces[f1].length, n2 = m.faces[f2].length;
    corners.union(base[f1] + k1, base[f2] + ((k2 + 1) % n2)); // at a
    corners.union(base[f1] + ((k1 + 1) % n1), base[f2] + k2); // at b
  }
  // Only a vertex on a cut splits: elsewhere corner groups are separate only where paper meets at a single point
  // (a hole touching the sheet's edge or another hole at a vertex), which stays one shared vertex, as it is when
  // the pattern has no cut at all.
  const onCut = new Uint8Array(nv);
  for (let e = 0; e < ne; e++) if (m.assignment[e] === 'C') onCut[m.ev[2 * e]] = onCut[m.ev[2 * e + 1]] = 1;
  // One copy per corner group; the group holding the vertex's first corner keeps the original index.
  const copyOfGroup = new Map<number, number>();
  const firstGroup = new Int32Array(nv).fill(-1);
  let duplicated = 0;
  const cornerVertex = (f: number, k: number): number => {
    const v = m.faces[f][k];
    if (!onCut[v]) return v;
    const g = corners.find(base[f] + k);
    let c = copyOfGroup.get(g);
    if (c === undefined) {
      if (firstGroup[v] < 0) {
        firstGroup[v] = g;
        c = v;
      } else {
        c = m.coords.length;
        m.coords.push(m.coords[v].slice());
        duplicated++;
      }
      copyOfGroup.set(g, c);
    }
    return c;
  };
  const newFaces = m.faces.map((f, fi) => f.map((_, k) => cornerVertex(fi, k)));
  // Re-point edges: each edge follows the corners of the first face on it; a cut edge gets a twin for face two.
  let cutEdges = 0;
  let closedSlits = 0;
  for (let e = 0; e < ne; e++) {
    const s = sides[e];
    const wasCut = m.assignment[e] === 'C';
    if (wasCut) {
      m.assignment[e] = 'B';
      m.foldAngle[e] = 0;
      cutEdges++;
    }
    if (s.length === 0) continue;
    const f1 = s[0], k1 = s[1];
    const n1 = newFaces[f1].length;
    m.ev[2 * e] = newFaces[f1][k1];
    m.ev[2 * e + 1] = newFaces[f1][(k1 + 1) % n1];
    if (s.length >= 4) {
      const f2 = s[2], k2 = s[3];
      const n2 = newFaces[f2].length;
      const b = newFaces[f2][k2], a = newFaces[f2][(k2 + 1) % n2];
      if (a !== m.ev[2 * e] || b !== m.ev[2 * e + 1]) {
        m.ev.push(a, b);
        m.assignment.push('B');
        m.foldAngle.push(0);
      } else if (wasCut) {
        // A one-segment slit with both ends inside the sheet has no vertex to split: it stays a free hinge.
        m.assignment[e] = 'U';
        closedSlits++;
      }
    }
  }
  m.faces = newFaces;
  return { duplicated, cutEdges: cutEdges - closedSlits, closedSlits };
}
