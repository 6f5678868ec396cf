// Self-contact in XR (issue #16): a held node pushed through the sheet stops at its surface. Under IWER in headless
// Chromium against the production build; the CPU worker in both runs, so they differ only in contact. The sheet
// (FLAP below) is a flap folded to 171° over a pinned lower square; the right controller grips the flap's inner node
// and jumps, in one XR frame, to a point under the lower layer. Judged in node from positions(): the node's signed
// distance to the lower triangle under it, and the exact self-intersection test.
import { expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { importPattern } from '../../app/fold/import.ts';
import { compileModel } from '../../app/model/compile.ts';
import { intersectingPairs } from '../../app/model/selfIntersection.ts';
import { add, dist, toWorld, useXrPage, xrHelpers } from './xrHelpers.ts';

let page: Page;
let errors: string[];
useXrPage((t) => ({ page, errors } = t));
const { stats, until, frames, settle, setController, button, waitHand } = xrHelpers(() => page);

// 2 × 1: the lower square 0..3 (triangles 0-1-2, 0-2-3) and the flap 1-4-5-2 as a fan about node 6 (1.6, 0.3),
// joined by the valley 1–2 (180°). Folded, node 6 lies over (0.4, 0.3), inside triangle 0-1-2 (y < x).
const FLAP = JSON.stringify({
  file_spec: 1.2,
  vertices_coords: [[0, 0], [1, 0], [1, 1], [0, 1], [2, 0], [2, 1], [1.6, 0.3]],
  edges_vertices: [[0, 1], [1, 4], [4, 5], [5, 2], [2, 3], [3, 0], [1, 2], [0, 2], [1, 6], [4, 6], [5, 6], [2, 6]],
  edges_assignment: ['B', 'B', 'B', 'B', 'B', 'B', 'V', 'F', 'F', 'F', 'F', 'F'],
  edges_foldAngle: [0, 0, 0, 0, 0, 0, 180, 0, 0, 0, 0, 0],
  faces_vertices: [[0, 1, 2], [0, 2, 3], [1, 4, 6], [4, 5, 6], [5, 2, 6], [2, 1, 6]],
});
const faces = compileModel(importPattern(FLAP, { format: 'fold' }).fold).faces;
const NODE = 6;
const LOWER = [0, 1, 2, 3];
/** The flap's free corners. */
const FLAP_FREE = [4, 5];
/** The Quest 3's frame rate: a jump of d metres within one frame is d·72 m/s. */
const FRAME_HZ = 72;

test('enter VR', async () => {
  await page.waitForSelector('[data-testid=enter-vr]', { timeout: 30_000 });
  await page.click('[data-testid=enter-vr]');
  await until((s) => s.xr.presenting && s.xr.views === 2, 'a presenting stereo session', 30_000);
});

/** Unit normal (b − a) × (c − a) of triangle a, b, c. */
function unitNormal(a: number[], b: number[], c: number[]): number[] {
  const u = [0, 1, 2].map((i) => b[i] - a[i]), v = [0, 1, 2].map((i) => c[i] - a[i]);
  const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
  const len = Math.hypot(n[0], n[1], n[2]);
  return n.map((x) => x / len);
}
/** Signed distance of p from the plane of triangle a, b, c (along unitNormal). */
function signedDistance(p: number[], a: number[], b: number[], c: number[]): number {
  const n = unitNormal(a, b, c);
  return n[0] * (p[0] - a[0]) + n[1] * (p[1] - a[1]) + n[2] * (p[2] - a[2]);
}

/**
 * Loads FLAP with contact on or off (CPU worker, paused), folds to 95 %, pins the lower square, grips NODE with the
 * right controller and moves it in one jump to 0.1 pattern units under the lower layer (along its normal); steps
 * 3000 with it held.
 */
async function push(contact: boolean) {
  await page.evaluate(
    async ([text, on]) => {
      const o = window.origami!;
      await o.setSolver('cpu-worker');
      await o.setContact({ enabled: on as boolean, thickness: 0.01 });
      await o.pause();
      await o.load(text as string, 'fold');
      await o.setFoldPercent(95);
      await o.step(3000);
      const p = await o.positions();
      for (const v of [0, 1, 2, 3]) await o.pin(v, p[v] as [number, number, number]);
    },
    [FLAP, contact] as const,
  );
  await frames(2);
  expect((await stats()).pins).toBe(LOWER.length);
  const p0 = await page.evaluate(() => window.origami!.positions());
  const m = await page.evaluate(() => window.origami!.worldMatrix());
  const start = signedDistance(p0[NODE], p0[0], p0[1], p0[2]);
  const here = toWorld(m, p0[NODE]);
  await setController('right', here);
  await waitHand('right', (x) => x.hover === NODE, `hover ${NODE}`);
  await button('right', 'squeeze', 1);
  const grabbed = await waitHand('right', (x) => x.kind === 'pin' && x.node === NODE, `pin ${NODE}`);
  // The free sheet folds about its middle, so the lower layer is not the plane z = 0: go along its normal.
  const n = unitNormal(p0[0], p0[1], p0[2]);
  const below = p0[NODE].map((x, i) => x - (start + 0.1) * n[i]);
  const jump = [0, 1, 2].map((i) => toWorld(m, below)[i] - here[i]);
  const to = add(grabbed.xr.hands.right.point, jump);
  await setController('right', to);
  await waitHand('right', (x) => dist(x.point, to) < 1e-6, 'controller under the sheet');
  await frames(2);
  await settle(3000);
  const p1 = await page.evaluate(() => window.origami!.positions());
  const s = await stats();
  await button('right', 'squeeze', 0);
  await waitHand('right', (x) => x.kind === null, 'released');
  await page.evaluate(async () => {
    for (const v of [0, 1, 2, 3]) await window.origami!.unpin(v);
  });
  return {
    start,
    end: signedDistance(p1[NODE], p1[0], p1[1], p1[2]),
    flap: FLAP_FREE.map((v) => signedDistance(p1[v], p1[0], p1[1], p1[2])),
    speed: Math.hypot(...jump) * FRAME_HZ,
    pairs: intersectingPairs(Float64Array.from(p1.flat()), faces).length,
    contact: s.contact,
    solver: s.solverChoice,
  };
}

test('contact on: the node pushed down through the lower layer at ≥ 2 m/s stops on its side, nothing crosses', async () => {
  const r = await push(true);
  const info = JSON.stringify(r);
  expect(r.solver).toBe('cpu-worker');
  // The flap starts above the lower layer (0.6·sin 9° ≈ 0.094 pattern units at 171°, less what the fold lacks).
  expect(r.start, info).toBeGreaterThan(0.03);
  // One jump between two XR frames: at least 2 m/s at 72 Hz (the solver is paused: for it the target moves at once).
  expect(r.speed, info).toBeGreaterThanOrEqual(2);
  expect(r.end, info).toBeGreaterThan(0);
  for (const d of r.flap) expect(d, info).toBeGreaterThan(0); // the flap as a whole stayed above
  expect(r.pairs, info).toBe(0);
  expect(r.contact.contacts, info).toBeGreaterThan(0); // the barrier is what holds it
  expect(errors).toEqual([]);
}, 120_000);

test('contact off (control): the same push passes the node through the lower layer', async () => {
  const r = await push(false);
  const info = JSON.stringify(r);
  expect(r.start, info).toBeGreaterThan(0.03);
  expect(r.speed, info).toBeGreaterThanOrEqual(2);
  // A pin is exact: the node is at its target, 0.1 under the pinned layer (float32 slack).
  expect(r.end, info).toBeLessThan(-0.09);
  // The free flap swings after it, through the layer to its far side (so no faces cross at the end).
  for (const d of r.flap) expect(d, info).toBeLessThan(0);
  expect(errors).toEqual([]);
}, 120_000);
