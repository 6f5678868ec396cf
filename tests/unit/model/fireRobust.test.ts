// FIRE's masses, boundary conditions, restart rule and robustness: the Gershgorin bound holds (λ_max(M⁻¹H) ≤ 1),
// pins hold exactly and match the Newton reference with the same pins, a sliver hinge is stable, absurd
// parameters and fold-percent jumps never give NaN.
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { evaluate } from '../../../app/model/forces.ts';
import { foldAngle } from '../../../app/model/creaseForces.ts';
import { FIRE_DEFAULTS, FireSolver } from '../../../app/model/fireSolver.ts';
import { HeavyBallSolver } from '../../../app/model/heavyBall.ts';
import { gershgorinMasses } from '../../../app/model/nodeMasses.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type Pin, type SolverParams } from '../../../app/model/types.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { singleCrease } from './patterns.ts';
import { rng } from './rng.ts';

const DEG = Math.PI / 180;
const STIFF: SolverParams = { ...DEFAULT_PARAMS, EA: 1e5, kFold: 0.1, kFacet: 1e4 };
const miura = (cells: number) =>
  compileModel(miuraOri({ cellsX: cells, cellsY: cells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);

/**
 * Largest eigenvalue of M^-½ H M^-½ at the flat rest state with fold 0, by power iteration. That state is
 * stress-free, so H is exactly the Gauss–Newton part the bound is built from. H·u by central differences of the
 * forces: at a stress-free point the truncation error is O(ε²) relative and round-off ~1e-16·|F|/ε ≈ 0.
 */
function lambdaMax(model: OrigamiModel, params: SolverParams, mass: Float64Array): number {
  const n3 = 3 * model.nodeCount, x0 = model.restPositions;
  const xp = new Float64Array(n3), xm = new Float64Array(n3), fp = new Float64Array(n3), fm = new Float64Array(n3);
  const y = new Float64Array(n3), u = new Float64Array(n3);
  const rand = rng(7);
  for (let d = 0; d < n3; d++) y[d] = rand() - 0.5;
  let lambda = 0;
  const eps = 1e-6;
  for (let it = 0; it < 300; it++) {
    let norm = 0;
    for (let d = 0; d < n3; d++) norm += y[d] * y[d];
    norm = Math.sqrt(norm);
    for (let d = 0; d < n3; d++) { u[d] = y[d] / norm / Math.sqrt(mass[Math.floor(d / 3)]); }
    for (let d = 0; d < n3; d++) { xp[d] = x0[d] + eps * u[d]; xm[d] = x0[d] - eps * u[d]; }
    evaluate(model, params, 0, xp, fp);
    evaluate(model, params, 0, xm, fm);
    lambda = 0;
    for (let d = 0; d < n3; d++) {
      y[d] = (fm[d] - fp[d]) / (2 * eps) / Math.sqrt(mass[Math.floor(d / 3)]); // M^-½ H M^-½ (unit vector)
      lambda += y[d] * y[d];
    }
    lambda = Math.sqrt(lambda);
  }
  return lambda;
}

describe('Gershgorin masses', () => {
  it.each([
    ['Miura 3×3, default', () => miura(3), DEFAULT_PARAMS],
    ['Miura 3×3, stiff', () => miura(3), STIFF],
    ['sliver hinge (flap height 1e-3 of its hinge)', () => compileModel(singleCrease('V', 90, 1e-3), { scale: 1 }), DEFAULT_PARAMS],
  ] as const)('%s: λ_max(M⁻¹H) ≤ 1, and not wastefully small', (_name, build, params) => {
    const model = build();
    const mass = gershgorinMasses(model, params);
    const lambda = lambdaMax(model, params, mass);
    // ≤ 1 is the theorem (plus 1e-6 for the difference quotient); ≥ 0.2 says the bound costs at most ~2.2× in
    // step size (√5) against the exact one, so the masses are a real preconditioner, not just a safe one.
    expect(lambda).toBeLessThanOrEqual(1 + 1e-6);
    expect(lambda).toBeGreaterThan(0.2);
  });

  it('a pull adds its stiffness to its node; a node without elements gets a finite positive mass', () => {
    const model = miura(2);
    const base = gershgorinMasses(model, DEFAULT_PARAMS);
    const pulled = gershgorinMasses(model, DEFAULT_PARAMS, model.restPositions, [{ node: 4, x: 0, y: 0, z: 0, stiffness: 123 }]);
    expect(pulled[4] - base[4]).toBeCloseTo(123, 9);
    expect(pulled[5]).toBe(base[5]);
    const none = gershgorinMasses(model, { ...DEFAULT_PARAMS, EA: 0, kFold: 0, kFacet: 0, kFace: 0 });
    expect(none.every((m) => m === 1)).toBe(true);
  });
});

describe('pins', () => {
  const model = miura(2);
  const at = (node: number, dz = 0, stiffness?: number): Pin => ({
    node,
    x: model.restPositions[3 * node],
    y: model.restPositions[3 * node + 1],
    z: model.restPositions[3 * node + 2] + dz,
    ...(stiffness === undefined ? {} : { stiffness }),
  });
  const last = model.nodeCount - 1;

  it('pinned nodes sit exactly on their targets and the rest matches Newton with the same pins', () => {
    const pins = [at(0), at(1), at(last, 0.1)];
    const ref = solveStatic(model, DEFAULT_PARAMS, 40, { pins });
    expect(ref.converged).toBe(true);
    const s = new FireSolver();
    s.load(model);
    s.setPins(pins);
    s.setFoldPercent(40);
    const r = s.relax(1e-9, 30_000);
    expect(r.converged).toBe(true);
    for (const p of pins) {
      expect([s.positions[3 * p.node], s.positions[3 * p.node + 1], s.positions[3 * p.node + 2]]).toEqual([p.x, p.y, p.z]);
    }
    // The pins fix the frame: compare node by node without alignment. Tolerance as in fireConvergence.test.ts.
    let err = 0;
    for (let v = 0; v < model.nodeCount; v++) {
      err = Math.max(err, Math.hypot(s.positions[3 * v] - ref.positions[3 * v], s.positions[3 * v + 1] - ref.positions[3 * v + 1], s.positions[3 * v + 2] - ref.positions[3 * v + 2]));
    }
    expect(err).toBeLessThan(1e-6);
  });

  it('a pull (finite stiffness) reaches the same equilibrium as Newton with that pull', () => {
    const pins = [at(0), at(1), at(last, 0.2, 5)];
    const ref = solveStatic(model, DEFAULT_PARAMS, 40, { pins });
    const s = new FireSolver();
    s.load(model);
    s.setPins(pins);
    s.setFoldPercent(40);
    expect(s.relax(1e-9, 30_000).converged).toBe(true);
    let err = 0;
    for (let d = 0; d < 3 * model.nodeCount; d++) err = Math.max(err, Math.abs(s.positions[d] - ref.positions[d]));
    expect(err).toBeLessThan(1e-6);
    // The pulled node is off its target (a spring, not a pin): the pull did work against the sheet.
    expect(Math.abs(s.positions[3 * last + 2] - pins[2].z)).toBeGreaterThan(1e-4);
  });

  it('a pin moved between steps is followed at once (moving boundary condition)', () => {
    const s = new FireSolver();
    s.load(model);
    s.setFoldPercent(30);
    for (let frame = 1; frame <= 5; frame++) {
      const pin = at(last, 0.02 * frame);
      s.setPins([at(0), pin]);
      expect(s.positions[3 * last + 2]).toBe(pin.z);
      s.step(20);
      expect(s.positions[3 * last + 2]).toBe(pin.z);
      expect(s.velocities[3 * last + 2]).toBe(0);
    }
  });
});

describe('restart rule', () => {
  it('a changed fold percent, param or pin set restarts FIRE; the same value does not', () => {
    const model = miura(2);
    const s = new FireSolver();
    s.load(model);
    s.setFoldPercent(50);
    const moving = () => s.velocities.some((v) => v !== 0);
    const fresh = () => !moving() && s.timeStep === FIRE_DEFAULTS.dtStart && s.mixing === FIRE_DEFAULTS.alphaStart;
    s.step(50);
    expect(moving()).toBe(true);
    s.setFoldPercent(50);
    s.setParams({ EA: DEFAULT_PARAMS.EA });
    s.setPins([]);
    expect(moving()).toBe(true);
    s.setFoldPercent(60);
    expect(fresh()).toBe(true);
    s.step(50);
    s.setParams({ kFold: 1 });
    expect(fresh()).toBe(true);
    s.step(50);
    s.setPins([{ node: 0, x: 0, y: 0, z: 0 }]);
    expect(fresh()).toBe(true);
  });
});

describe('robustness', () => {
  it('a sliver hinge (flap height 1e-3) folds to its target without NaN', () => {
    const model = compileModel(singleCrease('V', 90, 1e-3), { scale: 1 });
    const s = new FireSolver();
    s.load(model);
    s.setFoldPercent(100);
    const r = s.relax(1e-9, 50_000);
    expect(r.converged).toBe(true);
    const c = model.creases;
    // Two triangles and one driven hinge: the equilibrium is stress-free at exactly the target angle.
    expect(Math.abs(foldAngle(s.positions, c[0], c[1], c[2], c[3]) - 90 * DEG)).toBeLessThan(1e-6);
  });

  it.each([
    ['EA 1e6, ζ 0', { EA: 1e6, damping: 0 }],
    ['EA 1e6, kFold 1e3, kFacet 1e-6, kFace 0', { EA: 1e6, kFold: 1e3, kFacet: 1e-6, kFace: 0 }],
    ['all stiffness tiny', { EA: 1e-9, kFold: 1e-9, kFacet: 1e-9, kFace: 1e-9 }],
  ] as const)('%s with fold percent jumps ±100 stays finite', (_name, params) => {
    for (const solver of [new FireSolver(), new HeavyBallSolver(0.99)]) {
      const model = miura(2);
      solver.load(model);
      solver.setParams(params);
      for (const p of [100, -100, 100, 0, -100]) {
        solver.setFoldPercent(p);
        solver.step(300);
        expect(solver.positions.every(Number.isFinite)).toBe(true);
      }
    }
  });

  it('pins on missing nodes or with NaN targets are ignored, not a crash', () => {
    const model = miura(2);
    const s = new FireSolver();
    s.load(model);
    s.setPins([{ node: 10_000, x: 0, y: 0, z: 0 }, { node: 1, x: NaN, y: 0, z: 0 }, { node: -1, x: 0, y: 0, z: 0 }]);
    s.setFoldPercent(50);
    s.step(200);
    expect(s.positions.every(Number.isFinite)).toBe(true);
  });

  it('the Solver interface: readPositions is a copy, reset returns to rest at zero velocity', async () => {
    const model = miura(2);
    const s = new FireSolver();
    s.load(model);
    s.setFoldPercent(50);
    s.step(100);
    const read = await s.readPositions();
    read[0] += 1;
    expect(read[0]).not.toBe(s.positions[0]);
    s.reset();
    expect(Array.from(s.positions)).toEqual(Array.from(model.restPositions));
    expect(s.velocities.every((v) => v === 0)).toBe(true);
  });

  it('heavy ball rejects β outside [0, 1)', () => {
    expect(() => new HeavyBallSolver(1)).toThrow(/beta/);
    expect(() => new HeavyBallSolver(-0.1)).toThrow(/beta/);
  });
});
