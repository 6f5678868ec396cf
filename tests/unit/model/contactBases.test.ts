// Folding real bases and the crane continuously from flat to 100 % with the explicit float64 solver: with contact no
// two triangles intersect at any sampled state (app/model/selfIntersection.ts, exact), without it they do.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { intersectingPairs } from '../../../app/model/selfIntersection.ts';
import type { OrigamiModel } from '../../../app/model/types.ts';
import { APP_DEFAULT_PARAMS } from '../../../app/store.ts';

const LIBRARY = join(dirname(fileURLToPath(import.meta.url)), '../../../patterns/library');
/** 0.5 % of the sheet's largest side. */
const THICKNESS = 0.005;
const SAMPLES = 20;
const STEPS_PER_SAMPLE = 1000;

function modelOf(id: string): OrigamiModel {
  return compileModel(importPattern(readFileSync(join(LIBRARY, `${id}.fold`), 'utf8'), { format: 'fold' }).fold);
}

/** Intersecting triangle pairs after each 5 % of fold, ramped from 0 to 100 %. */
function foldRamp(model: OrigamiModel, contact: boolean): number[] {
  const s = new CpuSolver();
  s.load(model);
  s.setParams({ ...APP_DEFAULT_PARAMS });
  if (contact) s.setContact({ thickness: THICKNESS });
  const counts: number[] = [];
  for (let k = 1; k <= SAMPLES; k++) {
    s.setFoldPercent((100 * k) / SAMPLES);
    s.step(STEPS_PER_SAMPLE);
    counts.push(intersectingPairs(s.positions, model.faces).length);
  }
  return counts;
}

describe('bases folded from 0 to 100 %', () => {
  const zeros = Array(SAMPLES).fill(0);
  // Without contact the bird base, frog base and crane pass through themselves near 100 % (measured: 17, 161 and
  // 680 pairs at 100 %). The 6-triangle waterbomb base folds flat with its layers meeting but not crossing (0), so it
  // is checked with contact only.
  for (const id of ['bird-base', 'frog-base', 'crane', 'waterbomb-base']) {
    it(`${id}: no intersecting triangles with contact${id === 'waterbomb-base' ? '' : '; some without'}`, () => {
      const model = modelOf(id);
      expect(foldRamp(model, true)).toEqual(zeros);
      if (id !== 'waterbomb-base') expect(Math.max(...foldRamp(model, false))).toBeGreaterThan(0);
    });
  }
});
