// The GPU settle finish's pure rules (app/gpgpu/methods/finishHandOver.ts): the blend path from the shown state to
// the float64 result moves no node more than the cap in any frame, takes ⌈move / cap⌉ frames and ends on the result
// exactly; the trigger asks for the finish only in FIRE's stage and near the rest threshold.
import { describe, expect, test } from 'vitest';
import { BlendPath, FINISH_TRIGGER, wantsFinish } from '../../../app/gpgpu/methods/finishHandOver.ts';
import { rng } from '../model/rng.ts';
import { SettleMethod } from '../../../app/gpgpu/methods/settle.ts';
import type { GpuSolver } from '../../../app/gpgpu/GpuSolver.ts';

/** Largest node move between two xyz states (computed here, not by the code under test). */
function maxMove(a: Float64Array, b: Float64Array): number {
  let m = 0;
  for (let i = 0; i < a.length; i += 3) m = Math.max(m, Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1], a[i + 2] - b[i + 2]));
  return m;
}

describe('BlendPath', () => {
  test('a move of 3.5 caps takes 4 frames, none over the cap, and lands on the result bit for bit', () => {
    const rand = rng(7);
    const n = 50, cap = 0.01;
    const from = Float64Array.from({ length: 3 * n }, () => rand());
    const to = Float64Array.from(from);
    for (let i = 0; i < to.length; i++) to[i] += (rand() - 0.5) * 0.01;
    // Node 7 moves 3.5 caps along x: the largest move.
    to[21] = from[21] + 3.5 * cap; to[22] = from[22]; to[23] = from[23];
    const path = new BlendPath(from, to, cap);
    expect(path.frames).toBe(4);
    const x = new Float64Array(3 * n), prev = Float64Array.from(from);
    const moves: number[] = [];
    let last = false;
    while (!last) {
      last = path.next(x);
      moves.push(maxMove(prev, x));
      prev.set(x);
    }
    expect(moves).toHaveLength(4);
    // Straight path, equal fractions: each frame moves 3.5/4 of a cap (1e-12: float64 round-off of the interpolation).
    for (const m of moves) expect(m).toBeLessThanOrEqual(cap * (1 + 1e-12));
    expect(Math.max(...moves)).toBeCloseTo(0.875 * cap, 12);
    expect(Array.from(x)).toEqual(Array.from(to));
    expect(path.done).toBe(true);
    expect(() => path.next(x)).toThrow(/already at the end/);
  });

  test('a difference already below the cap is one frame, straight to the result', () => {
    const from = new Float64Array([0, 0, 0, 1, 1, 1]);
    const to = new Float64Array([0.004, 0, 0, 1, 1.003, 1]);
    const path = new BlendPath(from, to, 0.01);
    expect(path.frames).toBe(1);
    const x = new Float64Array(6);
    expect(path.next(x)).toBe(true);
    expect(Array.from(x)).toEqual(Array.from(to));
  });

  test('bad arguments are refused by name', () => {
    expect(() => new BlendPath(new Float64Array(3), new Float64Array(6), 0.01)).toThrow(/from has 3 values, to has 6/);
    expect(() => new BlendPath(new Float64Array(3), new Float64Array(3), 0)).toThrow(/cap must be > 0/);
  });
});

describe('wantsFinish', () => {
  test('only while FIRE polishes, and only within FINISH_TRIGGER of the rest threshold', () => {
    expect(wantsFinish('fire', FINISH_TRIGGER * 2e-3, 2e-3)).toBe(true);
    expect(wantsFinish('fire', FINISH_TRIGGER * 2e-3 * 1.01, 2e-3)).toBe(false);
    expect(wantsFinish('fire', NaN, 2e-3)).toBe(false);
    for (const stage of ['off', 'reading', 'solving', 'blending', 'holding', 'done', 'refused', 'failed'] as const) {
      expect(wantsFinish(stage, 0, 2e-3)).toBe(false);
    }
  });

  test('never at the flat rest (fold 0, no pins): FIRE is already there, and Newton there ran 60 iterations for nothing', () => {
    expect(wantsFinish('fire', 0, 2e-3, true)).toBe(false);
    expect(wantsFinish('fire', 1e-3, 2e-3, true)).toBe(false);
    expect(wantsFinish('fire', 1e-3, 2e-3, false)).toBe(true);
  });
});

// How SettleMethod.observeRest tells the host to count a landed rest sample (GpuSolver.runRestCheck feeds the rest
// rule nothing-at-rest for 'held', the sample twice for 'steady'): held while a finish is out, twice while the result
// is held fixed (the rule's next sample would read the same forces), as it is otherwise.
describe('SettleMethod.observeRest verdicts', () => {
  const host = { foldFraction: 0.5, contact: null, plasticityOn: false, loaded: null } as unknown as GpuSolver;
  test('explicit phase: as it is; polish: held while out, steady while holding, as it is after', () => {
    const m = new SettleMethod({ quietFrames: 0 });
    expect(m.phase).toBe('explicit');
    expect(m.observeRest(host, 0, 0)).toBe('sample');
    expect(m.policy.frame()).toBe(true); // no quiet frames: the next frame polishes
    expect(m.phase).toBe('polish');
    const verdict = (stage: typeof m.report.stage) => { m.report.stage = stage; return m.observeRest(host, 0, 1e-9); };
    for (const s of ['reading', 'solving', 'rereading', 'blending'] as const) expect(verdict(s)).toBe('held');
    expect(verdict('holding')).toBe('steady');
    for (const s of ['off', 'fire', 'done', 'refused', 'failed'] as const) expect(verdict(s)).toBe('sample'); // 'fire': no model, no finish
  });
});
