// Immersive mode under IWER (an emulated Meta Quest 3, installed by ?xr=emulate before the app starts) in
// headless Chromium against the production build. One page for the whole file, tests in order: enter VR,
// grab with a controller, two controllers, a hand pinch, a trigger pull on the Kresling storey, exit.
// Controllers and hands are moved through IWER's device object; where a node is in the world comes from
// window.origami.positions() and worldMatrix(), never from the app's XR code.
import { afterAll, beforeAll, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { startHarness, type Harness } from './harness';

let h: Harness;
let page: Page;
let errors: string[];

type V3 = [number, number, number];

beforeAll(async () => {
  h = await startHarness();
  ({ page, errors } = await h.openPage('/index.html?xr=emulate'));
  await page.waitForFunction(() => !!window.origami && !!window.__xrDevice);
  await page.evaluate(() => window.origami!.ready());
});
afterAll(async () => {
  await h?.close();
});

/** Pattern → world with the column-major matrix of worldMatrix(). */
function toWorld(m: number[], p: readonly number[]): V3 {
  return [
    m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12],
    m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
    m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14],
  ];
}
const dist = (a: readonly number[], b: readonly number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const add = (a: readonly number[], b: readonly number[]): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];

async function stats() {
  return page.evaluate(() => window.origami!.stats());
}
/** Polls `pred` on stats() (evaluated in node) until it holds; fails with the last stats after `timeoutMs`. */
async function until(pred: (s: Awaited<ReturnType<typeof stats>>) => boolean, what: string, timeoutMs = 20_000) {
  const t0 = Date.now();
  for (;;) {
    const s = await stats();
    if (pred(s)) return s;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}; xr stats: ${JSON.stringify(s.xr)}`);
    await new Promise((r) => setTimeout(r, 25));
  }
}
/** Waits for n XR frames to have passed (the app counts them). */
async function frames(n: number) {
  const start = (await stats()).xr.frames;
  await until((s) => s.xr.frames >= start + n, `${n} XR frames`);
}
async function worldPositions(): Promise<{ world: V3[]; matrix: number[] }> {
  return page.evaluate(async () => {
    const o = window.origami!;
    return { world: [] as [number, number, number][], matrix: await o.worldMatrix(), pattern: await o.positions() };
  }).then((r: any) => ({ matrix: r.matrix, world: r.pattern.map((p: number[]) => toWorld(r.matrix, p)) }));
}

test('Enter VR appears, enters an immersive-vr session, and renders in stereo', async () => {
  await page.waitForSelector('[data-testid=enter-vr]', { timeout: 30_000 });
  await page.click('[data-testid=enter-vr]');
  await until((s) => s.xr.presenting && s.xr.views === 2, 'a presenting stereo session', 30_000);
  await frames(3);
  const s = await stats();
  // Two views, one per eye, drawn side by side into the two halves of the one XR framebuffer.
  expect(s.xr.views).toBe(2);
  expect(s.xr.eyes).toEqual(['left', 'right']);
  const [w, hgt] = s.xr.framebuffer!;
  expect(s.xr.viewports).toEqual([
    [0, 0, w / 2, hgt],
    [w / 2, 0, w / 2, hgt],
  ]);
  expect(await page.$('[data-testid=enter-vr]')).toBeNull(); // hidden while in the session
  expect(s.xr.hands.left.mode).toBe('controller');
  expect(s.xr.hands.right.mode).toBe('controller');
  await h.screenshot(page, 'xr-stereo');
  expect(errors).toEqual([]);
});

/** Settles the sheet with the solver paused (frames still apply the XR pins): the test steps it itself. */
async function settle(n: number) {
  await page.evaluate(async (k) => {
    await window.origami!.pause();
    await window.origami!.step(k);
  }, n);
}

async function setController(hand: 'left' | 'right', p: readonly number[]) {
  await page.evaluate(([hd, x, y, z]) => window.__xrDevice!.controllers[hd as 'left']!.position.set(x as number, y as number, z as number), [hand, ...p]);
}
async function button(hand: 'left' | 'right', id: 'squeeze' | 'trigger', v: number) {
  await page.evaluate(([hd, b, val]) => window.__xrDevice!.controllers[hd as 'left']!.updateButtonValue(b as string, val as number), [hand, id, v] as const);
}
type HandStats = Awaited<ReturnType<typeof stats>>['xr']['hands']['left'];
async function waitHand(hand: 'left' | 'right', pred: (h: HandStats) => boolean, what: string) {
  return until((s) => pred(s.xr.hands[hand]), `${hand} hand: ${what}`);
}

test('squeeze near a node pins it to the controller; it follows a 10 cm move; released, it is free again', async () => {
  await page.evaluate(() => window.origami!.loadExample('miura-ori'));
  await settle(4000);
  const { world } = await worldPositions();
  const n = world.length;
  // The grabbed node: a corner; the anchor: the node farthest from it, pinned through the API (a hand
  // holding the other side), so the released sheet has something to relax against.
  const node = 0;
  let anchor = 0;
  for (let i = 0; i < n; i++) if (dist(world[i], world[node]) > dist(world[anchor], world[node])) anchor = i;
  const pattern0 = await page.evaluate(() => window.origami!.positions());
  await page.evaluate(([a, p]) => window.origami!.pin(a as number, p as [number, number, number]), [anchor, pattern0[anchor]] as const);

  await setController('right', world[node]);
  await waitHand('right', (x) => x.hover === node, `hover ${node}`);
  const pulses0 = (await stats()).xr.hapticPulses;
  await button('right', 'squeeze', 1);
  await waitHand('right', (x) => x.kind === 'pin' && x.node === node, `pin ${node}`);
  expect((await stats()).xr.hapticPulses).toBe(pulses0 + 1);
  const target = add(world[node], [0, 0.1, 0]);
  await setController('right', target);
  await waitHand('right', (x) => dist(x.point, target) < 1e-6, 'controller at the target');
  await frames(2);
  await settle(1500);
  const held = (await worldPositions()).world[node];
  // A pin is exact in the solver (float32): |error| ≲ 1e-6 m at ~1 m coordinates; 0.5 mm leaves room for the
  // grab-time offset taken from a read-back of a sheet at rest (it moves < 1e-5 m per read).
  expect(dist(held, target)).toBeLessThan(5e-4);
  expect((await stats()).pins).toBe(2);

  await button('right', 'squeeze', 0);
  await waitHand('right', (x) => x.kind === null, 'released');
  await frames(2);
  expect((await stats()).pins).toBe(1);
  await settle(3000);
  const relaxed = (await worldPositions()).world[node];
  // Free again: the bent sheet springs back toward its folded shape, away from where the hand left it.
  expect(dist(relaxed, target)).toBeGreaterThan(0.01);
  await page.evaluate((a) => window.origami!.unpin(a), anchor);
  expect(errors).toEqual([]);
});
