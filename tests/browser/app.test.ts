// The app as users get it (production build, default pattern): it loads without console errors, draws the
// paper, and folds it out of the plane. One page load for the whole file (Chromium + SwiftShader is CPU-heavy).
import { describe, expect, test } from 'vitest';
import { useAppPage } from './appPage.ts';
import { decodePng, startHarness, type Harness, type TestPage } from './harness.ts';

// The paper colours of app/display/paperMaterial.ts, restated as the test's own expectation.
const FRONT = [0xf4, 0xef, 0xe4];
const BACK = [0xe3, 0x9a, 0x2d];

/**
 * Is this pixel the paper, lit? Shading multiplies a colour by a light factor L, so c ≈ L·paper. The band
 * L ∈ [0.3, 1.12] covers the shader's 0.32 ambient … 1.1 full light; 14/255 per channel of residual leaves
 * room for antialiasing and 8-bit rounding but rejects the dark background (L ≈ 0.15) and the panel.
 */
function isPaper(r: number, g: number, b: number): boolean {
  for (const p of [FRONT, BACK]) {
    const L = (r * p[0] + g * p[1] + b * p[2]) / (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (L < 0.3 || L > 1.12) continue;
    const dr = r - L * p[0];
    const dg = g - L * p[1];
    const db = b - L * p[2];
    if (Math.sqrt(dr * dr + dg * dg + db * db) < 14) return true;
  }
  return false;
}

type Box = { x0: number; y0: number; x1: number; y1: number };

/** The DOM overlays' boxes (leva panel, live figures, strain legend, design credit): not the canvas, so pixel counts leave them out. */
async function panelBox(page: TestPage['page']): Promise<Box[]> {
  return page.evaluate(() => {
    const els = [
      document.getElementById('leva__root')?.firstElementChild,
      document.querySelector('[data-testid="stats"]'),
      document.querySelector('[data-testid="strain-legend"]'),
      document.querySelector('[data-testid="example-credit"]'),
    ];
    return els.flatMap((el) => {
      const r = el?.getBoundingClientRect();
      return r ? [{ x0: r.left, y0: r.top, x1: r.right, y1: r.bottom }] : [];
    });
  });
}

/** Visits every pixel of a screenshot outside the `skip` boxes (CSS px = image px: the harness uses DPR 1). */
function eachPixel(img: ReturnType<typeof decodePng>, skip: Box[], f: (r: number, g: number, b: number) => void): number {
  let n = 0;
  for (let y = 0; y < img.height; y++) {
    for (let x = 0; x < img.width; x++) {
      if (skip.some((b) => x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1)) continue;
      const i = 4 * (y * img.width + x);
      f(img.data[i], img.data[i + 1], img.data[i + 2]);
      n++;
    }
  }
  return n;
}

let h: Harness;
let t: TestPage;

useAppPage(
  (page, harness) => {
    t = page;
    h = harness;
  },
  { pause: false },
);

describe('app shell', () => {
  test('loads the default pattern with no console or page errors', async () => {
    const stats = await t.page.evaluate(() => window.origami!.stats());
    expect(stats.nodes).toBeGreaterThan(3);
    expect(stats.faces).toBeGreaterThan(1);
    expect(stats.lastError).toBeNull();
    expect(stats.frames).toBeGreaterThan(1);
    // The GPU solver is the default; falling back to the CPU one would show here (and on the error banner).
    expect(stats.solver).toMatch(/gpu/);
    expect(t.errors).toEqual([]);
  });

  test('draws the paper: the default view is not blank and shows paper-coloured pixels', async () => {
    // Let it fold a little so the view is the one a user sees a moment after opening.
    await t.page.waitForTimeout(500);
    const png = await h.screenshot(t.page, 'first-view');
    const img = decodePng(png);
    const colours = new Set<number>();
    let paper = 0;
    const counted = eachPixel(img, await panelBox(t.page), (r, g, b) => {
      colours.add((r << 16) | (g << 8) | b);
      if (isPaper(r, g, b)) paper++;
    });
    expect(colours.size).toBeGreaterThan(10);
    // The framed sheet covers a good part of the view; 2 % is far below that and far above stray pixels.
    expect(paper / counted).toBeGreaterThan(0.02);
    expect(t.errors).toEqual([]);
  });

  test('after stepping, the sheet leaves the plane', async () => {
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.pause();
      await o.reset();
      const rest = await o.positions();
      await o.setFoldPercent(100);
      await o.step(3000);
      const now = await o.positions();
      return { rest, now };
    });
    const size = extent(r.rest);
    const flatZ = Math.max(...r.rest.map((p) => Math.abs(p[2] - r.rest[0][2])));
    const maxZ = Math.max(...r.now.map((p) => Math.abs(p[2] - r.now[0][2])));
    // Reset puts the sheet back flat: rest z is 0, exact in float32 too; 1e-6 of the size allows rounding.
    expect(flatZ).toBeLessThan(1e-6 * size);
    // A pattern driven to 100 % for 3000 steps is well folded: any crease lifts its flap by a good fraction of
    // the sheet. 5 % of the largest extent is a low bar that a flat or barely-moving sheet cannot pass.
    expect(maxZ).toBeGreaterThan(0.05 * size);
    expect(r.now.every((p) => p.every(Number.isFinite))).toBe(true);
    await h.screenshot(t.page, 'folded-100');
    expect(t.errors).toEqual([]);
  });
});

function extent(pts: number[][]): number {
  let e = 0;
  for (let k = 0; k < 3; k++) {
    const v = pts.map((p) => p[k]);
    e = Math.max(e, Math.max(...v) - Math.min(...v));
  }
  return e;
}

describe('solvers and strain', () => {
  test('both solvers fold the sheet and draw strain colours instead of paper when strain is on', async () => {
    for (const solver of ['cpu', 'gpu'] as const) {
      const r = await t.page.evaluate(async (which) => {
        const o = window.origami!;
        await o.pause();
        await o.setSolver(which);
        await o.setStrain(true);
        await o.reset();
        await o.setFoldPercent(60);
        await o.step(1500);
        const pos = await o.positions();
        const stats = await o.stats();
        return { pos, stats };
      }, solver);
      expect(r.stats.solver).toMatch(solver === 'gpu' ? /gpu/ : /cpu/);
      expect(r.stats.lastError).toBeNull();
      const z = r.pos.map((p) => p[2]);
      expect(Math.max(...z) - Math.min(...z)).toBeGreaterThan(0.05 * extent(r.pos.map((p) => [p[0], p[1], 0])));
      await t.page.waitForTimeout(300);
      const img = decodePng(await h.screenshot(t.page, `strain-${solver}`));
      let paper = 0;
      let strainish = 0;
      const n = eachPixel(img, await panelBox(t.page), (r0, g0, b0) => {
        if (isPaper(r0, g0, b0)) paper++;
        // The strain ramp runs from pale blue-white (0.85, 0.88, 0.95) to red: blue above red, or red ≫ green.
        if ((b0 > r0 + 8 && b0 > 90) || (r0 > 120 && r0 > 2 * g0 && r0 > 2 * b0)) strainish++;
      });
      // Strain colouring replaces the paper colours on the sheet; the sheet covers well over 2 % of the view.
      expect(paper / n).toBeLessThan(0.005);
      expect(strainish / n).toBeGreaterThan(0.02);
    }
    await t.page.evaluate(() => window.origami!.setStrain(false));
    expect(t.errors).toEqual([]);
  });
});

/** Polls until the solver is asleep (at rest, no stepping); 60 s is far above the ~1 s the flat sheet needs. */
async function waitAsleep(page: TestPage['page']): Promise<void> {
  const t0 = Date.now();
  while (!(await page.evaluate(() => window.origami!.stats())).asleep) {
    if (Date.now() - t0 > 60_000) throw new Error('the sheet did not come to rest in 60 s');
    await page.waitForTimeout(100);
  }
}

describe('desktop drag', () => {
  test('pressing on a vertex and dragging up pins it under the pointer and drags the sheet (a free sheet follows it); release unpins', async () => {
    const page = t.page;
    // A user nearly always grabs a model at rest (asleep, demand frame loop, no stepping): the press must pin then.
    await page.evaluate(async () => {
      const o = window.origami!;
      await o.setSolver('gpu');
      await o.resume();
      await o.setFoldPercent(0);
      await o.reset();
    });
    await waitAsleep(page);
    // The load framing re-frames once on the first rest; whether that already happened (on the folded default
    // pattern, smaller than this flat sheet, which would put corners off screen) depends on how fast it settled.
    // Re-centre frames the flat sheet now and ends that automatic re-frame, so the view no longer depends on timing.
    await page.locator('#leva__root').getByRole('button', { name: 're-centre view', exact: true }).click();
    await page.waitForTimeout(500);
    await waitAsleep(page);
    const rest = await page.evaluate(() => window.origami!.positions());
    // Hovering makes the view read positions back for picking (throttled, async).
    await page.mouse.move(300, 300);
    await page.waitForTimeout(200);
    await page.mouse.move(310, 310);
    await page.waitForTimeout(300);
    const v = 0;
    const [x, y] = await page.evaluate((i) => window.origami!.screenPoint(i), v);
    const far = rest.length - 1;
    const farStart = await page.evaluate((i) => window.origami!.screenPoint(i), far);
    await page.mouse.move(x, y);
    const asleepAtPress = (await page.evaluate(() => window.origami!.stats())).asleep;
    await page.mouse.down();
    const pinsHeld = (await page.evaluate(() => window.origami!.stats())).pins;
    for (let k = 1; k <= 8; k++) await page.mouse.move(x, y - 10 * k);
    await page.waitForTimeout(600);
    const held = await page.evaluate(() => window.origami!.positions());
    // The camera must not have orbited: the controls did not take the press. screenPoint projects the positions
    // read before the press (no re-read while dragging) with the current camera, so any orbit would move it.
    const farDuring = await page.evaluate((i) => window.origami!.screenPoint(i), far);
    await h.screenshot(page, 'drag-corner');
    await page.mouse.up();
    const after = await page.evaluate(() => window.origami!.stats());
    await page.evaluate(() => window.origami!.pause());
    expect(asleepAtPress).toBe(true);
    expect(pinsHeld).toBe(1);
    expect(Math.hypot(farDuring[0] - farStart[0], farDuring[1] - farStart[1])).toBeLessThan(0.5);
    expect(after.pins).toBe(0);
    const size = extent(rest);
    // Up on screen is up in the world (+y = pattern +z) for a camera above the sheet: 80 px of a ~300 px sheet
    // lifts the corner by a good fraction of the size; 5 % is far above noise and far below what the drag gives.
    expect(held[v][2] - rest[v][2]).toBeGreaterThan(0.05 * size);
    expect(t.errors).toEqual([]);
  });
});

describe('panel', () => {
  test('the panel picks examples and toggles pause; API changes show in the panel', async () => {
    const page = t.page;
    await page.locator('#leva__root select#pattern').selectOption({ label: 'Bases: Bird base' });
    // The example's file is a lazy chunk: on a loaded 2-core machine fetching and compiling it can take seconds.
    // The polled value carries lastError so a failed load says why.
    await expect
      .poll(async () => {
        const st = await page.evaluate(() => window.origami!.stats());
        return st.pattern === 'bird-base.fold' ? st.pattern : `${st.pattern} (lastError: ${st.lastError})`;
      }, { timeout: 20_000 })
      .toBe('bird-base.fold');
    await page.evaluate(() => window.origami!.setFoldPercent(-30));
    await expect.poll(() => page.locator('#leva__root input').evaluateAll((els) => els.map((e) => (e as HTMLInputElement).value))).toContain('-30');
    const before = (await page.evaluate(() => window.origami!.stats())).paused;
    await page.getByText('play / pause').click();
    expect((await page.evaluate(() => window.origami!.stats())).paused).toBe(!before);
    expect(t.errors).toEqual([]);
  });
});

describe('harness', () => {
  test('a missing Chromium fails loudly with what to do (never a silent skip)', async () => {
    const saved = process.env.CHROMIUM_PATH;
    process.env.CHROMIUM_PATH = '/nonexistent/chromium';
    try {
      await expect(startHarness()).rejects.toThrow(/Chromium not found at \/nonexistent\/chromium.*(install|CHROMIUM_PATH)/);
    } finally {
      if (saved === undefined) delete process.env.CHROMIUM_PATH;
      else process.env.CHROMIUM_PATH = saved;
    }
  });
});
