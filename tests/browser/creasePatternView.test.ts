// The 2D crease-pattern view beside the 3D one: the tab shows it and narrows the canvas; its SVG has one line per
// FOLD edge of each assignment (counted from the file itself); a line-type toggle hides that type; hovering a 2D
// crease highlights it there and draws highlight-colour pixels over it in 3D; hovering a vertex in 3D highlights it
// in 2D; clicking a crease (2D, then 3D) opens its info box with the closed-form target and the measured angle.
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { useAppPage } from './appPage.ts';
import { decodePng, type Harness, type TestPage } from './harness.ts';

let t: TestPage;
let h: Harness;

useAppPage((page, harness) => {
  t = page;
  h = harness;
});

type Fold = { vertices_coords: number[][]; edges_vertices: [number, number][]; edges_assignment: string[]; edges_foldAngle: number[] };
const readFold = (name: string): { text: string; fold: Fold } => {
  const text = readFileSync(new URL(`../../patterns/library/${name}.fold`, import.meta.url), 'utf8');
  return { text, fold: JSON.parse(text) as Fold };
};
const SQUARE = readFold('square-base');
const VALLEY = readFold('valley-fold');

/** HIGHLIGHT_COLOR #00d5ff, whether drawn over the cream or orange paper or the background: little red, much green and blue. */
const isHighlight = (r: number, g: number, b: number) => r < 90 && g > 150 && b > 190;

/** Page coordinates of the midpoint of FOLD edge `e` in the 2D view (its SVG draws (x, −y)). */
async function svgEdgeMidpoint(page: Page, fold: Fold, e: number): Promise<[number, number]> {
  const [a, b] = fold.edges_vertices[e];
  const [pa, pb] = [fold.vertices_coords[a], fold.vertices_coords[b]];
  const mid = [(pa[0] + pb[0]) / 2, -(pa[1] + pb[1]) / 2];
  return page.locator('[data-testid="cp-svg"]').evaluate((svg, m) => {
    const p = new DOMPoint(m[0], m[1]).matrixTransform((svg as SVGSVGElement).getScreenCTM()!);
    return [p.x, p.y] as [number, number];
  }, mid);
}

/** Screen points of vertices in 3D; the picking positions are read on the first hover of the canvas. */
async function screenPoints(page: Page, vertices: number[]): Promise<[number, number][]> {
  const canvas = (await page.locator('canvas').first().boundingBox())!;
  await page.mouse.move(canvas.x + 40, canvas.y + 40);
  await page.mouse.move(canvas.x + 44, canvas.y + 44);
  const read = () => page.evaluate((vs) => Promise.all(vs.map((v) => window.origami!.screenPoint(v))).then((p) => p, () => null), vertices);
  await expect.poll(read, { message: 'picking positions read back' }).not.toBeNull();
  return (await read())!;
}

/** Highlight-colour pixels of a screenshot within `r` px of (x, y). */
function highlightPixelsNear(png: Buffer, x: number, y: number, r: number): number {
  const img = decodePng(png);
  let n = 0;
  for (let py = Math.round(y - r); py <= Math.round(y + r); py++) {
    for (let px = Math.round(x - r); px <= Math.round(x + r); px++) {
      if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
      const i = 4 * (py * img.width + px);
      if (isHighlight(img.data[i], img.data[i + 1], img.data[i + 2])) n++;
    }
  }
  return n;
}

const lines = (a: string) => t.page.locator(`[data-testid="cp-svg"] line[data-assignment="${a}"]`);

describe('crease-pattern view', () => {
  test('the tab shows it beside a narrower canvas, with the file’s lines per assignment; a line toggle hides its type', async () => {
    // Wide enough that the 3D view keeps room between the pane and the panel (panelCover.ts).
    await t.page.setViewportSize({ width: 1280, height: 720 });
    await t.page.evaluate((text) => window.origami!.load(text, 'fold').then(() => undefined), SQUARE.text);
    expect(await t.page.locator('[data-testid="cp-view"]').count()).toBe(0);
    await t.page.getByTestId('cp-toggle').click();
    await expect.poll(() => t.page.locator('[data-testid="cp-view"]').isVisible()).toBe(true);
    const pane = (await t.page.locator('[data-testid="cp-view"]').boundingBox())!;
    await expect.poll(async () => (await t.page.locator('canvas').first().boundingBox())!.x).toBeCloseTo(pane.x + pane.width, 0);
    await expect.poll(async () => (await t.page.locator('canvas').first().boundingBox())!.width).toBeCloseTo(1280 - pane.width, 0);
    // The panel's own checkbox follows the tab.
    expect(await t.page.locator('#leva__root input[id="crease pattern.cpView"]').isChecked()).toBe(true);

    const count = (a: string) => SQUARE.fold.edges_assignment.filter((x) => x === a).length;
    for (const a of ['M', 'V', 'B']) {
      expect(count(a), a).toBeGreaterThan(0);
      expect(await lines(a).count(), a).toBe(count(a));
    }
    // Every line sits on its edge: its end points are the file's coordinates, y flipped.
    const e = SQUARE.fold.edges_assignment.indexOf('M');
    const [a, b] = SQUARE.fold.edges_vertices[e];
    const drawn = await t.page.locator(`[data-testid="cp-svg"] line[data-edge="${e}"]`).evaluate((l) => ['x1', 'y1', 'x2', 'y2'].map((k) => Number(l.getAttribute(k))));
    const [pa, pb] = [SQUARE.fold.vertices_coords[a], SQUARE.fold.vertices_coords[b]];
    expect(drawn).toEqual([pa[0], -pa[1], pb[0], -pb[1]].map((x) => x + 0)); // + 0: −0 is written 0

    await t.page.locator('#leva__root').getByText('lines', { exact: true }).click();
    const toggle = t.page.locator('#leva__root input[id="lines.line_M"]');
    await toggle.evaluate((el) => (el as HTMLInputElement).click());
    await expect.poll(() => lines('M').count()).toBe(0);
    expect(await lines('V').count()).toBe(count('V'));
    await toggle.evaluate((el) => (el as HTMLInputElement).click());
    await expect.poll(() => lines('M').count()).toBe(count('M'));
    await t.page.locator('#leva__root').getByText('lines', { exact: true }).click();
    expect(t.errors).toEqual([]);
  });

  test('hovering a 2D crease highlights it in both views; hovering a vertex in 3D highlights it in 2D', async () => {
    // Half folded, so the 3D crease is off the flat sheet's plane.
    await t.page.evaluate(async () => {
      await window.origami!.setFoldPercent(50);
      await window.origami!.step(1500);
    });
    const e = SQUARE.fold.edges_assignment.indexOf('V');
    const [a, b] = SQUARE.fold.edges_vertices[e];
    const [sa, sb] = await screenPoints(t.page, [a, b]);
    const mid3d: [number, number] = [(sa[0] + sb[0]) / 2, (sa[1] + sb[1]) / 2];
    expect(Math.hypot(sa[0] - sb[0], sa[1] - sb[1]), 'the crease spans some pixels on screen').toBeGreaterThan(40);

    const mid2d = await svgEdgeMidpoint(t.page, SQUARE.fold, e);
    await t.page.mouse.move(mid2d[0], mid2d[1]);
    const mark = t.page.locator('[data-testid="cp-highlight-edge"]');
    await expect.poll(() => mark.getAttribute('data-edge')).toBe(String(e));
    await t.page.waitForTimeout(300);
    const on = await t.page.screenshot();
    await h.screenshot(t.page, 'cp-view-hover');
    const hit = highlightPixelsNear(on, mid3d[0], mid3d[1], 6);
    // Away from the crease (near the canvas's lower left corner) there is none.
    const canvas = (await t.page.locator('canvas').first().boundingBox())!;
    const away = highlightPixelsNear(on, canvas.x + 30, canvas.y + canvas.height - 30, 6);
    expect(hit, 'highlight-colour pixels on the hovered crease in 3D').toBeGreaterThan(10);
    expect(away).toBe(0);
    // Leaving the 2D view clears the highlight, and the colour goes from the 3D view.
    await t.page.mouse.move(canvas.x + canvas.width - 24, canvas.y + 24);
    await t.page.mouse.move(canvas.x + canvas.width - 20, canvas.y + 20);
    await expect.poll(() => mark.count()).toBe(0);
    await t.page.waitForTimeout(300);
    expect(highlightPixelsNear(await t.page.screenshot(), mid3d[0], mid3d[1], 6)).toBe(0);

    // A vertex in 3D: a corner of the sheet, hovered on its screen point, is marked in 2D.
    const corner = SQUARE.fold.vertices_coords.findIndex((p) => p[0] === 0 && p[1] === 0);
    expect(corner).toBeGreaterThanOrEqual(0);
    const [sc] = await screenPoints(t.page, [corner]);
    await t.page.mouse.move(sc[0], sc[1]);
    const dot = t.page.locator('[data-testid="cp-highlight-vertex"]');
    await expect.poll(() => dot.getAttribute('data-vertex')).toBe(String(corner));
    await t.page.waitForTimeout(300);
    expect(highlightPixelsNear(await t.page.screenshot(), sc[0], sc[1], 4), 'the vertex marked in 3D too').toBeGreaterThan(10);
    await t.page.mouse.move(canvas.x + canvas.width - 20, canvas.y + 20);
    expect(t.errors).toEqual([]);
  });

  test('clicking a crease shows its type, target = fold percent × file angle, and the measured angle at rest', async () => {
    const e = VALLEY.fold.edges_assignment.indexOf('V');
    const fileAngle = VALLEY.fold.edges_foldAngle[e];
    const percent = 50;
    await t.page.evaluate(
      async ([text, p]) => {
        const o = window.origami!;
        await o.load(text as string, 'fold');
        await o.setStepsPerFrame(1000);
        await o.setFoldPercent(p as number);
        await o.resume();
      },
      [VALLEY.text, percent],
    );
    await expect.poll(async () => (await t.page.evaluate(() => window.origami!.stats())).asleep, { timeout: 60_000 }).toBe(true);
    await t.page.evaluate(() => window.origami!.pause());
    const mid2d = await svgEdgeMidpoint(t.page, VALLEY.fold, e);
    await t.page.mouse.click(mid2d[0], mid2d[1]);
    const box = t.page.locator('[data-testid="cp-info"]');
    await expect.poll(() => box.getAttribute('data-edge')).toBe(String(e));
    expect(await box.locator('[data-testid="cp-info-type"]').getAttribute('data-value')).toBe('V');
    expect(await box.locator('[data-testid="cp-info-type"]').innerText()).toBe('valley');
    const num = async (id: string) => Number(await box.locator(`[data-testid="${id}"]`).getAttribute('data-value'));
    await expect.poll(() => box.locator('[data-testid="cp-info-measured"]').count()).toBe(1);
    expect(await num('cp-info-target')).toBeCloseTo((percent / 100) * fileAngle, 9);
    // One hinge between two free flaps: its rest state is exactly the target. At sleep the residual is under
    // 1e-4 of a crease force (app/engine/sleep.ts), a few hundredths of a degree on this hinge; 0.5° leaves room
    // for float32 and still fails for any other angle (a different percent, a sign error, the wrong crease).
    expect(Math.abs((await num('cp-info-measured')) - (percent / 100) * fileAngle)).toBeLessThan(0.5);
    // Stiffness: kFold × the hinge's rest length in model units (the 1 × 1 sheet is scale 1, so L0 = 1).
    const kFold = await t.page.evaluate(() => window.origami!.setParams({}).then((p) => p.kFold));
    expect(await num('cp-info-stiffness')).toBeCloseTo(kFold * 1, 9);
    await h.screenshot(t.page, 'cp-view-info');

    // The same crease clicked in 3D (after closing the box) opens it again.
    await box.getByRole('button', { name: 'close crease info' }).click();
    expect(await box.count()).toBe(0);
    const [a, b] = VALLEY.fold.edges_vertices[e];
    const [sa, sb] = await screenPoints(t.page, [a, b]);
    const third: [number, number] = [sa[0] + (sb[0] - sa[0]) / 3, sa[1] + (sb[1] - sa[1]) / 3];
    await t.page.mouse.move(third[0] + 2, third[1]);
    await t.page.mouse.move(third[0], third[1]);
    await expect.poll(() => t.page.locator('[data-testid="cp-highlight-edge"]').getAttribute('data-edge')).toBe(String(e));
    await t.page.mouse.click(third[0], third[1]);
    await expect.poll(() => box.getAttribute('data-edge')).toBe(String(e));

    // The panel's checkbox closes the view, and the canvas takes the whole window again.
    await t.page.locator('#leva__root input[id="crease pattern.cpView"]').evaluate((el) => (el as HTMLInputElement).click());
    await expect.poll(() => t.page.locator('[data-testid="cp-view"]').count()).toBe(0);
    await expect.poll(async () => (await t.page.locator('canvas').first().boundingBox())!.width).toBeCloseTo(1280, 0);
    expect(t.errors).toEqual([]);
  });
});
