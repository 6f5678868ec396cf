// The scene around the sheet in a session, under IWER (an emulated Quest 3 in a synthetic room: ?xr=emulate)
// in headless Chromium: in VR the controller models are lit (not black) and the floor is drawn; in AR the
// session blends with the room, hit-test places the sheet on the emulated table, and nothing is drawn where
// the floor is (the room shows through). Pixels are read from page screenshots; the IWER canvas container
// behind the app canvas is painted magenta, so a pixel the app leaves transparent reads magenta.
import { beforeAll, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { decodePng, type Harness, type RgbaImage } from './harness.ts';
import { add, dist, useXrPage, xrHelpers, type V3 } from './xrHelpers.ts';

let h: Harness;
let page: Page;
let errors: string[];

useXrPage((t, harness) => {
  ({ page, errors } = t);
  h = harness;
});
beforeAll(async () => {
  await page.evaluate(() => window.origami!.loadExample('miura-ori'));
});

const { stats, until, frames, setController, button } = xrHelpers(() => page);
const MAGENTA = [255, 0, 255];
/** The head: 1.6 m up, pitched down 25° so the lower half of each eye sees the floor. */
const PITCH = (-25 * Math.PI) / 180;

async function enter(which: 'vr' | 'ar') {
  await page.waitForSelector(`[data-testid=enter-${which}]`, { timeout: 30_000 });
  await page.click(`[data-testid=enter-${which}]`);
  await until((s) => s.xr.presenting && s.xr.views === 2, `a presenting ${which} session`, 30_000);
  await page.evaluate((pitch) => {
    const d = window.__xrDevice!;
    d.position.set(0, 1.6, 0);
    d.quaternion.set(Math.sin(pitch / 2), 0, 0, Math.cos(pitch / 2));
    d.canvasContainer.style.background = '#ff00ff';
    // The synthetic room's own rendering (AR only) would cover the container: hide it, the magenta shows instead.
    if (d.sem) d.sem.environmentCanvas.style.visibility = 'hidden';
  }, PITCH);
  await page.evaluate(() => window.origami!.pause()); // a still sheet: screenshots differ only where we move things
  await frames(3);
}

async function exit() {
  await page.evaluate(() => window.__xrDevice!.activeSession!.end());
  await until((s) => !s.xr.presenting, 'the session to end');
  await page.evaluate(() => window.origami!.resume());
}

async function shot(name: string): Promise<RgbaImage> {
  await frames(2);
  return decodePng(await h.screenshot(page, name));
}

const luminance = (d: Uint8Array, i: number) => 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];

/** Pixels of the left eye's lower outer corner (fractions of the whole image): floor, away from the sheet. */
function floorPatch(img: RgbaImage): number[][] {
  const out: number[][] = [];
  for (let y = Math.floor(img.height * 0.82); y < img.height * 0.95; y += 2)
    for (let x = Math.floor(img.width * 0.02); x < img.width * 0.1; x += 2) {
      const i = 4 * (y * img.width + x);
      out.push([img.data[i], img.data[i + 1], img.data[i + 2]]);
    }
  return out;
}
const isMagenta = (p: number[]) => p.every((v, k) => Math.abs(v - MAGENTA[k]) <= 2);

test('VR: the controller model is lit (not a black silhouette) and the floor is drawn', async () => {
  await enter('vr');
  expect(await page.evaluate(() => window.__xrDevice!.activeSession!.environmentBlendMode)).toBe('opaque');
  // Without the controller in view (far behind the head), then with it 30 cm ahead, a little below eye level.
  await setController('right', [0, 1.6, 3]);
  await setController('left', [-0.5, 1.6, 3]);
  const without = await shot('xr-scene-vr-no-controller');
  await setController('right', [0.03, 1.5, -0.3]);
  let changed: number[] = [];
  let img = without;
  // The controller's glTF model loads asynchronously: wait until it covers some pixels.
  const t0 = Date.now();
  while (changed.length < 400) {
    if (Date.now() - t0 > 30_000) throw new Error(`controller model never showed; xr stats: ${JSON.stringify((await stats()).xr)}`);
    img = await shot('xr-scene-vr-controller');
    changed = [];
    for (let i = 0; i < img.data.length; i += 4) {
      const d = Math.abs(img.data[i] - without.data[i]) + Math.abs(img.data[i + 1] - without.data[i + 1]) + Math.abs(img.data[i + 2] - without.data[i + 2]);
      if (d > 30) changed.push(luminance(img.data, i));
    }
  }
  changed.sort((a, b) => a - b);
  // The median over the pixels the controller changed: most are its body (the thin pointer ray is a few
  // pixels wide). Unlit, a MeshStandardMaterial renders black (luminance ≈ 0); lit, the grey plastic is well above.
  const median = changed[changed.length >> 1];
  expect(median).toBeGreaterThan(40);
  // The floor is drawn (ground and grid): neither the magenta behind the canvas nor the app's plain clear colour
  // (App.tsx's BACKGROUND, #1f242c, what VR showed before there was a floor) shows there.
  const floor = floorPatch(img);
  const clear = [0x1f, 0x24, 0x2c];
  expect(floor.length).toBeGreaterThan(50);
  expect(floor.filter((p) => isMagenta(p) || p.every((v, k) => Math.abs(v - clear[k]) <= 6))).toEqual([]);
  await exit();
  expect(errors).toEqual([]);
});

/** The rotation taking −z (a controller's pointing direction) onto the unit vector d, as x, y, z, w. */
function aim(d: V3): [number, number, number, number] {
  // q = (−z × d, 1 + (−z)·d), normalised.
  const q = [d[1], -d[0], 0, 1 - d[2]];
  const n = Math.hypot(...q);
  return q.map((v) => v / n) as [number, number, number, number];
}

test('AR: blends with the room; pointing at the table and pressing select places the sheet on it; no floor drawn', async () => {
  await enter('ar');
  const mode = await page.evaluate(() => window.__xrDevice!.activeSession!.environmentBlendMode);
  expect(['alpha-blend', 'additive']).toContain(mode);
  // The emulated table's height, from the runtime's tracked planes (not from the app).
  const tableY = await page.evaluate(() => {
    const planes = [...window.__xrDevice!.sem!.trackedPlanes].filter((p) => p.semanticLabel === 'table');
    if (planes.length !== 1) throw new Error(`expected one table plane, got ${planes.length}`);
    return planes[0].transform.position.y;
  });
  expect(tableY).toBeGreaterThan(0.3);

  // Aim the right controller from above the sheet's start (out of its 5 cm reach) down at a point of the table.
  const origin: V3 = [0.15, 1.35, -0.1];
  const target: V3 = [0.1, tableY, -0.65];
  const len = dist(target, origin);
  const d = [0, 1, 2].map((i) => (target[i] - origin[i]) / len) as V3;
  await setController('left', [-0.5, 1.6, 3]);
  await setController('right', origin);
  await page.evaluate((q) => window.__xrDevice!.controllers.right!.quaternion.set(...q), aim(d));
  // Closed form: the ray origin + t·d meets the plane y = tableY at t = (tableY − origin.y) / d.y.
  const t = (tableY - origin[1]) / d[1];
  const hit = add(origin, d.map((v) => v * t));
  const r = await until((s) => s.xr.ar.reticle.right !== null && dist(s.xr.ar.reticle.right, hit) < 1e-3, 'the reticle on the table');
  expect(r.xr.hands.right.hover).toBe(-1);
  const placed0 = r.xr.ar.placed;
  await button('right', 'trigger', 1);
  const s = await until((x) => x.xr.ar.placed === placed0 + 1, 'the sheet placed');
  await button('right', 'trigger', 0);
  // IWER's poses are float32 (≈1e-7 relative at metre scale) and three's raycast is exact on a flat plane: 0.1 mm.
  expect(Math.abs(s.xr.placement[1] - tableY)).toBeLessThan(1e-4);
  expect(dist(s.xr.placement, hit)).toBeLessThan(1e-4);
  // The sheet's world matrix follows the placement (no carried transform left over).
  s.xr.modelTransform.forEach((v, i) => expect(v).toBeCloseTo(i % 5 === 0 ? 1 : 0, 9));
  await h.screenshot(page, 'xr-scene-ar-placed');

  // Where the floor is, the app draws nothing: the canvas stays transparent and the magenta shows through.
  await setController('right', [0.3, 1.6, 3]);
  const img = await shot('xr-scene-ar-floor');
  const floor = floorPatch(img);
  expect(floor.length).toBeGreaterThan(50);
  expect(floor.filter((p) => !isMagenta(p))).toEqual([]);
  await exit();
  expect(errors).toEqual([]);
});
