// The float32 emulation behind the GPU explicit solver's stall (bench/experiments/f32Creep.ts): with float32 storage the plain
// x += dt·v freezes short of the Newton reference once every |dt·v| is under half an ulp of |x|; the compensated
// (Kahan) update the node pass now uses does not.
import { expect, test } from 'vitest';
import { creep, ulp32 } from './f32Creep.ts';
import { compileModel } from '../../app/model/compile.ts';
import { solveStatic } from '../../app/model/staticSolver.ts';
import { DEFAULT_PARAMS } from '../../app/model/types.ts';
import { miuraOri } from '../../patterns/generators/miura.ts';

test('ulp32 is the float32 spacing: x ± ulp/2·0.99 rounds back to x, x + ulp does not', () => {
  expect(ulp32(1)).toBe(2 ** -23);
  expect(ulp32(0.3)).toBe(2 ** -25);
  expect(ulp32(-0.3)).toBe(2 ** -25);
  // Not at a power of two: there the spacing below x is half the one above (ulp32 is the one above).
  for (const x of [0.1, 0.37, 0.55, 1.7, 12.25].map(Math.fround)) {
    const u = ulp32(x);
    expect(Math.fround(x + 0.49 * u)).toBe(x);
    expect(Math.fround(x - 0.49 * u)).toBe(x);
    expect(Math.fround(x + u)).not.toBe(x);
  }
});

test('3×3 Miura, 50 %: plain float32 storage freezes (all updates lost), the compensated update keeps converging', () => {
  const model = compileModel(miuraOri({ cellsX: 3, cellsY: 3, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
  const params = { ...DEFAULT_PARAMS };
  const ref = solveStatic(model, params, 50);
  expect(ref.converged).toBe(true);
  const plain = creep(model, params, 50, ref.positions, 'f32', 10_000, 1000);
  const kahan = creep(model, params, 50, ref.positions, 'f32-kahan', 10_000, 1000);
  const [p9, p10] = plain.slice(-2);
  // Frozen: an exact fixed point (nothing moves, so forces and v stop changing), every update rounded away,
  // well short of the reference (measured 1.57e-4).
  expect(p10.error).toBe(p9.error);
  expect(p10.lost).toBe(1);
  expect(p10.medianRatio).toBeLessThan(0.5);
  expect(p10.error).toBeGreaterThan(1e-4);
  // Compensated: measured 5e-6 at 10,000 steps (float64 converges at the same rate); 3e-5 is 5× under the freeze.
  expect(kahan[kahan.length - 1].error).toBeLessThan(3e-5);
});
