// The assembled forces are −∇E (finite differences), they cancel and carry no torque; the static solver only
// goes downhill; the explicit solver loses energy with damping and keeps it without; both solvers agree.
import { describe, expect, it } from 'vitest';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { createEvalState, evaluate } from '../../../app/model/forces.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { alignedError, kineticEnergy } from '../../../app/model/metrics.ts';
import { DEFAULT_PARAMS } from '../../../app/model/types.ts';
import { rng } from './rng.ts';

const DEG = Math.PI / 180;

function perturbedMiura(seed: number) {
  const { pattern, folded } = miuraOri({ cellsX: 2, cellsY: 2, a: 1, b: 1, gamma: 55 * DEG, theta: 35 * DEG });
  const model = compileModel(pattern);
  const r = rng(seed);
  // Folded state plus noise: every bar, crease and face angle is loaded.
  const x = Float64Array.from(folded, (v) => v / model.scale + 0.01 * (r() - 0.5));
  return { model, x };
}

describe('evaluate', () => {
  it('forces are −∇E (central differences) on a loaded configuration', () => {
    const { model, x } = perturbedMiura(7);
    const params = { ...DEFAULT_PARAMS, kFace: 0.3 };
    const f = new Float64Array(x.length);
    const state = createEvalState(model);
    evaluate(model, params, 0.8, x, f, state);
    // h = 1e-7 on coordinates O(0.1) with energy curvature ~EA/L0 ≈ 100: truncation ~h²·|E'''| ≈ 1e-10,
    // round-off ~ε·E/h ≈ 1e-9; relative to max|F| ≈ 1 a 1e-6 bound has margin and catches any wrong term.
    const h = 1e-7;
    let worst = 0, fmax = 0;
    for (let d = 0; d < x.length; d++) {
      const x0 = x[d];
      x[d] = x0 + h; const ep = evaluate(model, params, 0.8, x, null, { creaseAngle: Float64Array.from(state.creaseAngle) });
      x[d] = x0 - h; const em = evaluate(model, params, 0.8, x, null, { creaseAngle: Float64Array.from(state.creaseAngle) });
      x[d] = x0;
      worst = Math.max(worst, Math.abs(-(ep - em) / (2 * h) - f[d]));
      fmax = Math.max(fmax, Math.abs(f[d]));
    }
    expect(fmax).toBeGreaterThan(0.1);
    expect(worst / fmax).toBeLessThan(1e-6);
  });

  it('total force and torque vanish (translation and rotation invariance)', () => {
    const { model, x } = perturbedMiura(8);
    const f = new Float64Array(x.length);
    evaluate(model, { ...DEFAULT_PARAMS, kFace: 0.3 }, 0.8, x, f);
    const s = [0, 0, 0], t = [0, 0, 0];
    let fmax = 0;
    for (let v = 0; v < model.nodeCount; v++) {
      const [px, py, pz] = [x[3 * v], x[3 * v + 1], x[3 * v + 2]], [fx, fy, fz] = [f[3 * v], f[3 * v + 1], f[3 * v + 2]];
      s[0] += fx; s[1] += fy; s[2] += fz;
      t[0] += py * fz - pz * fy; t[1] += pz * fx - px * fz; t[2] += px * fy - py * fx;
      fmax = Math.max(fmax, Math.hypot(fx, fy, fz));
    }
    // Sums of O(100) terms of size ≤ fmax: round-off ~1e-14·fmax.
    expect(Math.hypot(...s) / fmax).toBeLessThan(1e-12);
    expect(Math.hypot(...t) / fmax).toBeLessThan(1e-12);
  });
});

describe('energy behaviour of the solvers', () => {
  it('the static solver decreases the energy at every step (10×10 Miura, fold percent 50)', () => {
    const { pattern } = miuraOri({ cellsX: 10, cellsY: 10, a: 1, b: 1, gamma: 60 * DEG });
    const model = compileModel(pattern);
    const r = solveStatic(model, DEFAULT_PARAMS, 50);
    expect(r.converged).toBe(true);
    expect(r.residual).toBeLessThan(1e-9);
    expect(r.energies.length).toBeGreaterThan(3);
    for (let t = 1; t < r.energies.length; t++) expect(r.energies[t]).toBeLessThanOrEqual(r.energies[t - 1]);
  });

  it('the explicit solver loses energy with ζ > 0 and keeps it with ζ = 0', () => {
    const { model, x } = perturbedMiura(9);
    const total = (s: CpuSolver) => evaluate(model, s.currentParams, 0, s.positions, null, { creaseAngle: Float64Array.from(s.creaseAngles) }) + kineticEnergy(model, s.velocities);
    const run = (damping: number) => {
      const s = new CpuSolver();
      s.load(model);
      s.setParams({ damping });
      s.setState(x);
      const e0 = total(s);
      let emax = e0, emin = e0;
      for (let k = 0; k < 40; k++) {
        s.step(50);
        const e = total(s);
        emax = Math.max(emax, e); emin = Math.min(emin, e);
      }
      return { e0, end: total(s), emax, emin };
    };
    const damped = run(0.45);
    expect(damped.end).toBeLessThan(0.1 * damped.e0);
    // Without damping, semi-implicit Euler is symplectic: the energy wobbles by O((ω dt)²) ≈ a few % at
    // dt = 1/(2π ω_max) but does not drift; 10 % bounds it.
    const free = run(0);
    expect(free.emax).toBeLessThan(1.1 * free.e0);
    expect(free.emin).toBeGreaterThan(0.9 * free.e0);
  });

  it('the explicit solver settles on the static solution (3×3 Miura, fold percent 50)', () => {
    const { pattern } = miuraOri({ cellsX: 3, cellsY: 3, a: 1, b: 1, gamma: 60 * DEG });
    const model = compileModel(pattern);
    const ref = solveStatic(model, DEFAULT_PARAMS, 50);
    const s = new CpuSolver();
    s.load(model);
    s.setFoldPercent(50);
    // Measured: error < 1e-3 panel lengths after 5,200 steps, < 1e-6 after 11,300 (ζ 0.45, linear decay of
    // ~1 decade per 2,000 steps), so ~1e-5 at 9,000: a 1e-4 bound has a decade of margin.
    s.step(9000);
    expect(alignedError(s.positions, ref.positions).max * model.scale).toBeLessThan(1e-4);
  });
});
