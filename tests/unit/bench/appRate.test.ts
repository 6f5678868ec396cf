// The app-as-it-runs row (bench/appRate.ts) and the like-for-like ratios against the issue's figures
// (bench/scaling.ts issueRatios): pure parts only; the timing itself is not a test.
import { describe, expect, it } from 'vitest';
import { appRow, type AppWindow } from '../../../bench/appRate.ts';
import { ISSUE_FIGURES, issueRatios, rateRow } from '../../../bench/scaling.ts';

const base = { label: 'app', source: 's', pattern: 'p', nodes: 182 };

describe('appRow', () => {
  it('reports the fastest window that stayed awake, frames per second from the same window', () => {
    const w: AppWindow[] = [
      { steps: 2000, frames: 20, ms: 2000, slept: false }, // 1,000 steps/s
      { steps: 4000, frames: 40, ms: 2000, slept: true }, // faster but slept: refused
      { steps: 2600, frames: 26, ms: 2000, slept: false }, // 1,300 steps/s: the best awake
    ];
    const r = appRow(base, w, '800×600');
    expect(r.solver).toBe('gpu-app');
    expect(r.stepsPerSecond).toBe(1300);
    expect(r.framesPerSecond).toBe(13);
    expect(r.msPerStep).toBeCloseTo(2000 / 2600, 4);
    expect(r.repeatsMsPerStep).toEqual([1, Math.round((2000 / 2600) * 1e4) / 1e4]);
    expect(r.viewport).toBe('800×600');
  });

  it('refuses when every window slept or took no step', () => {
    expect(() => appRow(base, [{ steps: 10, frames: 1, ms: 100, slept: true }, { steps: 0, frames: 0, ms: 100, slept: false }], 'x'))
      .toThrow(/no window with steps/);
  });
});

describe('issueRatios', () => {
  const row = (solver: string, nodes: number, sps: number) =>
    rateRow({ solver, label: solver, source: 's', pattern: 'p', nodes }, 1000, [(1000 * 1000) / sps]);

  it('puts the lab row against the paused figure and the app row against the app and box-pleat figures', () => {
    const md = issueRatios([row('gpu', 182, 3700), row('gpu-app', 182, 2000), row('gpu-app', 2704, 640), row('gpu', 2704, 999)], ISSUE_FIGURES).join('\n');
    expect(md).toContain('3,700 steps/s against the issue\'s original app, its 182-node Miura-ori, render loop paused (~1,850): **2×**');
    expect(md).toContain('2,000 steps/s against the issue\'s original app, its 182-node Miura-ori, as the app runs it (100 steps a frame, rendering) (~800): **2.5×**');
    // A range: ours over its top, then over its bottom (640 / 320 = 2, 640 / 170 = 3.76).
    expect(md).toContain('(~170–320): **2–3.76×**');
  });

  it('puts the CPU-worker app row against the app figures too, never against the paused one', () => {
    const md = issueRatios([row('cpu-worker-app', 182, 4000), row('cpu-worker-app', 2704, 680)], ISSUE_FIGURES).join('\n');
    expect(md).toContain('4,000 steps/s against the issue\'s original app, its 182-node Miura-ori, as the app runs it (100 steps a frame, rendering) (~800): **5×**');
    expect(md).toContain('680 steps/s against the issue\'s original app, a 2,704-node box-pleating pattern (~170–320): **2.13–4×**');
    expect(md).not.toContain('render loop paused');
  });

  it('says nothing without matching rows', () => {
    expect(issueRatios([row('cpu', 182, 5000)], ISSUE_FIGURES)).toEqual([]);
  });
});
