// API calls take effect in the order they were made, on every solver: a pause reaches a worker that steps on its
// own before the next call does, so nothing the loop ordered before a reset() lands after it, and a step(n) made
// paused takes exactly n steps. The original app's miura-ori.svg, folding while the calls are made.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, test } from 'vitest';
import { DEFAULT_STEPS_PER_FRAME, type SolverChoice } from '../../app/store.ts';
import { useAppPage } from './appPage.ts';
import type { TestPage } from './harness.ts';
import { ORIGAMI_SIMULATOR_DIR } from '../fixtures/reference.ts';

const MIURA_SVG = readFileSync(join(ORIGAMI_SIMULATOR_DIR, 'Tessellations/miura-ori.svg'), 'utf8');
/** Every solver choice (the store's Record over SolverChoice names each one). */
const SOLVERS = Object.keys(DEFAULT_STEPS_PER_FRAME) as SolverChoice[];

let t: TestPage;
useAppPage((page) => (t = page));

/** Loads the Miura on `solver`, folding to 100 % free-running until its z range passes 5 % of the sheet. */
async function foldingMiura(solver: SolverChoice): Promise<void> {
  await t.page.evaluate(async ({ svg, solver }) => {
    const o = window.origami!;
    await o.pause();
    await o.setSolver(solver);
    await o.load(svg, 'svg');
    await o.setFoldPercent(100);
    await o.resume();
  }, { svg: MIURA_SVG, solver });
  await expect
    .poll(async () => zRange(await t.page.evaluate(() => window.origami!.positions())), { timeout: 60_000, message: `${solver}: waiting for the Miura to lift while folding` })
    .toBeGreaterThan(0.05);
}

/** Largest minus smallest z of the positions, as a fraction of the largest x–y extent. */
function zRange(p: number[][]): number {
  const range = (d: number) => Math.max(...p.map((q) => q[d])) - Math.min(...p.map((q) => q[d]));
  return range(2) / Math.max(range(0), range(1));
}

describe('API calls in order', () => {
  test.each(SOLVERS)('%s: pause, fold 0 and reset back to back leave the sheet flat, and it stays flat', async (solver) => {
    await foldingMiura(solver);
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      const folded = await o.positions();
      // No await between the three: the calls as a script makes them.
      void o.pause();
      void o.setFoldPercent(0);
      await o.reset();
      const atReset = await o.positions();
      const steps = (await o.stats()).stepsTotal;
      // Long enough for many frames and, on a worker, for any chunk it had queued to land.
      await new Promise((res) => setTimeout(res, 700));
      const later = await o.positions();
      const s = await o.stats();
      return { folded, atReset, later, stepsAfter: s.stepsTotal - steps, solver: s.solverChoice, error: s.lastError };
    });
    expect(r.solver).toBe(solver);
    expect(r.error).toBeNull();
    expect(zRange(r.folded)).toBeGreaterThan(0.05);
    // The rest state of a flat pattern has z = 0 everywhere, exactly (reset copies it).
    expect(zRange(r.atReset)).toBe(0);
    expect(zRange(r.later)).toBe(0);
    expect(r.stepsAfter).toBe(0);
    expect(t.errors).toEqual([]);
  });

  test.each(SOLVERS)('%s: step(n) made right after pause() while folding takes exactly n steps', async (solver) => {
    await foldingMiura(solver);
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.pause();
      const before = (await o.stats()).stepsTotal;
      await o.step(300);
      const mid = (await o.stats()).stepsTotal;
      await new Promise((res) => setTimeout(res, 500));
      const after = (await o.stats()).stepsTotal;
      return { stepped: mid - before, later: after - mid };
    });
    // pause() resolves once the loop has stopped (with a worker: once its last chunk's frame has arrived).
    expect(r).toEqual({ stepped: 300, later: 0 });
  });
});
