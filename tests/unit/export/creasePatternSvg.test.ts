// Round-trip oracle: the SVG we write, read back by the project's own SVG importer, gives the same creases
// (same segments, assignment and fold angle) as the pattern we started from.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { creasePatternToSvg } from '../../../app/export/creasePatternSvg.ts';
import { importPattern } from '../../../app/fold/import.ts';
import { svgToFold } from '../../../app/fold/svg.ts';
import type { Assignment, CreasePattern } from '../../../app/fold/types.ts';

const lib = (f: string) => readFileSync(new URL(`../../../patterns/library/${f}`, import.meta.url), 'utf8');
const load = (f: string): CreasePattern => importPattern(lib(f), { filename: f }).fold;

/** The importer has one colour for facets: J (triangulation joins) come back as F. */
const expectedAssignment = (a: Assignment): Assignment => (a === 'J' ? 'F' : a);

function roundTrip(cp: CreasePattern) {
  const svg = creasePatternToSvg(cp);
  const back = svgToFold(svg, { source: 'export.svg' }).fold;
  const bv = back.vertices_coords!;
  const be = back.edges_vertices!;
  // Index the read-back segments by their (unordered) endpoint coordinates.
  const key = (p: number[], q: number[]) => {
    const a = `${p[0]},${p[1]}`;
    const b = `${q[0]},${q[1]}`;
    return a < b ? `${a}|${b}` : `${b}|${a}`;
  };
  const byKey = new Map<string, number>();
  be.forEach(([a, b], i) => byKey.set(key(bv[a], bv[b]), i));
  return { back, byKey, key };
}

function checkSameCreases(cp: CreasePattern) {
  const { back, byKey, key } = roundTrip(cp);
  expect(back.edges_vertices!.length).toBe(cp.edges_vertices.length);
  cp.edges_vertices.forEach(([a, b], i) => {
    // Coordinates are written with full double precision and the y flip is exact, so the keys match exactly.
    const j = byKey.get(key(cp.vertices_coords[a], cp.vertices_coords[b]));
    expect(j, `edge ${i} (${cp.edges_assignment[i]}) is missing from the SVG`).toBeDefined();
    expect(back.edges_assignment![j!]).toBe(expectedAssignment(cp.edges_assignment[i]));
    const want = cp.edges_foldAngle[i];
    const got = back.edges_foldAngle![j!];
    if (cp.edges_assignment[i] === 'U') expect(got).toBeNull();
    else if (cp.edges_assignment[i] === 'M' || cp.edges_assignment[i] === 'V') {
      // The opacity |θ|/180 is written in full precision; reading multiplies by 180 again: 1e-9° is rounding.
      expect(Math.abs((got as number) - (want as number))).toBeLessThan(1e-9);
    } else expect(got).toBe(0);
  });
}

describe('crease pattern → SVG → svgToFold', () => {
  it('a hand-made pattern with every assignment and partial angles comes back the same', () => {
    const cp: CreasePattern = {
      vertices_coords: [[0, 0], [2, 0], [2, 2], [0, 2], [1, 1], [1, 0], [0.5, 1.5]],
      edges_vertices: [[0, 5], [5, 1], [1, 2], [2, 3], [3, 0], [0, 4], [4, 2], [1, 4], [3, 4], [5, 4], [4, 6]],
      edges_assignment: ['B', 'B', 'B', 'B', 'B', 'V', 'M', 'U', 'F', 'J', 'C'],
      edges_foldAngle: [0, 0, 0, 0, 0, 90, -137.5, null, 0, 0, 0],
      faces_vertices: [],
    };
    checkSameCreases(cp);
  });

  for (const file of ['miura-ori.fold', 'bird-base.fold', 'kirigami-lattice.fold', 'kresling.fold']) {
    it(`${file}: every edge comes back with its assignment and fold angle`, () => {
      checkSameCreases(load(file));
    });
  }

  it('the exported SVG imports through the full pipeline to the same vertices and creases (miura-ori)', () => {
    const cp = load('miura-ori.fold');
    const again = importPattern(creasePatternToSvg(cp), { filename: 'miura-cp.svg' }).fold;
    expect(again.vertices_coords.length).toBe(cp.vertices_coords.length);
    const count = (p: CreasePattern, a: Assignment) => p.edges_assignment.filter((x) => x === a).length;
    for (const a of ['M', 'V', 'B'] as const) expect(count(again, a)).toBe(count(cp, a));
  });

  it('writes the importer’s colours and a viewBox that contains every vertex', () => {
    const cp = load('miura-ori.fold');
    const svg = creasePatternToSvg(cp);
    expect(svg).toMatch(/stroke="#ff0000"/);
    expect(svg).toMatch(/stroke="#0000ff"/);
    expect(svg).toMatch(/stroke="#000000"/);
    const [x, y, w, h] = svg.match(/viewBox="([^"]+)"/)![1].split(' ').map(Number);
    for (const [px, py] of cp.vertices_coords) {
      expect(px).toBeGreaterThanOrEqual(x);
      expect(px).toBeLessThanOrEqual(x + w);
      expect(-py).toBeGreaterThanOrEqual(y);
      expect(-py).toBeLessThanOrEqual(y + h);
    }
  });
});
