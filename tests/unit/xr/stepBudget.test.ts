// The frame-budget controller against a synthetic cost model: frame time = max(budget, overhead + c·steps)
// (a display that waits for vsync when the work fits). It must settle where the work just fits.
import { describe, expect, it } from 'vitest';
import { StepBudget } from '../../../app/xr/stepBudget.ts';

describe('StepBudget', () => {
  it('settles where the steps just fit the frame budget', () => {
    const budget = 1000 / 72;
    for (const c of [0.002, 0.01, 0.05]) {
      const b = new StepBudget({ initial: 10, max: 100_000 });
      const overhead = 3;
      const frame = (n: number) => Math.max(budget, overhead + c * n);
      for (let i = 0; i < 4000; i++) b.update(frame(b.steps), budget);
      const fit = (budget - overhead) / c; // steps that exactly fill the budget
      // Hysteresis band: it holds anywhere with frame ≤ 1.3·budget, and grows while frame ≤ 1.08·budget,
      // so the settled work lies in (1.08·budget, 1.3·budget] or just below a grow step from it.
      const work = overhead + c * b.steps;
      expect(work, `c ${c}`).toBeGreaterThan(budget * 0.8);
      expect(work, `c ${c}`).toBeLessThanOrEqual(budget * 1.3);
      expect(b.steps, `c ${c}`).toBeGreaterThan(fit * 0.75);
    }
  });

  it('shrinks when frames run long and never leaves [min, max]', () => {
    const b = new StepBudget({ initial: 1000, min: 5, max: 2000 });
    for (let i = 0; i < 500; i++) b.update(100, 1000 / 90);
    expect(b.steps).toBe(5);
    for (let i = 0; i < 500; i++) b.update(1, 1000 / 90);
    expect(b.steps).toBe(2000);
  });

  it('ignores non-finite or non-positive frame times', () => {
    const b = new StepBudget({ initial: 50 });
    for (let i = 0; i < 100; i++) {
      b.update(NaN, 11);
      b.update(-3, 11);
      b.update(Infinity, 11);
      b.update(5, 0);
    }
    expect(b.steps).toBe(50);
    expect(Number.isNaN(b.lastMeanMs)).toBe(true);
  });

  it('follow: leaves a solver it may not size alone, then restarts from that solver\'s steps', () => {
    const budget = 1000 / 72;
    const b = new StepBudget({ initial: 200 });
    // The worker: frames far over budget (a slow rasterizer) never lower its cap.
    for (let i = 0; i < 200; i++) expect(b.follow(4 * budget, budget, 1000, false)).toBe(1000);
    // Back on a solver it sizes, with the steps that solver switched to (setSolver's default), frames still slow:
    // it starts from those 200, not from its own value before, and shrinks them as update() does.
    const reference = new StepBudget({ initial: 200 });
    let n = 200;
    for (let i = 0; i < 40; i++) {
      n = b.follow(4 * budget, budget, n, true);
      reference.update(4 * budget, budget);
    }
    expect(n).toBe(reference.steps);
    expect(n).toBeLessThan(200);
  });

  it('follow with active true is update()', () => {
    const a = new StepBudget({ initial: 100 });
    const b = new StepBudget({ initial: 100 });
    for (let i = 0; i < 100; i++) expect(a.follow(5 + (i % 7), 11, a.steps, true)).toBe(b.update(5 + (i % 7), 11));
  });
});
