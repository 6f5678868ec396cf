// CI short form of `npm run stress`: the reduced sweep on the float64 explicit solver (the paper's scheme with the
// dt rule of eqs. 7–8). Inside the rule (dtFactor ≤ 1) nothing may diverge or go non-finite; beyond it every
// divergence must be a documented limit (KNOWN_LIMITS); the bisection is held to linear stability theory.
import { describe, expect, it } from 'vitest';
import {
  buildSweep,
  isKnownLimit,
  largestStableDtFactor,
  modelOf,
  runCpu,
  STRESS_CONTACT,
  type StressCase,
} from '../../../bench/stressCases.ts';
import { evaluate } from '../../../app/model/forces.ts';
import { maxStiffness } from '../../../app/model/dt.ts';
import { DEFAULT_PARAMS } from '../../../app/model/types.ts';

// Quick sweep, shortened further for CI: at dt×2 (the only factor beyond the rule in the quick sweep) every
// divergence of the full sweep shows within 60 steps (bench/results/stress.json), so 4 × 150 steps with the fold
// target jumping ±100 % each batch sees them; slower ones (EA 1 at dt×1.5: step 671) are for `npm run stress`.
const sweep = buildSweep(true);
const cases = sweep.cases.map((c) => ({ ...c, batches: 4, batchSteps: 150 }));
const dtOf = (c: StressCase) => c.params.dtFactor ?? 1;
describe('inside the dt rule (dtFactor ≤ 1): no divergence, no NaN, at any material and geometry', () => {
  const inside = cases.filter((c) => dtOf(c) <= 1);
  it.each(inside.map((c) => [c.id, c] as const))('%s', (_id, c) => {
    const r = runCpu(c, 'explicit');
    expect(r.nanRenderedSteps).toBe(0);
    expect(r.nanSolverSteps).toBe(0);
    expect(r.diverged).toBe(false);
    expect(r.steps).toBe(c.batches * c.batchSteps);
  });
});

describe('beyond the rule (dtFactor > 1): a divergence is a documented limit', () => {
  const beyond = cases.filter((c) => dtOf(c) > 1);
  it.each(beyond.map((c) => [c.id, c] as const))('%s', (_id, c) => {
    const r = runCpu(c, 'explicit');
    if (r.diverged) expect(isKnownLimit(c), `${c.id} diverged at step ${r.divergedAt}, not documented`).not.toBeNull();
  });
});

describe('FIRE with Gershgorin masses (its own step rule) holds on the same cases', () => {
  const inside = cases.filter((c) => dtOf(c) === 1);
  it.each(inside.map((c) => [c.id, c] as const))('%s', (_id, c) => {
    const r = runCpu(c, 'fire');
    expect(r.nanRenderedSteps).toBe(0);
    expect(r.diverged).toBe(false);
  });
});

describe('with self-contact on (npm run stress -- --contact): the folding, flipped and cut cases draw no NaN', () => {
  // The geometry cases at the default material and the rule, where layers meet (flipped and perturbed Miura, holes,
  // cuts): the barrier and its step bound must not bring NaN or a blow-up. The full sweep is `npm run stress`.
  const picked = cases.filter((c) => dtOf(c) === 1 && c.group !== 'material' && c.group !== 'sliver' && !/EA=/.test(c.id));
  it('picks the flipped, degenerate, perturbed and holes/cuts cases', () => {
    expect(new Set(picked.map((c) => c.group))).toEqual(new Set(['flipped', 'degenerate', 'perturbed', 'holes/cuts']));
  });
  const touched: string[] = [];
  it.each(picked.map((c) => [c.id, c] as const))('%s', (_id, c) => {
    const r = runCpu(c, 'explicit', true, STRESS_CONTACT);
    if ((r.maxContacts ?? 0) > 0) touched.push(c.id);
    expect(r.nanRenderedSteps).toBe(0);
    expect(r.nanSolverSteps).toBe(0);
    expect(r.diverged).toBe(false);
    expect(r.steps).toBe(c.batches * c.batchSteps);
  });
  it('the barrier acted in some of them (layers did meet)', () => {
    expect(touched.length).toBeGreaterThan(0);
  });
});

/** Largest eigenvalue of the Hessian at the rest state by power iteration on finite differences of the forces. */
function restHessianMax(params = DEFAULT_PARAMS): number {
  const m = modelOf('miura2');
  const n = 3 * m.nodeCount;
  const x0 = m.restPositions, xp = new Float64Array(n), xm = new Float64Array(n);
  const fp = new Float64Array(n), fm = new Float64Array(n);
  let v = new Float64Array(n).map((_, i) => Math.sin(1 + 7 * i)); // deterministic, not orthogonal to the top mode
  let lambda = 0;
  const h = 1e-6;
  for (let it = 0; it < 400; it++) {
    let norm = Math.hypot(...v);
    for (let i = 0; i < n; i++) { v[i] /= norm; xp[i] = x0[i] + h * v[i]; xm[i] = x0[i] - h * v[i]; }
    evaluate(m, params, 0, xp, fp);
    evaluate(m, params, 0, xm, fm);
    const hv = new Float64Array(n).map((_, i) => -(fp[i] - fm[i]) / (2 * h)); // H v (masses are 1)
    norm = Math.hypot(...hv);
    lambda = hv.reduce((s, y, i) => s + y * v[i], 0);
    v = hv.map((y) => y / norm);
  }
  return lambda;
}

describe('the bisection agrees with linear stability theory', () => {
  it('undamped, from a tiny perturbation of rest: largest stable dtFactor = 4π ω_rule / ω_max', () => {
    // Symplectic Euler on ẍ = −ω² x is stable iff ω dt < 2; the rule's dt is dtFactor / (2π ω_rule), so the
    // limit is dtFactor = 4π ω_rule / ω_max with ω_max² the top eigenvalue of M⁻¹H (masses 1 here).
    const m = modelOf('miura2');
    const params = { ...DEFAULT_PARAMS, damping: 0 };
    const omegaRule = Math.sqrt(maxStiffness(m, params));
    const predicted = (4 * Math.PI * omegaRule) / Math.sqrt(restHessianMax(params));
    const c: StressCase = {
      id: 'linear', group: 'oracle', pattern: 'miura2', params: { damping: 0 },
      init: { kind: 'perturb', amplitude: 1e-4, seed: 7 }, schedule: [0], batches: 1, batchSteps: 3000,
    };
    const { stable, unstable } = largestStableDtFactor(c, 0.5, 64, 0.01);
    // Bisection brackets to 1 %; a mode just above its limit grows by ~1 + √δ per step, so 3000 steps from 1e-4
    // panel lengths reach the blow-up bound for δ ≳ 1e-3 and the bracket sits on the limit within ~2 %.
    expect(stable).toBeLessThanOrEqual(predicted * 1.02);
    expect(unstable).toBeGreaterThanOrEqual(predicted * 0.98);
    expect(predicted).toBeGreaterThan(1); // the rule has margin when undamped
  });

  it('at the default material the rule has margin (largest stable dtFactor > 1)', () => {
    const c = sweep.materials.find((x) => x.id === 'material kFace=0')!;
    expect(largestStableDtFactor({ ...c, batches: 4, batchSteps: 150 }).stable).toBeGreaterThan(1);
  });
});

// FINDING (bug in app/model/dt.ts, not in these files): the paper's rule (eqs. 7–8) sizes dt from the axial
// stiffness only, but the beam damping c = 2ζ√(k m) is applied explicitly, and symplectic Euler with damping is
// stable only while (ω dt)² + 2 λ_C dt / m < 4 (λ_C the damping matrix's top eigenvalue). At ζ = 1 on a 2×2-cell
// Miura (γ 60°, EA 20, kFold/kFacet 0.7, kFace 0.2, dtFactor 1, fold target jumped to 100 % from rest) the
// sheet blows past |x| = 10 at step 18; even fold 50 % diverges (step 20), and on patterns/library/miura-ori.fold
// ζ = 0.7 diverges at step 544. Largest stable dtFactor measured: ζ 0.001 → 3.3, 0.45 → 1.58, 1 → 0.75.
// Fixed: app/model/dt.ts now caps dt by the damped stability limit (dampedStepLimit).
it('ζ = 1 at dtFactor 1 stays finite and bounded (the dt rule accounts for damping)', () => {
  const c = cases.find((x) => x.id === 'material ζ=1 dt×1')!;
  const r = runCpu(c, 'explicit');
  expect(r.diverged).toBe(false);
});
