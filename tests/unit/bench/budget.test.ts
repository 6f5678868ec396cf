// bench/run.ts step budgets: every convergence row stops on steps (not time), so runs repeat, and the full run's
// estimated cost (planRows) stays within the 10 minutes of issue 19.
import { describe, expect, it } from 'vitest';
import { STEP_COST, cases, planRows } from '../../../bench/run.ts';
import { type CpuCase, STIFF_PARAMS, caseModel, fire, newtonReference, paper, runSolver } from '../../../bench/cpu.ts';
import { gpuSpecs } from '../../../bench/gpu.ts';
import { LEGACY_PATTERNS, scalingSizes } from '../../../bench/scaling.ts';
import { savingsPatterns } from '../../../bench/savings.ts';

describe('planRows', () => {
  const c = (name: string, maxSteps: number, solverCaps: (number | undefined)[], referenceFromFireSteps?: number, fireAxial0?: number): CpuCase =>
    ({ name, maxSteps, referenceFromFireSteps, gpuSteps: { paper: 100, fire: 10, heavyBall: 20, fireAxial0 }, solvers: solverCaps.map((m) => ({ ...paper(0.45), maxSteps: m })) }) as unknown as CpuCase;
  const cost = { ...STEP_COST, cpuPerNodeMs: 0.001, newtonMs: 3, newtonPerNode3Ms: 1e-6, gpuMs: 1, gpuPerNodeMs: 0.01, scalingSizeMs: 7, legacyPatternMs: 9, savingsUnitMs: 5 };

  it('references; CPU rows: steps (a solver cap over the case one) × nodes × cost; GPU rows; scaling; savings once', () => {
    const rows = planRows([c('a', 1000, [undefined, 300]), c('b', 50, [undefined], 1000, 5)], (k) => (k.name === 'a' ? 10 : 100), { cpu: true, gpu: true, scaling: { sizes: 2, legacy: 1 }, savingsPatterns: 3 }, cost);
    expect(rows.map((r) => r.ms)).toEqual([
      3, 10, 3, // a's reference: Newton 3 + 10³·1e-6 (rounded); its rows 1000·10·0.001, 300·10·0.001
      104, 5, // b's reference: FIRE start 1000·100·0.001 + 3 + 100³·1e-6; its row 50·100·0.001
      110, 11, 11, 22, // case a on the GPU: steps · (1 + 10·0.01)
      200, 20, 10, 40, // case b: steps · (1 + 100·0.01); its FIRE row without the axial dashpot has its own 5 steps
      7, 7, 9, 15, // two scaling sizes, a legacy pattern, one savings unit of 3 patterns
    ]);
  });

  it('with the CPU rows skipped, each reference comes before its case\'s GPU rows', () => {
    const rows = planRows([c('a', 1000, [undefined]), c('b', 50, [undefined])], () => 10, { cpu: false, gpu: true, scaling: null, savingsPatterns: 0 }, cost);
    expect(rows.map((r) => r.what)).toEqual(['a reference', 'a paper [gpu]', 'a fire [gpu]', 'a fire axial 0 [gpu]', 'a heavy ball [gpu]', 'b reference', 'b paper [gpu]', 'b fire [gpu]', 'b fire axial 0 [gpu]', 'b heavy ball [gpu]']);
  });

  it('skipped parts plan nothing', () => {
    expect(planRows([c('a', 10, [undefined])], () => 1, { cpu: false, gpu: false, scaling: null, savingsPatterns: 0 }, cost)).toEqual([]);
  });

  it('the full run is estimated within 10 minutes, and every GPU row has a step budget and no time cap', () => {
    for (const quick of [false, true]) {
      const list = cases(quick);
      const rows = planRows(list, (k) => caseModel(k).nodeCount, { cpu: true, gpu: true, scaling: { sizes: scalingSizes(quick).length, legacy: LEGACY_PATTERNS.length }, savingsPatterns: savingsPatterns(quick).length });
      const minutes = rows.reduce((t, r) => t + r.ms, 0) / 60_000;
      expect(minutes).toBeLessThanOrEqual(10);
      for (const k of list) {
        for (const g of gpuSpecs(k)) {
          expect(g.maxSteps, `${k.name} ${g.id}`).toBeGreaterThan(0);
          expect(Number.isFinite(g.maxSteps)).toBe(true);
          expect(Object.keys(g)).not.toContain('maxMs');
        }
      }
    }
    expect(cases(false).map((x) => x.name)).toContain('boxpleat-default');
  });
});

describe('runSolver step budget', () => {
  // The stiff 2×2 Miura: the paper scheme is far from 1e-6 after 400 steps, so only the budget can stop it.
  const k: CpuCase = { name: 't', description: '', cells: 2, params: STIFF_PARAMS, percent: 50, maxSteps: 1_000, gpuSteps: { paper: 1, fire: 1, heavyBall: 1 }, solvers: [] };
  const ref = newtonReference(k);

  it('a row stops at its own step budget, and two runs take the same steps to the same error', () => {
    const spec = { ...paper(0.45), maxSteps: 400 };
    const a = runSolver(k, ref, spec), b = runSolver(k, ref, spec);
    expect(a.final?.steps).toBe(400);
    expect(a.budget).toEqual({ steps: 400 });
    expect(b.final?.steps).toBe(400);
    expect(b.final?.error).toBe(a.final?.error); // deterministic float64 stepping: bit-equal
  });

  it('without its own budget a row takes the case one, unless it converges first', () => {
    expect(runSolver(k, ref, paper(0.45)).final?.steps).toBe(1_000);
    const f = runSolver({ ...k, maxSteps: 1_000_000 }, ref, fire(1));
    expect(f.final!.steps).toBeLessThan(1_000_000);
    expect(f.final!.error).toBeLessThanOrEqual(1e-6);
  });
});
