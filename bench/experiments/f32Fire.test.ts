// The float32 emulation of GPU FIRE (bench/experiments/f32Fire.ts, bench/experiments/f32Forces.ts) on the stiff 4×4 Miura: what the GPU
// showed (tests/browser/gpuFire.test.ts) must show here too, or the emulation is no guide for the shaders.
// Oracle: the same FIRE in float64 against the Newton reference.
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../app/model/compile.ts';
import { solveStatic } from '../../app/model/staticSolver.ts';
import { miuraOri } from '../../patterns/generators/miura.ts';
import { STIFF_PARAMS } from '../cpu.ts';
import { runMode } from './f32Fire.ts';

describe('emulated float32 GPU FIRE, stiff 4×4 Miura, 50 %', () => {
  const model = compileModel(miuraOri({ cellsX: 4, cellsY: 4, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
  const ref = solveStatic(model, STIFF_PARAMS, 50).positions;
  const steps = 5000;
  const f64 = runMode(model, ref, 'f64', steps, 500);

  it('float64 reaches 1e-3 (the oracle run)', () => {
    expect(f64.to1e3).not.toBeNull(); // measured 4,500
  });

  it('float32 storage and geometry stall above 5e-3 (as the GPU did: 1.6e-2)', () => {
    const r = runMode(model, ref, 'gpu-hi', steps, 500);
    expect(r.final).toBeGreaterThan(5e-3);
  });

  it('compensated storage with two-float stretch and hinge follows float64: same sample to 1e-3, restarts within 2', () => {
    const r = runMode(model, ref, 'kahan-two-float-all', steps, 500);
    expect(r.to1e3).toBe(f64.to1e3);
    // The forces agree with float64 to ~1e-7 of themselves, so P's sign is decided alike except where P is
    // itself within rounding of 0: a restart or two may differ, not hundreds (beams-only two-float: 326).
    expect(Math.abs(r.restarts - f64.restarts)).toBeLessThanOrEqual(2);
  });
});
