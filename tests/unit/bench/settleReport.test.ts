// The settle bench's goal rows (bench/settleReport.ts) on made-up results with known answers, and its L-BFGS
// reference (bench/cpu.ts) against the closed form of a flat fold and against the Newton reference. No timing.
import { describe, expect, it } from 'vitest';
import { DEFAULT_PARAMS } from '../../../app/model/types.ts';
import { alignedError, sheetDiagonal } from '../../../app/model/metrics.ts';
import { newtonReference, type CpuCase } from '../../../bench/cpu.ts';
import { settleGoalLines, settleGoals, type SettleCase, type SettleResult, type SettleRow } from '../../../bench/settleReport.ts';

const row = (solver: string, cpuMs: number | null, frames: number | null, errorAtRest: number | null, budgetMs?: number): SettleRow =>
  ({ solver, label: solver, steps: frames === null ? null : frames * 50, frames, cpuMs, ms: cpuMs, errorAtRest, budgetMs, loadAverage: 1 });
const result = (cases: SettleCase[]): SettleResult => ({
  kind: 'origami-xr-settle', date: '2026-12-18T00:00:00Z', machine: {} as SettleResult['machine'], stepsPerFrame: 50,
  rampFrames: 30, quietFrames: 7, percent: 50, budget: { steps: 600_000, cpuMs: 90_000 }, cases,
});
const kase = (name: string, nodes: number, rows: SettleRow[]): SettleCase => ({ name, nodes, percent: 50, referenceIterations: 1, rows });

describe('settleGoals', () => {
  it('judges each goal on its own figures; time is the larger of CPU ms and frames at 60 Hz', () => {
    const g = settleGoals(result([
      // 2,000 / 80 = 25× (met); 80 ms CPU but 150 frames = 2.5 s at 60 Hz (2 s not met); error 1e-5 (met).
      kase('a', 400, [row('settle', 80, 150, 1e-5), row('paper-zeta0.45', 2000, 900, 1e-3)]),
      // 1,000 / 100 = 10× (not met); 1.2 s CPU over 30 frames (met); error 2e-3 (not met).
      kase('b', 400, [row('settle', 1200, 30, 2e-3), row('paper-zeta0.45', 12_000, 900, 1e-3)]),
    ]));
    expect(g.map((x) => [x.ratio, x.ms, x.meetsRatio, x.meetsTime, x.meetsError])).toEqual([
      [25, 2500, true, false, true],
      [10, 1200, false, true, false],
    ]);
    // By steps: 45,000 / 7,500 = 6 and 45,000 / 1,500 = 30. By time, each row the larger of CPU ms and frames at
    // 60 Hz: the original's 900 frames are 15 s; a: 15,000 / 2,500 = 6; b: 15,000 / 1,200 = 12.5.
    // (frames × 1000/60 is not exact in binary: to 1e-9.)
    const want = [[6, 6], [30, 12.5]];
    g.forEach((x, i) => { expect(x.stepRatio).toBeCloseTo(want[i][0], 9); expect(x.timeRatio).toBeCloseTo(want[i][1], 9); });
  });

  it('an original not at rest gives a lower bound from its budget; above 6,000 nodes the 2 s goal does not apply', () => {
    const [big] = settleGoals(result([kase('big', 6001, [row('settle', 4000, 100, 1e-6), row('paper-zeta0.45', null, null, null, 60_000)])]));
    expect(big.ratio).toBe(15);
    expect(big.atLeast).toBe(true);
    expect(big.meetsRatio).toBe(false);
    expect(big.meetsTime).toBeNull();
  });

  it('a default path not at rest meets nothing and reads so', () => {
    const goals = settleGoals(result([kase('slow', 5000, [row('settle', null, null, null, 60_000), row('paper-zeta0.45', null, null, null, 60_000)])]));
    expect(goals[0]).toMatchObject({ ratio: null, ms: null, meetsRatio: false, meetsTime: false, meetsError: false });
    const text = settleGoalLines(goals).join('\n');
    expect(text).toContain('Met: none');
    expect(text).toContain('slow (5000 nodes, 50 %) not at rest within 60 s CPU');
  });
});

describe('newtonReference with referenceMethod lbfgs', () => {
  const base: CpuCase = { name: 'crane flat', description: '', cells: 0, file: 'patterns/library/crane.fold', params: { ...DEFAULT_PARAMS }, percent: 100, maxSteps: 0, gpuSteps: { paper: 0, fire: 0, heavyBall: 0 }, solvers: [] };

  it('folds the crane flat to a zero-energy state: every bar, crease and face at rest', () => {
    const ref = newtonReference({ ...base, referenceMethod: 'lbfgs' });
    expect(ref.method).toBe('lbfgs');
    expect(ref.residual).toBeLessThanOrEqual(1e-9);
    // Every energy term is a non-negative penalty that vanishes at rest, and the crane folds flat, so its minimum is 0;
    // a residual of 1e-9 on a stiffness scale of order 1 leaves an energy of order (1e-9)², far under 1e-12.
    expect(ref.energy!).toBeLessThan(1e-12);
    // Fully folded: every crease with a target is at ±π (creases at rest at 0 % are the flat ones, targets 0).
    const model = ref.model;
    for (let c = 0; c < model.creaseCount; c++) {
      const target = model.creaseTargetAngle[c];
      if (target !== 0) expect(Math.abs(Math.abs(ref.creaseAngles[c]) - Math.abs(target))).toBeLessThan(1e-4);
    }
  });

  it('agrees with the Newton reference where Newton converges (the crane at 50 %)', () => {
    const l = newtonReference({ ...base, percent: 50, referenceMethod: 'lbfgs' });
    const n = newtonReference({ ...base, percent: 50 });
    // Both stop at a relative residual ≤ 1e-9 on one branch; the shapes then differ by about residual × condition
    // number, far under the bench's 1e-3 goal: 1e-5 of the diagonal leaves two orders of margin.
    expect(alignedError(l.positions, n.positions).max / sheetDiagonal(l.model.restPositions)).toBeLessThan(1e-5);
  });
});
