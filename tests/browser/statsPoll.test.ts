// The live-figures overlay (app/ui/StatsOverlay.tsx) polls twice a second; its strain and convergence need every
// position read back from the GPU. With the scene asleep (or paused) nothing moves, so a poll must keep the last
// figures and read nothing: counted here with the savings benchmark's WebGL2 wrapper (bench/savingsProbe.ts), whose
// readPixels count includes the async readbacks (readPixels into a pixel-pack buffer).
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { probeScript, type Probe } from '../../bench/savingsProbe';
import { startHarness, type Harness } from './harness';

let h: Harness;
let page: Page;
const errors: string[] = [];

type Stats = Awaited<ReturnType<NonNullable<Window['origami']>['stats']>>;
const stats = (): Promise<Stats> => page.evaluate(() => window.origami!.stats());
const reads = (): Promise<{ n: number; sizes: Record<string, number> }> =>
  page.evaluate(() => {
    const p = (window as unknown as { __probe: Probe }).__probe;
    return { n: p.counts.readPixels, sizes: { ...p.reads } };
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
    expect({ readPixels: b.n - a.n, sizes: b.sizes }).toEqual({ readPixels: 0, sizes: a.sizes });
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
});
