// Camera framing and the frame clock through the production build:
//  - re-centre frames the CURRENT (folded) shape, not the flat rest sheet: after folding a Miura-ori to 90 % (much
//    narrower than the flat sheet), re-centre makes the model's pixels cover a larger part of the view, and it stays
//    on screen, clear of the panel;
//  - on load the model is framed again once it first comes to rest (the default view shows the folded shape);
//  - auto steps per frame is not cut by a sleep/wake cycle (the wake frame's clock delta spans the whole sleep).
//    Under Playwright's fake clock every frame is 16 ms of page time whatever SwiftShader costs, so the controller's
//    input is known exactly: it must keep raising the steps across the wake.
import { describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { useAppPage } from './appPage.ts';
import { decodePng, type Harness, type TestPage } from './harness.ts';

let h: Harness;
let t: TestPage;

useAppPage(
  (page, harness) => {
    t = page;
    h = harness;
  },
  { pause: false },
);

type Box = { x0: number; y0: number; x1: number; y1: number };

/** The DOM overlays (leva panel, live figures, strain legend, design credit, the 2D view tab): not the canvas, so left out of the pixel box. */
async function overlays(page: Page): Promise<{ panel: Box | null; all: Box[] }> {
  return page.evaluate(() => {
    const box = (el: Element | null | undefined) => {
      const r = el?.getBoundingClientRect();
      return r && r.width > 0 ? { x0: r.left, y0: r.top, x1: r.right, y1: r.bottom } : null;
    };
    const panel = box(document.getElementById('leva__root')?.firstElementChild);
    const all = [panel, ...['stats', 'strain-legend', 'example-credit', 'cp-toggle'].map((id) => box(document.querySelector(`[data-testid="${id}"]`)))];
    return { panel, all: all.filter((b): b is NonNullable<typeof b> => b !== null) };
  });
}

/**
 * Bounding box of the non-background pixels outside the overlays, and its area as a fraction of the image.
 * Background #1f242c; 24/255 in any channel is far above 8-bit noise and far below the paper's and the creases'.
 */
async function modelBox(page: Page, name: string): Promise<Box & { fraction: number; width: number; height: number }> {
  // Boxes from before AND after the shot: the live figures appear after their first poll, which on a loaded machine
  // can land between the two (their text then counted as model pixels and made a flat-sheet view look 9× larger).
  const before = (await overlays(page)).all;
  const img = decodePng(await h.screenshot(page, name));
  const all = [...before, ...(await overlays(page)).all];
  const bg = [0x1f, 0x24, 0x2c];
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let y = 0; y < img.height; y++) {
    for (let x = 0; x < img.width; x++) {
      if (all.some((b) => x >= b.x0 - 1 && x <= b.x1 + 1 && y >= b.y0 - 1 && y <= b.y1 + 1)) continue;
      const i = 4 * (y * img.width + x);
      if (Math.max(Math.abs(img.data[i] - bg[0]), Math.abs(img.data[i + 1] - bg[1]), Math.abs(img.data[i + 2] - bg[2])) > 24) {
        if (x < x0) x0 = x;
        if (x > x1) x1 = x;
        if (y < y0) y0 = y;
        if (y > y1) y1 = y;
      }
    }
  }
  if (!(x1 >= x0)) throw new Error(`${name}: no model pixels in the screenshot`);
  return { x0, y0, x1, y1, fraction: ((x1 - x0 + 1) * (y1 - y0 + 1)) / (img.width * img.height), width: img.width, height: img.height };
}

/**
 * The Miura-ori loaded paused (after `stepsPerFrame`, when given), folded to `percent` with step(`steps`) and still
 * paused, then its model box once the frame is drawn (300 ms).
 */
async function foldedMiuraBox(page: Page, name: string, fold: { percent: number; steps: number; stepsPerFrame?: number }) {
  await page.evaluate(async ({ percent, steps, stepsPerFrame }) => {
    const o = window.origami!;
    await o.pause();
    if (stepsPerFrame !== undefined) await o.setStepsPerFrame(stepsPerFrame);
    await o.loadExample('miura-ori');
    await o.pause();
    await o.setFoldPercent(percent);
    await o.step(steps);
  }, fold);
  await page.waitForTimeout(300);
  return modelBox(page, name);
}

async function expectOnScreen(page: Page, b: Box & { width: number; height: number }) {
  const { panel } = await overlays(page);
  // Fully on screen: 2 px clear of every canvas edge, and left of the panel (the framing keeps clear of it).
  expect(b.x0).toBeGreaterThan(2);
  expect(b.y0).toBeGreaterThan(2);
  expect(b.y1).toBeLessThan(b.height - 3);
  expect(b.x1).toBeLessThan((panel ? panel.x0 : b.width) - 2);
}

describe('framing', () => {
  test('re-centre frames the folded shape: a Miura-ori at 90 % fills more of the view than the flat-sheet framing', async () => {
    const page = t.page;
    // Paused: the model never falls asleep, so only the load framing (rest bounds) and re-centre move the camera.
    const before = await foldedMiuraBox(page, 'framing-before-recentre', { percent: 90, steps: 3000 });
    await page.locator('#leva__root').getByRole('button', { name: 're-centre view', exact: true }).click();
    // Re-centre reads the positions asynchronously, then frames them: on a loaded machine that takes a few frames,
    // so wait (up to 10 s) for the new framing rather than a fixed delay.
    let after = await modelBox(page, 'framing-after-recentre');
    for (const t0 = Date.now(); after.fraction <= 1.5 * before.fraction && Date.now() - t0 < 10_000; ) {
      await page.waitForTimeout(250);
      after = await modelBox(page, 'framing-after-recentre');
    }
    // The folded Miura is several times narrower than the flat sheet; framing its bounds must enlarge it clearly.
    // 1.5× the screen area is far above pixel noise and well below what framing the fold gives (~3–4×).
    expect(after.fraction).toBeGreaterThan(1.5 * before.fraction);
    await expectOnScreen(page, after);
    expect(t.errors).toEqual([]);
  });

  test('on load, the model is framed again when it first comes to rest: the default view shows the folded shape large', async () => {
    const page = t.page;
    // The reference is the folded shape seen through the load framing (the flat sheet's bounds), made without
    // depending on how fast the model settles (at ζ 0.1 and 1000 steps a frame the Miura rests in ~8 frames, before
    // a screenshot could be taken): load paused, fold it with step() (a step wakes the model, so it never counts as
    // the first rest), and only then let it run and come to rest. Pausing and stepping leave the re-frame armed.
    const loadFramed = await foldedMiuraBox(page, 'framing-on-load', { percent: 80, steps: 4000, stepsPerFrame: 1000 });
    expect((await page.evaluate(() => window.origami!.stats())).asleep).toBe(false);
    await page.evaluate(() => window.origami!.resume());
    const t0 = Date.now();
    while (!(await page.evaluate(() => window.origami!.stats())).asleep) {
      if (Date.now() - t0 > 90_000) throw new Error('the Miura-ori did not come to rest in 90 s');
      await page.waitForTimeout(200);
    }
    // The re-frame reads the positions asynchronously once the model sleeps; on a loaded machine that can take more
    // than a fixed wait (a full-suite run saw the load framing unchanged after 500 ms): wait up to 10 s for it.
    let settled = await modelBox(page, 'framing-settled');
    for (const t1 = Date.now(); settled.fraction <= 1.5 * loadFramed.fraction && Date.now() - t1 < 10_000; ) {
      await page.waitForTimeout(250);
      settled = await modelBox(page, 'framing-settled');
    }
    expect(settled.fraction).toBeGreaterThan(1.5 * loadFramed.fraction);
    // "A good part of the viewport": the model's box covers over 20 % of the 800×600 view.
    expect(settled.fraction).toBeGreaterThan(0.2);
    await expectOnScreen(page, settled);
    expect(t.errors).toEqual([]);
  });
});

describe('auto steps per frame', () => {
  test('a sleep/wake cycle does not cut the steps (fake clock: every frame is 16 ms of page time)', async () => {
    const page = await h.browser.newPage({ viewport: { width: 800, height: 600 } });
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    try {
      await page.clock.install();
      await page.goto(`${h.baseUrl}/index.html?pattern=valley-fold&solver=gpu`, { waitUntil: 'load' });
      await page.evaluate(() => window.origami!.ready());
      await page.evaluate(() => window.origami!.pause());
      const now = await page.evaluate(() => Date.now());
      await page.clock.pauseAt(now + 1000);
      // Warm-up, auto off: the frames of the real-time page load (hundreds of ms in SwiftShader) leave the average;
      // one step per frame keeps the fold moving. 300 frames of 16 ms: 0.95^300 of a 500 ms start is < 0.01 ms.
      const asleep = () => page.evaluate(() => window.origami!.stats().then((s) => s.asleep));
      // The valley fold may come to rest within a few frames (how soon depends on the damping): to keep frames
      // coming, every 10 frames a sleeping model is woken by a fold change (20 % ↔ 90 %, never the 70 % used for
      // the wake under test). Each such wake's first frame is skipped by the rule, so only 16 ms frames are measured.
      let flip = false;
      const tenAwakeFrames = async () => {
        if (await asleep()) await page.evaluate((f) => window.origami!.setFoldPercent(f), (flip = !flip) ? 20 : 90);
        await page.clock.runFor(160);
      };
      await page.evaluate(() => window.origami!.setStepsPerFrame(1));
      await page.evaluate(() => window.origami!.resume());
      for (let i = 0; i < 30; i++) await tenAwakeFrames();
      await page.evaluate(() => window.origami!.setStepsPerFrame(100));
      const auto = page.locator('#leva__root input[id="solver.autoSteps"]');
      await auto.evaluate((el) => (el as HTMLInputElement).click());
      expect(await auto.isChecked()).toBe(true);
      const steps = () => page.locator('#leva__root input[id="solver.stepsPerFrame"]').evaluate((el) => Number((el as HTMLInputElement).value));
      // Awake, frames of 16 ms (< 18 ms): the controller raises the steps every 10 measured frames.
      for (let i = 0; (await steps()) <= 100; i++) {
        if (i > 20) throw new Error(`auto steps not raised above 100 in 200 fake frames of 16 ms (now ${await steps()})`);
        await tenAwakeFrames();
      }
      // Then let it come to rest.
      for (let i = 0; !(await asleep()); i++) {
        if (i > 400) throw new Error('valley fold did not come to rest in 4,000 fake frames');
        await page.clock.runFor(160);
      }
      const beforeSleep = await steps();
      expect(beforeSleep).toBeGreaterThan(100);
      // Asleep for 5 s of page time (no frames), then a fold change wakes it.
      await page.clock.runFor(5000);
      await page.evaluate(() => window.origami!.setFoldPercent(70));
      // Up to 60 frames of 16 ms, kept awake as above: with the rule the first 10 measured frames already raise the
      // steps. Without it the 5 s delta lifts the average to ~260 ms, it takes ~100 frames to fall under 18 ms, and
      // every decision until then cuts by 15 %: the steps stay below beforeSleep for far longer than 60 frames.
      for (let i = 0; i < 6 && (await steps()) <= beforeSleep; i++) await tenAwakeFrames();
      const afterWake = await steps();
      expect(afterWake).toBeGreaterThan(beforeSleep);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
