// Self-contact in the app: window.origami.setContact turns it on (a GPU choice keeps the GPU, which has it too:
// tests/browser/gpuContact.test.ts), the bird base folded 0 → 100 % through the worker has no intersecting triangles, judged in
// node by the exact test on the positions the page returns; without contact it passes through itself. Bad settings
// reject by name, and the panel's 'contact' folder follows the API.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, test } from 'vitest';
import { importPattern } from '../../app/fold/import.ts';
import { compileModel } from '../../app/model/compile.ts';
import { intersectingPairs } from '../../app/model/selfIntersection.ts';
import { useAppPage } from './appPage.ts';
import type { TestPage } from './harness.ts';

const BIRD = readFileSync(join(import.meta.dirname, '../../patterns/library/bird-base.fold'), 'utf8');
// The same import and compile as the page: faces index the FOLD's vertices, the order positions() answers in.
const faces = compileModel(importPattern(BIRD, { format: 'fold' }).fold).faces;

let t: TestPage;
useAppPage((page) => (t = page));

/** Fold 10 %, 20 % … 100 %, 1000 steps each, paused; intersecting triangle pairs after each. */
async function ramp(): Promise<number[]> {
  const counts: number[] = [];
  await t.page.evaluate(async (text) => {
    const o = window.origami!;
    await o.pause();
    await o.load(text, 'fold');
    await o.setParams({ damping: 0.1 });
  }, BIRD);
  for (let k = 1; k <= 10; k++) {
    const p = await t.page.evaluate(async (percent) => {
      const o = window.origami!;
      await o.setFoldPercent(percent);
      await o.step(1000);
      return o.positions();
    }, 10 * k);
    counts.push(intersectingPairs(Float64Array.from(p.flat()), faces).length);
  }
  return counts;
}

describe('self-contact in the app', () => {
  test('on: the GPU choice keeps the GPU, and through the worker the bird base folds to 100 % without passing through itself', async () => {
    const s = await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.setSolver('gpu');
      const setting = await o.setContact({ enabled: true, thickness: 0.01 });
      const stats = await o.stats();
      await o.setSolver('cpu-worker');
      return { setting, stats };
    });
    expect(s.setting).toEqual({ enabled: true, thickness: 0.01 });
    expect(s.stats.solverChoice).toBe('gpu');
    expect(await ramp()).toEqual(Array(10).fill(0));
    const c = (await t.page.evaluate(() => window.origami!.stats())).contact;
    expect(c.enabled).toBe(true);
    expect(c.contacts).toBeGreaterThan(0);
    // The bird base is a unit square: pattern and internal units agree. Listed pairs are apart, never touching.
    expect(c.minGap).toBeGreaterThan(0);
  }, 240_000);

  test('off: the same ramp passes through itself (the judge sees it)', async () => {
    await t.page.evaluate(() => window.origami!.setContact({ enabled: false }));
    const counts = await ramp();
    expect(counts[9]).toBeGreaterThan(0);
    expect((await t.page.evaluate(() => window.origami!.stats())).contact).toEqual({ enabled: false, thickness: 0.01, contacts: null, minGap: null });
  }, 240_000);

  test('bad settings reject by name and change nothing; the panel follows the API', async () => {
    const errors = await t.page.evaluate(async () => {
      const o = window.origami!;
      const tryIt = (c: unknown) => o.setContact(c as never).then(() => 'resolved', (e: Error) => e.message);
      return [await tryIt({ thickness: 2 }), await tryIt({ enabled: 'yes' }), await tryIt({ depth: 1 }), await tryIt(null)];
    });
    expect(errors[0]).toMatch(/setContact: contact.thickness must be a fraction of the sheet in 0.0001 … 0.05, got 2/);
    expect(errors[1]).toMatch(/setContact: contact.enabled must be true or false, got "yes"/);
    expect(errors[2]).toMatch(/setContact: unknown key "depth"; known: enabled, thickness/);
    expect(errors[3]).toMatch(/setContact: expected an object/);
    expect((await t.page.evaluate(() => window.origami!.stats())).contact.thickness).toBe(0.01);
    await t.page.evaluate(() => window.origami!.setContact({ enabled: true, thickness: 0.02 }));
    await t.page.locator('#leva__root').getByText('contact', { exact: true }).click();
    await expect.poll(async () => Number(await t.page.locator('#leva__root input[id="contact.thickness"]').inputValue()), { timeout: 10_000 }).toBe(2);
    expect(await t.page.locator('#leva__root input[id="contact.contactOn"]').isChecked()).toBe(true);
  }, 120_000);
});
