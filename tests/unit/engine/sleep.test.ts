// The rest-detection logic of app/engine/sleep.ts: thresholds, the two-check rule with epochs, wake
// classification, the per-second counter, and (the physics oracle) that "asleep" on the CPU solver means the sheet
// has no visible motion left to make.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../../../app/model/types.ts';
import { evaluate } from '../../../app/model/forces.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import {
  cpuRestSample,
  isAtRest,
  PerSecondCounter,
  restThresholds,
  settingsChange,
  SleepController,
  type SceneSettings,
} from '../../../app/engine/sleep.ts';

function libraryModel(name: string): OrigamiModel {
  const path = resolve(__dirname, '../../../patterns/library', `${name}.fold`);
  return compileModel(importPattern(readFileSync(path, 'utf8'), { filename: `${name}.fold` }).fold);
}

const T = { kinetic: 1e-9, residual: 1e-4 };
const rest = { kinetic: 1e-12, residual: 1e-6 };
const moving = { kinetic: 1e-3, residual: 1e-6 };

describe('SleepController', () => {
  test('asleep only after two consecutive at-rest samples; a moving sample in between restarts the count', () => {
    const s = new SleepController(2);
    s.thresholds = T;
    expect(s.observe(rest, s.epoch)).toBe(false);
    expect(s.observe(moving, s.epoch)).toBe(false);
    expect(s.restStreak).toBe(0);
    expect(s.observe(rest, s.epoch)).toBe(false);
    expect(s.observe(rest, s.epoch)).toBe(true);
    expect(s.asleep).toBe(true);
    expect(s.checks).toBe(4);
  });

  test('a wake starts a new epoch: samples taken before it never count, even when they arrive later', () => {
    const s = new SleepController(2);
    s.thresholds = T;
    const before = s.epoch;
    s.observe(rest, before);
    s.wake('fold');
    expect(s.asleep).toBe(false);
    expect(s.lastWake).toBe('fold');
    expect(s.epoch).not.toBe(before);
    // Two stale at-rest samples (async GPU reads issued before the change) land after it: ignored.
    expect(s.observe(rest, before)).toBe(false);
    expect(s.observe(rest, before)).toBe(false);
    expect(s.restStreak).toBe(0);
    expect(s.checks).toBe(1);
    // Fresh ones count again.
    s.observe(rest, s.epoch);
    expect(s.observe(rest, s.epoch)).toBe(true);
  });

  test('waking a sleeping model makes it step again until two new at-rest samples', () => {
    const s = new SleepController(2);
    s.thresholds = T;
    s.observe(rest, s.epoch);
    s.observe(rest, s.epoch);
    expect(s.asleep).toBe(true);
    for (const reason of ['pins', 'params', 'load', 'reset', 'solver', 'step', 'resume', 'recovery'] as const) {
      s.wake(reason);
      expect(s.asleep).toBe(false);
      expect(s.observe(rest, s.epoch)).toBe(false);
      expect(s.observe(rest, s.epoch)).toBe(true);
    }
    expect(s.wakes).toBe(8);
  });

  test('NaN is never rest; the sample must be strictly under both thresholds', () => {
    expect(isAtRest({ kinetic: NaN, residual: 0 }, T)).toBe(false);
    expect(isAtRest({ kinetic: 0, residual: NaN }, T)).toBe(false);
    expect(isAtRest({ kinetic: T.kinetic, residual: 0 }, T)).toBe(false);
    expect(isAtRest({ kinetic: 0, residual: T.residual }, T)).toBe(false);
    expect(isAtRest({ kinetic: 0, residual: 0 }, T)).toBe(true);
    expect(() => new SleepController(0)).toThrow(/checksToSleep/);
  });
});

describe('cpuRestSample', () => {
  test('max ½m|v|² and max |F| over free nodes, fixed nodes left out, NaN poisons', () => {
    const mass = Float64Array.from([1, 2, 0.5]);
    const v = Float64Array.from([0, 0, 1, 3, 4, 0, 10, 0, 0]);
    const f = Float64Array.from([1, 2, 2, 0, 0, 0.5, 100, 0, 0]);
    // Hand values: node 0: ½·1·1 = 0.5, |F| 3; node 1: ½·2·25 = 25, |F| 0.5; node 2 (fixed): ½·0.5·100 = 25, |F| 100.
    const s = cpuRestSample(mass, v, f, Uint8Array.from([0, 0, 1]));
    expect(s.kinetic).toBe(25);
    expect(s.residual).toBe(3);
    const all = cpuRestSample(mass, v, f, null);
    expect(all.residual).toBe(100);
    v[4] = NaN;
    expect(Number.isNaN(cpuRestSample(mass, v, f, null).kinetic)).toBe(true);
  });
});

describe('restThresholds', () => {
  const m = libraryModel('miura-ori');
  test('kinetic scales with EA·L̄, residual with the crease stiffness; float32 adds a floor that grows with EA', () => {
    const base = restThresholds(m, DEFAULT_PARAMS);
    const twice = restThresholds(m, { ...DEFAULT_PARAMS, EA: 2 * DEFAULT_PARAMS.EA, kFold: 2 * DEFAULT_PARAMS.kFold, kFacet: 2 * DEFAULT_PARAMS.kFacet });
    // Linear in the stiffness scale (same model): a material twice as stiff needs twice the force to move.
    expect(twice.kinetic / base.kinetic).toBeCloseTo(2, 12);
    expect(twice.residual / base.residual).toBeCloseTo(2, 12);
    let mean = 0;
    for (let b = 0; b < m.beamCount; b++) mean += m.beamRestLength[b] / m.beamCount;
    expect(base.residual).toBeCloseTo(1e-4 * DEFAULT_PARAMS.kFold * mean, 15);
    const f32 = restThresholds(m, DEFAULT_PARAMS, { float32: true });
    expect(f32.residual).toBeGreaterThanOrEqual(base.residual);
    const stiff = restThresholds(m, { ...DEFAULT_PARAMS, EA: 1e5 }, { float32: true });
    expect(stiff.residual).toBeGreaterThan(100 * f32.residual);
    // No stiffness at all: still positive, finite thresholds (never "rest only at exactly 0").
    const none = restThresholds(m, { EA: 0, kFold: 0, kFacet: 0, kFace: 0 });
    expect(none.kinetic).toBeGreaterThan(0);
    expect(none.residual).toBeGreaterThan(0);
  });

  test('an exact equilibrium stored in float32 is at rest only under the float32 floor', () => {
    // Rounding the Newton solution to float32 alone leaves max |F| ≈ 3e-5, 9× the float64 threshold and 50× under
    // the float32 floor: without the floor a GPU solver could never sleep (docs/NUMERICS.md §Float32 residuals).
    const model = compileModel(miuraOri({ cellsX: 10, cellsY: 10, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
    const ref = solveStatic(model, DEFAULT_PARAMS, 50);
    expect(ref.converged).toBe(true);
    const f = new Float64Array(3 * model.nodeCount);
    const stored = Float64Array.from(ref.positions, Math.fround);
    evaluate(model, DEFAULT_PARAMS, 0.5, stored, f, { creaseAngle: ref.creaseAngles });
    const sample = cpuRestSample(model.nodeMass, new Float64Array(f.length), f, null);
    expect(isAtRest(sample, restThresholds(model, DEFAULT_PARAMS))).toBe(false);
    expect(isAtRest(sample, restThresholds(model, DEFAULT_PARAMS, { float32: true }))).toBe(true);
  });
});

describe('settingsChange', () => {
  const base: SceneSettings = { foldPercent: 0, params: DEFAULT_PARAMS, paused: false, solver: 'gpu', strain: false, stepsPerFrame: 200 };
  test('solver-relevant changes wake, view-only ones only ask for a frame, others nothing', () => {
    expect(settingsChange(base, { ...base, foldPercent: 10 })).toBe('fold');
    expect(settingsChange(base, { ...base, params: { ...DEFAULT_PARAMS } })).toBe('params');
    expect(settingsChange(base, { ...base, plasticity: { mode: 'hand', yieldDeg: 10 } })).toBe('params');
    expect(settingsChange(base, { ...base, solver: 'cpu' })).toBe('solver');
    expect(settingsChange({ ...base, paused: true }, base)).toBe('resume');
    expect(settingsChange(base, { ...base, paused: true })).toBe('render');
    expect(settingsChange(base, { ...base, strain: true })).toBe('render');
    expect(settingsChange(base, { ...base, stepsPerFrame: 50 })).toBe('render');
    expect(settingsChange(base, { ...base })).toBe(null);
  });
});

describe('PerSecondCounter', () => {
  test('sums the last second and reads 0 after a second with nothing', () => {
    const c = new PerSecondCounter();
    for (let t = 0; t < 2000; t += 16) c.add(t, 100);
    // Window: the 100 ms slot of t = 1999 and the nine before, i.e. t ∈ [1000, 2000): 63 frames of 16 ms.
    expect(c.total(1999)).toBe(100 * Math.ceil((2000 - 1008) / 16));
    expect(c.total(2999)).toBe(0);
    expect(c.total(5000)).toBe(0);
    c.add(5000, 3);
    expect(c.total(5050)).toBe(3);
  });
});

describe('CPU solver: asleep means no visible motion left', () => {
  // Run until the two-check rule fires, then far beyond: the rest of the motion must stay under 1e-3 of the
  // sheet (internal units, sheet size 1) — under one pixel of an 800 px view that shows the whole sheet.
  for (const [name, percent] of [['valley-fold', 100], ['waterbomb-base', 50]] as const) {
    test(`${name} at ${percent} %`, () => {
      const m = libraryModel(name);
      const solver = new CpuSolver();
      solver.load(m);
      solver.setFoldPercent(percent);
      const sleep = new SleepController(2);
      sleep.thresholds = restThresholds(m, DEFAULT_PARAMS);
      const K = 50;
      let steps = 0;
      while (!sleep.asleep && steps < 40_000) {
        solver.step(K);
        steps += K;
        sleep.observe(cpuRestSample(m.nodeMass, solver.velocities, solver.forces, null), sleep.epoch);
      }
      expect(sleep.asleep).toBe(true);
      expect(steps).toBeGreaterThan(2 * K); // not asleep at the start of a fold
      const atSleep = Float64Array.from(solver.positions);
      solver.step(40_000);
      let moved = 0;
      for (let i = 0; i < m.nodeCount; i++) {
        const d = Math.hypot(...[0, 1, 2].map((k) => solver.positions[3 * i + k] - atSleep[3 * i + k]));
        moved = Math.max(moved, d);
      }
      expect(moved).toBeLessThan(1e-3);
      // And the sheet did fold: a wake after a change finds it far from rest again.
      solver.setFoldPercent(percent / 2);
      solver.step(1);
      expect(isAtRest(cpuRestSample(m.nodeMass, solver.velocities, solver.forces, null), sleep.thresholds)).toBe(false);
    });
  }
});
