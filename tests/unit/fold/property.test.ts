// Property tests over random line soups: cleaning never throws anything but FoldError, never hangs (every run
// is bounded by the test timeout), its output passes the invariants, and cleaning it again changes nothing.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cleanPattern } from '../../../app/fold/clean.ts';
import { FoldError, type Assignment, type FoldFile } from '../../../app/fold/types.ts';
import { checkPattern } from './cleanCheck.ts';

const ASG: Assignment[] = ['M', 'V', 'F', 'U', 'B', 'C'];

/** A square sheet (B border) plus random segments: shared endpoints, collinear overlaps, near-duplicates. */
const soupArb = fc
  .record({
    pts: fc.array(fc.tuple(fc.integer({ min: 0, max: 20 }), fc.integer({ min: 0, max: 20 })), { minLength: 2, maxLength: 14 }),
    segs: fc.array(fc.tuple(fc.nat(), fc.nat(), fc.constantFrom(...ASG)), { minLength: 1, maxLength: 18 }),
    jitter: fc.array(fc.tuple(fc.nat(), fc.double({ min: -1e-7, max: 1e-7, noNaN: true })), { maxLength: 4 }),
    outside: fc.boolean(),
  })
  .map(({ pts, segs, jitter, outside }): FoldFile => {
    // Grid points (so collinear overlaps and shared endpoints are common) inside a 20 × 20 sheet.
    const coords = [[0, 0], [20, 0], [20, 20], [0, 20], ...pts.map(([x, y]) => [x, y])];
    // Near-duplicates: copies of some points moved by < 1e-7 (well under eps = 1e-6 · diag ≈ 2.8e-5).
    for (const [i, d] of jitter) {
      const p = coords[i % coords.length];
      coords.push([p[0] + d, p[1] - d]);
    }
    if (outside) coords.push([25, 25]);
    const edges: [number, number][] = [[0, 1], [1, 2], [2, 3], [3, 0]];
    const asg: Assignment[] = ['B', 'B', 'B', 'B'];
    for (const [a, b, s] of segs) {
      edges.push([a % coords.length, b % coords.length]);
      asg.push(s);
    }
    return { vertices_coords: coords, edges_vertices: edges, edges_assignment: asg };
  });

describe('cleanPattern on random soups', () => {
  it('throws only FoldError; output is valid and a fixed point', () => {
    fc.assert(
      fc.property(soupArb, (fold) => {
        let r;
        try {
          r = cleanPattern(fold, { source: 'soup.fold' });
        } catch (e) {
          expect(e).toBeInstanceOf(FoldError);
          return;
        }
        expect(checkPattern(r.fold).slice(0, 3)).toEqual([]);
        const again = cleanPattern(structuredClone(r.fold), { source: 'soup.fold' });
        expect(again.fold.vertices_coords).toEqual(r.fold.vertices_coords);
        expect(again.fold.edges_vertices).toEqual(r.fold.edges_vertices);
        expect(again.fold.edges_assignment).toEqual(r.fold.edges_assignment);
        expect(again.fold.faces_vertices).toEqual(r.fold.faces_vertices);
      }),
      { numRuns: Number(process.env.RUNS ?? 300), seed: Number(process.env.SEED ?? 20250) },
    );
  });

  it('hostile numbers and shapes give FoldError, never another exception', () => {
    const anyFold = fc.record({
      vertices_coords: fc.array(fc.array(fc.oneof(fc.double(), fc.integer(), fc.constant(NaN)), { maxLength: 4 }), { maxLength: 6 }),
      edges_vertices: fc.array(fc.tuple(fc.integer({ min: -1, max: 7 }), fc.integer({ min: -1, max: 7 })), { maxLength: 8 }),
      edges_assignment: fc.option(fc.array(fc.constantFrom('B', 'M', 'V', 'X', 'c'), { maxLength: 8 }), { nil: undefined }),
    });
    fc.assert(
      fc.property(anyFold, (fold) => {
        try {
          const r = cleanPattern(fold as FoldFile);
          expect(r.fold.faces_vertices.length).toBeGreaterThan(0);
        } catch (e) {
          expect(e).toBeInstanceOf(FoldError);
        }
      }),
      { numRuns: 300, seed: 7 },
    );
  });
});

// Counterexamples fast-check found (RUNS=3000 with SEED=4242 and SEED=777), fixed, kept as regressions.
describe('former counterexamples', () => {
  it('a floating tree that a tip join closes into a loop, with a hole vertex on a diagonal: every join on two triangles', () => {
    // (3, 5), (10, 12), (11, 13) are collinear: earcut dropped the zero-area triangle between them, leaving the
    // join 4–5 through vertex 6 on one triangle only. Now that side is split at 6.
    const fold: FoldFile = {
      vertices_coords: [[0, 0], [20, 0], [20, 20], [0, 20], [3, 5], [11, 13], [10, 12], [11, 1], [1, 0]],
      edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [8, 4], [5, 7], [6, 7]],
      edges_assignment: ['B', 'B', 'B', 'B', 'M', 'M', 'M'],
    };
    const cp = cleanPattern(fold).fold;
    expect(checkPattern(cp)).toEqual([]);
    // No edge runs through vertex 6 = (10, 12): 4–5 is not an edge, 4–6 and 6–5 are.
    const has = (u: number, v: number) => cp.edges_vertices.some(([a, b]) => (a === u && b === v) || (a === v && b === u));
    expect(has(4, 5)).toBe(false);
    expect(has(4, 6) && has(6, 5)).toBe(true);
  });

  it('two crease tips in one face get joins that do not cross each other (RUNS=3000 SEED=3)', () => {
    // Creases (4, 2)–(20, 0), (4, 2)–(3, 1), (5, 1)–(0, 20): tips (3, 1) and (5, 1) were each joined to the
    // nearest visible vertex in the same round, and the two joins crossed.
    const fold: FoldFile = {
      vertices_coords: [[0, 0], [20, 0], [20, 20], [0, 20], [4, 2], [5, 1], [3, 1]],
      edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [4, 1], [4, 6], [5, 3]],
      edges_assignment: ['B', 'B', 'B', 'B', 'M', 'M', 'M'],
    };
    expect(checkPattern(cleanPattern(fold).fold)).toEqual([]);
  });

  it('a floating crease whose nesting ray passes through a vertex lands in the right face (RUNS=3000 SEED=3)', () => {
    // The floating crease (1, 17)–(2, 1) casts its ray +x from (1, 17) through the vertex (2, 17), where the
    // creases to the top corners rise; the side of the first edge hit there named the small top triangle as its
    // face, so the tip (1, 1) was joined across the floating crease.
    const fold: FoldFile = {
      vertices_coords: [[0, 0], [20, 0], [20, 20], [0, 20], [2, 17], [1, 17], [1, 1], [2, 1]],
      edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [6, 0], [4, 2], [4, 3], [5, 7]],
      edges_assignment: ['B', 'B', 'B', 'B', 'M', 'M', 'M', 'M'],
    };
    expect(checkPattern(cleanPattern(fold).fold)).toEqual([]);
  });

  it('a face whose ring runs both ways along a bridge to a floating loop triangulates fully (RUNS=3000 SEED=31337)', () => {
    // The crease (0, 0)–(7, 6) gets its tip joined to the floating V (4, 1)–(8, 7)–(3, 1), which its own tip join
    // closes into a triangle: the big face's ring then runs 0→7→5, round the loop, 5→7→0, and earcut alone
    // left part of the face uncovered.
    const fold: FoldFile = {
      vertices_coords: [[0, 0], [20, 0], [20, 20], [0, 20], [3, 1], [8, 7], [4, 1], [7, 6]],
      edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [7, 0], [5, 6], [5, 4]],
      edges_assignment: ['B', 'B', 'B', 'B', 'M', 'M', 'M'],
    };
    const r = cleanPattern(fold);
    expect(checkPattern(r.fold)).toEqual([]);
    expect(r.warnings.join()).not.toMatch(/could not be fully triangulated/);
  });

  // The hole is the triangle (1, 1), (0.952…, 0.952…), (0, 1); its corner (0, 1) lies on the sheet's edge. The
  // paper touches itself there at one point, so the cleaned mesh is a planar 2-complex, not a surface: by Euler's
  // formula for the plane, V − E + F = 1 − (bounded regions without paper) = 1 − 1 = 0. The checker used to walk
  // B edges in any order, joining the outer boundary and the hole into one closed walk through (0, 1) and
  // expecting 2 − 1 = 1; that was the checker's mistake (that count holds only if (0, 1) were split in two).
  const touching: FoldFile = {
    vertices_coords: [[0, 0], [20, 0], [20, 20], [0, 20], [1, 1], [0, 1]],
    edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [4, 0], [1, 5], [4, 5]],
    edges_assignment: ['B', 'B', 'B', 'B', 'B', 'B', 'B'],
  };
  const atTouch = (cp: { vertices_coords: number[][] }) =>
    cp.vertices_coords.filter((c) => c[0] === 0 && c[1] === 1).length;

  it('an all-B hole touching the sheet edge at a vertex: one hole, Euler 0, the touching vertex shared', () => {
    const r = cleanPattern(touching);
    expect(checkPattern(r.fold)).toEqual([]);
    expect(r.warnings).toContain('found 1 holes');
    const V = r.fold.vertices_coords.length, E = r.fold.edges_vertices.length, F = r.fold.faces_vertices.length;
    expect(V - E + F).toBe(0);
    expect(atTouch(r.fold)).toBe(1);
    // Area: the 20 × 20 sheet minus the hole triangle, by the shoelace formula on its three corners.
    const h = [[1, 1], [20 / 21, 20 / 21], [0, 1]];
    const hole = Math.abs((h[1][0] - h[0][0]) * (h[2][1] - h[0][1]) - (h[1][1] - h[0][1]) * (h[2][0] - h[0][0])) / 2;
    let area = 0;
    for (const [a, b, c] of r.fold.faces_vertices) {
      const [p, q, s] = [a, b, c].map((v) => r.fold.vertices_coords[v]);
      area += ((q[0] - p[0]) * (s[1] - p[1]) - (q[1] - p[1]) * (s[0] - p[0])) / 2;
    }
    expect(area).toBeCloseTo(400 - hole, 9);
  });

  it('the same touching vertex stays shared when a cut elsewhere in the sheet runs the cut stage', () => {
    const fold = structuredClone(touching);
    fold.vertices_coords!.push([10, 20], [10, 15]);
    fold.edges_vertices!.push([6, 7]);
    fold.edges_assignment!.push('C');
    const r = cleanPattern(fold);
    expect(checkPattern(r.fold)).toEqual([]);
    expect(atTouch(r.fold)).toBe(1);
    // The cut from the sheet's edge does split its end on the edge: (10, 20) twice.
    expect(r.fold.vertices_coords.filter((c) => c[0] === 10 && c[1] === 20).length).toBe(2);
  });
});
