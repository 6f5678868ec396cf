// Test helper: compares two crease patterns line by line. Each pattern's M/V edges are normalised to the unit
// square (an SVG's y flipped), collinear pieces that touch with the same assignment are merged into one line, and
// lines are matched by their end points within `tol`. The best of the square's 8 symmetries (applied to `ours`) and
// a global M↔V swap (the same paper seen from the other side) is reported.
import type { CreasePattern } from '../../../app/fold/types.ts';

export type P = readonly [number, number];
export interface Seg {
  a: P;
  b: P;
  asg: 'M' | 'V';
}

/** The pattern's M/V edges, mapped onto the unit square (by its bounding box; `flipY` for SVG, whose y points down). */
export function normalisedCreases(f: CreasePattern, flipY: boolean): Seg[] {
  const xy = f.vertices_coords;
  const x0 = Math.min(...xy.map((p) => p[0])), y0 = Math.min(...xy.map((p) => p[1]));
  const size = Math.max(...xy.map((p) => p[0] - x0), ...xy.map((p) => p[1] - y0));
  const n = (p: number[]): P => [(p[0] - x0) / size, flipY ? 1 - (p[1] - y0) / size : (p[1] - y0) / size];
  const out: Seg[] = [];
  f.edges_vertices.forEach(([p, q], e) => {
    const asg = f.edges_assignment[e];
    if (asg === 'M' || asg === 'V') out.push({ a: n(xy[p]), b: n(xy[q]), asg });
  });
  return out;
}

const key = (p: P) => `${p[0].toFixed(6)},${p[1].toFixed(6)}`;

/** Merges pieces that share an end point, run the same way (within ~0.5°) and carry the same assignment. */
export function mergeCollinear(segs: readonly Seg[]): Seg[] {
  const live = segs.map((s) => ({ ...s }));
  const dirOf = (s: Seg) => {
    const dx = s.b[0] - s.a[0], dy = s.b[1] - s.a[1], L = Math.hypot(dx, dy);
    return [dx / L, dy / L];
  };
  let merged = true;
  while (merged) {
    merged = false;
    for (let i = 0; i < live.length && !merged; i++) {
      for (let j = i + 1; j < live.length && !merged; j++) {
        const s = live[i], t = live[j];
        if (s.asg !== t.asg) continue;
        const u = dirOf(s), v = dirOf(t);
        if (Math.abs(u[0] * v[1] - u[1] * v[0]) > 0.01) continue;
        const ends: [P, P][] = [[s.a, s.b], [s.b, s.a]];
        for (const [shared, far] of ends) {
          for (const [tShared, tFar] of [[t.a, t.b], [t.b, t.a]] as [P, P][]) {
            if (merged || key(shared) !== key(tShared)) continue;
            // Touching at `shared` and running on opposite sides of it: one line.
            const d1 = [far[0] - shared[0], far[1] - shared[1]], d2 = [tFar[0] - shared[0], tFar[1] - shared[1]];
            if (d1[0] * d2[0] + d1[1] * d2[1] >= 0) continue;
            live[i] = { a: far, b: tFar, asg: s.asg };
            live.splice(j, 1);
            merged = true;
          }
        }
      }
    }
  }
  return live;
}

/** The 8 symmetries of the unit square. */
export const SQUARE_SYMMETRIES: ((p: P) => P)[] = [
  (p) => [p[0], p[1]], (p) => [1 - p[1], p[0]], (p) => [1 - p[0], 1 - p[1]], (p) => [p[1], 1 - p[0]],
  (p) => [1 - p[0], p[1]], (p) => [p[0], 1 - p[1]], (p) => [p[1], p[0]], (p) => [1 - p[1], 1 - p[0]],
];

export interface Comparison {
  symmetry: number;
  swapped: boolean;
  ours: number;
  theirs: number;
  /** Lines of ours with a line of theirs at both ends (within tol). */
  matched: number;
  agree: number;
  disagree: Seg[];
  oursOnly: Seg[];
  theirsOnly: Seg[];
}

/** Matches our lines to theirs; returns the symmetry and M↔V choice with the most agreeing lines. */
export function compareLines(ours: readonly Seg[], theirs: readonly Seg[], tol: number): Comparison {
  const near = (p: P, q: P) => Math.hypot(p[0] - q[0], p[1] - q[1]) <= tol;
  let best: Comparison | null = null;
  SQUARE_SYMMETRIES.forEach((g, symmetry) => {
    for (const swapped of [false, true]) {
      const used = new Set<number>();
      const disagree: Seg[] = [], oursOnly: Seg[] = [];
      let agree = 0;
      for (const s of ours) {
        const a = g(s.a), b = g(s.b);
        const asg = swapped ? (s.asg === 'M' ? 'V' : 'M') : s.asg;
        const k = theirs.findIndex((t, i) => !used.has(i) && ((near(a, t.a) && near(b, t.b)) || (near(a, t.b) && near(b, t.a))));
        if (k < 0) {
          oursOnly.push(s);
          continue;
        }
        used.add(k);
        if (theirs[k].asg === asg) agree++;
        else disagree.push(s);
      }
      const c: Comparison = {
        symmetry, swapped, ours: ours.length, theirs: theirs.length, matched: agree + disagree.length, agree, disagree, oursOnly,
        theirsOnly: theirs.filter((_, i) => !used.has(i)),
      };
      if (!best || c.agree > best.agree || (c.agree === best.agree && c.matched > best.matched)) best = c;
    }
  });
  return best!;
}
