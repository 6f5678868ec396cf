import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { FoldError } from '../../../app/fold/types.ts';
import type { CreasePattern } from '../../../app/fold/types.ts';
import { REFERENCE_DIR } from '../../fixtures/reference.ts';

const REFERENCE = REFERENCE_DIR;

function foldFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    return statSync(p).isDirectory() ? foldFiles(p) : name.endsWith('.fold') ? [p] : [];
  });
}

const count = (cp: { edges_assignment: string[] }, a: string) => cp.edges_assignment.filter((x) => x === a).length;

/** Sum of signed triangle areas in x–y (shoelace); positive when faces are CCW. */
function area(cp: CreasePattern): number {
  let s = 0;
  for (const f of cp.faces_vertices) {
    for (let i = 0; i < f.length; i++) {
      const p = cp.vertices_coords[f[i]];
      const q = cp.vertices_coords[f[(i + 1) % f.length]];
      s += (p[0] * q[1] - q[0] * p[1]) / 2;
    }
  }
  return s;
}

describe('importPattern', () => {
  it.each(foldFiles(REFERENCE).map((f) => [f.slice(REFERENCE.length + 1), f]))(
    '%s: keeps vertex indices and M/V creases, faces triangulated',
    (name, file) => {
      const raw = JSON.parse(readFileSync(file, 'utf8'));
      const { fold } = importPattern(readFileSync(file, 'utf8'), { filename: name });
      // DESIGN: a clean FOLD input keeps its vertex indices (cleaning may only append vertices).
      expect(fold.vertices_coords.slice(0, raw.vertices_coords.length)).toEqual(raw.vertices_coords);
      expect(count(fold, 'M')).toBe(count(raw, 'M'));
      expect(count(fold, 'V')).toBe(count(raw, 'V'));
      expect(fold.faces_vertices.every((f) => f.length === 3)).toBe(true);
      expect(fold.edges_foldAngle).toHaveLength(fold.edges_vertices.length);
    },
  );
  it('a flat unit square with a diagonal: CCW triangles of total area 1 (shoelace oracle)', () => {
    const text = readFileSync(join(REFERENCE, 'fold-spec/diagonal-cp.fold'), 'utf8');
    const { fold, warnings } = importPattern(text, { filename: 'diagonal-cp.fold' });
    expect(area(fold)).toBeCloseTo(1, 12); // exact inputs; only round-off
    expect(fold.faces_vertices).toHaveLength(2);
    expect(warnings).toEqual([]);
  });
  it('prefixes every warning with the file name, once', () => {
    const text = JSON.stringify({
      vertices_coords: [[0, 0], [1, 0], [1, 1], [0, 1]],
      edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
      edges_assignment: ['B', 'B', 'B', 'B', 'V'],
      edges_foldAngle: [0, 0, 0, 0, -90],
    });
    const { fold, warnings } = importPattern(text, { filename: 'w.fold' });
    expect(fold.edges_foldAngle[fold.edges_vertices.findIndex(([a, b]) => a + b === 2)]).toBe(90);
    expect(warnings.length).toBeGreaterThan(0);
    for (const w of warnings) expect(w).toMatch(/^w\.fold: (?!w\.fold)/);
  });
  it('imports SVG and .cp through the same door (format by extension or sniffed)', () => {
    const svg = '<svg xmlns="http://www.w3.org/2000/svg"><rect x="0" y="0" width="100" height="100" stroke="#000" fill="none"/>' +
      '<line x1="0" y1="0" x2="100" y2="100" stroke="#00f"/></svg>';
    const a = importPattern(svg, { filename: 'sq.svg' }).fold;
    const b = importPattern(svg).fold; // sniffed
    expect(count(a, 'V')).toBe(1);
    expect(b).toEqual(a);
    const cp = '1 0 0 1 0\n1 1 0 1 1\n1 1 1 0 1\n1 0 1 0 0\n2 0 0 1 1\n';
    const c = importPattern(cp, { filename: 'sq.txt', format: 'cp' }).fold;
    expect(count(c, 'M')).toBe(1);
    expect(Math.abs(area(c))).toBeCloseTo(1, 12);
  });
  it('errors name the file', () => {
    const bad = (text: string, filename: string) => {
      try {
        importPattern(text, { filename });
      } catch (e) {
        expect(e).toBeInstanceOf(FoldError);
        return (e as Error).message;
      }
      throw new Error('expected a FoldError');
    };
    expect(bad('{"vertices_coords": [[0,0],[1,0]], "edges_vertices": [[0,2]]}', 'e.fold')).toBe(
      'e.fold: edges_vertices[0][1]: refers to vertex 2 of 2 (indices 0–1)',
    );
    expect(bad('1 0 0 x 1\n', 'e.cp')).toMatch(/^e\.cp line 1/);
    expect(bad('<svg><line', 'e.svg')).toMatch(/^e\.svg/);
    expect(bad('what is this', 'e.txt')).toMatch(/^e\.txt: unknown pattern format/);
  });
});
