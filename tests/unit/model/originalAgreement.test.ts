// This app's CLI (simulate --triangulation original at the original's material) against equilibria recorded from
// the original Origami Simulator's own page (tests/fixtures/original-equilibria.json, made by
// bench/experiments/originalEquilibria.ts): the same shape to 1e-3 of the sheet diagonal, every fold the same way.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { join } from 'node:path';
import { compareWithOriginal, FIXTURE, matchRest, REFERENCE_DIR, type OriginalCase } from './originalCompare.ts';
import { importPattern } from '../../../app/fold/import.ts';

const doc = JSON.parse(readFileSync(FIXTURE, 'utf8')) as { material: Record<string, number>; cases: OriginalCase[] };

describe("agreement with the original app's equilibria", () => {
  it('was recorded at EA 20, fold 0.7, facet 0.7, face 0.2, at rest', () => {
    expect(doc.material).toEqual({ axialStiffness: 20, creaseStiffness: 0.7, panelStiffness: 0.7, faceStiffness: 0.2 });
    for (const c of doc.cases) for (const f of c.frames) expect(f.lastMove).toBeLessThanOrEqual(2e-6);
  });
  for (const c of doc.cases) {
    it(`${c.file} at ${c.frames.map((f) => f.foldPercent).join(' and ')} %`, { timeout: 240_000 }, async () => {
      const result = await compareWithOriginal(c, 'original', () => 0.2);
      for (const a of result) {
        expect(a.folds).toBeGreaterThan(0);
        expect(a.flipped).toBe(0);
        expect(a.distanceError).toBeLessThanOrEqual(1e-3);
      }
    });
    it(`${c.file}: --triangulation original makes the original's triangles`, () => {
      const cp = importPattern(readFileSync(join(REFERENCE_DIR, c.file), 'utf8'), { filename: c.file, triangulation: 'original' }).fold;
      const { map } = matchRest(cp.vertices_coords, c.rest);
      const key = (t: number[]) => [...t].sort((a, b) => a - b).join(',');
      expect(cp.faces_vertices.map((t) => key(t.map((v) => map[v]))).sort()).toEqual(c.faces.map(key).sort());
    });
  }
  it('tells the shipped settings apart: the crane at 50 % folds otherwise with the conditioned rule and old kFace', async () => {
    const crane = doc.cases.find((c) => c.file.endsWith('traditionalCrane.svg'))!;
    const [a] = await compareWithOriginal(crane, 'conditioned', (s) => 0.2 / s);
    expect(a.distanceError).toBeGreaterThan(1e-2);
  });
});
