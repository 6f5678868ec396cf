// The panel's material rows show every value the API accepts unchanged (one range: app/model/paramSpec.ts), the API
// rejects values outside it, the import settings re-import the pattern shown, and the size row reads the pattern.
import { describe, expect, test } from 'vitest';
import { PARAM_SPECS } from '../../app/model/paramSpec.ts';
import { GAP_FOLD } from '../fixtures/gapFold.ts';
import { useAppPage } from './appPage.ts';
import type { TestPage } from './harness.ts';

let t: TestPage;
useAppPage((page) => {
  t = page;
});

const panel = () => t.page.locator('#leva__root');
const stats = () => t.page.evaluate(() => window.origami!.stats());

async function openFolder(name: string) {
  await panel().getByText(name, { exact: true }).click();
}

describe('material', () => {
  test('setParams at both ends of each range shows the same value in the panel', async () => {
    await openFolder('material');
    for (const p of PARAM_SPECS) {
      const input = panel().locator(`input[id="material.${p.key}"]`);
      for (const v of [p.min, p.max]) {
        const out = await t.page.evaluate(([k, x]) => window.origami!.setParams({ [k]: x }), [p.key, v] as const);
        expect(out[p.key]).toBe(v);
        await expect.poll(async () => Number(await input.inputValue())).toBe(v);
      }
    }
    // Finer than leva's own 2 decimals: the Kresling tower's soft creases (kFold 0.001) show as they are.
    await t.page.evaluate(() => window.origami!.setParams({ kFold: 0.001 }));
    await expect.poll(() => panel().locator('input[id="material.kFold"]').inputValue()).toBe('0.001');
    // Labels in words, each material one with its unit (force F, length R: app/model/paramSpec.ts).
    expect(await panel().innerText()).toMatch(/axial stiffness \(EA\) \[F\][\s\S]*fold stiffness \[F\/rad\][\s\S]*face stiffness \[F·R\/rad\][\s\S]*damping ratio ζ[\s\S]*time step \(× stable dt\)/);
  });

  test('an out-of-range setParams rejects naming the parameter and range, and the panel keeps its value', async () => {
    await t.page.evaluate(() => window.origami!.setParams({ EA: 500, damping: 0 }));
    const ea = panel().locator('input[id="material.EA"]');
    await expect.poll(async () => Number(await ea.inputValue())).toBe(500);
    expect(Number(await panel().locator('input[id="material.damping"]').inputValue())).toBe(0);
    const err = await t.page.evaluate(() => window.origami!.setParams({ EA: 2e6 }).then(() => 'resolved', (e: Error) => e.message));
    expect(err).toBe('setParams: EA (axial stiffness (EA)) must be a number in 0.1 … 1000000, got 2000000');
    expect((await t.page.evaluate(() => window.origami!.setParams({}))).EA).toBe(500);
    expect(Number(await ea.inputValue())).toBe(500);
  });
});

describe('pattern', () => {
  test('the size row gives the pattern size in its unit and its counts', async () => {
    const fold = JSON.stringify({
      frame_unit: 'mm',
      vertices_coords: [[-50, 20], [150, 20], [150, 120], [-50, 120], [50, 20], [50, 120]],
      edges_vertices: [[0, 4], [4, 1], [1, 2], [2, 5], [5, 3], [3, 0], [4, 5]],
      edges_assignment: ['B', 'B', 'B', 'B', 'B', 'B', 'M'],
    });
    await t.page.evaluate((text) => window.origami!.load(text, 'fold'), fold);
    await expect.poll(() => panel().innerText()).toContain('200 × 100 mm · 6 vertices · 1 crease');
  });

  test('a larger merge tolerance merges the two vertices 0.2 apart that a smaller one keeps', async () => {
    await t.page.evaluate((text) => window.origami!.load(text, 'fold', { filename: 'gap.fold' }), GAP_FOLD);
    expect((await stats()).nodes).toBe(6);
    await openFolder('import');
    const merge = panel().locator('input[id="import.mergeTolerance"]');
    const setMerge = async (text: string) => {
      await merge.fill(text);
      await merge.press('Enter');
    };
    await setMerge('0.3');
    await expect.poll(async () => (await stats()).nodes).toBe(5);
    expect((await stats()).pattern).toBe('gap.fold');
    await setMerge('0.1');
    await expect.poll(async () => (await stats()).nodes).toBe(6);
    await setMerge('0.3');
    await expect.poll(async () => (await stats()).nodes).toBe(5);
    await setMerge('auto');
    await expect.poll(async () => (await stats()).nodes).toBe(6);
    // A bad entry is named on the banner and changes nothing.
    await setMerge('-2');
    const banner = t.page.getByTestId('error-banner');
    await expect.poll(() => banner.isVisible()).toBe(true);
    expect(await banner.innerText()).toMatch(/merge tolerance must be "auto" or a distance ≥ 0/);
    expect((await stats()).nodes).toBe(6);
    await banner.getByRole('button', { name: 'Dismiss' }).click();
  });

  test('a finer curve tolerance flattens an SVG circle into more segments', async () => {
    // Radius 100, diagonal 200√2: within t of the diagonal a circle needs n ≥ π / acos(1 − t·200√2/100) chords.
    const circle = '<svg xmlns="http://www.w3.org/2000/svg"><circle cx="0" cy="0" r="100" stroke="#000" fill="none"/></svg>';
    const minChords = (percent: number) => Math.PI / Math.acos(1 - ((percent / 100) * 200 * Math.SQRT2) / 100);
    // Merge tolerance 0: the SVG default (~1 px here) would merge back the detail of chords flatter than that.
    const merge = panel().locator('input[id="import.mergeTolerance"]');
    await merge.fill('0');
    await merge.press('Enter');
    await t.page.evaluate((text) => window.origami!.load(text, 'svg', { filename: 'circle.svg' }), circle);
    const curve = panel().locator('input[id="import.curveTolerance"]');
    const nodesAt = async (percent: number) => {
      const before = (await stats()).nodes;
      await curve.fill(String(percent));
      await curve.press('Enter');
      await expect.poll(async () => (await stats()).nodes).not.toBe(before);
      return (await stats()).nodes;
    };
    const coarse = await nodesAt(1);
    const fine = await nodesAt(0.01);
    expect(coarse).toBeGreaterThanOrEqual(Math.floor(minChords(1)));
    expect(fine).toBeGreaterThanOrEqual(Math.floor(minChords(0.01)));
    expect(fine).toBeGreaterThan(coarse);
    expect(t.errors).toEqual([]);
  });
});
