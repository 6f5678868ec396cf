// Independent single-vertex flat-foldability check for the tests: at every interior vertex (no B or C edge on
// it), the M/V creases must satisfy Maekawa (|M − V| = 2), Kawasaki (alternating sector sums π) and be crimpable
// down to nothing (big-little-big: a sector no larger than its neighbours has opposite creases on its sides).
// F, J and U edges are flat there and ignored.
import type { FoldFile } from '../../app/fold/types.ts';

export interface VertexProblem {
  vertex: number;
  problem: string;
}

/** Sector angles (radians) and assignments around a vertex, CCW from the crease of smallest angle. */
export function vertexSectors(fold: FoldFile, v: number): { sectors: number[]; asg: string[] } | null {
  const xy = fold.vertices_coords!;
  const ev = fold.edges_vertices!;
  const ea = fold.edges_assignment!;
  const rays: { a: number; asg: string }[] = [];
  for (let e = 0; e < ev.length; e++) {
    const [p, q] = ev[e];
    if (p !== v && q !== v) continue;
    if (ea[e] === 'B' || ea[e] === 'C') return null; // boundary vertex
    if (ea[e] !== 'M' && ea[e] !== 'V') continue;
    const o = p === v ? q : p;
    rays.push({ a: Math.atan2(xy[o][1] - xy[v][1], xy[o][0] - xy[v][0]), asg: ea[e] });
  }
  rays.sort((r, s) => r.a - s.a);
  const sectors = rays.map((r, i) => (i + 1 < rays.length ? rays[i + 1].a : rays[0].a + 2 * Math.PI) - r.a);
  return { sectors, asg: rays.map((r) => r.asg) };
}

/** Crimps one sector that is no larger than its neighbours and has opposite creases; null when none applies. */
function crimpOnce(s: readonly number[], a: readonly string[], tol: number): { s: number[]; a: string[] } | null {
  const n = s.length;
  for (let i = 0; i < n; i++) {
    // Sector i lies between crease i and crease i+1.
    const prev = s[(i - 1 + n) % n], next = s[(i + 1) % n];
    if (s[i] > prev + tol || s[i] > next + tol || a[i] === a[(i + 1) % n]) continue;
    const out = { s: [] as number[], a: [] as string[] };
    for (let step = 2; step < n; step++) {
      const k = (i + step) % n;
      out.a.push(a[k]);
      out.s.push(k === (i - 1 + n) % n ? prev - s[i] + next : s[k]);
    }
    return out;
  }
  return null;
}

export function flatFoldProblems(fold: FoldFile, tolRad = 1e-9): VertexProblem[] {
  const problems: VertexProblem[] = [];
  const n = fold.vertices_coords!.length;
  for (let v = 0; v < n; v++) {
    const r = vertexSectors(fold, v);
    if (!r || r.sectors.length === 0) continue;
    const { sectors, asg } = r;
    const m = asg.filter((a) => a === 'M').length, vv = asg.length - m;
    if (Math.abs(m - vv) !== 2) problems.push({ vertex: v, problem: `Maekawa: ${m} M, ${vv} V` });
    let alt = 0;
    sectors.forEach((s, i) => (alt += i % 2 ? -s : s));
    if (sectors.length % 2 || Math.abs(alt) > tolRad) {
      problems.push({ vertex: v, problem: `Kawasaki: alternating sum ${(alt * 180) / Math.PI}° over ${sectors.length} sectors` });
      continue;
    }
    let cur: { s: number[]; a: string[] } = { s: [...sectors], a: [...asg] };
    while (cur.s.length > 2) {
      const next = crimpOnce(cur.s, cur.a, tolRad);
      if (!next) break;
      cur = next;
    }
    if (cur.s.length > 2 || (cur.s.length === 2 && cur.a[0] !== cur.a[1])) {
      problems.push({ vertex: v, problem: `not crimpable (big-little-big): ${asg.join('')}` });
    }
  }
  return problems;
}
