// planarize: counts against brute-force oracles, overlaps, index preservation, and a 10^5-edge soup.
import { describe, expect, it } from 'vitest';
import { planarize } from '../../../app/fold/planarize.ts';
import { cleanPattern } from '../../../app/fold/clean.ts';
import type { Assignment } from '../../../app/fold/types.ts';
import { checkPattern } from './cleanCheck.ts';

const graph = (xy: number[], ev: number[], a: Assignment = 'M') => ({
  xy, ev, assignment: Array(ev.length / 2).fill(a) as Assignment[], foldAngle: Array(ev.length / 2).fill(0),
});

/** Do open segments ab and cd cross at one interior point? (strict orientation signs) */
function crosses(s: number[], t: number[]): boolean {
  const o = (ax: number, ay: number, bx: number, by: number, cx: number, cy: number) => (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  const d1 = o(s[0], s[1], s[2], s[3], t[0], t[1]), d2 = o(s[0], s[1], s[2], s[3], t[2], t[3]);
  const d3 = o(t[0], t[1], t[2], t[3], s[0], s[1]), d4 = o(t[0], t[1], t[2], t[3], s[2], s[3]);
  return d1 * d2 < 0 && d3 * d4 < 0;
}

describe('planarize', () => {
  it('random segments in general position: V = 2n + crossings, E = n + 2·crossings', () => {
    let seed = 11;
    const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    for (let trial = 0; trial < 5; trial++) {
      const n = 40;
      const segs = Array.from({ length: n }, () => [rnd(), rnd(), rnd(), rnd()]);
      let k = 0;
      for (let i = 0; i < n; i++) for (let j = i + 1; j < n; j++) if (crosses(segs[i], segs[j])) k++;
      const xy = segs.flat();
      const ev = segs.flatMap((_, i) => [2 * i, 2 * i + 1]);
      // eps 1e-12: random points and crossings are ~1/n² apart, far more than that.
      const { graph: g, stats } = planarize(graph(xy, ev), 1e-12);
      expect(stats.crossings).toBe(k);
      expect(g.xy.length / 2).toBe(2 * n + k);
      expect(g.ev.length / 2).toBe(n + 2 * k);
    }
  });

  it('collinear overlaps split into shared pieces', () => {
    // [0,2] and [1,3] on the x-axis → pieces 0–1, 1–2, 2–3.
    const { graph: g } = planarize(graph([0, 0, 2, 0, 1, 0, 3, 0], [0, 1, 2, 3]), 1e-9);
    expect(g.xy.length / 2).toBe(4);
    expect(g.ev.length / 2).toBe(3);
    const lens = [];
    for (let e = 0; e < 3; e++) lens.push(Math.abs(g.xy[2 * g.ev[2 * e]] - g.xy[2 * g.ev[2 * e + 1]]));
    expect(lens.sort()).toEqual([1, 1, 1]);
  });

  it('a clean graph keeps every index; splits append', () => {
    const xy = [0, 0, 1, 0, 1, 1, 0, 1];
    const ev = [0, 1, 1, 2, 2, 3, 3, 0];
    const { graph: g } = planarize(graph(xy, ev), 1e-9);
    expect(g.xy).toEqual(xy);
    expect(g.ev).toEqual(ev);
    // Add a crossing segment: the first four edges keep their index and vertices 0–3 keep theirs.
    const { graph: h } = planarize(graph([...xy, 0.5, -1, 0.5, 2], [...ev, 4, 5]), 1e-9);
    expect(h.xy.slice(0, 8)).toEqual(xy);
    expect(h.ev[0]).toBe(0);
    expect(h.ev[2 * 1]).toBe(1);
    expect(h.ev[2 * 1 + 1]).toBe(2);
  });

  it('a 10^5-edge soup (fine grid of unit segments plus random long lines) cleans in one piece', () => {
    const n = 224; // 2·224·225 = 100 800 grid segments
    const xy: number[] = [];
    const id = (i: number, j: number) => i * (n + 1) + j;
    for (let i = 0; i <= n; i++) for (let j = 0; j <= n; j++) xy.push(j, i);
    const edges: [number, number][] = [];
    const asg: Assignment[] = [];
    for (let i = 0; i <= n; i++) {
      for (let j = 0; j <= n; j++) {
        if (j < n) { edges.push([id(i, j), id(i, j + 1)]); asg.push(i === 0 || i === n ? 'B' : 'F'); }
        if (i < n) { edges.push([id(i, j), id(i + 1, j)]); asg.push(j === 0 || j === n ? 'B' : 'F'); }
      }
    }
    let seed = 5;
    const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    const coords = [];
    for (let k = 0; k < xy.length; k += 2) coords.push([xy[k], xy[k + 1]]);
    for (let k = 0; k < 30; k++) {
      // Random chords from the left edge to the right edge, off the lattice.
      const a = coords.length;
      coords.push([0, 0.5 + rnd() * (n - 1)], [n, 0.5 + rnd() * (n - 1)]);
      edges.push([a, a + 1]);
      asg.push(k % 2 ? 'M' : 'V');
    }
    expect(edges.length).toBeGreaterThan(100_000);
    const t0 = performance.now();
    const r = cleanPattern({ vertices_coords: coords, edges_vertices: edges, edges_assignment: asg }, { source: 'big.fold' });
    console.log(`10^5-edge soup: ${edges.length} → ${r.fold.edges_vertices.length} edges, ${r.fold.faces_vertices.length} triangles in ${(performance.now() - t0).toFixed(0)} ms`);
    const p = checkPattern(r.fold);
    expect(p.slice(0, 5)).toEqual([]);
  });
  it("merge survivor: 'first' keeps the first-drawn corner, 'original' the last of B, M, V, F in that order", () => {
    // Four segments ending near (1, 0): a V drawn first, then B, F and M. Order B < M < V < F: F (index 5) survives.
    const xy = [0, 0, 1, 0.01, 2, 2, 1.02, 0, 0, 2, 1, -0.01, 2, 0, 1.01, 0.02];
    const ev = [0, 1, 2, 3, 4, 5, 6, 7];
    const g = { xy, ev, assignment: ['V', 'B', 'F', 'M'] as Assignment[], foldAngle: [0, 0, 0, 0] };
    const corner = (survivor: 'first' | 'original') => {
      const out = planarize(g, 0.1, { survivor }).graph;
      const v = out.ev[1]; // the V segment's far end
      return [out.xy[2 * v], out.xy[2 * v + 1]];
    };
    expect(corner('first')).toEqual([1, 0.01]);
    expect(corner('original')).toEqual([1, -0.01]);
    // Same rank: the later-drawn one survives.
    const twoM = { ...g, assignment: ['M', 'M', 'M', 'M'] as Assignment[] };
    const v = planarize(twoM, 0.1, { survivor: 'original' }).graph;
    expect([v.xy[2 * v.ev[1]], v.xy[2 * v.ev[1] + 1]]).toEqual([1.01, 0.02]);
  });
});
