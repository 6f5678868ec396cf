// The L-BFGS polish's Hessian factor (app/model/hessianFactor.ts): its solve against a dense solve of the same
// H + σD (assembled densely from the same element blocks, D the Gershgorin masses), an assembly and factorisation
// sliced one piece a call against one call (bit for bit), the σ restart where H is indefinite, and fixed nodes.
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { ELEMENTS_A_LOOK, HessianFactor } from '../../../app/model/hessianFactor.ts';
import { HessianAssembler } from '../../../app/model/hessian.ts';
import { LbfgsSolver } from '../../../app/model/lbfgs.ts';
import { gershgorinMasses } from '../../../app/model/nodeMasses.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type Pin, type SolverParams } from '../../../app/model/types.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { DenseSink } from './denseSink.ts';
import { rng } from './rng.ts';

function miura(cells: number): OrigamiModel {
  return compileModel(miuraOri({ cellsX: cells, cellsY: cells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
}

/** A Miura 2×2 part-way from flat to 50 %: off equilibrium, so the crease terms' stress parts are in H. */
function midway() {
  const model = miura(2);
  const l = new LbfgsSolver(model, DEFAULT_PARAMS, 50);
  l.iterate({ iterations: 15 });
  return { model, x: Float64Array.from(l.positions), state: { creaseAngle: Float64Array.from(l.creaseAngles) } };
}


/** H + σD densely, as the factor should have it. */
function denseShifted(model: OrigamiModel, params: SolverParams, x: Float64Array, state: { creaseAngle: Float64Array }, sigma: number, fixed: Uint8Array) {
  const n = 3 * model.nodeCount, sink = new DenseSink(n);
  new HessianAssembler(model, params, 0.5, [], fixed).assemble(x, state, sink);
  const mass = gershgorinMasses(model, params, x);
  for (let v = 0; v < model.nodeCount; v++) if (!fixed[v]) for (let d = 0; d < 3; d++) sink.a[(3 * v + d) * (n + 1)] += sigma * mass[v];
  return sink.a;
}

/** Gauss–Jordan with partial pivoting: A⁻¹ (dense, n×n). */
function inverse(a: Float64Array, n: number): Float64Array {
  const m = Float64Array.from(a), inv = new Float64Array(n * n);
  for (let i = 0; i < n; i++) inv[i * (n + 1)] = 1;
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(m[r * n + c]) > Math.abs(m[p * n + c])) p = r;
    for (const t of [m, inv]) for (let k = 0; k < n; k++) { const s = t[c * n + k]; t[c * n + k] = t[p * n + k]; t[p * n + k] = s; }
    const d = m[c * n + c];
    for (const t of [m, inv]) for (let k = 0; k < n; k++) t[c * n + k] /= d;
    for (let r = 0; r < n; r++) {
      if (r === c) continue;
      const f = m[r * n + c];
      if (f === 0) continue;
      for (const t of [m, inv]) for (let k = 0; k < n; k++) t[r * n + k] -= f * t[c * n + k];
    }
  }
  return inv;
}

const norm1 = (a: Float64Array, n: number) => {
  let best = 0;
  for (let c = 0; c < n; c++) { let s = 0; for (let r = 0; r < n; r++) s += Math.abs(a[r * n + c]); best = Math.max(best, s); }
  return best;
};

describe('HessianFactor', () => {
  it('solves (H + σD) x = b to float64 accuracy against a dense solve', () => {
    const { model, x, state } = midway();
    const fixed = new Uint8Array(model.nodeCount);
    const f = new HessianFactor(model, DEFAULT_PARAMS, 0.5, [], fixed, 1e-4);
    f.begin(x, state);
    expect(f.advance()).toBe(true);
    expect(f.ready).toBe(true);
    const n = 3 * model.nodeCount, A = denseShifted(model, DEFAULT_PARAMS, x, state, f.sigma, fixed), Ainv = inverse(A, n);
    const rand = rng(7), b = Float64Array.from({ length: n }, () => rand() - 0.5), z = new Float64Array(n);
    f.solve(b, z);
    const ref = new Float64Array(n);
    for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) ref[r] += Ainv[r * n + c] * b[c];
    // Cholesky is backward stable: forward error ≤ c·n·ε·κ₁(A). κ₁ from the dense inverse; 10·n·ε·κ leaves a wide
    // margin, and a wrong order, a missed block or the wrong σ miss by O(1) (checked by breaking each).
    const kappa = norm1(A, n) * norm1(Ainv, n);
    let err = 0, scale = 0;
    for (let i = 0; i < n; i++) { err = Math.max(err, Math.abs(z[i] - ref[i])); scale = Math.max(scale, Math.abs(ref[i])); }
    expect(kappa).toBeLessThan(1e10); // the bound below means something
    expect(err / scale).toBeLessThan(10 * n * 2.2e-16 * kappa);
    expect(err / scale).toBeLessThan(1e-6);
    // And the residual of the factor's own answer, relative: at round-off.
    let res = 0, bn = 0;
    for (let r = 0; r < n; r++) {
      let s = -b[r];
      for (let c = 0; c < n; c++) s += A[r * n + c] * z[c];
      res = Math.max(res, Math.abs(s)); bn = Math.max(bn, Math.abs(b[r]));
    }
    expect(res / bn).toBeLessThan(1e-9);
  });

  it('a factorisation sliced one supernode a call is bit for bit the one made in one call', () => {
    const { model, x, state } = midway();
    const fixed = new Uint8Array(model.nodeCount);
    const whole = new HessianFactor(model, DEFAULT_PARAMS, 0.5, [], fixed, 1e-4);
    whole.begin(x, state);
    whole.advance();
    const sliced = new HessianFactor(model, DEFAULT_PARAMS, 0.5, [], fixed, 1e-4);
    sliced.begin(x, state);
    let calls = 0;
    while (!sliced.advance(0)) calls++;
    // A 0 ms budget still takes one slice a call: ELEMENTS_A_LOOK elements of the assembly, then one supernode (σ was not
    // raised: no restart here).
    expect(sliced.restarts).toBe(0);
    const elements = model.beamCount + model.creaseCount + model.faceCount;
    expect(sliced.slices).toBeGreaterThan(1);
    expect(calls + 1).toBe(Math.ceil(elements / ELEMENTS_A_LOOK) + sliced.slices);
    expect(Array.from(sliced.values)).toEqual(Array.from(whole.values));
    const b = Float64Array.from({ length: 3 * model.nodeCount }, (_, i) => Math.sin(i)), z1 = new Float64Array(b.length), z2 = new Float64Array(b.length);
    whole.solve(b, z1); sliced.solve(b, z2);
    expect(Array.from(z2)).toEqual(Array.from(z1));
  });

  it('where H + σD is not positive definite it starts over at 10σ, and then solves that matrix', () => {
    // The flat sheet with its creases driven to 50 %: k(θ − θ*)∇²θ makes H indefinite there (the fold's own
    // instability), and a σ of 1e-12 cannot lift the negative directions, so a pivot fails and σ grows.
    const model = miura(2), x = Float64Array.from(model.restPositions), state = { creaseAngle: Float64Array.from(model.creaseRestAngle) };
    const fixed = new Uint8Array(model.nodeCount);
    const f = new HessianFactor(model, DEFAULT_PARAMS, 0.5, [], fixed, 1e-12);
    f.begin(x, state);
    f.advance();
    expect(f.ready).toBe(true);
    expect(f.restarts).toBeGreaterThan(0);
    expect(Math.abs(f.sigma / (1e-12 * 10 ** f.restarts) - 1)).toBeLessThan(1e-12); // ×10 a restart
    const n = 3 * model.nodeCount, A = denseShifted(model, DEFAULT_PARAMS, x, state, f.sigma, fixed);
    const b = Float64Array.from({ length: n }, (_, i) => Math.cos(3 * i)), z = new Float64Array(n);
    f.solve(b, z);
    let res = 0, bn = 0, zn = 0;
    for (let r = 0; r < n; r++) {
      let s = -b[r];
      for (let c = 0; c < n; c++) s += A[r * n + c] * z[c];
      res = Math.max(res, Math.abs(s)); bn = Math.max(bn, Math.abs(b[r])); zn = Math.max(zn, Math.abs(z[r]));
    }
    // Backward stable: residual ≤ c·n·ε·‖A‖‖z‖ (‖A‖ ≤ its largest row sum).
    let rowMax = 0;
    for (let r = 0; r < n; r++) { let s = 0; for (let c = 0; c < n; c++) s += Math.abs(A[r * n + c]); rowMax = Math.max(rowMax, s); }
    expect(res).toBeLessThan(10 * n * 2.2e-16 * rowMax * zn);
    expect(bn).toBeGreaterThan(0);
  });

  it('a fixed node keeps a zero step; a solve before the factor is done is refused by name', () => {
    const { model, x, state } = midway();
    const fixed = new Uint8Array(model.nodeCount);
    fixed[0] = 1; fixed[5] = 1;
    const pins: Pin[] = [];
    const f = new HessianFactor(model, DEFAULT_PARAMS, 0.5, pins, fixed);
    const b = Float64Array.from({ length: 3 * model.nodeCount }, (_, i) => (i < 3 || (i >= 15 && i < 18) ? 0 : 1 + (i % 5)));
    expect(() => f.solve(b, new Float64Array(b.length))).toThrow(/HessianFactor.solve: the factor is idle/);
    f.begin(x, state);
    f.advance();
    const z = new Float64Array(b.length);
    f.solve(b, z);
    expect([z[0], z[1], z[2], z[15], z[16], z[17]]).toEqual([0, 0, 0, 0, 0, 0]);
    expect(z.some((v, i) => i > 2 && v !== 0)).toBe(true);
    expect(() => new HessianFactor(model, DEFAULT_PARAMS, 0.5, pins, fixed, 0)).toThrow(/sigma/);
  });
});
