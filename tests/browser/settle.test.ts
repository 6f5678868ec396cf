// The settle solvers (app/model/settlePolicy.ts) in the app, on every backend: fold 50 % and wait — the solver
// switched to the polish, reached rest (the app sleeps), and the shape is within 1e-3 of the sheet's diagonal of the
// static Newton reference (app/model/staticSolver.ts, in node on the same pattern and params); moving the fold
// again switches back to explicit, and it polishes to rest once more; so does a pull (mouse drag, XR grab).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { importPattern } from '../../app/fold/import';
import { compileModel } from '../../app/model/compile';
import { solveStatic } from '../../app/model/staticSolver';
import { alignedError, sheetDiagonal } from '../../app/model/metrics';
import type { OrigamiModel } from '../../app/model/types';
import { APP_DEFAULT_PARAMS } from '../../app/store';
import { useAppPage } from './appPage';
import { untilStats } from './appStats';
import type { TestPage } from './harness';
import { ORIGAMI_SIMULATOR_DIR } from '../fixtures/reference';

const MIURA_SVG = readFileSync(resolve(ORIGAMI_SIMULATOR_DIR, 'Tessellations/miura-ori.svg'), 'utf8');

let t: TestPage;
useAppPage((page) => (t = page), { path: '/index.html?solver=gpu-settle' });

/** The model the app compiles from the same text (app/api load: format 'svg'). */
const model: OrigamiModel = compileModel(importPattern(MIURA_SVG, { format: 'svg', filename: 'pattern.svg' }).fold);

/** The app's positions (pattern frame) back in the internal frame, as the node solvers hold them. */
function internal(p: number[][]): Float64Array {
  const { scale, center } = model;
  const out = new Float64Array(3 * p.length);
  p.forEach((q, i) => q.forEach((v, d) => (out[3 * i + d] = (v - center[d]) / scale)));
  return out;
}

describe('settle: explicit while the fold moves, the polish once it is still', () => {
  for (const solver of ['gpu-settle', 'cpu-settle-worker', 'cpu-settle'] as const) {
    test(`${solver}: polishes to the Newton reference at 50 %, back to explicit on the next move`, { timeout: 180_000 }, async () => {
      await t.page.evaluate(async ({ solver, text }) => {
        const o = window.origami!;
        await o.setSolver(solver);
        await o.load(text, 'svg');
        await o.setFoldPercent(50);
        await o.resume();
      }, { solver, text: MIURA_SVG });
      const early = await untilStats(t.page, (s) => s.stepsTotal > 0, 'first steps');
      expect(early.solverChoice).toBe(solver);
      const rested = await untilStats(t.page, (s) => s.asleep, 'rest at 50 %', 150_000);
      expect(rested.settle).toBe('polish');
      expect(rested.lastError).toBeNull();

      const ref = solveStatic(model, { ...APP_DEFAULT_PARAMS }, 50);
      expect(ref.converged).toBe(true);
      const diag = sheetDiagonal(model.restPositions);
      const x = internal(await t.page.evaluate(() => window.origami!.positions()));
      expect(alignedError(model.restPositions, ref.positions).max / diag).toBeGreaterThan(0.05); // far from flat
      expect(alignedError(x, ref.positions).max / diag).toBeLessThan(1e-3);

      // Paused, so that the quiet frames cannot pass before the check: the move, one frame of steps, explicit.
      const moving = await t.page.evaluate(async () => {
        const o = window.origami!;
        await o.pause();
        await o.setFoldPercent(55);
        await o.step(1);
        const s = await o.stats();
        await o.resume();
        return s;
      });
      expect(moving.settle).toBe('explicit');
      expect(moving.foldPercent).toBe(55);
      const again = await untilStats(t.page, (s) => s.asleep && s.settle === 'polish', 'rest at 55 %', 150_000);
      expect(again.lastError).toBeNull();

      // A pull (the path of a mouse drag and an XR grab: Engine.pin) is an input too.
      const pulled = await t.page.evaluate(async () => {
        const o = window.origami!;
        await o.pause();
        const p0 = (await o.positions())[0];
        await o.pull(0, [p0[0], p0[1], p0[2] + 0.05], 10);
        await o.step(1);
        const s = await o.stats();
        await o.unpin(0);
        return s;
      });
      expect(pulled.pins).toBe(1);
      expect(pulled.settle).toBe('explicit');
      await t.page.evaluate(() => window.origami!.pause());
    });
  }
});
