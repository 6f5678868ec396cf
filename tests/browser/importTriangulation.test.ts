// The triangulation rule end to end, through the API (setImportSettings, faces()) and the panel's import folder:
// one quad whose rules disagree. Its shorter diagonal is 1–3 (√17 against √18), which the original's rule takes;
// 0–2 gives the larger smallest angle (18.4° against 14.0°), which the default (conditioned) rule takes.
import { expect, test } from 'vitest';
import { useAppPage } from './appPage.ts';
import type { TestPage } from './harness.ts';

let t: TestPage;
useAppPage((page) => {
  t = page;
});

const QUAD = JSON.stringify({
  file_spec: 1.2,
  vertices_coords: [[0, 0], [3, 0], [3, 3], [-1, 1]],
  edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0]],
  edges_assignment: ['B', 'B', 'B', 'B'],
});

/** The diagonal the two triangles share, as "a–b" (a < b); throws unless the pattern is two triangles. */
async function diagonal(): Promise<string> {
  const faces = await t.page.evaluate(() => window.origami!.faces());
  if (faces.length !== 2) throw new Error(`expected two triangles, got ${JSON.stringify(faces)}`);
  return faces[0].filter((v) => faces[1].includes(v)).sort((a, b) => a - b).join('–');
}
const load = () => t.page.evaluate((text) => window.origami!.load(text, 'fold', { filename: 'quad.fold' }), QUAD);

test("setImportSettings: 'original' splits the quad along its shorter diagonal, the default along 0–2", async () => {
  await load();
  expect(await diagonal()).toBe('0–2');
  const set = (s: object) => t.page.evaluate((x) => window.origami!.setImportSettings(x), s);
  expect((await set({ triangulation: 'original' })).triangulation).toBe('original');
  expect(await diagonal()).toBe('1–3'); // the pattern shown is imported again
  await load();
  expect(await diagonal()).toBe('1–3'); // and later loads keep the setting
  // Bad settings reject naming what is wrong, and change nothing.
  const fails = (s: object) => t.page.evaluate((x) => window.origami!.setImportSettings(x).then(() => 'resolved', (e: Error) => e.message), s);
  expect(await fails({ triangulation: 'delaunay' })).toBe('setImportSettings: triangulation must be one of conditioned, original, got "delaunay"');
  expect(await fails({ vertTol: 3 })).toBe('setImportSettings: unknown key "vertTol"; known: epsilon, curveTolerance, triangulation');
  expect(await fails({ epsilon: -1 })).toMatch(/^setImportSettings: merge tolerance must be a finite number ≥ 0/);
  expect(await diagonal()).toBe('1–3');
  // null: back to the default rule.
  expect((await set({ triangulation: null })).triangulation).toBeUndefined();
  expect(await diagonal()).toBe('0–2');
  expect(t.errors).toEqual([]);
});

test("the panel's import → triangulation menu: 'original' re-imports the quad along 1–3, and back", async () => {
  await load();
  expect(await diagonal()).toBe('0–2');
  const panel = t.page.locator('#leva__root');
  await panel.getByText('import', { exact: true }).click();
  const menu = panel.locator('select[id="import.triangulation"]');
  await menu.selectOption('original');
  await expect.poll(diagonal).toBe('1–3');
  await load(); // a pattern loaded after picking it is split the same way
  expect(await diagonal()).toBe('1–3');
  expect((await t.page.evaluate(() => window.origami!.stats())).faces).toBe(2);
  await menu.selectOption('conditioned');
  await expect.poll(diagonal).toBe('0–2');
  expect(t.errors).toEqual([]);
});
