// The live-figures overlay (app/ui/StatsOverlay.tsx) polls twice a second. On the GPU path its max strain is a 1×1
// reduction (GpuSolver.readMaxStrain) and no positions leave the GPU. Counted here with the savings benchmark's WebGL2
// wrapper (bench/savingsProbe.ts), whose readPixels count includes the async readbacks (readPixels into a pixel-pack
// buffer), against the solver's own per-purpose counter (stats().gpuReadback, app/gpgpu/readback.ts): asleep nothing
// is read; awake only 1×1 texels (health flag, rest metric, the overlay's max strain).
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { probeScript, type Probe } from '../../bench/savingsProbe.ts';
import { startHarness, type Harness } from './harness.ts';

let h: Harness;
let page: Page;
const errors: string[] = [];

type Stats = Awaited<ReturnType<NonNullable<Window['origami']>['stats']>>;
const stats = (): Promise<Stats> => page.evaluate(() => window.origami!.stats());
/** The wrapper's counts and the solver's, with the page's clock and step count, in one page task. */
const reads = () =>
  page.evaluate(async () => {
    const p = (window as unknown as { __probe: Probe }).__probe;
    const s = await window.origami!.stats();
    return { n: p.counts.readPixels, texels: p.counts.readPixelsTexels, sizes: { ...p.reads }, solver: s.gpuReadback!, steps: s.stepsTotal, now: performance.now() };
  });
const sleepMs = (ms: number) => new Promise((r) => setTimeout(r, ms));

async function until(pred: (s: Stats) => boolean, what: string, timeoutMs = 60_000): Promise<Stats> {
  const t0 = Date.now();
  for (;;) {
    const s = await stats();
    if (pred(s)) return s;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}`);
    await sleepMs(50);
  }
}

beforeAll(async () => {
  h = await startHarness();
  page = await h.browser.newPage({ viewport: { width: 800, height: 600 } });
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  await page.addInitScript({ content: probeScript() });
  await page.goto(`${h.baseUrl}/index.html?solver=gpu`, { waitUntil: 'load' });
  await page.evaluate(() => window.origami!.ready());
  await page.evaluate(() => window.origami!.loadExample('valley-fold'));
});
afterAll(async () => {
  await h?.close();
});

describe('stats overlay polling', () => {
  test('asleep: no positions readback over 2 s, and the figures stay', async () => {
    await page.evaluate(() => window.origami!.setFoldPercent(60));
    await until((s) => s.asleep, 'asleep');
    // The first poll after the last steps still reads (the step count moved since its last read); let it land.
    await sleepMs(1200);
    const a = await reads();
    const s0 = await stats();
    await sleepMs(2000);
    const b = await reads();
    const s1 = await stats();
    expect(s1.asleep).toBe(true);
    expect(s1.stepsTotal).toBe(s0.stepsTotal);
    expect({ readPixels: b.n - a.n, texels: b.texels - a.texels, sizes: b.sizes }).toEqual({ readPixels: 0, texels: 0, sizes: a.sizes });
    expect(b.solver.texels - a.solver.texels).toBe(0);
    const text = await page.getByTestId('stats').innerText();
    expect(text).toMatch(/max strain\s+\d/);
    expect(await page.getByTestId('convergence').innerText()).toBe('settled');

    // Paused: the same (and the overlay says paused without a read).
    await page.evaluate(() => window.origami!.pause());
    await sleepMs(700);
    const c = await reads();
    await sleepMs(1500);
    expect((await reads()).n - c.n).toBe(0);
    expect(await page.getByTestId('convergence').innerText()).toBe('paused');

    // The wrapper does see the poll's readback: a change (step(), which wakes the model) makes the next poll read.
    await page.evaluate(() => window.origami!.resume());
    const d = await reads();
    await page.evaluate(() => window.origami!.step(20));
    await sleepMs(1200);
    expect((await reads()).n - d.n).toBeGreaterThan(0);
    expect(errors).toEqual([]);
  }, 120_000);

  test('awake, overlay open: only 1×1 reads (health flag, rest metric, max strain), no positions', async () => {
    // A user dragging the fold slider: 45…55 % every 100 ms keeps the model awake (and undo's 400 ms settle timer off).
    await page.evaluate(() => {
      let k = 0;
      (window as unknown as { __fold: number }).__fold = window.setInterval(() => void window.origami!.setFoldPercent(45 + (k++ % 11)), 100);
    });
    await until((s) => !s.asleep && s.stepsLastSecond > 0, 'awake and stepping');
    await sleepMs(600);
    const a = await reads();
    await sleepMs(2000);
    const b = await reads();
    await page.evaluate(() => window.clearInterval((window as unknown as { __fold: number }).__fold));
    const steps = b.steps - a.steps;
    const texels = b.texels - a.texels;
    const by = Object.fromEntries(Object.keys(b.solver.byPurpose).map((k) => {
      const key = k as keyof typeof b.solver.byPurpose;
      return [k, b.solver.byPurpose[key] - a.solver.byPurpose[key]];
    }));
    expect(steps).toBeGreaterThan(0);
    // Every texel the page read went through the solver's counter, one texel a read.
    expect(texels).toBe(b.solver.texels - a.solver.texels);
    expect(texels).toBe(b.n - a.n);
    expect({ ...by, health: 0, rest: 0, figures: 0 }).toEqual({ health: 0, rest: 0, figures: 0, positions: 0, creases: 0, strain: 0, fence: 0, fire: 0, contact: 0, finish: 0 });
    // At most one flag per 64 steps, one rest sample per 32 (GpuSolver defaults), one strain read per 500 ms poll.
    expect(by.health).toBeLessThanOrEqual(Math.floor(steps / 64) + 1);
    expect(by.rest).toBeLessThanOrEqual(Math.floor(steps / 32) + 1);
    expect(by.figures).toBeGreaterThan(0);
    expect(by.figures).toBeLessThanOrEqual(Math.floor((b.now - a.now) / 500) + 1);
    expect(texels).toBe(by.health + by.rest + by.figures);
    expect(await page.getByTestId('stats').innerText()).toMatch(/max strain\s+\d+\.\d{3} %/);
    expect(await page.getByTestId('convergence').innerText()).toBe('moving');
    expect(errors).toEqual([]);
  }, 120_000);
});
