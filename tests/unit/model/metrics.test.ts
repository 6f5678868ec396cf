// Metrics against closed forms: uniform stretch gives strain s everywhere, Kabsch undoes any rigid motion
// (and not a reflection), residual vanishes at rest and scales with the drive.
import { describe, expect, it } from 'vitest';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { alignedError, beamStrain, creaseAngles, foldAngleErrors, kineticEnergy, maxMean, nodeStrain, residual } from '../../../app/model/metrics.ts';
import { DEFAULT_PARAMS } from '../../../app/model/types.ts';
import { rng } from './rng.ts';

const { pattern, folded } = miuraOri({ cellsX: 2, cellsY: 2, a: 1, b: 1, gamma: Math.PI / 3, theta: Math.PI / 6 });
const model = compileModel(pattern);

describe('metrics', () => {
  it('uniform stretch by 1 + s gives strain s on every beam and node', () => {
    const x = model.restPositions.map((v) => v * 1.03);
    for (const s of beamStrain(model, x)) expect(s).toBeCloseTo(0.03, 14);
    for (const s of nodeStrain(model, x)) expect(s).toBeCloseTo(0.03, 14);
    const mm = maxMean(nodeStrain(model, x));
    expect(mm.max).toBeCloseTo(0.03, 14);
    expect(mm.mean).toBeCloseTo(0.03, 14);
  });

  it('Kabsch alignment removes a rigid motion exactly and leaves a reflection', () => {
    const r = rng(5);
    const ref = Float64Array.from(folded);
    // Random rotation from a random unit quaternion, plus a shift.
    let [w, a, b, c] = [r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5];
    const nq = Math.hypot(w, a, b, c); w /= nq; a /= nq; b /= nq; c /= nq;
    const R = [
      1 - 2 * (b * b + c * c), 2 * (a * b - w * c), 2 * (a * c + w * b),
      2 * (a * b + w * c), 1 - 2 * (a * a + c * c), 2 * (b * c - w * a),
      2 * (a * c - w * b), 2 * (b * c + w * a), 1 - 2 * (a * a + b * b),
    ];
    const moved = new Float64Array(ref.length);
    for (let v = 0; v < ref.length / 3; v++) {
      for (let i = 0; i < 3; i++) moved[3 * v + i] = R[3 * i] * ref[3 * v] + R[3 * i + 1] * ref[3 * v + 1] + R[3 * i + 2] * ref[3 * v + 2] + [3, -2, 7][i];
    }
    expect(alignedError(moved, ref).max).toBeLessThan(1e-12);
    // Mirror image (z → −z) of a non-planar shape cannot be rotated back: error of the order of its height.
    const mirror = ref.map((v, t) => (t % 3 === 2 ? -v : v));
    expect(alignedError(mirror, ref).max).toBeGreaterThan(0.1);
    // A single node displaced by d among N: rms ≈ d/√N at most (alignment can only reduce it).
    const bumped = Float64Array.from(ref);
    bumped[2] += 0.01;
    expect(alignedError(bumped, ref).rms).toBeLessThanOrEqual(0.01 / Math.sqrt(ref.length / 3) + 1e-15);
  });

  it('fold-angle errors and residual: zero at the rigid state with its own targets', () => {
    const x = folded.map((v) => v / model.scale);
    const angles = creaseAngles(model, x);
    expect(Math.max(...foldAngleErrors(model, 1, angles))).toBeLessThan(1e-12);
    const res = residual(model, DEFAULT_PARAMS, 1, x, { state: { creaseAngle: angles } });
    expect(res.relative).toBeLessThan(1e-12);
    expect(res.scale).toBeGreaterThan(0); // floored by the drive at the flat rest state
    // At the flat rest state, half-driven: nothing cancels, so the relative residual is O(1).
    expect(residual(model, DEFAULT_PARAMS, 0.5, model.restPositions).relative).toBeGreaterThan(0.05);
  });

  it('kinetic energy is ½ Σ m v²', () => {
    const v = new Float64Array(3 * model.nodeCount).fill(0);
    v[0] = 3; v[4] = 4;
    expect(kineticEnergy(model, v)).toBeCloseTo(0.5 * 9 + 0.5 * 16, 15);
  });
});
