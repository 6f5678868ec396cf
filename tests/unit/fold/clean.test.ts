// cleanPattern end to end on small hand-made inputs whose answer is known in closed form.
import { describe, expect, it } from 'vitest';
import { cleanPattern } from '../../../app/fold/clean.ts';
import { FoldError, type Assignment, type FoldFile } from '../../../app/fold/types.ts';
import { checkPattern } from './cleanCheck.ts';

const sq = (s = 1): number[][] => [[0, 0], [s, 0], [s, s], [0, s]];
const soup = (coords: number[][], edges: [number, number][], asg: Assignment[]): FoldFile => ({
  vertices_coords: coords,
  edges_vertices: edges,
  edges_assignment: asg,
});
/** An N × N sheet (B square) with one copy of a floating piece in each unit cell: its points relative to the cell,
 * its edges between them, its assignments per cell. */
function tiledSheet(N: number, points: number[][], edges: [number, number][], assign: (i: number, j: number) => Assignment[]) {
  const coords: number[][] = [[0, 0], [N, 0], [N, N], [0, N]];
  const e: [number, number][] = [[0, 1], [1, 2], [2, 3], [3, 0]];
  const a: Assignment[] = ['B', 'B', 'B', 'B'];
  for (let i = 0; i < N; i++) {
    for (let j = 0; j < N; j++) {
      const k = coords.length;
      for (const [x, y] of points) coords.push([i + x, j + y]);
      for (const [u, v] of edges) e.push([k + u, k + v]);
      a.push(...assign(i, j));
    }
  }
  return { coords, e, a };
}
const area = (cp: { vertices_coords: number[][]; faces_vertices: number[][] }) =>
  cp.faces_vertices.reduce((s, [a, b, c]) => {
    const [p, q, r] = [a, b, c].map((i) => cp.vertices_coords[i]);
    return s + ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])) / 2;
  }, 0);

describe('checker', () => {
  it('catches overlapping triangles, a CW face and a missing edge (the oracle can fail)', () => {
    const bad = {
      vertices_coords: [[0, 0], [1, 0], [0, 1], [1, 1]],
      edges_vertices: [[0, 1], [1, 2], [2, 0], [1, 3], [3, 0]] as [number, number][],
      edges_assignment: ['B', 'F', 'B', 'B', 'B'] as Assignment[],
      edges_foldAngle: [0, 0, 0, 0, 0],
      faces_vertices: [[0, 1, 2], [0, 3, 1]],
    };
    const p = checkPattern(bad);
    expect(p.some((x) => /not CCW/.test(x))).toBe(true);
    expect(p.some((x) => /cross/.test(x))).toBe(true);
  });
});

describe('clean FOLD input keeps its indices', () => {
  it('square with diagonals given with faces', () => {
    const fold: FoldFile = {
      vertices_coords: [[0, 0], [2, 0], [2, 2], [0, 2], [1, 1]],
      edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 4], [4, 2], [1, 4], [4, 3]],
      edges_assignment: ['B', 'B', 'B', 'B', 'V', 'V', 'M', 'M'],
      edges_foldAngle: [0, 0, 0, 0, 90, 90, -90, -90],
      faces_vertices: [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
    };
    const r = cleanPattern(fold, { source: 'x.fold' });
    expect(r.fold.vertices_coords).toEqual(fold.vertices_coords);
    expect(r.fold.edges_vertices).toEqual(fold.edges_vertices);
    expect(r.fold.edges_assignment).toEqual(fold.edges_assignment);
    expect(r.fold.edges_foldAngle).toEqual(fold.edges_foldAngle);
    expect(r.fold.faces_vertices).toEqual(fold.faces_vertices);
    expect(r.warnings).toEqual([]);
  });

  it('a CW quad file: faces made CCW, J edges appended after the originals', () => {
    const fold: FoldFile = {
      vertices_coords: [[0, 0], [0, 1], [3, 1], [3, 0]],
      edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0]],
      edges_assignment: ['B', 'B', 'B', 'B'],
      faces_vertices: [[0, 1, 2, 3]],
    };
    const r = cleanPattern(fold);
    expect(r.fold.vertices_coords).toEqual(fold.vertices_coords);
    expect(r.fold.edges_vertices.slice(0, 4)).toEqual(fold.edges_vertices);
    expect(r.fold.edges_assignment).toEqual(['B', 'B', 'B', 'B', 'J']);
    expect(checkPattern(r.fold)).toEqual([]);
    expect(area(r.fold)).toBeCloseTo(3, 12);
  });
});

describe('line soups', () => {
  it('square with two crossing diagonals: one new vertex at the centre, four triangles', () => {
    const r = cleanPattern(soup(sq(2), [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2], [1, 3]], ['B', 'B', 'B', 'B', 'M', 'V']));
    expect(r.fold.vertices_coords.length).toBe(5);
    expect(r.fold.vertices_coords[4]).toEqual([1, 1]);
    expect(r.fold.faces_vertices.length).toBe(4);
    expect(r.fold.edges_assignment.filter((a) => a === 'J')).toEqual([]);
    expect(r.warnings.some((w) => /split 1 crossing/.test(w))).toBe(true);
    expect(checkPattern(r.fold)).toEqual([]);
  });

  it('near-duplicates merge, a T-junction splits, duplicates go (M/V preferred over B), isolated vertices go', () => {
    const coords = [...sq(10), [10 + 1e-9, 10], [5, 0], [5, 10], [20, 20]];
    // 4 duplicates 2 (within eps), 5 lies on edge 0–1 (T-junction), 7 is isolated, edge 0–1 drawn again as M.
    const edges: [number, number][] = [[0, 1], [1, 2], [4, 3], [3, 0], [5, 6], [0, 1]];
    const r = cleanPattern(soup(coords, edges, ['B', 'B', 'B', 'B', 'V', 'M']), { source: 'a.fold' });
    expect(r.warnings.join('\n')).toMatch(/merged 1 vertices/);
    expect(r.warnings.join('\n')).toMatch(/removed 1 isolated/);
    expect(r.warnings.join('\n')).toMatch(/T-junction/);
    expect(checkPattern(r.fold)).toEqual([]);
    expect(area(r.fold)).toBeCloseTo(100, 9);
    // The crease 5–6 survives as V between two triangles; the sheet's edge through the M duplicate is B.
    const v = r.fold.edges_assignment.filter((a) => a === 'V').length;
    expect(v).toBe(1);
  });

  it('a square hole (separate component) is a hole: area 100 − 4, Euler 1 − 1', () => {
    const coords = [...sq(10), [4, 4], [6, 4], [6, 6], [4, 6]];
    const e: [number, number][] = [[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4]];
    const r = cleanPattern(soup(coords, e, Array(8).fill('B')));
    expect(checkPattern(r.fold)).toEqual([]);
    expect(area(r.fold)).toBeCloseTo(96, 9);
    expect(r.warnings.join()).toMatch(/1 holes/);
  });

  it('a lone square of B edges is paper, not a hole', () => {
    const r = cleanPattern(soup(sq(), [[0, 1], [1, 2], [2, 3], [3, 0]], ['B', 'B', 'B', 'B']));
    expect(area(r.fold)).toBeCloseTo(1, 12);
  });

  it('a crease ending inside the paper is joined to a vertex so both its sides are triangles', () => {
    const coords = [...sq(4), [2, 0], [2, 2]];
    const r = cleanPattern(soup(coords, [[0, 4], [4, 1], [1, 2], [2, 3], [3, 0], [4, 5]], ['B', 'B', 'B', 'B', 'B', 'V']));
    expect(checkPattern(r.fold)).toEqual([]);
    expect(area(r.fold)).toBeCloseTo(16, 9);
  });

  it('a cut from the edge into the paper duplicates the vertices along it, not its inner end', () => {
    // Cut from (2,0) to (2,2) to (2,3): (2,0) is on the boundary, (2,2) mid-cut, (2,3) the inner end.
    const coords = [...sq(4), [2, 0], [2, 2], [2, 3]];
    const e: [number, number][] = [[0, 4], [4, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6]];
    const r = cleanPattern(soup(coords, e, ['B', 'B', 'B', 'B', 'B', 'C', 'C']));
    const V = r.fold.vertices_coords;
    const at = (x: number, y: number) => V.filter((c) => c[0] === x && c[1] === y).length;
    expect(at(2, 0)).toBe(2);
    expect(at(2, 2)).toBe(2);
    expect(at(2, 3)).toBe(1);
    expect(r.fold.edges_assignment.includes('C')).toBe(false);
    expect(checkPattern(r.fold)).toEqual([]);
    expect(area(r.fold)).toBeCloseTo(16, 9);
  });

  it('a cut across the sheet splits it into two components', () => {
    const coords = [...sq(4), [2, 0], [2, 4]];
    const e: [number, number][] = [[0, 4], [4, 1], [1, 2], [2, 5], [5, 3], [3, 0], [4, 5]];
    const r = cleanPattern(soup(coords, e, ['B', 'B', 'B', 'B', 'B', 'B', 'C']));
    expect(r.fold.vertices_coords.length).toBe(8);
    expect(checkPattern(r.fold)).toEqual([]);
  });

  it('fills fold angles: M −180, V 180 when absent; B/F/J 0', () => {
    const r = cleanPattern(soup(sq(2), [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]], ['B', 'B', 'B', 'B', 'M']));
    const a = r.fold.edges_foldAngle;
    r.fold.edges_assignment.forEach((s, i) => expect(a[i]).toBe(s === 'M' ? -180 : 0));
  });
});

describe('epsilon', () => {
  it('SVG sources merge 2 px gaps on a 600 px drawing, FOLD sources do not', () => {
    const coords = [[0, 0], [600, 0], [600, 600], [0, 600], [0, 2]];
    const e: [number, number][] = [[0, 1], [1, 2], [2, 3], [3, 4]];
    const svg = cleanPattern(soup(coords, e, ['B', 'B', 'B', 'B']), { source: 'drawing.svg' });
    expect(svg.fold.vertices_coords.length).toBe(4);
    expect(() => cleanPattern(soup(coords, e, ['B', 'B', 'B', 'B']), { source: 'drawing.fold' })).toThrow(FoldError);
  });
  it('opts.epsilon overrides the default', () => {
    const coords = [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0.01]];
    const e: [number, number][] = [[0, 1], [1, 2], [2, 3], [3, 4]];
    const r = cleanPattern(soup(coords, e, ['B', 'B', 'B', 'B']), { epsilon: 0.05 });
    expect(r.fold.vertices_coords.length).toBe(4);
  });
});

describe('bad input is a FoldError naming the element', () => {
  const cases: [string, FoldFile, RegExp][] = [
    ['no vertices', { vertices_coords: [] }, /vertices_coords/],
    ['NaN coordinate', { vertices_coords: [[0, NaN]] }, /vertices_coords\[0\]/],
    ['edge index out of range', { vertices_coords: [[0, 0], [1, 0]], edges_vertices: [[0, 5]] }, /edges_vertices\[0\]/],
    ['unknown assignment', { vertices_coords: [[0, 0], [1, 0]], edges_vertices: [[0, 1]], edges_assignment: ['Q' as Assignment] }, /edges_assignment\[0\]/],
    ['3D without faces', { vertices_coords: [[0, 0, 0], [1, 0, 1], [0, 1, 0]], edges_vertices: [[0, 1], [1, 2], [2, 0]] }, /not flat/],
    ['face index out of range', { vertices_coords: [[0, 0], [1, 0], [0, 1]], faces_vertices: [[0, 1, 9]] }, /faces_vertices\[0\]/],
    ['open polyline', { vertices_coords: [[0, 0], [1, 0], [1, 1]], edges_vertices: [[0, 1], [1, 2]] }, /no face/],
  ];
  for (const [what, fold, where] of cases) {
    it(what, () => {
      expect(() => cleanPattern(fold)).toThrow(FoldError);
      expect(() => cleanPattern(fold)).toThrow(where);
    });
  }
});

describe('many floating pieces', () => {
  it('a 32 × 32 grid of disconnected crease squares inside a sheet: each nested, joined and triangulated', () => {
    // Exercises the grid-based nesting rays (1,024 components) and one face with 1,024 hole rings.
    const { coords, e, a } = tiledSheet(
      32, [[0.3, 0.3], [0.7, 0.3], [0.7, 0.7], [0.3, 0.7]], [[0, 1], [1, 2], [2, 3], [3, 0]],
      (i, j) => Array<Assignment>(4).fill((i + j) % 2 ? 'M' : 'V'),
    );
    const r = cleanPattern(soup(coords, e, a));
    // Nothing merged, split or dropped: the input indices survive.
    expect(r.fold.vertices_coords.slice(0, coords.length)).toEqual(coords);
    expect(r.fold.edges_vertices.slice(0, e.length)).toEqual(e);
    // A triangulated disk with V vertices, b of them on the boundary, has 2V − b − 2 triangles.
    const V = coords.length;
    expect(r.fold.faces_vertices.length).toBe(2 * V - 4 - 2);
    expect(checkPattern(r.fold).slice(0, 5)).toEqual([]);
  });

  it('a 30 × 30 grid of floating V-shaped creases: every one of the 1,800 tips gets a join, none crossing', () => {
    // Exercises the grid-based visibility search for crease-end joins: 900 components, 1,800 tips, one face.
    const { coords, e, a } = tiledSheet(30, [[0.2, 0.3], [0.5, 0.8], [0.8, 0.3]], [[0, 1], [1, 2]], () => ['M', 'V']);
    const r = cleanPattern(soup(coords, e, a));
    // No vertex of degree 1 is left (every tip joined), and the result passes the independent checks.
    const deg = new Int32Array(r.fold.vertices_coords.length);
    for (const [u, v] of r.fold.edges_vertices) { deg[u]++; deg[v]++; }
    expect(deg.filter((d) => d === 1).length).toBe(0);
    expect(r.fold.faces_vertices.length).toBe(2 * coords.length - 4 - 2);
    expect(checkPattern(r.fold).slice(0, 5)).toEqual([]);
  });
});
