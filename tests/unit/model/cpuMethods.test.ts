// The CPU host (cpuIntegrator.ts) runs each method's update rule as its header states it. Oracle: each rule written
// out plainly here in float64, step by step from the same start, with the same force evaluation (forces.ts
// `evaluate`: the forces are not under test, the update is) and the masses from their own module. And the restart
// rule's invariants: a relaxation drops its momentum on any change of input, the explicit dynamics keeps it.
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { createEvalState, evaluate } from '../../../app/model/forces.ts';
import { gershgorinMasses } from '../../../app/model/nodeMasses.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { FIRE_DEFAULTS, FireSolver } from '../../../app/model/fireSolver.ts';
import { HeavyBallSolver } from '../../../app/model/heavyBall.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type Pin, type SolverParams } from '../../../app/model/types.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';

const model = compileModel(miuraOri({ cellsX: 3, cellsY: 3, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
const params: SolverParams = { ...DEFAULT_PARAMS };
const r = model.restPositions;
/** One fixed pin (moved off the sheet) and one pull. */
const pins: Pin[] = [
  { node: 0, x: r[0], y: r[1], z: r[2] + 0.05 },
  { node: 7, x: r[21] + 0.1, y: r[22], z: r[23] + 0.2, stiffness: 3 },
];
const isFixed = (node: number) => node === 0;

/** Elastic forces + the pull at x (what every method's F is, before its own terms). */
function forcesAt(m: OrigamiModel, ff: number, x: Float64Array, f: Float64Array, st: ReturnType<typeof createEvalState>): void {
  evaluate(m, params, ff, x, f, st);
  const p = pins[1];
  const k = p.stiffness!;
  f[21] += k * (p.x - x[21]);
  f[22] += k * (p.y - x[22]);
  f[23] += k * (p.z - x[23]);
}

function placeFixed(x: Float64Array, v: Float64Array): void {
  x[0] = pins[0].x; x[1] = pins[0].y; x[2] = pins[0].z;
  v[0] = v[1] = v[2] = 0;
}

const maxDiff = (a: Float64Array, b: Float64Array) => a.reduce((m, t, i) => Math.max(m, Math.abs(t - b[i])), 0);
// The reference and the host do the same float64 operations in a different order (e.g. dt·f/m against (dt/m)·f):
// rounding of ~1e-16 per operation, grown over 60 steps of a stable iteration, stays orders below 1e-12 (pattern
// size 1). A wrong rule (a missing term, a swapped order of kick and mix, a wrong constant) moves nodes by ≥ 1e-6.
const TOL = 1e-12;

/** Runs `steps` on the solver and the reference side by side, at fold 60 % then (a change of input) 80 %. */
function compare(solver: CpuSolver | FireSolver | HeavyBallSolver, reference: (ff: number, restart: boolean) => { x: Float64Array; v: Float64Array }) {
  solver.load(model);
  solver.setParams(params);
  solver.setPins(pins);
  let worst = 0;
  for (const [percent, steps] of [[60, 40], [80, 20]] as const) {
    solver.setFoldPercent(percent);
    for (let s = 0; s < steps; s++) {
      solver.step(1);
      const ref = reference(percent / 100, s === 0);
      worst = Math.max(worst, maxDiff(solver.positions, ref.x), maxDiff(solver.velocities, ref.v));
    }
  }
  return worst;
}

describe('CPU methods against their update rules written out', () => {
  it('explicit: v += dt/m (F + beam damping c(v_q − v_p) + pulls), x += dt v, fixed pins placed', () => {
    const solver = new CpuSolver();
    const x = Float64Array.from(r), v = new Float64Array(r.length), f = new Float64Array(r.length);
    const st = createEvalState(model);
    placeFixed(x, v);
    const worst = compare(solver, (ff) => {
      const dt = solver.timeStep; // the dt rule has its own tests (dtPulls.test.ts); the update is under test here
      forcesAt(model, ff, x, f, st);
      for (let b = 0; b < model.beamCount; b++) {
        const p = model.beams[2 * b], q = model.beams[2 * b + 1];
        const k = params.EA / model.beamRestLength[b];
        const c = 2 * params.damping * Math.sqrt(k * Math.min(model.nodeMass[p], model.nodeMass[q]));
        for (let d = 0; d < 3; d++) {
          const df = c * (v[3 * q + d] - v[3 * p + d]);
          f[3 * p + d] += df;
          f[3 * q + d] -= df;
        }
      }
      for (let i = 0; i < x.length; i++) {
        v[i] += (dt * f[i]) / model.nodeMass[Math.floor(i / 3)];
        x[i] += dt * v[i];
      }
      placeFixed(x, v);
      return { x, v };
    });
    expect(worst).toBeLessThan(TOL);
    expect(maxDiff(solver.positions, r)).toBeGreaterThan(1e-3); // it moved: the comparison is not of two rest states
  });

  it('FIRE: Bitzek step control, then v += dt M⁻¹F, v ← (1−α)v + α|v|_M M⁻¹F/|F|_M⁻¹, x += dt v', () => {
    const o = FIRE_DEFAULTS;
    const solver = new FireSolver();
    const mass = gershgorinMasses(model, params, r, pins);
    const x = Float64Array.from(r), v = new Float64Array(r.length), f = new Float64Array(r.length);
    const st = createEvalState(model);
    placeFixed(x, v);
    let dt = o.dtStart, alpha = o.alphaStart, positive = 0, restarts = 0;
    const worst = compare(solver, (ff, changed) => {
      if (changed) { v.fill(0); dt = o.dtStart; alpha = o.alphaStart; positive = 0; } // the restart rule
      forcesAt(model, ff, x, f, st);
      f[0] = f[1] = f[2] = 0; // the fixed node
      let P = 0, moving = false;
      for (let i = 0; i < x.length; i++) { P += f[i] * v[i]; moving ||= v[i] !== 0; }
      if (P > 0) {
        positive++;
        if (positive > o.nMin) { dt = Math.min(dt * o.fInc, o.dtMax); alpha *= o.fAlpha; }
      } else if (moving) {
        v.fill(0); dt = Math.max(dt * o.fDec, o.dtMin); alpha = o.alphaStart; positive = 0; restarts++;
      }
      for (let i = 0; i < x.length; i++) v[i] += (dt * f[i]) / mass[Math.floor(i / 3)];
      let vM = 0, fMinv = 0;
      for (let i = 0; i < x.length; i++) {
        const mi = mass[Math.floor(i / 3)];
        vM += mi * v[i] * v[i];
        fMinv += (f[i] * f[i]) / mi;
      }
      if (fMinv > 0) {
        const scale = Math.sqrt(vM) / Math.sqrt(fMinv);
        for (let i = 0; i < x.length; i++) v[i] = (1 - alpha) * v[i] + (alpha * scale * f[i]) / mass[Math.floor(i / 3)];
      }
      for (let i = 0; i < x.length; i++) x[i] += dt * v[i];
      return { x, v };
    });
    expect(worst).toBeLessThan(TOL);
    expect(solver.mixing).toBeCloseTo(alpha, 12);
    expect(solver.timeStep).toBeCloseTo(dt, 12);
    expect(solver.restarts).toBe(restarts);
  });

  it('heavy ball: v ← β v + dt M⁻¹F, x += dt v', () => {
    const beta = 0.9, dt = 0.8;
    const solver = new HeavyBallSolver(beta, dt);
    const mass = gershgorinMasses(model, params, r, pins);
    const x = Float64Array.from(r), v = new Float64Array(r.length), f = new Float64Array(r.length);
    const st = createEvalState(model);
    placeFixed(x, v);
    const worst = compare(solver, (ff, changed) => {
      if (changed) v.fill(0);
      forcesAt(model, ff, x, f, st);
      f[0] = f[1] = f[2] = 0;
      for (let i = 0; i < x.length; i++) {
        v[i] = beta * v[i] + (dt * f[i]) / mass[Math.floor(i / 3)];
        x[i] += dt * v[i];
      }
      return { x, v };
    });
    expect(worst).toBeLessThan(TOL);
  });
});

describe('restart rule (restartRule.ts)', () => {
  const moving = (s: CpuSolver | FireSolver | HeavyBallSolver) => s.velocities.some((t, i) => t !== 0 && !isFixed(Math.floor(i / 3)));
  const changes: [string, (s: CpuSolver | FireSolver | HeavyBallSolver) => void][] = [
    ['fold percent', (s) => s.setFoldPercent(70)],
    ['params', (s) => s.setParams({ kFold: 0.9 })],
    ['pins', (s) => s.setPins([pins[0]])],
    ['plasticity', (s) => s.setPlasticity({ mode: 'pattern', yieldDeg: 20 })],
  ];
  for (const [what, change] of changes) {
    it(`a change of ${what} zeroes a relaxation's velocity and keeps the explicit one's; a repeat changes nothing`, () => {
      for (const s of [new CpuSolver(), new FireSolver(), new HeavyBallSolver()]) {
        s.load(model);
        s.setPins(pins);
        s.setFoldPercent(60);
        s.step(30);
        expect(moving(s)).toBe(true);
        // Repeated values are no change (FIRE would lose its momentum every frame a slider sits still).
        s.setFoldPercent(60);
        s.setParams({ ...s.currentParams });
        s.setPins(pins.map((p) => ({ ...p })));
        expect(moving(s)).toBe(true);
        change(s);
        expect(moving(s)).toBe(s instanceof CpuSolver);
      }
    });
  }
});

describe('pulls (cpuIntegrator.ts)', () => {
  it('a pull list that shrinks acts as the shorter list: the dropped pull leaves no force behind', () => {
    const at = (node: number, dz: number, stiffness: number): Pin => ({
      node, x: model.restPositions[3 * node], y: model.restPositions[3 * node + 1], z: model.restPositions[3 * node + 2] + dz, stiffness,
    });
    const run = (second: Pin[]) => {
      const s = new CpuSolver();
      s.load(model);
      s.setParams({ ...DEFAULT_PARAMS });
      s.setPins([at(4, 0.2, 5), at(10, -0.3, 7)]);
      s.step(20);
      s.setPins(second);
      s.step(20);
      return Array.from(s.positions);
    };
    // The second list drops the pull on node 10; a zero-stiffness pull there adds exactly no force, so both runs must
    // agree bit for bit. A stale pull left in the reused arrays would keep pulling node 10 in the first run only.
    const dropped = run([at(4, 0.2, 5)]);
    const zeroed = run([at(4, 0.2, 5), at(10, -0.3, 0)]);
    expect(dropped).toEqual(zeroed);
    expect(dropped).not.toEqual(run([at(4, 0.2, 5), at(10, -0.3, 7)])); // node 10's pull does move the sheet
  });
});
