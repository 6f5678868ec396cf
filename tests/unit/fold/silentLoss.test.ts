// Nothing is lost without a word: coordinates that overflow or underflow double precision are refused naming
// the file and field, a singular SVG transform drops its content with a warning naming the element, and merging
// collinear boundary points keeps a finely sampled circle a circle (the deviation is bounded per chord, not per
// step). Also the frame lookup and the CSS rule index give the same answers as before they were made linear.
import { describe, expect, it } from 'vitest';
import { cleanPattern, EPSILON_EXACT, MAX_COORDINATE, MIN_EXTENT } from '../../../app/fold/clean.ts';
import { importPattern } from '../../../app/fold/import.ts';
import { parseFold } from '../../../app/fold/parseFold.ts';
import { svgToFold } from '../../../app/fold/svg.ts';
import type { FoldFile } from '../../../app/fold/types.ts';
import { errorOf } from './errorOf.ts';

const squareWith = (s: number, dx = 0): FoldFile => ({
  vertices_coords: [[dx - s, -s], [dx + s, -s], [dx + s, s], [dx - s, s]],
  edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
  edges_assignment: ['B', 'B', 'B', 'B', 'V'],
});

describe('coordinates beyond double precision are refused', () => {
  it('a ±1e308 square (its diagonal overflows) names the file and the field', () => {
    const e = errorOf(() => importPattern(JSON.stringify(squareWith(1e308)), { filename: 'big.fold' }));
    expect(e.where).toBe('big.fold: vertices_coords');
    expect(e.message).toMatch(/^big\.fold: vertices_coords: coordinates reach 1\.00e\+308, beyond the 1e\+150 .*scale the pattern down$/);
  });
  it('a small pattern far from the origin is refused too (products of coordinates overflow)', () => {
    expect(errorOf(() => cleanPattern(squareWith(1, 1e200))).where).toBe('vertices_coords');
  });
  it('all coordinates scaled by 1e-300 are refused; in SVG, scale(1e-300) around the pattern is', () => {
    const e = errorOf(() => importPattern(JSON.stringify(squareWith(1e-300)), { filename: 'tiny.fold' }));
    expect(e.message).toMatch(/^tiny\.fold: vertices_coords: the pattern is only 2\.83e-300 across, below the 1e-100 .*scale the pattern up$/);
    const svg = '<svg xmlns="http://www.w3.org/2000/svg"><g transform="scale(1e-300)"><rect width="100" height="100" stroke="black"/>' +
      '<line x1="0" y1="0" x2="100" y2="100" stroke="blue"/></g></svg>';
    expect(errorOf(() => importPattern(svg, { filename: 'tiny.svg' })).where).toBe('tiny.svg: vertices_coords');
  });
  it('the limits themselves still import, with the crease kept', () => {
    for (const s of [MAX_COORDINATE / 2, MIN_EXTENT]) {
      const cp = importPattern(JSON.stringify(squareWith(s)), { filename: 'ok.fold' }).fold;
      expect(cp.edges_assignment.filter((a) => a === 'V')).toHaveLength(1);
      expect(cp.faces_vertices).toHaveLength(2);
    }
  });
});

describe('a singular SVG transform drops its content with a warning naming the element', () => {
  const page = (g: string) => `<svg xmlns="http://www.w3.org/2000/svg">\n<rect width="100" height="100" stroke="black"/>\n` +
    `<line x1="0" y1="0" x2="100" y2="100" stroke="red"/>\n${g}\n</svg>`;
  it.each([
    ['matrix(0 0 0 0 0 0)', '<g transform="matrix(0 0 0 0 0 0)"><line x1="0" y1="100" x2="100" y2="0" stroke="blue"/></g>', '<g> at line 4: transform "matrix(0 0 0 0 0 0)"', 1],
    ['scale(0) on a shape', '<line transform="scale(0)" x1="0" y1="100" x2="100" y2="0" stroke="blue"/>', '<line> at line 4: transform "scale(0)"', 1],
    ['scale(1, 0) on a group of two', '<g transform="scale(1, 0)"><line x1="0" y1="100" x2="100" y2="0" stroke="blue"/><line x1="0" y1="50" x2="100" y2="50" stroke="blue"/></g>', '<g> at line 4: transform "scale(1, 0)"', 2],
    ['a rank-1 matrix', '<g transform="matrix(1 2 2 4 0 0)"><line x1="0" y1="100" x2="100" y2="0" stroke="blue"/></g>', '<g> at line 4: transform "matrix(1 2 2 4 0 0)"', 1],
    ['a product that underflows', '<g transform="scale(1e-200)"><g transform="scale(1e-200)"><line x1="0" y1="100" x2="100" y2="0" stroke="blue"/></g></g>', '<g> at line 4: transform "scale(1e-200)"', 1],
  ])('%s', (_, g, where, shapes) => {
    const { fold, warnings } = svgToFold(page(g), { source: 's.svg' });
    expect(warnings).toContain(`s.svg ${where} is singular (collapses to a line or point): ${shapes} shape(s) not drawn`);
    expect(fold.edges_assignment).not.toContain('V'); // dropped, and said so
    expect(fold.edges_assignment).toContain('M'); // the rest is kept
  });
  it('a tiny but regular scale is not singular', () => {
    const { warnings } = svgToFold(page('<g transform="scale(1e-300)"><line x1="0" y1="100" x2="100" y2="0" stroke="blue"/></g>'), { source: 's.svg' });
    expect(warnings.join('\n')).not.toMatch(/singular/);
  });
});

describe('merging collinear boundary points bounds the cumulative deviation', () => {
  it('a 200,000-point circle border stays a circle within the merge distance', () => {
    const n = 200_000;
    const R = 1;
    const coords: number[][] = [];
    const ev: [number, number][] = [];
    for (let k = 0; k < n; k++) {
      const t = (2 * Math.PI * k) / n;
      coords.push([R * Math.cos(t), R * Math.sin(t)]);
      ev.push([k, (k + 1) % n]);
    }
    const { fold, warnings } = cleanPattern({ vertices_coords: coords, edges_vertices: ev, edges_assignment: ev.map(() => 'B') }, { source: 'c.fold' });
    const eps = EPSILON_EXACT * 2 * Math.SQRT2 * R; // the FOLD default: 1e-6 of the bounding box's diagonal
    // Every kept vertex is on the circle, and every chord's midpoint (its farthest point) within eps of it.
    const vs = fold.vertices_coords;
    for (const [x, y] of vs) expect(Math.abs(Math.hypot(x, y) - R)).toBeLessThan(1e-12);
    let worst = 0;
    for (let e = 0; e < fold.edges_vertices.length; e++) {
      if (fold.edges_assignment[e] !== 'B') continue; // joins are chords inside the disc
      const [a, b] = fold.edges_vertices[e];
      worst = Math.max(worst, R - Math.hypot((vs[a][0] + vs[b][0]) / 2, (vs[a][1] + vs[b][1]) / 2));
    }
    expect(worst).toBeLessThan(eps);
    // The fewest chords whose sagitta R(1 − cos(π/m)) stays under eps is m = π/√(2 eps/R) ≈ 1,320; greedy
    // chords over the discrete points land within a few percent of it, far from the 4-vertex sliver.
    const ideal = Math.PI / Math.sqrt((2 * eps) / R);
    expect(vs.length).toBeGreaterThan(ideal);
    expect(vs.length).toBeLessThan(1.2 * ideal);
    expect(warnings).toContain(`merged ${n - vs.length} collinear boundary vertices`);
    expect(warnings.join('\n')).not.toMatch(/isolated/); // merged vertices are not also counted as isolated
    // Area: that of the circle to within the chords' sagitta.
    let area = 0;
    for (const [a, b, c] of fold.faces_vertices) {
      area += ((vs[b][0] - vs[a][0]) * (vs[c][1] - vs[a][1]) - (vs[c][0] - vs[a][0]) * (vs[b][1] - vs[a][1])) / 2;
    }
    expect(Math.abs(area - Math.PI * R * R)).toBeLessThan(2 * Math.PI * R * eps);
  });
  it('a straight border drawn as 100,000 pieces still becomes one edge per side', () => {
    const n = 25_000;
    const coords: number[][] = [];
    for (let s = 0; s < 4; s++) {
      for (let k = 0; k < n; k++) {
        const t = k / n;
        coords.push([[t, 0], [1, t], [1 - t, 1], [0, 1 - t]][s]);
      }
    }
    const ev = coords.map((_, k): [number, number] => [k, (k + 1) % coords.length]);
    const { fold } = cleanPattern({ vertices_coords: coords, edges_vertices: ev, edges_assignment: ev.map(() => 'B') });
    expect(fold.vertices_coords.sort()).toEqual([[0, 0], [0, 1], [1, 0], [1, 1]]);
  });
});

describe('the linear frame lookup and CSS index answer as before', () => {
  it('20,000 frames each inheriting from the previous: the last one with coordinates is used', () => {
    const frames: object[] = [{ frame_title: 'f0', file_custom: 1 }];
    for (let i = 1; i < 20_000; i++) frames.push({ frame_parent: i, frame_inherit: true });
    Object.assign(frames[19_999], squareWith(1));
    const { fold, warnings } = parseFold(JSON.stringify({ file_frames: frames }), 'f.fold');
    expect(warnings).toEqual(['the top level has no vertices_coords: using file_frames[19999]']);
    expect(fold.frame_title).toBe('f0'); // inherited down the whole chain
    expect(fold.edges_vertices).toHaveLength(5);
  });
  it('a frame inheriting coordinates from an earlier one is found at its own index; cycles and bad parents are named', () => {
    // file_frames[1] (frame 2) inherits from frame 3 = file_frames[2], which has the coordinates.
    const frames = [{ frame_title: 'a' }, { frame_parent: 3, frame_inherit: true }, { ...squareWith(1) }];
    expect(parseFold(JSON.stringify({ file_frames: frames }), 'f.fold').warnings).toEqual(['the top level has no vertices_coords: using file_frames[1]']);
    const cyc = { file_frames: [{ frame_title: 'x' }, { frame_parent: 3, frame_inherit: true }, { frame_parent: 2, frame_inherit: true }] };
    expect(errorOf(() => parseFold(JSON.stringify(cyc), 'c.fold')).message).toBe('c.fold: file_frames[1]: frame_parent chain has a cycle');
    const bad = { file_frames: [{ frame_parent: 7, frame_inherit: true }] };
    expect(errorOf(() => parseFold(JSON.stringify(bad), 'b.fold')).message).toBe('b.fold: file_frames[0].frame_parent: must be a frame index 0…1, got 7');
  });
  it('50,000 universal rules cascade as one; a later same-selector rule still beats an earlier other one', () => {
    const lines = '<line x1="0" y1="0" x2="100" y2="100" class="c"/><line x1="0" y1="100" x2="100" y2="0"/>';
    const sheet = '*{stroke:blue}'.repeat(50_000) + '.c{stroke:green} .c{stroke:red} line{stroke:black} *{stroke:blue}';
    const { fold } = svgToFold(`<svg xmlns="http://www.w3.org/2000/svg"><style>${sheet}</style>${lines}</svg>`);
    // .c (specificity 100) beats line (1) beats * (0); among the two .c rules the later (red) wins.
    expect(fold.edges_assignment).toEqual(['M', 'B']);
    // Rules are merged only when their selectors are the same: .c.c (specificity 200) still beats a later .c.
    const twice = svgToFold(`<svg xmlns="http://www.w3.org/2000/svg"><style>.c.c{stroke:blue} .c{stroke:red}</style>${lines}</svg>`);
    expect(twice.fold.edges_assignment?.[0]).toBe('V');
  });
});
