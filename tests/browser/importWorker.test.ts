// Imports run in a Web Worker (app/worker/import.worker.ts): a 12 MB pattern imports while the page keeps drawing,
// with progress on screen and a Cancel that keeps the pattern shown; text over the size limit is refused with a
// message that says how past it, and the panel asks before a large file starts.
import { describe, expect, test } from 'vitest';
import { useAppPage } from './appPage.ts';
import type { TestPage } from './harness.ts';

let t: TestPage;
useAppPage((page) => (t = page));

/** An n × n grid of square faces (FOLD, faces given), the middle row a valley: (n+1)² vertices. */
function gridFold(n: number): string {
  const v: number[][] = [];
  const ev: number[][] = [];
  const ea: string[] = [];
  const fv: number[][] = [];
  const id = (i: number, j: number) => j * (n + 1) + i;
  for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) v.push([i / n, j / n]);
  for (let j = 0; j <= n; j++) for (let i = 0; i < n; i++) {
    ev.push([id(i, j), id(i + 1, j)]);
    ea.push(j === 0 || j === n ? 'B' : j === n / 2 ? 'V' : 'F');
  }
  for (let j = 0; j < n; j++) for (let i = 0; i <= n; i++) {
    ev.push([id(i, j), id(i, j + 1)]);
    ea.push(i === 0 || i === n ? 'B' : 'F');
  }
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) fv.push([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
  return JSON.stringify({ file_spec: 1.1, vertices_coords: v, edges_vertices: ev, edges_assignment: ea, faces_vertices: fv });
}

const BIG = gridFold(400);

/** The pattern shown and its node count. */
const shown = () => t.page.evaluate(async () => {
  const s = await window.origami!.stats();
  return { pattern: s.pattern, nodes: s.nodes };
});

/** Starts loading BIG in the page (not awaited there) and records rAF intervals until it settles. */
async function startBigLoad(): Promise<void> {
  await t.page.evaluate((text) => {
    const w = window as unknown as { bigLoad: Promise<unknown>; intervals: number[] };
    w.intervals = [];
    let last = performance.now();
    let done = false;
    const tick = (now: number) => {
      w.intervals.push(now - last);
      last = now;
      if (!done) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
    w.bigLoad = window.origami!.load(text, 'fold').then(
      (s) => ({ ok: true, nodes: s.nodes }),
      (e: Error) => ({ ok: false, message: e.message }),
    ).finally(() => (done = true));
  }, BIG);
}

const bigLoadResult = () => t.page.evaluate(() => (window as unknown as { bigLoad: Promise<{ ok: boolean; nodes?: number; message?: string }> }).bigLoad);

describe('import in a worker', () => {
  test('text over the size limit is refused, names the way past it, and the pattern shown stays', async () => {
    const before = await shown();
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      const junk = 'x'.repeat(33 * 1024 * 1024);
      const refused = await o.load(junk).then(() => 'loaded', (e: Error) => e.message);
      // Past the limit the text is imported: this one is no pattern at all, so the importer says so instead.
      const allowed = await o.load(junk, undefined, { allowLarge: true }).then(() => 'loaded', (e: Error) => e.message);
      return { refused, allowed };
    });
    expect(r.refused).toMatch(/33\.0 MB is over the 32\.0 MB import limit/);
    expect(r.refused).toMatch(/allowLarge/);
    expect(r.allowed).not.toMatch(/import limit/);
    expect(r.allowed).not.toBe('loaded');
    expect(await shown()).toEqual(before);
    await t.page.evaluate(() => document.querySelector<HTMLButtonElement>('[data-testid=error-banner] button')?.click());
  });

  test('a dropped file over the limit waits for "Import anyway"', async () => {
    await t.page.evaluate(() => {
      const dt = new DataTransfer();
      dt.items.add(new File(['y'.repeat(33 * 1024 * 1024)], 'huge.fold'));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, cancelable: true }));
    });
    const ask = t.page.locator('[data-testid=import-large]');
    await expect.poll(() => ask.textContent(), { timeout: 20_000, message: 'waiting for the large-file question' }).toMatch(/huge\.fold is 33\.0 MB, over the 32\.0 MB limit/);
    await ask.getByRole('button', { name: 'Import anyway' }).click();
    // Imported past the limit: the importer's own complaint about the text reaches the banner.
    const banner = t.page.locator('[data-testid=error-banner]');
    await expect.poll(() => banner.textContent(), { timeout: 60_000, message: 'waiting for the import error on the banner' }).toMatch(/huge\.fold/);
    expect(await banner.textContent()).not.toMatch(/import limit/);
    await banner.getByRole('button', { name: 'Dismiss' }).click();
  });

  test('Cancel ends a running import; the pattern shown stays and the banner stays clear', async () => {
    const before = await shown();
    await startBigLoad();
    const progress = t.page.locator('[data-testid=import-progress]');
    await expect.poll(() => progress.textContent(), { timeout: 30_000, message: 'waiting for the import progress' }).toMatch(/Importing pattern\.fold/);
    await progress.getByRole('button', { name: 'Cancel' }).click();
    const r = await bigLoadResult();
    expect(r).toEqual({ ok: false, message: 'pattern.fold: import cancelled' });
    expect(await shown()).toEqual(before);
    expect(await t.page.evaluate(async () => (await window.origami!.stats()).lastError)).toBeNull();
    await expect.poll(() => progress.count(), { message: 'waiting for the progress box to go' }).toBe(0);
  });

  test('a 12 MB pattern imports while the page keeps drawing, with its progress shown', async () => {
    await startBigLoad();
    const progress = t.page.locator('[data-testid=import-progress]');
    const seen = await expect.poll(() => progress.textContent(), { timeout: 30_000, message: 'waiting for the import progress' });
    await seen.toMatch(/Importing pattern\.fold: (reading|cleaning and triangulating|building the model) \(\d+ %\)/);
    const r = await bigLoadResult();
    expect(r).toEqual({ ok: true, nodes: 401 * 401 });
    const intervals = await t.page.evaluate(() => (window as unknown as { intervals: number[] }).intervals);
    const long = intervals.filter((ms) => ms > 100).length;
    console.log(`[importWorker] 12 MB grid: ${intervals.length} frames during the import, ${long} over 100 ms, longest ${Math.max(...intervals).toFixed(0)} ms`);
    // The import takes seconds (node: ~5 s for this file): the page drew all along. The last frames build the
    // meshes and solver textures of 160,801 nodes on this thread, which may take a few long ones; nothing else may.
    expect(intervals.length).toBeGreaterThan(30);
    expect(long / intervals.length).toBeLessThan(0.1);
    // Back to a small pattern, so what follows this file's page is not a 320,000-triangle sheet.
    await t.page.evaluate(() => window.origami!.loadExample('miura-ori'));
    expect(t.errors).toEqual([]);
  });
});
