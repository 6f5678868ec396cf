// The static reference reaches a relative residual of 1e-9 on a Miura sheet at stiff material too
// (EA 1e5, kFold 0.1, kFacet 1e4: condition number ~2e6, where the explicit scheme does not converge).
import { describe, expect, it } from 'vitest';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { beamStrain, maxMean } from '../../../app/model/metrics.ts';
import { DEFAULT_PARAMS } from '../../../app/model/types.ts';

describe('static solver, stiff material', () => {
  it('5×5 Miura γ 60°, fold percent 50 (10×10 measured outside the unit tests: ~6 s of CPU): residual ≤ 1e-9, energy monotone, nearly rigid panels', () => {
    const { pattern } = miuraOri({ cellsX: 5, cellsY: 5, a: 1, b: 1, gamma: Math.PI / 3 });
    const model = compileModel(pattern);
    const r = solveStatic(model, { ...DEFAULT_PARAMS, EA: 1e5, kFold: 0.1, kFacet: 1e4 }, 50);
    expect(r.converged).toBe(true);
    expect(r.residual).toBeLessThan(1e-9);
    // Monotone up to the solver's own round-off allowance: at the minimum a full step may raise E by ≤ 1e-14·|E|
    // (staticSolver.ts's Armijo test), where E changes by less than its rounding error.
    for (let t = 1; t < r.energies.length; t++) expect(r.energies[t]).toBeLessThanOrEqual(r.energies[t - 1] + 1e-14 * Math.abs(r.energies[t - 1]));
    // Folded well away from flat, yet bars barely strained: the drive is resisted by geometry, not stretching
    // (EA 1e5 vs kFold 0.1: strain ~kFold/EA·O(10) ≈ 1e-5 at most).
    expect(r.energy).toBeGreaterThan(0);
    expect(maxMean(beamStrain(model, r.positions)).max).toBeLessThan(1e-4);
    let zmax = 0;
    for (let v = 0; v < model.nodeCount; v++) zmax = Math.max(zmax, Math.abs(r.positions[3 * v + 2] - r.positions[2]));
    expect(zmax * model.scale).toBeGreaterThan(0.3); // panel lengths: really folded
  });
});
