// The panel's 'view' folder (app/ui/ViewPanel.tsx) against the production build, on the 4-unit square of
// squareFold.ts held flat (fold 0 %, paused): the camera presets, the two paper colours, and auto-rotation.
//  - 'top' looks down the sheet normal: a square parallel to the image plane projects to a square (equal sides and
//    equal diagonals), which the default view (37° above the horizon) does not give;
//  - 'front' looks along the sheet plane: the sheet is edge-on, all four corners on one screen row;
//  - the front colour is what 'top' shows and the back colour what 'bottom' shows (pure hues: see hueDeg);
//  - auto-rotate moves the camera from frame to frame when on and leaves it still over as many frames when off.
import { beforeAll, describe, expect, test } from 'vitest';
import { setPaperColours, useAppPage } from './appPage.ts';
import { decodePng, type Harness, type TestPage } from './harness.ts';
import { SQUARE } from './squareFold.ts';

let h: Harness;
let t: TestPage;

useAppPage((page, harness) => {
  t = page;
  h = harness;
});

// The view folder starts collapsed: open it once.
beforeAll(async () => {
  await t.page.locator('#leva__root').getByText('view', { exact: true }).click();
});

type Pt = [number, number];

/** Screen points (CSS px) of the square's corners 0–3 (in order round the square) and its centre 4. */
async function points(): Promise<Pt[]> {
  return t.page.evaluate(async () => {
    const o = window.origami!;
    return Promise.all([0, 1, 2, 3, 4].map((v) => o.screenPoint(v)));
  });
}

const dist = (a: Pt, b: Pt) => Math.hypot(a[0] - b[0], a[1] - b[1]);

/** Largest relative departure from a square: four sides and two diagonals each against their mean. */
function squareError(p: Pt[]): number {
  const sides = [dist(p[0], p[1]), dist(p[1], p[2]), dist(p[2], p[3]), dist(p[3], p[0])];
  const diags = [dist(p[0], p[2]), dist(p[1], p[3])];
  const rel = (xs: number[]) => {
    const m = xs.reduce((a, b) => a + b, 0) / xs.length;
    return Math.max(...xs.map((x) => Math.abs(x - m) / m));
  };
  // A rhombus with equal diagonals is a square; the side/diagonal ratio pins it too (√2).
  const ratio = Math.abs(diags[0] / sides[0] - Math.SQRT2) / Math.SQRT2;
  return Math.max(rel(sides), rel(diags), ratio);
}

/** Clicks a preset and waits (up to 10 s) for the re-framing, which reads the positions asynchronously first. */
async function preset(name: string): Promise<Pt[]> {
  const before = await points();
  await t.page.locator('#leva__root').getByRole('button', { name, exact: true }).click();
  for (const t0 = Date.now(); Date.now() - t0 < 10_000; await t.page.waitForTimeout(100)) {
    const now = await points();
    if (now.some((q, i) => dist(q, before[i]) > 0.5)) {
      // One more frame's worth of settling, then the final reading.
      await t.page.waitForTimeout(100);
      return points();
    }
  }
  throw new Error(`preset '${name}' did not move the camera within 10 s`);
}

/**
 * Hue in degrees (0 red, 120 green, 240 blue) of the mean colour of a 5×5 patch at `p`. The paper shader multiplies
 * the side's colour by one light factor for all three channels (paperMaterial.ts), and the output transfer maps
 * 0 to 0 channel by channel: a pure hue (one channel on, two off) keeps its hue whatever the lighting.
 */
async function hueAt(p: Pt, name: string): Promise<{ hue: number; rgb: number[] }> {
  const img = decodePng(await h.screenshot(t.page, name));
  const sum = [0, 0, 0];
  for (let dy = -2; dy <= 2; dy++) {
    for (let dx = -2; dx <= 2; dx++) {
      const i = 4 * ((Math.round(p[1]) + dy) * img.width + Math.round(p[0]) + dx);
      for (let k = 0; k < 3; k++) sum[k] += img.data[i + k];
    }
  }
  const [r, g, b] = sum.map((s) => s / 25);
  const max = Math.max(r, g, b), min = Math.min(r, g, b);
  if (max - min < 1) return { hue: NaN, rgb: [r, g, b] };
  let hue = max === r ? ((g - b) / (max - min)) * 60 : max === g ? (2 + (b - r) / (max - min)) * 60 : (4 + (r - g) / (max - min)) * 60;
  if (hue < 0) hue += 360;
  return { hue, rgb: [r, g, b] };
}

/** Inside triangle 0-1-4, halfway from the centre to edge 0–1's midpoint: well clear of every crease line drawn. */
function paperSample(p: Pt[]): Pt {
  return [0.5 * p[4][0] + 0.25 * (p[0][0] + p[1][0]), 0.5 * p[4][1] + 0.25 * (p[0][1] + p[1][1])];
}

describe('view presets', () => {
  test("'top' looks down the sheet normal: the square's corners form a square on screen; the default view does not", async () => {
    await t.page.evaluate(async (text) => {
      const o = window.origami!;
      await o.load(text);
      await o.pause();
      await o.setFoldPercent(0);
      await o.reset();
    }, JSON.stringify(SQUARE));
    // screenPoint projects the positions the view last read for picking, which hovering triggers (throttled, async).
    await t.page.mouse.move(100, 300);
    await t.page.waitForTimeout(200);
    await t.page.mouse.move(110, 310);
    await t.page.waitForTimeout(300);
    // The default view is 37° above the horizon: the far and near edges foreshorten by sin 37° ≈ 0.6.
    expect(squareError(await points())).toBeGreaterThan(0.1);
    const top = await preset('top');
    // Exact in theory: only OrbitControls' 1e-6 rad polar-angle clamp and float32 positions (~1e-7) depart from
    // straight down; 1e-3 of the side (well under a pixel for a sheet a few hundred pixels wide) bounds both.
    expect(squareError(top)).toBeLessThan(1e-3);
    expect(dist(top[0], top[1])).toBeGreaterThan(50); // framed, not a dot
    expect(t.errors).toEqual([]);
  });

  test("'front' looks along the sheet plane: the flat sheet is edge-on, every corner on one screen row", async () => {
    const p = await preset('front');
    const ys = p.map((q) => q[1]);
    const xs = p.map((q) => q[0]);
    // The camera sits at the height of the plane (the flat sheet's box has no height): every point of the plane
    // projects onto the horizon row. 0.5 px covers float32 positions; the sheet still spans many pixels across.
    expect(Math.max(...ys) - Math.min(...ys)).toBeLessThan(0.5);
    expect(Math.max(...xs) - Math.min(...xs)).toBeGreaterThan(50);
    expect(t.errors).toEqual([]);
  });

  test('front and back colours: the front colour from the top, the back colour from below', async () => {
    // Pure red front, pure blue back: far from the default cream and orange, and each a single channel.
    await setPaperColours(t.page, '#ff0000', '#0000ff');
    const fromTop = await hueAt(paperSample(await preset('top')), 'view-top-red');
    const fromBelow = await hueAt(paperSample(await preset('bottom')), 'view-bottom-blue');
    // Hue within 10° of pure red (0°/360°) and of pure blue (240°): antialiasing does not reach the patch and
    // 8-bit rounding of a dim channel moves the hue by well under a degree.
    const offRed = Math.min(fromTop.hue, 360 - fromTop.hue);
    expect(offRed, `top pixel ${fromTop.rgb}`).toBeLessThan(10);
    expect(Math.abs(fromBelow.hue - 240), `bottom pixel ${fromBelow.rgb}`).toBeLessThan(10);
    // Lit, not the background (#1f242c): the lit channel is well above the background's.
    expect(fromTop.rgb[0]).toBeGreaterThan(80);
    expect(fromBelow.rgb[2]).toBeGreaterThan(80);
    expect(t.errors).toEqual([]);
  });

  test('auto-rotate: the camera turns over frames when on, and stays put over as many frames when off', async () => {
    await preset('iso');
    const frames = () => t.page.evaluate(() => window.origami!.stats().then((s) => s.frames));
    const toggle = t.page.locator('#leva__root input[id="view.autoRotate"]');
    // Off: frames from single steps of the flat sheet at rest (they draw, the sheet stays where it is).
    const off0 = await points();
    const f0 = await frames();
    // Frames of one demand loop coalesce: step, then let a frame pass, until 10 frames were drawn (10 s at most).
    for (const t0 = Date.now(); (await frames()) - f0 < 10 && Date.now() - t0 < 10_000; await t.page.waitForTimeout(50)) {
      await t.page.evaluate(() => window.origami!.step(1));
    }
    const offFrames = (await frames()) - f0;
    expect(offFrames).toBeGreaterThanOrEqual(10);
    const off1 = await points();
    for (let i = 0; i < 4; i++) expect(dist(off0[i], off1[i])).toBeLessThan(0.5);
    // On: the controls' change events keep frames coming; wait for as many frames as the off phase drew, and 30 at
    // least (0.1 rad at the default speed).
    const want = Math.max(offFrames, 30);
    await toggle.evaluate((el) => (el as HTMLInputElement).click());
    expect(await toggle.isChecked()).toBe(true);
    const f1 = await frames();
    for (const t0 = Date.now(); (await frames()) - f1 < want; await t.page.waitForTimeout(100)) {
      if (Date.now() - t0 > 20_000) throw new Error(`auto-rotate drew ${(await frames()) - f1} frames in 20 s (want ${want})`);
    }
    const on1 = await points();
    await toggle.evaluate((el) => (el as HTMLInputElement).click());
    expect(await toggle.isChecked()).toBe(false);
    // Every frame turns the camera by speed·2π/3600 about the vertical (2 by default): 0.1 rad over 30 frames moves
    // corners ~100 px from the centre by ~10 px.
    expect(Math.max(...[0, 1, 2, 3].map((i) => dist(off1[i], on1[i])))).toBeGreaterThan(2);
    // The centre stays (the camera circles round the target, which is the sheet centre): a rotation, not a pan.
    expect(dist(off1[4], on1[4])).toBeLessThan(1);
    expect(t.errors).toEqual([]);
  });
});
