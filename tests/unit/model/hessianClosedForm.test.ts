// The closed-form second derivatives of the fold angle and the face corner angle (app/model/hessian.ts) against
// central differences of the analytic gradients they differentiate, on random non-degenerate elements and on hinges
// folded near 0 and near ±180°; their symmetry; the assembled H·v against central differences of the force; and
// solveStatic with the closed forms against solveStatic with the central-difference blocks they replaced.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { foldAngle } from '../../../app/model/creaseForces.ts';
import { cornerAngle } from '../../../app/model/faceForces.ts';
import { createEvalState, evaluate } from '../../../app/model/forces.ts';
import { cornerAngleHessian, foldAngleHessian, HessianAssembler } from '../../../app/model/hessian.ts';
import { alignedError, sheetDiagonal } from '../../../app/model/metrics.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../../../app/model/types.ts';
import { importPattern } from '../../../app/fold/import.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { DenseSink } from './denseSink.ts';
import { rng } from './rng.ts';

type Grad = (p: Float64Array, g: Float64Array) => number;
const foldGrad: Grad = (p, g) => foldAngle(p, 0, 1, 2, 3, g);
const cornerGrad: Grad = (p, g) => cornerAngle(p, 0, 1, 2, g);

/** ∂g/∂p by central differences with step h: column c of the s×s result is (g(p + h e_c) − g(p − h e_c))/2h. */
function fdJacobian(grad: Grad, p: Float64Array, h: number): Float64Array {
  const s = p.length, J = new Float64Array(s * s), gp = new Float64Array(s), gm = new Float64Array(s), q = Float64Array.from(p);
  for (let c = 0; c < s; c++) {
    q[c] = p[c] + h; grad(q, gp);
    q[c] = p[c] - h; grad(q, gm);
    q[c] = p[c];
    for (let r = 0; r < s; r++) J[r * s + c] = (gp[r] - gm[r]) / (2 * h);
  }
  return J;
}

const maxAbs = (a: ArrayLike<number>) => { let m = 0; for (let t = 0; t < a.length; t++) m = Math.max(m, Math.abs(a[t])); return m; };

/**
 * Largest |H − J_fd| over max |H|. With h = 1e-5 on unit-size elements (heights ≥ 0.2 below) the truncation
 * h²·|g'''|/6 is ~1e-10 and the round-off ε|g|/h ~1e-11, relative to |H| ~ 1: 1e-6 leaves four decades of room
 * and still catches any wrong term (a missing or mis-signed one is O(1) relative).
 */
function fdError(hess: (p: Float64Array, g: Float64Array, H: Float64Array) => number, grad: Grad, p: Float64Array): number {
  const s = p.length, g = new Float64Array(s), H = new Float64Array(s * s);
  hess(p, g, H);
  const J = fdJacobian(grad, p, 1e-5);
  let d = 0;
  for (let t = 0; t < s * s; t++) d = Math.max(d, Math.abs(H[t] - J[t]));
  return d / maxAbs(H);
}

function asymmetry(H: Float64Array, s: number): number {
  let d = 0;
  for (let r = 0; r < s; r++) for (let c = 0; c < r; c++) d = Math.max(d, Math.abs(H[r * s + c] - H[c * s + r]));
  return d / maxAbs(H);
}

/** A hinge j = origin, k = (L, 0, 0) plus noise, flaps of height ≥ 0.2 at fold angle `rho` (radians), along-hinge offsets random. */
function hinge(rand: () => number, rho: number): Float64Array {
  const L = 0.5 + rand(), hi = 0.2 + rand(), hl = 0.2 + rand();
  const ti = -0.5 + 2 * rand(), tl = -0.5 + 2 * rand();
  // Flap i in the −y half-plane; flap l turned about the hinge by π − rho from flap i's plane.
  const p = Float64Array.from([ti, -hi, 0, 0, 0, 0, L, 0, 0, tl, hl * Math.cos(rho), hl * Math.sin(rho)]);
  // Random rotation and shift: the formulas must not depend on the frame.
  const [a, b, c] = [rand() * 6.3, rand() * 6.3, rand() * 6.3];
  const R = [
    Math.cos(a) * Math.cos(b), Math.cos(a) * Math.sin(b) * Math.sin(c) - Math.sin(a) * Math.cos(c), Math.cos(a) * Math.sin(b) * Math.cos(c) + Math.sin(a) * Math.sin(c),
    Math.sin(a) * Math.cos(b), Math.sin(a) * Math.sin(b) * Math.sin(c) + Math.cos(a) * Math.cos(c), Math.sin(a) * Math.sin(b) * Math.cos(c) - Math.cos(a) * Math.sin(c),
    -Math.sin(b), Math.cos(b) * Math.sin(c), Math.cos(b) * Math.cos(c),
  ];
  const sh = [rand() - 0.5, rand() - 0.5, rand() - 0.5];
  const out = new Float64Array(12);
  for (let v = 0; v < 4; v++) for (let r = 0; r < 3; r++) out[3 * v + r] = sh[r] + R[3 * r] * p[3 * v] + R[3 * r + 1] * p[3 * v + 1] + R[3 * r + 2] * p[3 * v + 2];
  return out;
}

describe('fold-angle Hessian (closed form)', () => {
  it('matches central differences of the gradient on random hinges', () => {
    const rand = rng(19);
    for (let t = 0; t < 200; t++) {
      const p = Float64Array.from({ length: 12 }, () => rand() * 2 - 1);
      // Non-degenerate: hinge and both flap heights well above zero.
      const g = new Float64Array(12);
      foldGrad(p, g);
      const e = Math.hypot(p[6] - p[3], p[7] - p[4], p[8] - p[5]);
      if (e < 0.3 || 1 / Math.hypot(g[0], g[1], g[2]) < 0.2 || 1 / Math.hypot(g[9], g[10], g[11]) < 0.2) continue;
      expect(fdError(foldAngleHessian, foldGrad, p)).toBeLessThan(1e-6);
    }
  });

  it('matches near 0 and near ±180° fold angles', () => {
    const rand = rng(7);
    for (const deg of [0, 1e-4, -1e-4, 1, -1, 179, -179, 179.9999, -179.9999, 180]) {
      for (let t = 0; t < 10; t++) {
        const p = hinge(rand, (deg * Math.PI) / 180);
        const g = new Float64Array(12), H = new Float64Array(144);
        const rho = foldAngleHessian(p, g, H);
        // The construction's angle, up to the branch at ±π: checks the hinge is what the test means.
        expect(Math.abs(Math.abs(rho) - Math.abs((deg * Math.PI) / 180))).toBeLessThan(1e-9);
        expect(fdError(foldAngleHessian, foldGrad, p)).toBeLessThan(1e-6);
      }
    }
  });

  it('is symmetric to round-off', () => {
    const rand = rng(3);
    for (const deg of [0, 37, -120, 179.99]) {
      const H = new Float64Array(144);
      foldAngleHessian(hinge(rand, (deg * Math.PI) / 180), new Float64Array(12), H);
      // Exact symmetry analytically (a second derivative); 1e-12 relative allows a few ulps of the ~50-term sums.
      expect(asymmetry(H, 12)).toBeLessThan(1e-12);
    }
  });
});

describe('corner-angle Hessian (closed form)', () => {
  it('matches central differences of the gradient on random triangles, near 0 and near 180° included', () => {
    const rand = rng(11);
    for (let t = 0; t < 200; t++) {
      // Corner angle spread over (0, π): p1 on the x axis, p2 at angle alpha, random lengths, random frame.
      const alpha = t < 20 ? 0.05 + 0.01 * rand() : t < 40 ? Math.PI - 0.05 - 0.01 * rand() : 0.1 + 2.9 * rand();
      const lu = 0.5 + rand(), lv = 0.5 + rand();
      const loc = [0, 0, 0, lu, 0, 0, lv * Math.cos(alpha), lv * Math.sin(alpha), 0];
      const a = rand() * 6.3, b = rand() * 6.3;
      const p = new Float64Array(9);
      for (let v = 0; v < 3; v++) {
        const [x, y, z] = [loc[3 * v], loc[3 * v + 1], loc[3 * v + 2]];
        const x1 = Math.cos(a) * x - Math.sin(a) * y, y1 = Math.sin(a) * x + Math.cos(a) * y;
        p[3 * v] = x1 + 0.3; p[3 * v + 1] = Math.cos(b) * y1 - Math.sin(b) * z - 0.2; p[3 * v + 2] = Math.sin(b) * y1 + Math.cos(b) * z + 0.1;
      }
      const H = new Float64Array(81);
      expect(Math.abs(cornerAngleHessian(p, new Float64Array(9), H) - alpha)).toBeLessThan(1e-12);
      // Near 0 / π the angle's curvature grows like 1/sin: still ~1/0.05 here, well inside the 1e-6 budget.
      expect(fdError(cornerAngleHessian, cornerGrad, p)).toBeLessThan(1e-6);
      expect(asymmetry(H, 9)).toBeLessThan(1e-12);
    }
  });

  it('is zero for a degenerate corner (as its gradient is)', () => {
    const H = new Float64Array(81).fill(1);
    cornerAngleHessian(Float64Array.from([0, 0, 0, 1, 0, 0, 2, 0, 0]), new Float64Array(9), H);
    expect(maxAbs(H)).toBe(0);
  });
});

function miura(cells: number): OrigamiModel {
  return compileModel(miuraOri({ cellsX: cells, cellsY: cells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
}
const crane = () => compileModel(importPattern(readFileSync(resolve('patterns/library/crane.fold'), 'utf8'), { filename: 'crane.fold' }).fold);


describe('assembled Hessian', () => {
  it.each([['crane', crane], ['miura 3×3', () => miura(3)]])('%s: H·v matches central differences of the force along v', (_name, make) => {
    const model = make();
    // Off equilibrium, folded part-way (a few Newton steps from flat at 60 %): stresses non-zero in every term.
    const x = Float64Array.from(solveStatic(model, DEFAULT_PARAMS, 60, { maxIter: 3 }).positions);
    const state = createEvalState(model);
    evaluate(model, DEFAULT_PARAMS, 0.6, x, null, state);
    const n = 3 * model.nodeCount, sink = new DenseSink(n);
    new HessianAssembler(model, DEFAULT_PARAMS, 0.6, [], new Uint8Array(model.nodeCount)).assemble(x, state, sink);
    const rand = rng(5), v = Float64Array.from({ length: n }, () => rand() - 0.5);
    const h = 1e-6, fp = new Float64Array(n), fm = new Float64Array(n);
    const xp = x.map((xi, i) => xi + h * v[i]), xm = x.map((xi, i) => xi - h * v[i]);
    evaluate(model, DEFAULT_PARAMS, 0.6, xp, fp, { creaseAngle: Float64Array.from(state.creaseAngle) });
    evaluate(model, DEFAULT_PARAMS, 0.6, xm, fm, { creaseAngle: Float64Array.from(state.creaseAngle) });
    let d = 0, m = 0;
    for (let r = 0; r < n; r++) {
      let hv = 0;
      for (let c = 0; c < n; c++) hv += sink.a[r * n + c] * v[c];
      const fd = -(fp[r] - fm[r]) / (2 * h); // force is −∇E
      d = Math.max(d, Math.abs(hv - fd)); m = Math.max(m, Math.abs(hv));
    }
    // Bars (EA ≫ crease stiffness) dominate |H v|; h = 1e-6 gives truncation ~1e-12 and round-off ε|f|/h ~1e-9
    // relative: 1e-6 is the element tests' budget.
    expect(d / m).toBeLessThan(1e-6);
  });
});

describe('solveStatic with the closed forms against the central-difference blocks', () => {
  afterEach(() => { vi.restoreAllMocks(); });

  /** The blocks the assembly had before: ∇²φ by central differences of the gradient, step 1e-5 × the element's size. */
  function centralDifferenceBlocks(this: { local: Float64Array; g: Float64Array; block: Float64Array }, x: Float64Array, nodes: Int32Array, count: number, k: number, stress: number) {
    const s = 3 * count, loc = new Float64Array(s);
    for (let t = 0; t < count; t++) for (let d = 0; d < 3; d++) loc[3 * t + d] = x[3 * nodes[t] + d];
    let size = Infinity;
    for (let a = 0; a < count; a++) for (let b = a + 1; b < count; b++) size = Math.min(size, Math.hypot(loc[3 * a] - loc[3 * b], loc[3 * a + 1] - loc[3 * b + 1], loc[3 * a + 2] - loc[3 * b + 2]));
    const grad = count === 4 ? foldGrad : cornerGrad, g = new Float64Array(s);
    grad(loc, g);
    const J = fdJacobian(grad, loc, 1e-5 * size);
    for (let t = 0; t < s * s; t++) this.block[t] = k * g[Math.floor(t / s)] * g[t % s] + stress * J[t];
  }

  it.each([['crane', crane, 50], ['miura 10×10', () => miura(10), 50]] as const)('%s: the same equilibrium to round-off', (_name, make, percent) => {
    const model = make();
    const closed = solveStatic(model, DEFAULT_PARAMS, percent);
    // secondOrder is private: reached through an untyped view of the prototype, for this comparison only.
    vi.spyOn(HessianAssembler.prototype as unknown as { secondOrder: typeof centralDifferenceBlocks }, 'secondOrder').mockImplementation(centralDifferenceBlocks);
    const fd = solveStatic(model, DEFAULT_PARAMS, percent);
    expect(closed.converged && fd.converged).toBe(true);
    // Unpinned, the sheet's rigid motions are null modes of H: the two may drift apart along them, so compare shapes.
    const d = alignedError(closed.positions, fd.positions).max / sheetDiagonal(fd.positions);
    // The blocks differ by the central differences' ~1e-10 relative error, so the Newton paths stay together and
    // the shapes agree to round-off (measured ~1e-15); 1e-9 of the diagonal is the solver's own tolerance.
    expect(d).toBeLessThan(1e-9);
    expect(Math.abs(closed.iterations - fd.iterations)).toBeLessThanOrEqual(1);
  });
});
