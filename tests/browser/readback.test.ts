// With nothing asking for positions, an awake GPU page reads back only 1×1 texels: the health flag, the rest metric
// and the stats overlay's max strain (reductions on the GPU), counted by purpose by the solver's own counter
// (stats().gpuReadback, app/gpgpu/readback.ts). The page here is slow on purpose: its frames come further apart than
// undo's FOLD_SETTLE_MS, the main thread idle between them, as with a large model on a software rasterizer. A fold set
// every frame is one drag still moving, so undo must not record a step (and read the positions back) between frames.
import { afterAll, beforeAll, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { readFileSync } from 'node:fs';
import { startHarness, type Harness } from './harness.ts';

// undo's settle time, from its source (the module itself imports the app's shaders, which node cannot load).
const FOLD_SETTLE_MS = Number(/export const FOLD_SETTLE_MS = (\d+);/.exec(readFileSync(new URL('../../app/ui/undo.ts', import.meta.url), 'utf8'))?.[1]);

declare global {
  interface Window {
    /** > 0: every requestAnimationFrame callback runs at the next multiple of this many ms instead (SLOW_FRAMES). */
    __frameMs?: number;
    __stopDrag?: () => void;
  }
}

/**
 * Init script: while __frameMs is set, animation frames come on a timer, __frameMs apart (the app's, three's and the
 * test's callbacks alike). As with real frames, a callback asked for before a frame runs in it, in the order asked,
 * one asked for during a frame runs in the next, and one cancelled before it ran does not run.
 */
const SLOW_FRAMES = `(() => {
  const raf = window.requestAnimationFrame.bind(window), caf = window.cancelAnimationFrame.bind(window);
  const real = new Map();
  let queue = new Map(), current = null, timer = null, last = 0, next = 1;
  window.__frameMs = 0;
  const frame = () => {
    timer = null;
    last = performance.now();
    current = queue;
    queue = new Map();
    // A callback cancelled by one that ran before it in this frame does not run (Map iteration skips deleted keys).
    for (const [id, cb] of current) {
      current.delete(id);
      cb(last);
    }
    current = null;
  };
  window.requestAnimationFrame = (cb) => {
    const id = next++, F = window.__frameMs;
    if (!F) {
      real.set(id, raf((t) => { real.delete(id); cb(t); }));
      return id;
    }
    queue.set(id, cb);
    if (timer === null) timer = setTimeout(frame, Math.max(0, last + F - performance.now()));
    return id;
  };
  window.cancelAnimationFrame = (id) => {
    if (queue.delete(id) || (current !== null && current.delete(id))) return;
    const r = real.get(id);
    if (r !== undefined) { real.delete(id); caf(r); }
  };
})();`;

let h: Harness;
let page: Page;
let errors: string[] = [];

type Stats = Awaited<ReturnType<NonNullable<Window['origami']>['stats']>>;
const stats = (): Promise<Stats> => page.evaluate(() => window.origami!.stats());
const sleepMs = (ms: number) => new Promise((r) => setTimeout(r, ms));

beforeAll(async () => {
  h = await startHarness();
  const t = await h.openPage('/index.html?solver=gpu');
  page = t.page;
  errors = t.errors;
  await page.addInitScript({ content: SLOW_FRAMES });
  await page.reload({ waitUntil: 'load' });
  await page.evaluate(() => window.origami!.ready());
  await page.evaluate(() => window.origami!.loadExample('miura-ori'));
  // At rest first: the camera's one framing read after a load's first settle is behind us.
  for (const t0 = Date.now(); !(await stats()).asleep; await sleepMs(200)) {
    if (Date.now() - t0 > 60_000) throw new Error('miura-ori did not come to rest in 60 s');
  }
  await sleepMs(1000);
});
afterAll(async () => {
  await h?.close();
});

test('awake on a slow page, nothing asking: only 1×1 reads over 8 frames, 0 texels of positions', async () => {
  expect(FOLD_SETTLE_MS).toBeGreaterThan(0);
  // Frames every FOLD_SETTLE_MS + 100 ms, and a new fold percent in each (a drag).
  await page.evaluate((ms) => {
    window.__frameMs = ms;
    let on = true, k = 0;
    const tick = () => {
      if (!on) return;
      void window.origami!.setFoldPercent(45 + (k++ % 11));
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
    window.__stopDrag = () => { on = false; window.__frameMs = 0; };
  }, FOLD_SETTLE_MS + 100);
  const a = await stats();
  let b = a;
  // 8 frames: before the fix, each one ended in an undo step's full positions read.
  for (const t0 = Date.now(); b.frames - a.frames < 8; b = await stats()) {
    if (Date.now() - t0 > 90_000) throw new Error(`only ${b.frames - a.frames} frames in 90 s`);
    await sleepMs(200);
  }
  await page.evaluate(() => window.__stopDrag!());
  const ra = a.gpuReadback!, rb = b.gpuReadback!;
  const by = Object.fromEntries(Object.keys(rb.byPurpose).map((k) => {
    const key = k as keyof typeof rb.byPurpose;
    return [k, rb.byPurpose[key] - ra.byPurpose[key]];
  }));
  expect(b.asleep).toBe(false);
  expect(b.history.index).toBe(a.history.index); // no undo step in the middle of the drag
  expect(b.stepsTotal).toBeGreaterThan(a.stepsTotal);
  expect({ ...by, health: 0, rest: 0, figures: 0 }).toEqual({ health: 0, rest: 0, figures: 0, positions: 0, creases: 0, strain: 0, fence: 0, fire: 0, contact: 0, finish: 0 });
  // One texel a read: no read of more than 1×1 under any purpose.
  expect(rb.texels - ra.texels).toBe(rb.reads - ra.reads);
  expect(rb.texels - ra.texels).toBe(by.health + by.rest + by.figures);

  // The drag ends: one undo step, and its read is the only positions read since (the step was asked for).
  for (const t0 = Date.now(); (await stats()).history.index === a.history.index; await sleepMs(100)) {
    if (Date.now() - t0 > 30_000) throw new Error('no undo step recorded after the drag ended');
  }
  await sleepMs(FOLD_SETTLE_MS + 600);
  const end = await stats();
  expect(end.history.index).toBe(a.history.index + 1);
  expect(end.gpuReadback!.byPurpose.positions - rb.byPurpose.positions).toBe(121); // miura-ori: 121 nodes, 11×11
  expect(errors).toEqual([]);
}, 180_000);
