// Solver recovery in the app (issue 15): the stiff far pull `pull(0, [1e6,1e6,1e6], 1e9)`. On the GPU solver the
// health monitor halves dt to its 1/1024 floor, then the app pauses itself with a banner and resets to rest
// instead of looping; released, dt comes back to 1 after clean checks. The CPU paths (main thread, both workers)
// catch the same pull with the GPU's blow-up bound (positions far outside the sheet, still finite): pause, banner,
// rest. The waits below are hang guards on outcomes that do not depend on timing, not timing assertions.
import { expect, test } from 'vitest';
import type { TestPage } from './harness.ts';
import { useAppPage } from './appPage.ts';
import { DT_SCALE_FLOOR, MAX_STRIKES, RESTORE_AFTER } from '../../app/gpgpu/dtAdaptation.ts';

let t: TestPage;
useAppPage((p) => {
  t = p;
});

type Health = { checks: number; recoveries: number; halts: number; dtScale: number };

test('gpu: the stiff far pull ends paused at rest with a banner; released, dtScale comes back to 1', async () => {
  const r = await t.page.evaluate(async () => {
    const o = window.origami!;
    await o.loadExample('square-base');
    await o.pause();
    await o.setFoldPercent(0);
    await o.reset();
    const rest = await o.positions();
    await o.setStepsPerFrame(200);
    await o.pull(0, [1e6, 1e6, 1e6], 1e9);
    await o.resume();
    const t0 = performance.now();
    while (!(await o.stats()).paused && performance.now() - t0 < 90_000) await new Promise((res) => setTimeout(res, 50));
    const s = await o.stats();
    const atHalt = await o.positions();
    const err = Math.max(...atHalt.map((p, i) => Math.max(...p.map((x, d) => Math.abs(x - rest[i][d])))));
    // Released: one health check per 64-step chunk (steps count from the reset), each read before the next chunk.
    await o.unpin(0);
    const h0 = s.health as { checks: number };
    let checks = h0.checks, chunks = 0;
    for (; chunks < 100 && ((await o.stats()).health as { dtScale: number }).dtScale < 1; chunks++) {
      await o.step(64);
      const t1 = performance.now();
      while (((await o.stats()).health as { checks: number }).checks === checks && performance.now() - t1 < 10_000) {
        await new Promise((res) => setTimeout(res, 10));
      }
      checks = ((await o.stats()).health as { checks: number }).checks;
    }
    const s2 = await o.stats();
    await o.setStepsPerFrame(50);
    return { paused: s.paused, error: s.lastError, health: s.health, err, chunks, after: s2.health, paused2: s2.paused };
  });
  const h = r.health as Health;
  expect(r.paused).toBe(true);
  expect(r.error).toMatch(/paused and reset to rest/);
  expect(h.halts).toBe(1);
  expect(h.dtScale).toBe(DT_SCALE_FLOOR);
  expect(h.recoveries).toBeGreaterThanOrEqual(10);
  expect(h.recoveries).toBeLessThanOrEqual(10 + MAX_STRIKES);
  expect(r.err).toBeLessThan(1e-4); // the rest shape (float32 on the GPU, pattern units)
  const a = r.after as Health;
  expect(a.dtScale).toBe(1);
  expect(r.chunks).toBe(10 * RESTORE_AFTER);
  expect(a.checks - h.checks).toBe(10 * RESTORE_AFTER);
  expect(a.recoveries).toBe(h.recoveries);
  expect(a.halts).toBe(1);
  expect(t.errors).toEqual([]);
});

for (const solver of ['cpu', 'cpu-worker', 'cpu-fire-worker'] as const) {
  test(`${solver}: the stiff far pull is caught by the blow-up bound: paused, banner, back at rest`, async () => {
    const r = await t.page.evaluate(async (solver) => {
      const o = window.origami!;
      await o.pause();
      await o.setSolver(solver);
      await o.loadExample('square-base'); // a good load clears the banner of the test before
      await o.setFoldPercent(0);
      await o.reset();
      const rest = await o.positions();
      await o.pull(0, [1e6, 1e6, 1e6], 1e9);
      await o.resume();
      const t0 = performance.now();
      while (!(await o.stats()).lastError && performance.now() - t0 < 60_000) await new Promise((res) => setTimeout(res, 50));
      const s = await o.stats();
      await o.unpin(0);
      const p = await o.positions();
      const err = Math.max(...p.map((q, i) => Math.max(...q.map((x, d) => Math.abs(x - rest[i][d])))));
      return { paused: s.paused, error: s.lastError, err };
    }, solver);
    expect(r.error).toMatch(/unstable \(positions far outside the sheet\).*reset to rest/);
    expect(r.paused).toBe(true);
    expect(r.err).toBeLessThan(1e-9);
    expect(t.errors).toEqual([]);
  });
}
