// The solver the app starts on (app/engine/defaultSolver.ts, applied in App.tsx): under SwiftShader — CI's renderer,
// a software rasterizer — index.html with no query starts on the settle method in the CPU worker (explicit while
// the input moves, then FIRE and a Newton finish: issue 19), says why in the stats overlay, and folds the default
// pattern to rest in the polish; `?solver=` picks another; an unknown `?solver=` logs a warning and changes nothing.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { appStats, untilStats } from './appStats.ts';
import { startHarness, type Harness } from './harness.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

/** Opens the app at `path` with its console (errors and warnings) recorded, and waits until it is ready. */
async function open(path: string): Promise<{ page: Page; errors: string[]; warnings: string[] }> {
  const page = await h.browser.newPage({ viewport: { width: 800, height: 600 } });
  const errors: string[] = [];
  const warnings: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
    if (m.type() === 'warning') warnings.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`${h.baseUrl}${path}`, { waitUntil: 'load' });
  await page.evaluate(() => window.origami!.ready());
  return { page, errors, warnings };
}

const HINT = '[data-testid="solver-hint"]';

describe('starting solver', () => {
  test('no query under SwiftShader: the settle CPU worker, the hint, and the default pattern folds to rest', async () => {
    const { page, errors } = await open('/index.html');
    try {
      const renderer = await page.evaluate(() => {
        const gl = document.querySelector('canvas')!.getContext('webgl2')!;
        const info = gl.getExtension('WEBGL_debug_renderer_info');
        return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
      });
      expect(renderer).toMatch(/swiftshader/i); // the premise
      const s0 = await appStats(page);
      expect(s0.solverChoice).toBe('cpu-settle-worker');
      expect(s0.solver).toBe('cpu-settle-worker');
      expect(s0.health).toBeUndefined(); // no GPU solver runs
      // The panel shows the choice, and it started as setSolver does it: with the worker's steps-per-frame default.
      const menu = page.locator('#leva__root select[id="solver.solver"]');
      expect(await menu.evaluate((el) => (el as HTMLSelectElement).selectedOptions[0]?.textContent)).toBe('CPU settle, worker (float64, Newton finish)');
      expect(Number(await page.locator('#leva__root input[id="solver.stepsPerFrame"]').inputValue())).toBe(1000);
      await expect.poll(() => page.locator(HINT).textContent(), { timeout: 10_000 }).toBe('software WebGL (SwiftShader): CPU worker is faster');

      // The default pattern (flat at rest, z = 0 in the pattern frame) folds: a few hundred worker steps later it is
      // out of plane, and finite.
      const s1 = await untilStats(page, (s) => s.stepsTotal >= s0.stepsTotal + 300 || s.asleep, '300 worker steps');
      expect(s1.stepsTotal).toBeGreaterThan(0);
      const p = await page.evaluate(() => window.origami!.positions());
      expect(p.length).toBe(s1.nodes);
      expect(p.every((q) => q.every((v) => Number.isFinite(v)))).toBe(true);
      let extent = 0;
      let zMax = 0;
      for (const q of p) {
        extent = Math.max(extent, Math.abs(q[0]), Math.abs(q[1]));
        zMax = Math.max(zMax, Math.abs(q[2]));
      }
      expect(zMax).toBeGreaterThan(0.02 * extent);
      // With the input still, the default path polishes and the app sleeps.
      const rested = await untilStats(page, (s) => s.asleep, 'rest after the load', 150_000);
      expect(rested.settle).toBe('polish');

      // The hint says why the app chose this solver: once the user picks another it goes.
      await page.evaluate(() => window.origami!.setSolver('gpu'));
      await expect.poll(() => page.locator(HINT).count(), { timeout: 10_000 }).toBe(0);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  for (const [id, name] of [
    ['gpu', 'gpu'],
    ['cpu', 'cpu'],
    ['cpu-worker', 'cpu-worker'],
    ['gpu-settle', 'gpu-settle'],
    ['cpu-settle', 'cpu-settle'],
  ] as const) {
    test(`?solver=${id} starts on ${id}, without the hint`, async () => {
      const { page, errors } = await open(`/index.html?solver=${id}`);
      try {
        const s = await appStats(page);
        expect(s.solverChoice).toBe(id);
        expect(s.solver).toBe(name);
        // The overlay is up (it polls every 500 ms) and has no hint line.
        await expect.poll(() => page.locator('[data-testid="stats"]').count(), { timeout: 10_000 }).toBe(1);
        expect(await page.locator(HINT).count()).toBe(0);
        expect(errors).toEqual([]);
      } finally {
        await page.close();
      }
    });
  }

  test('?solver=bogus: the software default, and a console warning naming it', async () => {
    const { page, errors, warnings } = await open('/index.html?solver=bogus');
    try {
      const s = await appStats(page);
      expect(s.solverChoice).toBe('cpu-settle-worker');
      expect(s.solver).toBe('cpu-settle-worker');
      expect(warnings.some((w) => w.includes('?solver=bogus') && w.includes('cpu-settle-worker'))).toBe(true);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
