// The example picker and the credit line: the loaded example's designer shows in the UI, the picker shows every
// example by category with a thumbnail that renders, and picking one loads it and credits its designer.
import { describe, expect, test } from 'vitest';
import { CATEGORIES, EXAMPLES } from '../../patterns/index.ts';
import { useAppPage } from './appPage.ts';
import type { Harness, TestPage } from './harness.ts';

let t: TestPage;
let h: Harness;

useAppPage((page, harness) => {
  t = page;
  h = harness;
});

describe('example picker', () => {
  test('the loaded example is credited: "Design: <designer>" is visible, the full credit in its tooltip', async () => {
    await t.page.evaluate(() => window.origami!.loadExample('os-lang-cardinal'));
    const credit = t.page.locator('[data-testid="example-credit"]');
    await expect.poll(() => credit.textContent()).toContain('Design: Robert J. Lang');
    expect(await credit.isVisible()).toBe(true);
    expect(await credit.getAttribute('title')).toMatch(/TreeMaker[\s\S]*Origami Simulator[\s\S]*MIT/);
    await h.screenshot(t.page, 'example-credit');
    // Not under the panel, nor under the strain legend when that shows.
    const panel = (await t.page.locator('#leva__root > div').first().boundingBox())!;
    const box = (await credit.boundingBox())!;
    expect(box.x + box.width).toBeLessThan(panel.x);
    await t.page.evaluate(() => window.origami!.setStrain(true));
    await expect.poll(() => t.page.locator('[data-testid="strain-legend"]').isVisible()).toBe(true);
    const legend = (await t.page.locator('[data-testid="strain-legend"]').boundingBox())!;
    const lifted = (await credit.boundingBox())!;
    expect(lifted.y + lifted.height).toBeLessThanOrEqual(legend.y);
    await t.page.evaluate(() => window.origami!.setStrain(false));
    expect(t.errors).toEqual([]);
  });

  test('the picker lists every example under its category, and every thumbnail renders', async () => {
    await t.page.locator('#leva__root').getByText('browse examples…', { exact: true }).click();
    const picker = t.page.locator('[data-testid="example-picker"]');
    await expect.poll(() => picker.isVisible()).toBe(true);
    const sections = await picker.locator('section[data-category]').evaluateAll((els) => els.map((e) => e.getAttribute('data-category')));
    expect(sections).toEqual(CATEGORIES.filter((c) => EXAMPLES.some((e) => e.category === c)));
    expect(await picker.locator('button[data-example]').count()).toBe(EXAMPLES.length);
    await h.screenshot(t.page, 'example-picker');
    // The category chips jump to their section.
    await picker.getByRole('button', { name: /^Curved creases/ }).click();
    await expect.poll(() => picker.locator('section[data-category="Curved creases"]').evaluate((el) => Math.abs(el.getBoundingClientRect().top - el.parentElement!.getBoundingClientRect().top) < 1)).toBe(true);
    // Lazy images: scroll each into view, then every one has decoded to a picture.
    const sizes = await picker.locator('img').evaluateAll(async (imgs) => {
      const out: { alt: string; w: number }[] = [];
      for (const img of imgs as HTMLImageElement[]) {
        img.loading = 'eager';
        await img.decode().catch(() => undefined);
        out.push({ alt: img.alt, w: img.naturalWidth });
      }
      return out;
    });
    expect(sizes).toHaveLength(EXAMPLES.length);
    for (const s of sizes) expect(s.w, s.alt).toBeGreaterThan(0);
    await h.screenshot(t.page, 'example-picker-curved');
    // Each card's tooltip carries the credit, source and licence.
    const tip = await picker.locator('button[data-example="os-whirlpool"]').getAttribute('title');
    expect(tip).toMatch(/Tomoko Fuse[\s\S]*Sara Adams[\s\S]*Source: Origami Simulator[\s\S]*Licence: MIT/);
    expect(t.errors).toEqual([]);
  });

  test('the filter narrows the list; a click loads that example, closes the picker and credits it', async () => {
    const picker = t.page.locator('[data-testid="example-picker"]');
    await picker.getByLabel('filter examples').fill('konjevod');
    expect(await picker.locator('button[data-example]').count()).toBe(EXAMPLES.filter((e) => e.designer === 'Goran Konjevod').length);
    await picker.locator('button[data-example="os-box-pleat-pyramid"]').click();
    await expect.poll(async () => (await t.page.evaluate(() => window.origami!.stats())).pattern, { timeout: 20_000 }).toBe('BoxPleatPyramid.fold');
    expect(await picker.count()).toBe(0);
    await expect.poll(() => t.page.locator('[data-testid="example-credit"]').textContent()).toContain('Design: Goran Konjevod');
    const st = await t.page.evaluate(() => window.origami!.stats());
    expect(st.foldPercent).toBe(EXAMPLES.find((e) => e.id === 'os-box-pleat-pyramid')!.defaultFoldPercent);
    // A user's own file has no catalogue credit: the line goes.
    await t.page.evaluate(() => window.origami!.load('{"vertices_coords":[[0,0],[1,0],[1,1],[0,1]],"edges_vertices":[[0,1],[1,2],[2,3],[3,0]],"edges_assignment":["B","B","B","B"]}', 'fold'));
    await expect.poll(() => t.page.locator('[data-testid="example-credit"]').count()).toBe(0);
    expect(t.errors).toEqual([]);
  });
});
