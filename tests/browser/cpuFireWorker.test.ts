// FIRE in the solver worker ('cpu-fire-worker', app/worker) through window.origami on the production build, opened
// with ?solver=cpu-fire-worker: positions equal FireSolver's run in node on the same pattern and params (same code,
// float64), free-running to rest puts the app to sleep (and the state then is a paused step(n)'s with the same n:
// chunking and pacing do not change FIRE's path), and a pin holds exactly.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { importPattern } from '../../app/fold/import.ts';
import { compileModel } from '../../app/model/compile.ts';
import { FireSolver } from '../../app/model/fireSolver.ts';
import type { OrigamiModel } from '../../app/model/types.ts';
import { APP_DEFAULT_PARAMS } from '../../app/store.ts';
import { useAppPage } from './appPage.ts';
import { appStats, untilStats, type AppStats } from './appStats.ts';
import type { TestPage } from './harness.ts';
import { ORIGAMI_SIMULATOR_DIR } from '../fixtures/reference.ts';

const reference = ORIGAMI_SIMULATOR_DIR;
const MIURA_SVG = readFileSync(resolve(reference, 'Tessellations/miura-ori.svg'), 'utf8');

let t: TestPage;
useAppPage((page) => (t = page), { path: '/index.html?solver=cpu-fire-worker' });

const stats = (): Promise<AppStats> => appStats(t.page);
const sleepMs = (ms: number) => new Promise((r) => setTimeout(r, ms));

/** The model the app compiles from the same text (app/api load: format 'svg', filename 'pattern.svg'). */
function miuraModel(): OrigamiModel {
  return compileModel(importPattern(MIURA_SVG, { format: 'svg', filename: 'pattern.svg' }).fold);
}

/** FireSolver in node after load, the app's params, the fold and n steps: positions in the pattern frame. */
function fireInNode(model: OrigamiModel, foldPercent: number, n: number): number[][] {
  const s = new FireSolver();
  s.load(model);
  s.setParams(APP_DEFAULT_PARAMS);
  s.setFoldPercent(foldPercent);
  s.step(n);
  const { scale, center } = model;
  const x = s.positions;
  return Array.from({ length: model.nodeCount }, (_, i) => [0, 1, 2].map((d) => x[3 * i + d] * scale + center[d]));
}

/** Largest |a − b| and the sheet's extent (largest |coordinate| of a). */
function compare(a: number[][], b: number[][]): { diff: number; extent: number } {
  let diff = 0, extent = 0;
  for (let i = 0; i < a.length; i++) {
    for (let d = 0; d < 3; d++) {
      extent = Math.max(extent, Math.abs(a[i][d]));
      diff = Math.max(diff, Math.abs(a[i][d] - b[i][d]));
    }
  }
  return { diff, extent };
}

/**
 * Paused, the reference Miura loaded (from rest) and folded to `fold` %, nothing stepped; returns stepsTotal then.
 * The read first is a barrier: every frame the worker posted before (the start-up's steps) has arrived.
 */
function loadMiura(fold: number): Promise<number> {
  return t.page.evaluate(async ({ svg, fold }) => {
    const o = window.origami!;
    await o.pause();
    await o.load(svg, 'svg');
    await o.setFoldPercent(fold);
    await o.positions();
    return (await o.stats()).stepsTotal;
  }, { svg: MIURA_SVG, fold });
}

/** step(n) now (paused or not); the positions and stats after it. */
function stepAndRead(n: number): Promise<{ p: number[][]; s: AppStats }> {
  return t.page.evaluate(async (n) => {
    const o = window.origami!;
    await o.step(n);
    return { p: await o.positions(), s: await o.stats() };
  }, n);
}

describe('cpu-fire-worker', () => {
  test('step(n) gives node FireSolver’s positions on the same pattern and params, to float64 rounding', async () => {
    const a = await loadMiura(70);
    const { p, s } = await stepAndRead(300);
    const r = { p, choice: s.solverChoice, solver: s.solver, steps: s.stepsTotal - a };
    expect(r.choice).toBe('cpu-fire-worker');
    expect(r.solver).toBe('cpu-fire-worker');
    expect(r.steps).toBe(300);
    const model = miuraModel();
    const want = fireInNode(model, 70, 300);
    const rest = fireInNode(model, 70, 0);
    expect(r.p.length).toBe(want.length);
    // Same code and order on float64 (positions travel as Float64Array); the pattern-frame mapping rounds a few
    // times on numbers of size `extent`: 1e-12 of it. The fold moved the sheet, so this is not the rest state's.
    const { diff, extent } = compare(r.p, want);
    expect(compare(want, rest).diff).toBeGreaterThan(1e-2 * extent);
    expect(diff).toBeLessThanOrEqual(1e-12 * extent);
    expect(t.errors).toEqual([]);
  });

  test('free-running reaches rest and the app falls asleep; the state is a paused step(n)’s with the same n', async () => {
    const before = await loadMiura(50);
    await t.page.evaluate(() => window.origami!.resume());
    const s = await untilStats(t.page, (x) => x.asleep && x.pattern !== null, 'asleep');
    const { last, thresholds } = s.rest;
    expect(last.kinetic < thresholds.kinetic && last.residual < thresholds.residual).toBe(true);
    // Asleep stays asleep: once the last chunk's frame has landed (300 ms), a second later no step was taken.
    await sleepMs(300);
    const a = await stats();
    await sleepMs(1000);
    const b = await stats();
    expect({ asleep: b.asleep, steps: b.stepsTotal, lastSecond: b.stepsLastSecond }).toEqual({ asleep: true, steps: a.stepsTotal, lastSecond: 0 });
    const p = await t.page.evaluate(() => window.origami!.positions());
    // Every step the worker took since the load (paused until resume) is counted in stepsTotal.
    const steps = b.stepsTotal - before;
    console.log(`[cpuFireWorker] 182-node Miura, flat → 50 %: asleep after ${steps} FIRE steps`);
    // FIRE settles this in a few hundred steps (node: 460 to the two-check rule at 50 %); the explicit scheme takes
    // ~4,200. A bound of 2,000 catches the worker stepping the wrong solver or never sampling rest.
    expect(steps).toBeLessThan(2000);
    // Free-running (chunks cut by the time slice, pacing, rest samples, run on/off) leaves FIRE's path alone: the
    // same load, fold and number of steps taken as one paused step(n) in the same worker code gives the same state,
    // to the bit. (Against node's FireSolver this far the match is only ~1e-11 of the extent: Chromium's and node's
    // V8 round a last bit differently here and there, and FIRE's restart decisions near rest amplify it; the
    // first test holds node to 1e-12 over 300 steps.)
    await loadMiura(50);
    const q = (await stepAndRead(steps)).p;
    expect(q).toEqual(p);
    await t.page.evaluate(() => window.origami!.pause());
    expect(t.errors).toEqual([]);
  });

  test('a pin holds its vertex exactly at the target, stepped and free-running to rest', async () => {
    await loadMiura(30);
    const rest = fireInNode(miuraModel(), 30, 0);
    const extent = compare(rest, rest).extent;
    // A corner vertex lifted by a fifth of the sheet: held, stepped, then free-running to rest.
    const target: [number, number, number] = [rest[0][0], rest[0][1], rest[0][2] + 0.2 * extent];
    await t.page.evaluate((target) => window.origami!.pin(0, target), target);
    const held = (await stepAndRead(200)).p[0];
    await t.page.evaluate(() => window.origami!.resume());
    const r = { extent, target, held, rest };
    const s = await untilStats(t.page, (x) => x.asleep, 'asleep with the pin');
    expect(s.pins).toBe(1);
    const p = await t.page.evaluate(() => window.origami!.positions());
    // Pattern → internal → pattern frame: a few roundings of numbers of size `extent`.
    for (let d = 0; d < 3; d++) {
      expect(Math.abs(r.held[d] - r.target[d])).toBeLessThanOrEqual(1e-12 * r.extent);
      expect(Math.abs(p[0][d] - r.target[d])).toBeLessThanOrEqual(1e-12 * r.extent);
    }
    // The sheet moved (the fold and the lifted corner): the pin is not holding a sheet that never stepped.
    expect(compare(p, r.rest).diff).toBeGreaterThan(1e-2 * r.extent);
    await t.page.evaluate(async () => {
      await window.origami!.pause();
      await window.origami!.unpin(0);
    });
    expect(t.errors).toEqual([]);
  });
});
