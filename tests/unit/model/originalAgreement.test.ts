// This app's CLI (simulate --triangulation original at the original's material) against equilibria recorded from
// the original Origami Simulator's own page (tests/fixtures/original-equilibria.json, made by
// bench/experiments/originalEquilibria.ts): the same shape to 1e-3 of the sheet diagonal, every fold the same way.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { compareWithOriginal, FIXTURE, matchRest, REFERENCE_DIR, type OriginalCase } from './originalCompare.ts';
import { importPattern } from '../../../app/fold/import.ts';
import type { TriangulationRule } from '../../../app/fold/triangulate.ts';

const doc = JSON.parse(readFileSync(FIXTURE, 'utf8')) as { material: Record<string, number>; restMove: number; cases: OriginalCase[] };
const byName = (s: string) => doc.cases.find((c) => c.file.endsWith(s))!;
const atRest = (c: OriginalCase, k: number) => c.frames[k].lastMove <= doc.restMove;

/** Triangles of `--triangulation <rule>` that the original does not have, as vertex-index keys. */
function missingTriangles(c: OriginalCase, rule: TriangulationRule = 'original'): string[] {
  const cp = importPattern(readFileSync(join(REFERENCE_DIR, c.file), 'utf8'), { filename: c.file, triangulation: rule }).fold;
  const { map } = matchRest(cp.vertices_coords, c.rest);
  const key = (t: number[]) => [...t].sort((a, b) => a - b).join(',');
  const theirs = new Set(c.faces.map(key));
  expect(cp.faces_vertices).toHaveLength(c.faces.length);
  return cp.faces_vertices.map((t) => key(t.map((v) => map[v]))).filter((k) => !theirs.has(k));
}

function expectAgreement(c: OriginalCase, result: Awaited<ReturnType<typeof compareWithOriginal>>): void {
  result.forEach((a, k) => {
    if (!atRest(c, k)) return; // a frame the original did not settle is no equilibrium to hold to
    expect(a.folds).toBeGreaterThan(0);
    expect(a.flipped).toBe(0);
    expect(a.distanceError).toBeLessThanOrEqual(1e-3);
  });
}

describe("agreement with the original app's equilibria", () => {
  it('was recorded at EA 20, fold 0.7, facet 0.7, face 0.2; miura and crane at rest at 50 and 90 %', () => {
    expect(doc.material).toEqual({ axialStiffness: 20, creaseStiffness: 0.7, panelStiffness: 0.7, faceStiffness: 0.2 });
    for (const name of ['miura-ori.svg', 'traditionalCrane.svg']) {
      const c = byName(name);
      expect(c.frames.map((f) => f.foldPercent)).toEqual([50, 90]);
      c.frames.forEach((_, k) => expect(atRest(c, k)).toBe(true));
    }
    expect(atRest(byName('huffmanWaterbomb.svg'), 0)).toBe(true);
  });
  for (const name of ['miura-ori.svg', 'traditionalCrane.svg']) {
    it(`${name}: --triangulation original makes the original's triangles and its shape at 50 and 90 %`, { timeout: 240_000 }, async () => {
      const c = byName(name);
      expect(missingTriangles(c)).toEqual([]);
      expectAgreement(c, await compareWithOriginal(c, 'original', () => 0.2));
    });
  }
  it("huffmanWaterbomb.svg: --triangulation original merges as the original, makes its triangles and its shape at 50 %", { timeout: 240_000 }, async () => {
    const c = byName('huffmanWaterbomb.svg');
    // Its squares are drawn to 0.02 px: only the original's merge survivor (docs/NUMERICS.md) splits them its way.
    expect(missingTriangles(c)).toEqual([]);
    expectAgreement(c, await compareWithOriginal(c, 'original', () => 0.2));
  });
  it('miura-ori.svg: the default rule too makes its triangles and its shape at 50 and 90 %', { timeout: 240_000 }, async () => {
    // On its parallelograms the better-conditioned split is also the shorter diagonal: the rules agree.
    const c = byName('miura-ori.svg');
    expect(missingTriangles(c, 'conditioned')).toEqual([]);
    expectAgreement(c, await compareWithOriginal(c, 'conditioned', () => 0.2));
  });
  it("huffmanWaterbomb.svg: the default keeps the first-drawn corners and splits two squares the other way", () => {
    // Both diagonals are within 2e-4 of each other there; which is shorter depends on whose endpoint survives.
    expect(missingTriangles(byName('huffmanWaterbomb.svg'), 'conditioned')).toHaveLength(4);
  });
  it('tells the shipped settings apart: the crane at 50 % folds otherwise with the conditioned rule and old kFace', async () => {
    const [a] = await compareWithOriginal(byName('traditionalCrane.svg'), 'conditioned', (s) => 0.2 / s);
    expect(a.distanceError).toBeGreaterThan(1e-2);
  });
});
