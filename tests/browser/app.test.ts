import { afterAll, beforeAll, expect, test } from 'vitest';
import { startHarness, type Harness } from './harness';

let h: Harness;
beforeAll(async () => { h = await startHarness(); });
afterAll(async () => { await h?.close(); });

test('harness serves the build', async () => {
  const { page, errors } = await h.openPage('/index.html');
  expect(await page.title()).toBe('Origami XR');
  expect(errors).toEqual([]);
});
