// bench/run.ts stepBudgetMinutes: the stepping caps of a run add up as the cases and GPU specs say (made-up caps).
import { describe, expect, it } from 'vitest';
import { cases, stepBudgetMinutes } from '../../../bench/run.ts';
import type { CpuCase } from '../../../bench/cpu.ts';

describe('stepBudgetMinutes', () => {
  const c = (name: string, solvers: number, maxCpuMs: number) => ({ name, solvers: new Array(solvers).fill(null), maxCpuMs }) as unknown as CpuCase;

  it('sums solvers × CPU cap per case, GPU time caps, and counts step-capped GPU rows apart', () => {
    const b = stepBudgetMinutes([c('a', 5, 60_000), c('b', 2, 30_000)], (k) => (k.name === 'a' ? [120_000, undefined, 60_000] : null));
    expect(b).toEqual({ cpu: 6, gpu: 3, gpuStepCapped: 1 }); // (5·60 + 2·30) s = 6 min; (120 + 60) s = 3 min
  });

  it('the full case list has a finite CPU cap per row and includes the box pleat', () => {
    const list = cases(false);
    expect(list.map((x) => x.name)).toContain('boxpleat-default');
    const b = stepBudgetMinutes(list, () => null);
    expect(Number.isFinite(b.cpu) && b.cpu > 0).toBe(true);
    expect(list.every((x) => x.maxCpuMs > 0 && x.maxSteps > 0)).toBe(true);
  });
});
