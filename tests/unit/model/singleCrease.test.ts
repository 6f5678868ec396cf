// One hinge between two triangles: driven angle, tip-force statics and the small-oscillation frequency
// (docs/NUMERICS.md §Single crease).
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { foldAngle } from '../../../app/model/creaseForces.ts';
import { beamStrain, maxMean, residual } from '../../../app/model/metrics.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type Pin } from '../../../app/model/types.ts';
import { singleCrease } from './patterns.ts';

const DEG = Math.PI / 180;

/** Pins the hinge (nodes 0, 1) and the lower flap (node 3) at rest; node 2 is the free flap tip. */
function holdAllButTip(model: OrigamiModel): Pin[] {
  return [0, 1, 3].map((node) => ({
    node,
    x: model.restPositions[3 * node],
    y: model.restPositions[3 * node + 1],
    z: model.restPositions[3 * node + 2],
  }));
}

const angleOf = (model: OrigamiModel, x: Float64Array) => {
  const c = model.creases;
  return foldAngle(x, c[0], c[1], c[2], c[3]);
};

describe('single crease', () => {
  it('is compiled with the valley-positive node order', () => {
    const model = compileModel(singleCrease('V', 90), { scale: 1 });
    expect(model.creaseCount).toBe(1);
    const x = Float64Array.from(model.restPositions);
    // Lift the tip (node 2) toward +z: a valley fold of the +y flap.
    x[3 * 2 + 1] -= 0.1; // keep the bars roughly the same length; sign is what matters here
    x[3 * 2 + 2] += 0.5;
    expect(angleOf(model, x)).toBeGreaterThan(0);
    expect(model.creaseTargetAngle[0]).toBeCloseTo(90 * DEG, 15);
    const m = compileModel(singleCrease('M', -90), { scale: 1 });
    expect(m.creaseTargetAngle[0]).toBeCloseTo(-90 * DEG, 15);
  });

  it('static solver drives the flap to exactly its target, bars at rest length', () => {
    const model = compileModel(singleCrease('V', 90), { scale: 1 });
    const r = solveStatic(model, DEFAULT_PARAMS, 100, { pins: holdAllButTip(model) });
    expect(r.converged).toBe(true);
    expect(r.residual).toBeLessThan(1e-9);
    // Stress-free target: with the residual at 1e-9 the angle is off by ~1e-9 rad at most (stiffness O(1)).
    expect(Math.abs(angleOf(model, r.positions) - 90 * DEG)).toBeLessThan(1e-8);
    expect(maxMean(beamStrain(model, r.positions)).max).toBeLessThan(1e-9);
  });

  it('explicit solver (ζ 0.45) drives the flap to its target', () => {
    const model = compileModel(singleCrease('V', 90), { scale: 1 });
    const s = new CpuSolver();
    s.load(model);
    s.setFoldPercent(100);
    s.setPins(holdAllButTip(model));
    // Overdamped fold mode decays like exp(−k t / (c_total h²)) ≈ exp(−0.09 t); dt ≈ 0.036, so 20,000 steps
    // (t ≈ 700) bring the error below 1e-20 of the start — far under round-off.
    s.step(20000);
    expect(Math.abs(angleOf(model, s.positions) - 90 * DEG)).toBeLessThan(1e-10);
    expect(maxMean(beamStrain(model, s.positions)).max).toBeLessThan(1e-10);
    expect(residual(model, s.currentParams, 1, s.positions, { pins: holdAllButTip(model) }).relative).toBeLessThan(1e-9);
  });

  it('a tip force normal to the flap gives ρ = ρ0 + F h / k (94.092556° for k 0.7, h 1, F 0.05)', () => {
    const model = compileModel(singleCrease('V', 90), { scale: 1 });
    const k = 0.7 * 1; // L0·kFold with L0 = 1
    const rhoStar = 90 * DEG + (0.05 * 1) / k;
    expect(rhoStar / DEG).toBeCloseTo(94.092556, 6);
    // The force is fixed in space, normal to the flap at ρ*, so at equilibrium the bars carry nothing and the
    // torque is exactly F·h. The flap normal at ρ* is ∇_tip ρ / |∇_tip ρ| evaluated there.
    const x = Float64Array.from(model.restPositions);
    const mid = [x[0] / 2 + x[3] / 2, x[1] / 2 + x[4] / 2, 0];
    // Rotate the tip about the hinge (x axis) by ρ* (valley: toward +z).
    const r = x[7] - mid[1];
    x[7] = mid[1] + r * Math.cos(rhoStar);
    x[8] = r * Math.sin(rhoStar);
    const g = new Float64Array(12);
    const c = model.creases;
    foldAngle(x, c[0], c[1], c[2], c[3], g);
    const slot = [c[0], c[1], c[2], c[3]].indexOf(2);
    const gn = Math.hypot(g[3 * slot], g[3 * slot + 1], g[3 * slot + 2]);
    const loads = new Float64Array(12);
    for (let d = 0; d < 3; d++) loads[6 + d] = (0.05 * g[3 * slot + d]) / gn;
    const sol = solveStatic(model, { ...DEFAULT_PARAMS, kFace: 0 }, 100, { pins: holdAllButTip(model), loads });
    expect(sol.converged).toBe(true);
    // Exact oracle; the solver's 1e-9 relative residual on forces O(0.05) leaves angle errors ~1e-9 rad.
    expect(Math.abs(angleOf(model, sol.positions) - rhoStar)).toBeLessThan(1e-8);
    expect(maxMean(beamStrain(model, sol.positions)).max).toBeLessThan(1e-9);
  });

  it('oscillates at ω = √(k/(m h²)) in the rigid-bar limit', () => {
    const model = compileModel(singleCrease('V', 90), { scale: 1 });
    const s = new CpuSolver();
    s.load(model);
    // Stiff bars (EA 1e4: axial ω ≈ 100, 120× the hinge mode) make the flap rigid; no damping, no face springs.
    s.setParams({ EA: 1e4, damping: 0, kFace: 0 });
    s.setFoldPercent(100);
    s.setPins(holdAllButTip(model));
    const rho0 = 90 * DEG, amp = 1 * DEG;
    const x = Float64Array.from(model.restPositions);
    const r = x[7] - (x[1] + x[4]) / 2;
    x[7] = (x[1] + x[4]) / 2 + r * Math.cos(rho0 + amp);
    x[8] = r * Math.sin(rho0 + amp);
    s.setState(x);
    const omega = Math.sqrt(0.7 / (1 * 1 * 1)); // 0.836660
    expect(omega).toBeCloseTo(0.83666, 5);
    const dt = s.timeStep;
    // Upward zero crossings of ρ − ρ0 over ~5 periods, linearly interpolated.
    const crossings: number[] = [];
    let prev = angleOf(model, s.positions) - rho0;
    const steps = Math.ceil((5.2 * 2 * Math.PI) / omega / dt);
    let maxDev = 0;
    for (let t = 1; t <= steps; t++) {
      s.step(1);
      const cur = angleOf(model, s.positions) - rho0;
      if (prev < 0 && cur >= 0) crossings.push((t - 1 + prev / (prev - cur)) * dt);
      prev = cur;
      // Phase check against ρ0 + amp·cos(ωt) (semi-implicit Euler lags position by dt/2 in velocity; its
      // frequency error is (ω dt)²/24 ≈ 4e-8, so over 5 periods the phase error is far below 1e-3 rad).
      maxDev = Math.max(maxDev, Math.abs(cur - amp * Math.cos(omega * t * dt)));
    }
    expect(crossings.length).toBeGreaterThanOrEqual(4);
    const period = (crossings[crossings.length - 1] - crossings[0]) / (crossings.length - 1);
    // Bar compliance shifts ω by ~(ω/ω_axial)² ≈ 7e-5; large-amplitude effects are absent (the hinge law is
    // linear in ρ); 1e-3 leaves margin yet catches a wrong mass, k or h by far.
    expect(Math.abs(period * omega - 2 * Math.PI) / (2 * Math.PI)).toBeLessThan(1e-3);
    expect(maxDev / amp).toBeLessThan(1e-2);
  });
});
