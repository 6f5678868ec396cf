// Every reference pattern (tests/fixtures/reference, .svg and .fold) through the full import, then the
// independent invariants of cleanCheck.ts: CCW triangles, no crossings, edges on 1 (B) or 2 triangles,
// Euler per component = 1 − holes, triangle area = area inside the boundary loops.
import { readdirSync, readFileSync, statSync, existsSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { checkPattern } from './cleanCheck.ts';
import { REFERENCE_DIR } from '../../fixtures/reference.ts';

const ROOT = REFERENCE_DIR;

/**
 * Files whose geometry the oracles cannot judge, with the reason; their topology is still checked. None now:
 * origamisimulator/needsCollisions/rose.svg (a lattice of holes touching at vertices) was here until the checker
 * traced boundary cycles around each empty region instead of walking B edges in any order.
 */
const TOPOLOGY_ONLY: Record<string, string> = {};

function walk(d: string): string[] {
  return readdirSync(d).flatMap((n) => {
    const p = join(d, n);
    return statSync(p).isDirectory() ? walk(p) : /\.(svg|fold)$/i.test(n) ? [p] : [];
  });
}

const files = existsSync(ROOT) ? walk(ROOT).map((f) => relative(ROOT, f)).sort() : [];

describe('reference patterns import clean', () => {
  it('finds the reference folder', () => {
    expect(files.length).toBeGreaterThan(50);
  });
  for (const name of files) {
    it(name, () => {
      const r = importPattern(readFileSync(join(ROOT, name), 'utf8'), { filename: name });
      const cp = r.fold;
      expect(cp.faces_vertices.length).toBeGreaterThan(0);
      // Folded forms and 3D states: faces overlap or leave the plane by design, so only topology applies.
      const folded =
        (Array.isArray(cp.frame_classes) && cp.frame_classes.includes('foldedForm')) ||
        cp.vertices_coords.some((c) => (c[2] ?? 0) !== (cp.vertices_coords[0][2] ?? 0));
      const odd = name in TOPOLOGY_ONLY;
      const problems = checkPattern(cp, { topologyOnly: folded || odd, skipEuler: odd });
      expect(problems.slice(0, 5)).toEqual([]);
      if (odd) {
        // Still planar, CCW and triangulated: those checks on their own.
        const all = checkPattern(cp, { skipEuler: true }).filter((p) => !/area .* ≠/.test(p));
        expect(all.slice(0, 5)).toEqual([]);
      }
    });
  }
});
