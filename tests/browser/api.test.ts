// window.origami against the production build: frames and vertex order, bad files, pins, and the
// postMessage bridge from a parent page. One app page plus one parent page holding the app in an iframe.
import { describe, expect, test } from 'vitest';
import { useAppPage } from './appPage.ts';
import type { Harness, TestPage } from './harness.ts';
import { SQUARE } from './squareFold.ts';

let h: Harness;
let t: TestPage;

useAppPage((page, harness) => {
  t = page;
  h = harness;
});

describe('window.origami', () => {
  test('load() keeps FOLD vertex order and pattern units; worldMatrix maps the pattern into the x–z plane', async () => {
    const r = await t.page.evaluate(async (text) => {
      const o = window.origami!;
      const summary = await o.load(text);
      return { summary, pos: await o.positions(), m: await o.worldMatrix() };
    }, JSON.stringify(SQUARE));
    expect(r.summary.nodes).toBe(5);
    expect(r.summary.faces).toBe(4);
    // Rest positions come back as the file's coordinates, vertex by vertex. The GPU solver keeps internal
    // coordinates (|x| ≤ 0.5) in float32: rounding 2^-25 ≈ 3e-8, times the scale 4 → 1.2e-7; bound 1e-6.
    r.pos.forEach((p, i) => {
      expect(Math.abs(p[0] - SQUARE.vertices_coords[i][0])).toBeLessThan(1e-6);
      expect(Math.abs(p[1] - SQUARE.vertices_coords[i][1])).toBeLessThan(1e-6);
      expect(Math.abs(p[2])).toBeLessThan(1e-6);
    });
    // Column-major pattern→world: pattern z (the sheet normal) must map to world +y, pattern x–y into x–z.
    const apply = (v: number[]) => [0, 1, 2].map((row) => r.m[row] * v[0] + r.m[4 + row] * v[1] + r.m[8 + row] * v[2] + r.m[12 + row]);
    const c = apply([12, 22, 0]);
    const up = apply([12, 22, 1]).map((x, k) => x - c[k]);
    expect(Math.abs(up[0]) + Math.abs(up[2])).toBeLessThan(1e-12);
    expect(up[1]).toBeGreaterThan(0);
    for (const v of SQUARE.vertices_coords) expect(Math.abs(apply([v[0], v[1], 0])[1] - c[1])).toBeLessThan(1e-12);
    // Hand-sized: the 4-unit square spans 0.3–0.5 m in the world.
    const span = apply([14, 20, 0])[0] - apply([10, 20, 0])[0];
    expect(span).toBeGreaterThan(0.3);
    expect(span).toBeLessThan(0.5);
  });

  test('a broken file rejects with a readable error, shows it, and the previous model stays', async () => {
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      const before = (await o.positions()).length;
      const attempt = async (text: string) => {
        try {
          await o.load(text);
          return 'resolved';
        } catch (e) {
          return (e as Error).message;
        }
      };
      const truncated = await attempt('{"vertices_coords": [[0, 0], [1, 0]');
      const badIndex = await attempt(
        JSON.stringify({ vertices_coords: [[0, 0], [1, 0], [0, 1]], edges_vertices: [[0, 1], [1, 7]], faces_vertices: [[0, 1, 2]] }),
      );
      await new Promise((res) => setTimeout(res, 100));
      const banner = document.querySelector('[data-testid="error-banner"]')?.textContent ?? '';
      return { before, after: (await o.positions()).length, truncated, badIndex, banner, stats: await o.stats() };
    });
    expect(r.before).toBe(5);
    expect(r.after).toBe(5);
    expect(r.truncated).not.toBe('resolved');
    expect(r.truncated).toMatch(/json/i);
    expect(r.badIndex).not.toBe('resolved');
    // The message must point at the offending field and element, not just say "error".
    expect(r.badIndex).toMatch(/edges_vertices\[1\]/);
    expect(r.badIndex).toMatch(/7/);
    expect(r.stats.lastError).toBe(r.badIndex);
    expect(r.banner).toContain(r.badIndex);
    expect(r.stats.nodes).toBe(5);
  });

  test('pin() holds a vertex at its target while the sheet folds; unpin() releases it', async () => {
    const target: [number, number, number] = [10.5, 20.25, 0.8];
    const r = await t.page.evaluate(async (tg) => {
      const o = window.origami!;
      await o.reset();
      await o.setFoldPercent(80);
      await o.pin(0, tg);
      await o.step(1500);
      const pinned = await o.positions();
      const released = await o.unpin(0);
      await o.step(200);
      const free = await o.positions();
      const bad = await o.pin(99, [0, 0, 0]).then(() => 'resolved', (e: Error) => e.message);
      return { pinned, free, released, bad };
    }, target);
    // Pinned means exactly at the target: the solver writes the position itself; float32 (GPU) rounding of
    // a coordinate ~20 is 2^-23·20 ≈ 2.4e-6, and the pattern↔internal conversion adds a few ulps, so 1e-5.
    for (let k = 0; k < 3; k++) expect(Math.abs(r.pinned[0][k] - target[k])).toBeLessThan(1e-5);
    // The rest of the sheet moved (it folds), so the pin is not just a frozen solver.
    expect(Math.max(...r.pinned.map((p) => Math.abs(p[2])))).toBeGreaterThan(0.8 + 0.05);
    expect(r.released).toBe(true);
    expect(r.free.every((p) => p.every(Number.isFinite))).toBe(true);
    expect(r.bad).toMatch(/vertex/);
  });

  test('a file dropped on the window loads through the importer (SVG: square with a crossing M and V)', async () => {
    // Two crossing diagonals: the importer must split them at the centre, so 5 vertices and 4 triangles.
    const svg =
      '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">' +
      '<rect x="0" y="0" width="100" height="100" fill="none" stroke="#000"/>' +
      '<line x1="0" y1="0" x2="100" y2="100" stroke="#f00"/>' +
      '<line x1="100" y1="0" x2="0" y2="100" stroke="#00f"/></svg>';
    const r = await t.page.evaluate(async (text) => {
      const dt = new DataTransfer();
      dt.items.add(new File([text], 'dropped.svg', { type: 'image/svg+xml' }));
      window.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, cancelable: true }));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, cancelable: true }));
      const o = window.origami!;
      const t0 = performance.now();
      while ((await o.stats()).pattern !== 'dropped.svg' && performance.now() - t0 < 10_000) {
        await new Promise((res) => setTimeout(res, 50));
      }
      return o.stats();
    }, svg);
    expect(r.pattern).toBe('dropped.svg');
    expect(r.nodes).toBe(5);
    expect(r.faces).toBe(4);
  });

  test('a blow-up is never shown: the GPU solver rolls back, positions stay finite and the user is told', async () => {
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.setSolver('gpu');
      await o.reset();
      await o.setParams({ dtFactor: 40 }); // 40× the stable step: explicit integration must diverge
      await o.setFoldPercent(100);
      await o.step(400);
      // Health flags come back asynchronously over later frames.
      const t0 = performance.now();
      const told = async () => /unstable/.test((await o.stats()).lastError ?? '');
      while (!(await told()) && performance.now() - t0 < 20_000) await new Promise((res) => setTimeout(res, 50));
      const stats = await o.stats();
      const pos = await o.positions();
      await o.setParams({ dtFactor: 1 });
      return { stats, finite: pos.every((p) => p.every(Number.isFinite)) };
    });
    expect(r.stats.lastError).toMatch(/unstable/);
    expect((r.stats.health as { recoveries: number }).recoveries).toBeGreaterThan(0);
    expect(r.finite).toBe(true);
  });

  test('postMessage from a parent page reaches the API in an iframe (opened with ?pattern=) and gets replies; reads are refused to it', async () => {
    const parent = await h.browser.newPage();
    try {
      await parent.setContent(`<iframe id="app" src="${h.baseUrl}/index.html?pattern=square-base&solver=gpu" width="400" height="300"></iframe>`);
      const r = await parent.evaluate(async () => {
        const frame = document.getElementById('app') as HTMLIFrameElement;
        let next = 1;
        // Each call fails after `ms` instead of hanging the test.
        const call = (method: string, args: unknown[] = [], ms = 30_000) =>
          new Promise<{ id: number; result?: unknown; error?: string }>((resolve, reject) => {
            const id = next++;
            const timer = setTimeout(() => {
              window.removeEventListener('message', onMsg);
              reject(new Error(`no reply to ${method} within ${ms} ms`));
            }, ms);
            const onMsg = (ev: MessageEvent) => {
              if (ev.data && ev.data.id === id) {
                clearTimeout(timer);
                window.removeEventListener('message', onMsg);
                resolve(ev.data);
              }
            };
            window.addEventListener('message', onMsg);
            frame.contentWindow!.postMessage({ id, method, args }, '*');
          });
        // The frame is cross-origin (its load state is not ours to read): ask until its API answers.
        for (let i = 0; ; i++) {
          try {
            await call('ready', [], 250);
            break;
          } catch (e) {
            if (i > 200) throw e;
          }
        }
        await call('ready');
        const fold = await call('setFoldPercent', [42]);
        const stats = await call('stats');
        const unknown = await call('explode');
        const bad = await call('setFoldPercent', ['x']);
        return { fold, stats, unknown, bad };
      });
      expect(r.fold.error).toBeUndefined();
      // This parent (about:blank) has an opaque origin: reads answer only allowed origins (embedPolicy.test.ts).
      expect(r.stats.error).toMatch(/^stats: refused for origin null:/);
      // Read from the app side instead: Playwright evaluates in the frame.
      const frame = parent.frames().find((f) => f.url().startsWith(`${h.baseUrl}/index.html`))!;
      const stats = await frame.evaluate(() => window.origami!.stats());
      expect(stats.nodes).toBeGreaterThan(3);
      // ?pattern=<id> picked the example (the default is the Miura-ori).
      expect(stats.pattern).toBe('square-base.fold');
      expect(stats.foldPercent).toBe(42);
      expect(r.unknown.error).toMatch(/unknown method "explode"/);
      expect(r.bad.error).toMatch(/setFoldPercent: expected a number/);
    } finally {
      await parent.close();
    }
    expect(t.errors).toEqual([]);
  });
});
