// The automatic steps-per-frame controller and the frame clock that feeds it (app/engine/autoSteps.ts): it raises the
// steps while frames are faster than its lower threshold, lowers them above the upper one, holds in between, and
// a sleep/wake cycle (a long idle gap in R3F's clock delta) moves neither the frame average nor the steps.
import { describe, expect, test } from 'vitest';
import {
  AUTO_EVERY,
  AUTO_FAST_MS,
  AUTO_MAX,
  AUTO_MIN,
  AUTO_SLOW_MS,
  FrameClock,
  nextAutoSteps,
  stepsFollowFrameTime,
} from '../../../app/engine/autoSteps.ts';
import type { SolverChoice } from '../../../app/store.ts';

/** Runs `frames` frames of `ms` each through the clock and the controller, as ViewSettings does. */
function run(clock: FrameClock, steps: number, frames: number, ms: number, looping = true): number {
  for (let i = 0; i < frames; i++) if (clock.frame(ms / 1000, looping)) steps = nextAutoSteps(steps, clock.frameMs);
  return steps;
}

describe('nextAutoSteps', () => {
  test('raises steps while frames are under the lower threshold, never past the maximum', () => {
    let n = 100;
    for (let i = 0; i < 5; i++) {
      const next = nextAutoSteps(n, AUTO_FAST_MS - 1);
      expect(next).toBe(Math.ceil(n * 1.05));
      n = next;
    }
    // Growth by 5 % rounds up, so even a small count grows (5 → 6, not stuck at 5).
    expect(nextAutoSteps(AUTO_MIN, 10)).toBe(AUTO_MIN + 1);
    expect(nextAutoSteps(AUTO_MAX, 5)).toBe(AUTO_MAX);
    expect(nextAutoSteps(AUTO_MAX - 1, 5)).toBe(AUTO_MAX);
  });

  test('lowers steps above the upper threshold, never under the minimum', () => {
    expect(nextAutoSteps(200, AUTO_SLOW_MS + 1)).toBeCloseTo(170, 10);
    expect(nextAutoSteps(AUTO_MIN + 1, 100)).toBeCloseTo((AUTO_MIN + 1) * 0.85, 10);
    expect(nextAutoSteps(AUTO_MIN + 0.5, 100)).toBe(AUTO_MIN);
    expect(nextAutoSteps(AUTO_MIN, 100)).toBe(AUTO_MIN);
  });

  test('holds inside the dead band and when nothing was measured yet', () => {
    for (const ms of [AUTO_FAST_MS, (AUTO_FAST_MS + AUTO_SLOW_MS) / 2, AUTO_SLOW_MS]) expect(nextAutoSteps(300, ms)).toBe(300);
    expect(nextAutoSteps(300, 0)).toBe(300);
    expect(nextAutoSteps(300, NaN)).toBe(300);
  });
});

describe('FrameClock + controller', () => {
  test('fast frames raise the steps, slow frames lower them, each decision every AUTO_EVERY measured frames', () => {
    const c = new FrameClock();
    // The first frame has no predecessor that asked for it: not measured.
    expect(c.frame(0.01, true)).toBe(false);
    expect(c.frameMs).toBe(0);
    const up = run(c, 100, 10 * AUTO_EVERY, 10);
    expect(up).toBeGreaterThan(100 * 1.05 ** 9);
    const down = run(new FrameClock(), 1000, 1 + 10 * AUTO_EVERY, 40);
    expect(down).toBeLessThan(1000 * 0.85 ** 9);
  });

  test('a sleep/wake cycle does not reduce the steps: the first frame after an idle loop is skipped', () => {
    const c = new FrameClock();
    const awake = run(c, 100, 1 + 5 * AUTO_EVERY, 10);
    const emaAwake = c.frameMs;
    // The frame in which the model falls asleep does not ask for the next one; the loop idles for 5 s.
    c.frame(0.01, false);
    // Frames drawn on demand while asleep (orbit, resize) are no frame times either.
    c.frame(0.3, false);
    // Wake: R3F's clock delta of the first frame spans the whole idle time.
    c.frame(5, true);
    expect(c.frameMs).toBeCloseTo(emaAwake, 12);
    const after = run(c, awake, 3 * AUTO_EVERY, 10);
    // Still growing: without the rule the 5 s delta lifts the average to ~260 ms and the next cuts take ~40 %.
    expect(after).toBeGreaterThan(awake);
  });

  test('the same gap with the rule broken (every delta measured) would cut the steps: the test can fail', () => {
    // Oracle for the test above: treating the wake frame as a frame time drives the controller down.
    const c = new FrameClock();
    let n = run(c, 100, 1 + 5 * AUTO_EVERY, 10);
    const before = n;
    n = run(c, n, 1, 5000); // measured: the previous frame was looping
    n = run(c, n, 3 * AUTO_EVERY, 10);
    expect(n).toBeLessThan(before);
  });

  test('non-finite or non-positive deltas are skipped', () => {
    const c = new FrameClock();
    c.frame(0.01, true);
    c.frame(0.02, true);
    const ema = c.frameMs;
    c.frame(NaN, true);
    c.frame(0, true);
    c.frame(-1, true);
    expect(c.frameMs).toBe(ema);
  });
});

describe('stepsFollowFrameTime', () => {
  test('every solver that steps in the frame follows the frame time; the worker, capped per 60 Hz period, does not', () => {
    const all: SolverChoice[] = ['gpu', 'gpu-fire', 'gpu-heavy-ball', 'cpu', 'cpu-worker', 'cpu-fire-worker'];
    expect(all.filter((s) => !stepsFollowFrameTime(s))).toEqual(['cpu-worker', 'cpu-fire-worker']);
  });

  test('the choices left alone are exactly the menu’s worker solvers (a new worker entry gets the same treatment)', async () => {
    const { SOLVERS } = await import('../../../app/engine/solvers.ts');
    const workers = SOLVERS.filter((e) => e.backend === 'worker').map((e) => e.id);
    expect(SOLVERS.filter((e) => !stepsFollowFrameTime(e.id)).map((e) => e.id)).toEqual(workers);
    expect(workers).toEqual(['cpu-worker', 'cpu-fire-worker', 'cpu-settle-worker']);
  });
});
