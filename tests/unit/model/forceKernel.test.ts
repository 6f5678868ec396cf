// The fast force kernel (forces.ts `evaluate`, forceKernel.ts) against the readable reference (`evaluateReference`)
// on real patterns, folded, randomly perturbed, past ±π, with degenerate faces, U creases and every term alone.
//
// What may differ, and the tolerances that follow from it:
// - Beams and hinges do the reference's floating-point operations in its order: their forces and the unwrapped
//   angle state must be bit-identical (asserted exactly).
// - Faces: the normal is computed once per face instead of once per corner, α − α0 comes from a series of the
//   rotated atan2 form instead of atan2 minus α0, and the corner sums are regrouped. Each changes a corner's
//   α − α0 by a few ulp of π (δ ≈ 1e-15 rad) and its gradient by a few ulp; a node's face force then moves by at
//   most Σ over its faces of kFace·δ·|∇α| with |∇α| ≤ 2/(shortest side). The bound below uses δ = 8 ulp(π).
// - Energy: the kernel sums each kind of term on its own before adding (the reference adds every term to one
//   running total), so the totals differ by up to (number of terms)·ulp(E), plus Σ kFace·|α − α0|·δ from faces.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { createEvalState, evaluate, evaluateReference } from '../../../app/model/forces.ts';
import { foldAngle } from '../../../app/model/creaseForces.ts';
import { CREASE_FREE, DEFAULT_PARAMS, type OrigamiModel, type SolverParams } from '../../../app/model/types.ts';
import { singleCrease } from './patterns.ts';
import { rng } from './rng.ts';
import { ORIGAMI_SIMULATOR_DIR } from '../../fixtures/reference.ts';

const REF = ORIGAMI_SIMULATOR_DIR;
const load = (file: string) =>
  compileModel(importPattern(readFileSync(join(REF, file), 'utf8'), { filename: file }).fold);

const PATTERNS: [string, OrigamiModel][] = [
  ['BoxPleatPyramid.fold', load('Pleating/BoxPleatPyramid.fold')],
  ['traditionalCrane.svg', load('Origami/traditionalCrane.svg')],
  ['waterbomb.svg', load('Tessellations/waterbomb.svg')],
];

const ULP_PI = 2 ** -51; // spacing of doubles in [2, 4)
const DELTA = 8 * ULP_PI;

/** Per-component bound on the face part of the difference (header): kFace·δ·Σ_faces∋node 2/(shortest side). */
function faceBound(model: OrigamiModel, x: Float64Array, kFace: number): Float64Array {
  const out = new Float64Array(3 * model.nodeCount);
  const side = (p: number, q: number) => {
    const dx = x[3 * p] - x[3 * q], dy = x[3 * p + 1] - x[3 * q + 1], dz = x[3 * p + 2] - x[3 * q + 2];
    return Math.sqrt(dx * dx + dy * dy + dz * dz);
  };
  for (let t = 0; t < model.faceCount; t++) {
    const [a, b, c] = model.faces.subarray(3 * t, 3 * t + 3);
    const shortest = Math.min(side(a, b), side(b, c), side(c, a));
    // A face with a zero-length side takes the reference's own per-corner path: its forces are exact.
    if (shortest === 0) continue;
    const g = (kFace * DELTA * 2) / shortest;
    for (const n of [a, b, c]) for (let d = 0; d < 3; d++) out[3 * n + d] += g;
  }
  return out;
}

interface Outcome { energy: number; forces: Float64Array; angles: Float64Array }

function run(
  ev: typeof evaluate, model: OrigamiModel, params: SolverParams, ff: number, x: Float64Array, angles?: Float64Array,
): Outcome {
  const forces = new Float64Array(3 * model.nodeCount);
  const state = createEvalState(model);
  if (angles) state.creaseAngle.set(angles);
  const energy = ev(model, params, ff, x, forces, state);
  return { energy, forces, angles: state.creaseAngle };
}

/** The fast kernel agrees with the reference at (x, angles) within the header's bounds; returns the worst ratio. */
function expectAgree(model: OrigamiModel, params: SolverParams, ff: number, x: Float64Array, angles?: Float64Array): number {
  const ref = run(evaluateReference, model, params, ff, x, angles);
  const fast = run(evaluate, model, params, ff, x, angles);
  expect(fast.angles).toEqual(ref.angles);
  const bound = faceBound(model, x, params.kFace);
  // Face terms are added onto the beam and hinge sum: each addition of a slightly different face term can round to
  // a neighbouring double, an ulp of the partial sums; ≤ ~8 faces a node, so 16 ulp of the larger of the two sums.
  const noFace = params.kFace === 0 ? ref : run(evaluateReference, model, { ...params, kFace: 0 }, ff, x, angles);
  let worst = 0;
  for (let i = 0; i < ref.forces.length; i++) {
    const diff = Math.abs(fast.forces[i] - ref.forces[i]);
    const tol = bound[i] + 16 * Number.EPSILON * Math.max(Math.abs(noFace.forces[i]), Math.abs(ref.forces[i]));
    worst = Math.max(worst, diff / (tol + 1e-300));
    if (params.kFace === 0) expect(fast.forces[i]).toBe(ref.forces[i]);
  }
  expect(worst).toBeLessThanOrEqual(1);
  const terms = model.beamCount + model.creaseCount + 3 * model.faceCount;
  const energyTol = terms * Number.EPSILON * Math.abs(ref.energy) + params.kFace * 3 * model.faceCount * Math.PI * DELTA;
  expect(Math.abs(fast.energy - ref.energy)).toBeLessThanOrEqual(energyTol);
  // Energy without forces and without a state: the same answers.
  expect(Math.abs(evaluate(model, params, ff, x, null) - evaluateReference(model, params, ff, x, null))).toBeLessThanOrEqual(energyTol);
  return worst;
}

const foldedCache = new Map<OrigamiModel, { x: Float64Array; angles: Float64Array }>();

/** Positions and unwrapped angles after 200 explicit steps toward 60 % (once per model: the box pleat is slow). */
function folded(model: OrigamiModel) {
  let out = foldedCache.get(model);
  if (!out) {
    const s = new CpuSolver();
    s.load(model);
    s.setFoldPercent(60);
    s.step(200);
    out = { x: Float64Array.from(s.positions), angles: Float64Array.from(s.creaseAngles) };
    foldedCache.set(model, out);
  }
  return out;
}

function perturbed(x: Float64Array, amplitude: number, seed: number): Float64Array {
  const r = rng(seed);
  return x.map((v) => v + amplitude * (2 * r() - 1));
}

describe('fast force kernel = reference', () => {
  for (const [name, model] of PATTERNS) {
    it(`${name}: at rest, unfolded, exactly the reference (zero face forces: the kernel's rest frame)`, () => {
      const ref = run(evaluateReference, model, DEFAULT_PARAMS, 0, model.restPositions);
      const fast = run(evaluate, model, DEFAULT_PARAMS, 0, model.restPositions);
      expect(fast.forces).toEqual(ref.forces);
      expect(fast.energy).toBe(ref.energy);
      expect(fast.angles).toEqual(ref.angles);
    });

    it(`${name}: rest, folded and perturbed states, default params`, () => {
      expectAgree(model, DEFAULT_PARAMS, 0.5, model.restPositions);
      const { x, angles } = folded(model);
      expectAgree(model, DEFAULT_PARAMS, 0.5, x, angles);
      expectAgree(model, DEFAULT_PARAMS, -0.8, x, angles);
      // Large enough that face angles move by ~0.1 rad (past the series' range on some corners: both paths run).
      for (const a of [1e-3, 3e-2]) expectAgree(model, DEFAULT_PARAMS, 0.5, perturbed(x, a, 11), angles);
    });

    it(`${name}: each term alone, kFace 0, U creases, parameters changed between calls`, () => {
      const { x, angles } = folded(model);
      const xp = perturbed(x, 1e-2, 5);
      for (const p of [
        { EA: 0, kFold: 0, kFacet: 0 }, { EA: 0, kFace: 0, kFacet: 0 }, { EA: 0, kFace: 0, kFold: 0 },
        { kFace: 0 }, { EA: 55, kFold: 3, kFacet: 0.01, kFace: 2 },
      ]) expectAgree(model, { ...DEFAULT_PARAMS, ...p }, 0.7, xp, angles);
      // A third of the creases free (U): a new model object, so the kernel's tables must follow it.
      const kinds = Uint8Array.from(model.creaseKind, (k, c) => (c % 3 === 0 ? CREASE_FREE : k));
      expectAgree({ ...model, creaseKind: kinds }, DEFAULT_PARAMS, 0.7, xp, angles);
      // A params object edited in place between calls is seen too.
      const params = { ...DEFAULT_PARAMS };
      expectAgree(model, params, 0.7, xp, angles);
      params.EA = 7;
      params.kFacet = 2;
      expectAgree(model, params, 0.7, xp, angles);
    });

    it(`${name}: unwrapped angles several turns away and near ±π`, () => {
      const { x, angles } = folded(model);
      const r = rng(3);
      // The state off by whole turns plus noise (the unwrap's fmod path), and by ±(π − small) (its branch choice).
      const turns = angles.map((a) => a + 2 * Math.PI * Math.round(6 * r() - 3) + 0.3 * (r() - 0.5));
      const nearPi = angles.map((a) => a + (r() < 0.5 ? 1 : -1) * (Math.PI - 1e-9 * r()));
      expectAgree(model, DEFAULT_PARAMS, 0.5, x, turns);
      expectAgree(model, DEFAULT_PARAMS, 0.5, x, nearPi);
    });

    it(`${name}: degenerate faces (a side of length 0, collinear corners)`, () => {
      const { x, angles } = folded(model);
      const xd = Float64Array.from(x);
      for (let t = 0; t < model.faceCount; t += 97) {
        const [a, b, c] = model.faces.subarray(3 * t, 3 * t + 3);
        for (let d = 0; d < 3; d++) {
          if (t % 2 === 0) xd[3 * b + d] = xd[3 * a + d]; // p1 onto p0
          else xd[3 * c + d] = 0.5 * (xd[3 * a + d] + xd[3 * b + d]); // p2 on the side p0–p1
        }
      }
      const ref = run(evaluateReference, model, DEFAULT_PARAMS, 0.5, xd, angles);
      const fast = run(evaluate, model, DEFAULT_PARAMS, 0.5, xd, angles);
      expect(fast.forces.every(Number.isFinite)).toBe(true);
      expect(Number.isFinite(fast.energy)).toBe(true);
      expectAgree(model, DEFAULT_PARAMS, 0.5, xd, angles);
      expect(Math.abs(fast.energy - ref.energy)).toBeLessThan(1e-9 * Math.abs(ref.energy));
    });
  }

  it('face rest angles that are not those of the rest positions (prestressed faces) are kept', () => {
    // The kernel measures corner angles against its own rest frame plus an offset where faceRestAngles differ by
    // more than rounding: a model edited to 0.02 rad off on every fifth corner must still match the reference.
    const [, base] = PATTERNS[1];
    const model = { ...base, faceRestAngles: base.faceRestAngles.map((a, o) => (o % 5 === 0 ? a + 0.02 : a)) };
    const rest = run(evaluateReference, model, DEFAULT_PARAMS, 0, model.restPositions);
    expect(rest.forces.some((v) => Math.abs(v) > 1e-4)).toBe(true); // the prestress is felt
    expectAgree(model, DEFAULT_PARAMS, 0, model.restPositions);
    const { x, angles } = folded(base);
    expectAgree(model, DEFAULT_PARAMS, 0.6, perturbed(x, 1e-2, 4), angles);
  });

  it('a single hinge folded through ±π: the same unwrapped angle past π', () => {
    const model = compileModel(singleCrease('V', 180), { scale: 1 });
    const x = Float64Array.from(model.restPositions);
    const [i, j, k, l] = model.creases;
    let angle: Float64Array = model.creaseRestAngle.slice();
    // Rotate flap i about the hinge j–k (along x) in steps of 0.3 rad up to 1.2 turns; the state carries the turn.
    const [hy, hz] = [x[3 * j + 1], x[3 * j + 2]];
    const [y0, z0] = [x[3 * i + 1] - hy, x[3 * i + 2] - hz];
    for (let phi = 0; phi < 2.4 * Math.PI; phi += 0.3) {
      x[3 * i + 1] = hy + y0 * Math.cos(phi) - z0 * Math.sin(phi);
      x[3 * i + 2] = hz + y0 * Math.sin(phi) + z0 * Math.cos(phi);
      expectAgree(model, DEFAULT_PARAMS, 1, x, angle);
      angle = run(evaluate, model, DEFAULT_PARAMS, 1, x, angle).angles;
    }
    expect(Math.abs(angle[0])).toBeGreaterThan(2 * Math.PI); // it did go past a whole turn
    expect(Math.abs(foldAngle(x, i, j, k, l))).toBeLessThanOrEqual(Math.PI);
  });

  it('the face bound is tight: far below the face forces it guards', () => {
    // Guard on the test itself: with faces alone at a perturbed state, the bound is under 1e-11 of the largest face
    // force, so a wrong face term (an error of that size or more) would break it.
    const [, model] = PATTERNS[1];
    const { x, angles } = folded(model);
    const xp = perturbed(x, 1e-2, 9);
    const params = { ...DEFAULT_PARAMS, EA: 0, kFold: 0, kFacet: 0 };
    const ref = run(evaluateReference, model, params, 0.5, xp, angles);
    const fmax = ref.forces.reduce((m, v) => Math.max(m, Math.abs(v)), 0);
    const bmax = faceBound(model, xp, params.kFace).reduce((m, v) => Math.max(m, v), 0);
    expect(bmax).toBeLessThan(1e-11 * fmax);
  });
});
