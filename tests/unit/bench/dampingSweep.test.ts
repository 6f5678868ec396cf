// The pure summary of bench/dampingSweep.ts on hand-made error histories (the numbers in docs/DAMPING.md rest on it).
import { describe, expect, it } from 'vitest';
import { summarise } from '../../../bench/dampingSweep.ts';

const h = (errors: number[]) => errors.map((error, k) => ({ steps: 10 * (k + 1), error }));

describe('dampingSweep summarise', () => {
  it('monotone decay: crossings at the first sample below each tol, no ringing past 1e-2', () => {
    const r = summarise(h([1, 0.1, 0.009, 0.002, 0.0009, 0.0001]));
    expect(r).toEqual({ steps1e2: 30, steps1e3: 50, overshoot: 0.009, reExits: 0 });
  });
  it('ringing: overshoot is the worst error after first reaching 1e-2; each way back out counts', () => {
    const r = summarise(h([1, 0.005, 0.03, 0.008, 0.02, 0.0005, 0.0002]));
    expect(r.overshoot).toBe(0.03);
    expect(r.reExits).toBe(2);
    // Thresholds count from where the error STAYS below: the last exit at 50 steps, back in at 60.
    expect(r.steps1e2).toBe(60);
    expect(r.steps1e3).toBe(60);
  });
  it('never below 1e-2: no crossing, no overshoot', () => {
    expect(summarise(h([1, 0.5, 0.2]))).toEqual({ steps1e2: null, steps1e3: null, overshoot: null, reExits: 0 });
  });
});
