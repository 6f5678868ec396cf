// settleHealth() awaited across a load(): the health monitor whose read is in flight is disposed by the load, and
// the wait must still end. (It once awaited the same settled promise forever, in microtasks only, so the page never
// ran another task: the app-level wedge of loadWhileBusy.test.ts, here at the solver's own API.)
import { expect, test } from 'vitest';
import { useLabPage } from './labPage.ts';

const t = useLabPage();

// A wedged page never answers, so the failure shows as this test's timeout.
test('GPU explicit: settleHealth() begun before a load resolves after it', { timeout: 60_000 }, async () => {
  const r = await t.page.evaluate(async () => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 4, cellsY: 4 });
    lab.gpu.step(128); // health checks every 64 steps: a flag read is in flight now
    const settled = lab.gpu.settleHealth();
    lab.loadMiura({ cellsX: 5, cellsY: 5 }); // disposes the monitor that read belongs to
    await settled;
    lab.gpu.step(64);
    await lab.gpu.settleHealth();
    return lab.gpu.readPositions().then((p) => p.length);
  });
  expect(r).toBe(3 * 121); // 5×5 Miura: 11 × 11 nodes
  expect(t.errors).toEqual([]);
});
