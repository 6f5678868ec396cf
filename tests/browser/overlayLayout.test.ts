// The strain legend stays visible beside the leva panel: at 800×600 and 1920×1080, with every panel folder open
// (the panel then fills the right side's full height), its box lies inside the viewport and meets neither the
// panel's nor, while an error shows, the error banner's.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { startHarness, type Harness, type TestPage } from './harness.ts';

let h: Harness;
let t: TestPage;

type Box = { x: number; y: number; width: number; height: number };

const FOLDERS = ['solver', 'material', 'lines', 'export'];

function intersects(a: Box, b: Box): boolean {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

async function box(selector: string): Promise<Box> {
  const b = await t.page.locator(selector).first().boundingBox();
  if (!b) throw new Error(`${selector}: not laid out`);
  return b;
}

beforeAll(async () => {
  h = await startHarness();
  t = await h.openPage('/index.html?solver=gpu');
  await t.page.evaluate(() => window.origami!.ready());
  await t.page.evaluate(() => window.origami!.setStrain(true));
  for (const name of FOLDERS) await t.page.locator('#leva__root').getByText(name, { exact: true }).first().click();
});
afterAll(async () => {
  await h?.close();
});

describe('strain legend placement', () => {
  for (const vp of [{ width: 800, height: 600 }, { width: 1920, height: 1080 }]) {
    test(`${vp.width}×${vp.height}, panel open: the legend is inside the viewport and clear of the panel and the error banner`, async () => {
      await t.page.setViewportSize(vp);
      const legendSel = '[data-testid="strain-legend"]';
      await expect.poll(() => t.page.locator(legendSel).isVisible()).toBe(true);
      const panel = await box('#leva__root > *');
      // The hard case: the open panel spans (nearly) the whole height, so any bottom-right legend would sit under it.
      expect(panel.height).toBeGreaterThan(vp.height - 100);
      const legend = await box(legendSel);
      expect(intersects(legend, panel), JSON.stringify({ legend, panel })).toBe(false);
      expect(legend.x).toBeGreaterThanOrEqual(0);
      expect(legend.y).toBeGreaterThanOrEqual(0);
      expect(legend.x + legend.width).toBeLessThanOrEqual(vp.width);
      expect(legend.y + legend.height).toBeLessThanOrEqual(vp.height);

      // A bad load shows the banner (bottom left as well): it stacks above the legend instead of over it.
      const rejected = await t.page.evaluate(() => window.origami!.load('{ not json').then(() => false, () => true));
      expect(rejected).toBe(true);
      const banner = await box('[data-testid="error-banner"]');
      expect(intersects(legend, banner), JSON.stringify({ legend, banner })).toBe(false);
      await t.page.locator('[data-testid="error-banner"] button[aria-label="Dismiss"]').click();
    });
  }
});
