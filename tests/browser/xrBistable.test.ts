// A trigger pull on a bistable pattern moves it to its other stable state, which it keeps after release.
// The closed Kresling tower (patterns/library/kresling-tower.fold, n 6, R 1): state 1 h1 1.6, φ1 80°; state 2
// h2 0.577337339079, φ2 160° (docs/NUMERICS.md §Kresling tower). It is bistable in the model only at soft creases
// (KRESLING_TOWER_PARAMS, kFold 0.001 with EA 20; tests/unit/patterns/kreslingTower.test.ts). GPU FIRE: the
// paper's explicit scheme over-damps the soft twist mode and would need far more steps.
// Under IWER (?xr=emulate) in headless Chromium against the production build; the bottom ring is held through
// the API (pins), the right controller's trigger pulls top vertex 0; the solver is paused and stepped by the test.
import { afterAll, beforeAll, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { KRESLING_TOWER_PARAMS } from '../../patterns/generators/kreslingTower.ts';
import { startHarness, type Harness } from './harness.ts';
import { dist, toWorld, xrHelpers, type V3 } from './xrHelpers.ts';

let h: Harness;
let page: Page;
let errors: string[];
const { stats, until, frames, settle, setController, button, waitHand } = xrHelpers(() => page);

const n = 6, R = 1, h1 = 1.6, phi2 = (160 * Math.PI) / 180, h2 = 0.577337339079;
const TOP = n; // vertex 0 of the top ring (ring r, vertex j → index r·n + j)

beforeAll(async () => {
  h = await startHarness();
  ({ page, errors } = await h.openPage('/index.html?xr=emulate&solver=gpu'));
  await page.waitForFunction(() => !!window.origami && !!window.__xrDevice);
  await page.evaluate(() => window.origami!.ready());
  await page.waitForSelector('[data-testid=enter-vr]', { timeout: 30_000 });
  await page.click('[data-testid=enter-vr]');
  await until((s) => s.xr.presenting && s.xr.views === 2, 'a presenting stereo session', 30_000);
});
afterAll(async () => {
  await h?.close();
});

/** Mean top-ring z minus mean bottom-ring z, pattern units, from window.origami.positions(). */
async function height(): Promise<number> {
  const p = await page.evaluate(() => window.origami!.positions());
  let s = 0;
  for (let j = 0; j < n; j++) s += p[n + j][2] - p[j][2];
  return s / n;
}

/** Fresh tower in state 1, soft creases, GPU FIRE, paused; the bottom ring pinned where it is. */
async function freshTower() {
  await page.evaluate(async (params) => {
    const o = window.origami!;
    await o.setSolver('gpu-fire');
    await o.loadExample('kresling-tower');
    await o.setParams(params);
    await o.pause();
    await o.step(500);
    const p = await o.positions();
    for (let v = 0; v < 6; v++) await o.pin(v, p[v] as [number, number, number]);
  }, { ...KRESLING_TOWER_PARAMS });
  await frames(2);
  expect((await stats()).pins).toBe(n);
}

/**
 * Trigger-pulls the top vertex toward `fraction` of the way from its state-1 place to its state-2 place (pattern
 * frame: angle φ2, height h2 above the bottom ring), steps `pullSteps` with the pull on, releases, steps 4000,
 * then 2000 more. Returns the heights under the pull, after release, and later.
 */
async function pull(fraction: number, pullSteps: number) {
  const p0 = await page.evaluate(() => window.origami!.positions());
  const m = await page.evaluate(() => window.origami!.worldMatrix());
  const s2: V3 = [R * Math.cos(phi2), R * Math.sin(phi2), p0[0][2] + h2];
  const target = p0[TOP].map((x, d) => x + fraction * (s2[d] - x));
  const here = toWorld(m, p0[TOP]), there = toWorld(m, target);
  await setController('right', here);
  await waitHand('right', (x) => x.hover === TOP, `hover ${TOP}`);
  await button('right', 'trigger', 1);
  await waitHand('right', (x) => x.kind === 'pull' && x.node === TOP, `pull ${TOP}`);
  await setController('right', there);
  await waitHand('right', (x) => dist(x.point, there) < 1e-6, 'controller at the target');
  await frames(2); // the pull's new target reaches the solver
  expect((await stats()).pins).toBe(n + 1);
  await settle(pullSteps);
  const pulled = await height();
  await button('right', 'trigger', 0);
  await waitHand('right', (x) => x.kind === null, 'released');
  await frames(2);
  expect((await stats()).pins).toBe(n);
  await settle(4000);
  const released = await height();
  await settle(2000);
  return { pulled, released, later: await height() };
}

test('the tower loads in state 1 and holds it (bottom ring pinned)', async () => {
  await freshTower();
  // float32 GPU positions of a stress-free state: ~1e-6 of the 2-unit tower; 1e-3 is generous.
  expect(Math.abs((await height()) - h1)).toBeLessThan(1e-3);
  expect(errors).toEqual([]);
});

test('a full trigger pull toward state 2 snaps the tower there; released, it stays in state 2', async () => {
  await freshTower();
  const r = await pull(1, 3000);
  // Node (float64) says 0.5938 with the bottom ring pinned: 2.9 % above h2, the creases' pull toward state 1's
  // angles. 5 % of h2 bounds that and float32; state 1 is 1.0 away.
  expect(Math.abs(r.released - h2) / h2, JSON.stringify(r)).toBeLessThan(0.05);
  // Stays: 2000 more steps move it by less than float32 settling noise (1e-3 ≈ 0.05 % of the tower).
  expect(Math.abs(r.later - r.released), JSON.stringify(r)).toBeLessThan(1e-3);
  expect(errors).toEqual([]);
});

test('control: a pull a third of the way, or a full one for only 20 steps, springs back to state 1', async () => {
  await freshTower();
  const weak = await pull(0.3, 3000);
  expect(weak.pulled, JSON.stringify(weak)).toBeLessThan(h1 - 0.01); // it did move the tower
  expect(Math.abs(weak.later - h1), JSON.stringify(weak)).toBeLessThan(1e-2);
  await freshTower();
  const short = await pull(1, 20);
  expect(Math.abs(short.later - h1), JSON.stringify(short)).toBeLessThan(1e-2);
  expect(errors).toEqual([]);
});
