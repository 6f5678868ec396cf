// Analytic gradients of the fold angle, bar length and corner angle against central finite differences,
// plus translation and rotation invariance (forces sum to zero, no net torque).
import { describe, expect, it } from 'vitest';
import { foldAngle, unwrapAngle } from '../../../app/model/creaseForces.ts';
import { beamLength } from '../../../app/model/beamForces.ts';
import { cornerAngle } from '../../../app/model/faceForces.ts';
import { rng } from './rng.ts';

// Central differences with h = 1e-6 on O(1) coordinates: truncation ~h²·|∇³| ≈ 1e-12, round-off ~ε/h ≈ 1e-10,
// so 1e-6 relative to the gradient's norm leaves four orders of margin while catching any wrong term.
const H = 1e-6;
const TOL = 1e-6;

function fd(f: (p: Float64Array) => number, p: Float64Array, nodes: number): Float64Array {
  const g = new Float64Array(3 * nodes);
  for (let t = 0; t < 3 * nodes; t++) {
    const x0 = p[t];
    p[t] = x0 + H;
    const fp = f(p);
    p[t] = x0 - H;
    const fm = f(p);
    p[t] = x0;
    g[t] = (fp - fm) / (2 * H);
  }
  return g;
}

function relErr(a: Float64Array, b: Float64Array): number {
  let d = 0, n = 0;
  for (let t = 0; t < a.length; t++) {
    d = Math.max(d, Math.abs(a[t] - b[t]));
    n = Math.max(n, Math.abs(b[t]));
  }
  return d / n;
}

/** Σ g_n and Σ x_n × g_n, relative to |g|·|x|: zero for any function invariant under translation and rotation. */
function invariance(p: Float64Array, g: Float64Array, nodes: number): { force: number; torque: number } {
  const s = [0, 0, 0], t = [0, 0, 0];
  let gn = 0, xn = 0;
  for (let v = 0; v < nodes; v++) {
    const [x, y, z] = [p[3 * v], p[3 * v + 1], p[3 * v + 2]];
    const [gx, gy, gz] = [g[3 * v], g[3 * v + 1], g[3 * v + 2]];
    s[0] += gx; s[1] += gy; s[2] += gz;
    t[0] += y * gz - z * gy; t[1] += z * gx - x * gz; t[2] += x * gy - y * gx;
    gn = Math.max(gn, Math.hypot(gx, gy, gz));
    xn = Math.max(xn, Math.hypot(x, y, z));
  }
  return { force: Math.hypot(...s) / gn, torque: Math.hypot(...t) / (gn * xn) };
}

function randomPoints(r: () => number, nodes: number): Float64Array {
  return Float64Array.from({ length: 3 * nodes }, () => 2 * r() - 1);
}

describe('fold angle gradient', () => {
  it('matches central differences on 200 random hinges and is rigid-motion invariant', () => {
    const r = rng(1);
    let tested = 0;
    for (let trial = 0; tested < 200; trial++) {
      const p = randomPoints(r, 4);
      const g = new Float64Array(12);
      const rho = foldAngle(p, 0, 1, 2, 3, g);
      // Non-degenerate and away from the branch cut at ±π (the wrapped angle jumps there by design).
      if (Math.abs(rho) > 3 || Math.hypot(g[0], g[1], g[2]) > 20 || Math.hypot(g[9], g[10], g[11]) > 20) continue;
      tested++;
      const num = fd((q) => foldAngle(q, 0, 1, 2, 3), p, 4);
      expect(relErr(g, num)).toBeLessThan(TOL);
      const inv = invariance(p, g, 4);
      expect(inv.force).toBeLessThan(1e-12);
      expect(inv.torque).toBeLessThan(1e-12);
    }
  });

  it('has |∇_i ρ| = 1/h_i (docs/NUMERICS.md §Gradient)', () => {
    // Hinge along x, flap i at height 0.5 from it, flap l at 2.
    const p = Float64Array.from([0.3, 0.5, 0, 1, 0, 0, 0, 0, 0, 0.7, -2, 0]);
    const g = new Float64Array(12);
    foldAngle(p, 0, 1, 2, 3, g);
    expect(Math.hypot(g[0], g[1], g[2])).toBeCloseTo(2, 12);
    expect(Math.hypot(g[9], g[10], g[11])).toBeCloseTo(0.5, 12);
  });
});

describe('unwrapping through ±π', () => {
  it('a flap rotated from 170° to 190° gives a continuous angle', () => {
    // Hinge j = (1,0,0), k = (0,0,0) (face (i,k,j) CCW with i on +y), flap l flat at −y; flap i rotated by φ.
    const p = Float64Array.from([0.5, 1, 0, 1, 0, 0, 0, 0, 0, 0.5, -1, 0]);
    let prev = 0;
    const seen: number[] = [];
    for (let deg = 0; deg <= 190; deg += 0.5) {
      const phi = (deg * Math.PI) / 180;
      p[1] = Math.cos(phi);
      p[2] = Math.sin(phi);
      prev = unwrapAngle(foldAngle(p, 0, 1, 2, 3), prev);
      seen.push(prev);
      // Valley (flap toward +z) is positive, and equals the rotation.
      expect(prev).toBeCloseTo(phi, 12);
    }
    for (let t = 1; t < seen.length; t++) expect(Math.abs(seen[t] - seen[t - 1])).toBeLessThan(0.01);
    expect(seen[seen.length - 1]).toBeGreaterThan(Math.PI);
  });
});

describe('bar length gradient', () => {
  it('matches central differences on random bars', () => {
    const r = rng(2);
    for (let t = 0; t < 100; t++) {
      const p = randomPoints(r, 2);
      const g = new Float64Array(3);
      beamLength(p, 0, 1, g);
      const full = Float64Array.from([g[0], g[1], g[2], -g[0], -g[1], -g[2]]);
      expect(relErr(full, fd((q) => beamLength(q, 0, 1), p, 2))).toBeLessThan(TOL);
      const inv = invariance(p, full, 2);
      expect(inv.force).toBeLessThan(1e-12);
      expect(inv.torque).toBeLessThan(1e-12);
    }
  });
});

describe('corner angle gradient', () => {
  it('matches central differences on random triangles and is rigid-motion invariant', () => {
    const r = rng(3);
    let tested = 0;
    while (tested < 200) {
      const p = randomPoints(r, 3);
      const g = new Float64Array(9);
      const a = cornerAngle(p, 0, 1, 2, g);
      if (a < 0.05 || a > Math.PI - 0.05) continue; // keep away from the degenerate corners
      tested++;
      expect(relErr(g, fd((q) => cornerAngle(q, 0, 1, 2), p, 3))).toBeLessThan(TOL);
      const inv = invariance(p, g, 3);
      expect(inv.force).toBeLessThan(1e-12);
      expect(inv.torque).toBeLessThan(1e-12);
    }
  });

  it('gives zero (not NaN) for a degenerate corner', () => {
    const p = Float64Array.from([0, 0, 0, 1, 0, 0, 2, 0, 0]);
    const g = new Float64Array(9);
    cornerAngle(p, 0, 1, 2, g);
    expect(Array.from(g).every((x) => x === 0)).toBe(true);
  });
});
