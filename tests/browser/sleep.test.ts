// The solver sleeps when the model is at rest and wakes on any change (app/engine/sleep.ts), through the production
// build: a settled sheet costs no solver steps, no GPU passes and no frames; fold percent, pins, API step() and a
// solver switch wake it; camera orbit and resize draw frames without waking it. Also prints (does not assert) frames,
// steps and main-thread time per second asleep vs awake.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { CDPSession } from 'playwright-core';
import { startHarness, type Harness, type TestPage } from './harness.ts';

let h: Harness;
let t: TestPage;
let cdp: CDPSession;

type Stats = Awaited<ReturnType<NonNullable<Window['origami']>['stats']>>;
const stats = (): Promise<Stats> => t.page.evaluate(() => window.origami!.stats());

async function until(pred: (s: Stats) => boolean, what: string, timeoutMs = 60_000): Promise<Stats> {
  const t0 = Date.now();
  for (;;) {
    const s = await stats();
    if (pred(s)) return s;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}; stats: ${JSON.stringify({ ...s, warnings: undefined })}`);
    await new Promise((r) => setTimeout(r, 50));
  }
}
const sleepMs = (ms: number) => new Promise((r) => setTimeout(r, ms));

/** Main-thread task time of the page (CDP Performance metrics), seconds. */
async function taskSeconds(): Promise<number> {
  const { metrics } = (await cdp.send('Performance.getMetrics')) as { metrics: { name: string; value: number }[] };
  return metrics.find((m) => m.name === 'TaskDuration')?.value ?? NaN;
}

/** Frames, steps and main-thread ms over a window of `ms`, as seen from outside the page. */
async function measure(ms: number) {
  const a = await stats();
  const ta = await taskSeconds();
  const t0 = Date.now();
  await sleepMs(ms);
  const b = await stats();
  const tb = await taskSeconds();
  const sec = (Date.now() - t0) / 1000;
  const frames = (b.frames - a.frames) / sec;
  return {
    framesPerSecond: +frames.toFixed(1),
    stepsPerSecond: Math.round((b.stepsTotal - a.stepsTotal) / sec),
    solverPassesLastSecond: b.solverPassesLastSecond,
    mainThreadMsPerSecond: +(((tb - ta) * 1000) / sec).toFixed(1),
    msPerFrame: frames > 0 ? +((1000 / frames).toFixed(1)) : null,
    asleepAtEnd: b.asleep,
  };
}

beforeAll(async () => {
  h = await startHarness();
  t = await h.openPage('/index.html?solver=gpu');
  cdp = await t.page.context().newCDPSession(t.page);
  await cdp.send('Performance.enable');
  await t.page.evaluate(() => window.origami!.ready());
  await t.page.evaluate(() => window.origami!.loadExample('valley-fold'));
});
afterAll(async () => {
  await h?.close();
});

describe('sleep', () => {
  test('GPU explicit: settles, falls asleep, and then costs no steps, passes or frames', async () => {
    await t.page.evaluate(() => window.origami!.setFoldPercent(60));
    const woke = await stats();
    expect(woke.asleep).toBe(false);
    const awake = await measure(1000);
    const s = await until((x) => x.asleep, 'asleep');
    expect(s.solver).toBe('gpu');
    expect(s.rest.checks).toBeGreaterThanOrEqual(2);
    // The last accepted sample is under the thresholds it was judged by.
    expect(s.rest.last.kinetic).toBeLessThan(s.rest.thresholds.kinetic);
    expect(s.rest.last.residual).toBeLessThan(s.rest.thresholds.residual);
    // Let the last frame and any stray async readback land, then nothing may move for 1.5 s.
    await sleepMs(300);
    const a = await stats();
    const asleep = await measure(1500);
    const b = await stats();
    expect(b.asleep).toBe(true);
    expect(b.stepsTotal).toBe(a.stepsTotal);
    expect(b.frames).toBe(a.frames);
    expect(b.stepsLastSecond).toBe(0);
    expect(b.solverPassesLastSecond).toBe(0);
    expect(b.framesLastSecond).toBe(0);
    console.log(`[sleep] valley-fold GPU explicit, SwiftShader 800×600: awake ${JSON.stringify(awake)}; asleep ${JSON.stringify(asleep)}`);
    expect(t.errors).toEqual([]);
  });

  test('setFoldPercent wakes it: it steps again, then sleeps again', async () => {
    const a = await until((x) => x.asleep, 'asleep');
    await t.page.evaluate(() => window.origami!.setFoldPercent(20));
    const woke = await stats();
    expect(woke.asleep).toBe(false);
    expect(woke.rest.lastWake).toBe('fold');
    await until((x) => x.stepsTotal > a.stepsTotal, 'steps after the fold change');
    await until((x) => x.asleep, 'asleep again');
  });

  test('a pin wakes it; unpin wakes it again', async () => {
    const a = await until((x) => x.asleep, 'asleep');
    const p = await t.page.evaluate(() => window.origami!.positions());
    await t.page.evaluate((q) => window.origami!.pin(3, [q[0], q[1], q[2] + 0.2]), p[3]);
    const woke = await stats();
    expect(woke.asleep).toBe(false);
    expect(woke.rest.lastWake).toBe('pins');
    await until((x) => x.stepsTotal > a.stepsTotal, 'steps after the pin');
    // It settles with the pin held: hard-pinned nodes' reaction forces are not a residual.
    const held = await until((x) => x.asleep, 'asleep with the pin');
    const q = await t.page.evaluate(() => window.origami!.positions());
    expect(Math.abs(q[3][2] - (p[3][2] + 0.2))).toBeLessThan(1e-5);
    await t.page.evaluate(() => window.origami!.unpin(3));
    expect((await stats()).asleep).toBe(false);
    await until((x) => x.stepsTotal > held.stepsTotal, 'steps after unpin');
    await until((x) => x.asleep, 'asleep after unpin');
  });

  test('camera orbit and resize draw frames without waking the solver; API step() wakes it', async () => {
    const a = await until((x) => x.asleep, 'asleep');
    await sleepMs(200);
    const before = await stats();
    // Shift-drag is the camera's (DesktopDrag leaves it to the orbit controls).
    await t.page.keyboard.down('Shift');
    await t.page.mouse.move(400, 300);
    await t.page.mouse.down();
    await t.page.mouse.move(480, 320, { steps: 8 });
    await t.page.mouse.up();
    await t.page.keyboard.up('Shift');
    const orbit = await until((x) => x.frames > before.frames, 'a frame after orbit', 10_000);
    expect(orbit.asleep).toBe(true);
    expect(orbit.stepsTotal).toBe(a.stepsTotal);
    await t.page.setViewportSize({ width: 640, height: 480 });
    const resized = await until((x) => x.frames > orbit.frames, 'a frame after resize', 10_000);
    expect(resized.asleep).toBe(true);
    expect(resized.stepsTotal).toBe(a.stepsTotal);
    // One evaluate: the stats come before any frame of the woken loop can run (no task in between).
    const stepped = await t.page.evaluate(async () => {
      await window.origami!.step(10);
      return window.origami!.stats();
    });
    expect(stepped.stepsTotal).toBe(a.stepsTotal + 10);
    expect(stepped.rest.lastWake).toBe('step');
    expect(stepped.asleep).toBe(false);
    await until((x) => x.asleep, 'asleep after step()');
  });

  test('measurement (printed, not asserted beyond zero cost asleep): miura-ori, GPU explicit, awake vs asleep', async () => {
    await t.page.evaluate(() => window.origami!.setSolver('gpu'));
    await t.page.evaluate(() => window.origami!.loadExample('miura-ori'));
    await t.page.evaluate(() => window.origami!.setFoldPercent(50));
    const awake = await measure(1000);
    const s = await until((x) => x.asleep, 'miura asleep', 120_000);
    await sleepMs(300);
    const asleep = await measure(1000);
    expect(asleep.stepsPerSecond).toBe(0);
    expect(asleep.framesPerSecond).toBe(0);
    console.log(
      `[sleep] miura-ori (${s.nodes} nodes) GPU explicit, ${s.stepsTotal} steps to sleep, SwiftShader 640×480: ` +
        `awake ${JSON.stringify(awake)}; asleep ${JSON.stringify(asleep)}; last rest sample ${JSON.stringify(s.rest)}`,
    );
  });

  for (const solver of ['gpu-fire', 'cpu'] as const) {
    test(`${solver}: a solver switch wakes it, it settles and sleeps`, async () => {
      await t.page.evaluate((s) => window.origami!.setSolver(s), solver);
      await t.page.evaluate(() => window.origami!.setFoldPercent(70));
      expect((await stats()).asleep).toBe(false);
      const s = await until((x) => x.asleep, `${solver} asleep`);
      await sleepMs(300);
      const a = await stats();
      await sleepMs(1000);
      const b = await stats();
      expect(b.stepsTotal).toBe(a.stepsTotal);
      expect(b.stepsLastSecond).toBe(0);
      expect(s.rest.last.residual).toBeLessThan(s.rest.thresholds.residual);
      expect(t.errors).toEqual([]);
    });
  }
});
