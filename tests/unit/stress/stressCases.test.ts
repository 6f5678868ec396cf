// The stress sweep's own pieces, held to closed-form geometry: the slivers have the aspect ratio they claim, a
// flipped start really inverts its triangle, a collinear one really has zero area, the noise stays in its bound,
// and the runner does report a divergence when there is one (so the sweep's "ok" can fail).
import { describe, expect, it } from 'vitest';
import { buildSweep, initialPositions, modelOf, runCpu, type PatternKey, type StressCase } from '../../../bench/stressCases.ts';
import type { OrigamiModel } from '../../../app/model/types.ts';

/** Smallest height / longest side over the model's triangles, at rest. */
function worstAspect(m: OrigamiModel): number {
  let worst = Infinity;
  const p = m.restPositions;
  for (let t = 0; t < m.faceCount; t++) {
    const [a, b, c] = [m.faces[3 * t], m.faces[3 * t + 1], m.faces[3 * t + 2]];
    const u = [0, 1, 2].map((d) => p[3 * b + d] - p[3 * a + d]);
    const v = [0, 1, 2].map((d) => p[3 * c + d] - p[3 * a + d]);
    const w = [0, 1, 2].map((d) => p[3 * c + d] - p[3 * b + d]);
    const cross = Math.hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]);
    const lmax = Math.max(Math.hypot(...u), Math.hypot(...v), Math.hypot(...w));
    worst = Math.min(worst, cross / lmax / lmax); // height / longest side
  }
  return worst;
}

/** z of (b − a) × (c − a): twice the signed area seen from +z (the sheet is flat in x–y at rest). */
function signedArea2(x: Float64Array, m: OrigamiModel, t: number): number {
  const [a, b, c] = [m.faces[3 * t], m.faces[3 * t + 1], m.faces[3 * t + 2]];
  return (x[3 * b] - x[3 * a]) * (x[3 * c + 1] - x[3 * a + 1]) - (x[3 * b + 1] - x[3 * a + 1]) * (x[3 * c] - x[3 * a]);
}

describe('patterns', () => {
  it.each([
    ['sliver-hinge-1e-3', 1e-3],
    ['sliver-hinge-1e-2', 1e-2],
  ] as const)('%s has a flap of aspect 1 : %s', (key, h) => {
    // Sliver (½,0), (½+h,½), (½,1): height h over the unit hinge. 1e-9 covers float rounding of the frame.
    expect(worstAspect(modelOf(key))).toBeCloseTo(h, 9);
  });
  it.each(['miura-thin-b1e-3', 'miura-skew-g1e-3'] as const)('%s has slivers near 1:1000', (key: PatternKey) => {
    const r = worstAspect(modelOf(key));
    // b = 0.001 (or sin γ ≈ 0.001) over unit sides: half-panel triangles of aspect ~0.5e-3…1e-3.
    expect(r).toBeLessThan(1.5e-3);
    expect(r).toBeGreaterThan(1e-4);
  });
  it('the hole grid has 16 triangles (9 squares less one, two each) and 16 nodes', () => {
    const m = modelOf('hole-grid');
    expect(m.faceCount).toBe(16);
    expect(m.nodeCount).toBe(16);
  });
  it('the library kirigami and pop-up import to triangles with cuts (more nodes than the file: cut sides split)', () => {
    expect(modelOf('kirigami-lattice').faceCount).toBeGreaterThan(0);
    expect(modelOf('popup-box').nodeCount).toBeGreaterThan(12);
  });
});

describe('initial states', () => {
  const m = modelOf('miura2');
  const face = 5;
  it('flip inverts the chosen triangle (signed area changes sign, same magnitude)', () => {
    const a0 = signedArea2(m.restPositions, m, face);
    const a1 = signedArea2(initialPositions(m, { kind: 'flip', face, corner: 0, depth: 1 }), m, face);
    expect(a0).toBeGreaterThan(0);
    expect(a1).toBeCloseTo(-a0, 12); // a reflection across the opposite side: exact up to rounding
  });
  it('depth 0 puts the node on its opposite side (zero area)', () => {
    const a = signedArea2(initialPositions(m, { kind: 'flip', face, corner: 0, depth: 0 }), m, face);
    expect(Math.abs(a)).toBeLessThan(1e-15);
  });
  it('perturbation moves every coordinate by at most amplitude × shortest beam, and is reproducible', () => {
    const lmin = Math.min(...m.beamRestLength);
    const x = initialPositions(m, { kind: 'perturb', amplitude: 0.5, seed: 2 });
    const y = initialPositions(m, { kind: 'perturb', amplitude: 0.5, seed: 2 });
    let maxd = 0;
    for (let t = 0; t < x.length; t++) maxd = Math.max(maxd, Math.abs(x[t] - m.restPositions[t]));
    expect(maxd).toBeLessThanOrEqual(0.5 * lmin);
    expect(maxd).toBeGreaterThan(0.4 * lmin); // 75 uniform draws: the largest is near the bound
    expect(Array.from(x)).toEqual(Array.from(y));
  });
});

describe('the runner', () => {
  const c: StressCase = {
    id: 't', group: 't', pattern: 'miura2', params: { damping: 0, dtFactor: 8 },
    init: { kind: 'rest' }, schedule: [100, -100], batches: 4, batchSteps: 150,
  };
  it('reports a divergence when dt is far past stability (dtFactor 8, undamped; linear limit 5.2)', () => {
    const r = runCpu(c);
    expect(r.diverged).toBe(true);
    expect(r.divergedAt).toBeGreaterThan(0);
    expect(r.steps).toBe(r.divergedAt); // stops there by default
  });
  it('run to the end, the unguarded explicit solver lets Inf/NaN reach its positions, and the runner counts it', () => {
    const r = runCpu(c, 'explicit', false);
    expect(r.steps).toBe(600);
    expect(r.nanRenderedSteps).toBeGreaterThan(0);
  });
  it('the quick sweep covers every axis of the issue', () => {
    const s = buildSweep(true);
    const groups = new Set(s.cases.map((x) => x.group));
    for (const g of ['material', 'sliver', 'flipped', 'degenerate', 'perturbed', 'holes/cuts']) expect(groups).toContain(g);
    const eas = s.materials.map((x) => x.params.EA).filter((x) => x !== undefined);
    expect(Math.min(...(eas as number[]))).toBe(1);
    expect(Math.max(...(eas as number[]))).toBe(1e6);
  });
});
