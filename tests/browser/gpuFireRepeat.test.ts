// GPU FIRE is repeatable: the same stiff case run twice in one page, and again after a reload of the pattern and
// a run at other material in between (the benchmark's order), gives the same trajectory bit for bit — FIRE's
// decisions, the health monitor's and the positions. (A bench row once froze at the flat state; this pins down
// that nothing carried between runs or timing of the async health reads changes the result.)
import { expect, test } from 'vitest';
import { useLabPage } from './labPage.ts';

const t = useLabPage();

const STIFF = { EA: 1e5, kFold: 0.1, kFacet: 1e4 };

test('stiff 4×4 Miura, GPU FIRE: two runs, a reload and a run between give identical trajectories', async () => {
  const r = await t.page.evaluate(async (stiff) => {
    const lab = window.lab;
    const opts = {
      solver: 'gpu-fire' as const, params: stiff, foldPercent: 50, maxSteps: 1500, sampleEvery: 100,
      tols: [1e-2], stopAtLast: false, axialDamping: 0.3, trace: true,
    };
    lab.loadMiura({ cellsX: 4, cellsY: 4 });
    const a = await lab.convergence(opts);
    const b = await lab.convergence(opts);
    await lab.convergence({ ...opts, params: {}, maxSteps: 300, trace: false }); // default material between
    lab.loadMiura({ cellsX: 4, cellsY: 4 });
    const c = await lab.convergence(opts);
    // Checks read differ by how many were in flight; recoveries and the dt scale must not.
    const strip = (s: typeof a) => ({
      trace: s.trace!.map(({ checks: _c, ...p }) => p), positions: s.finalPositions,
      recoveries: s.health!.recoveries, dtScale: s.health!.dtScale, fire: s.fireState,
    });
    return { a: strip(a), b: strip(b), c: strip(c), first: a.trace![0].error, last: a.final!.error };
  }, STIFF);
  // The runs fold (a frozen sheet would also repeat, with a constant error): by step 1,500 the error is well
  // below that of step 100 (measured 0.83 vs 1.45).
  expect(r.last).toBeLessThan(0.8 * r.first);
  expect(r.a.recoveries).toBe(0);
  expect(r.b).toEqual(r.a);
  expect(r.c).toEqual(r.a);
  expect(t.errors).toEqual([]);
});
