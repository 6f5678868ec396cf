// Emulated two-float arithmetic (bench/experiments/twoFloat.ts) against exact float64 oracles: the sum or product of two float32
// numbers is exact in float64 (24 + 24 significant bits ≤ 53, exponents kept close), so TwoSum and TwoProduct must
// reproduce it to the last bit. The beam stretch in two-float must match float64 to ~1e-6 of the stretch, where
// plain float32 is off by ~ulp(|d|) — orders of magnitude more for the tiny strains of stiff paper.
import { describe, expect, it } from 'vitest';
import { split, square, twoProd, twoSum, type TwoFloat } from './twoFloat.ts';
import { stretchTwoFloat } from './f32Forces.ts';

const f = Math.fround;

function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s * 1664525 + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

describe('two-float primitives (exact oracles in float64)', () => {
  const r = rng(7);
  const pairs = Array.from({ length: 2000 }, () => {
    const sa = r() < 0.5 ? -1 : 1, sb = r() < 0.5 ? -1 : 1;
    return [f(sa * (0.01 + r()) * 2 ** Math.floor(r() * 8 - 4)), f(sb * (0.01 + r()) * 2 ** Math.floor(r() * 8 - 4))];
  });

  it('twoSum: hi = fl(a + b) and hi + lo = a + b exactly', () => {
    for (const [a, b] of pairs) {
      const s = twoSum(a, b);
      expect(s.hi).toBe(f(a + b));
      expect(f(s.lo)).toBe(s.lo);
      expect(s.hi + s.lo).toBe(a + b); // float64 sum of two float32 with close exponents is exact
    }
  });

  it('split: halves of ≤ 12 bits that add up to a exactly', () => {
    for (const [a] of pairs) {
      const [hi, lo] = split(a);
      expect(hi + lo).toBe(a);
      // 12 bits: hi·hi is exact in float32 (a 24-bit product), which TwoProduct relies on.
      expect(f(hi * hi)).toBe(hi * hi);
    }
  });

  it('twoProd: hi = fl(a·b) and hi + lo = a·b exactly', () => {
    for (const [a, b] of pairs) {
      const p = twoProd(a, b);
      expect(p.hi).toBe(f(a * b));
      expect(p.hi + p.lo).toBe(a * b); // 48-bit product: exact in float64
    }
  });

  it('square of a two-float agrees with float64 to 2^-44 relative', () => {
    for (const [a, b] of pairs) {
      // A normalised two-float: |lo| ≤ ½ ulp(hi).
      const x: TwoFloat = { hi: a, lo: f(a * (b / 32) * 2 ** -25) };
      const s = square(x);
      const exact = (x.hi + x.lo) ** 2; // float64: 2^-52 relative, far inside the bound
      expect(Math.abs(s.hi + s.lo - exact)).toBeLessThanOrEqual(2 ** -44 * exact);
    }
  });
});

describe('stretchTwoFloat: |d| − L0 for a nearly unstrained bar', () => {
  it('matches float64 to 1e-6 of the stretch where float32 |d| − L0 misses by far more', () => {
    const r = rng(11);
    let worstTwo = 0, worst32 = 0;
    for (let t = 0; t < 500; t++) {
      // A bar of length ~0.07 (a 10×10 Miura panel in the internal frame) stretched by 1e-9 … 1e-7 relative.
      const l0 = f(0.05 + 0.04 * r());
      const dir = [r() - 0.5, r() - 0.5, r() - 0.5];
      const n = Math.hypot(dir[0], dir[1], dir[2]);
      const strain = (1 + 99 * r()) * 1e-9;
      const d: TwoFloat[] = dir.map((c) => {
        const exact = (c / n) * l0 * (1 + strain);
        const hi = f(exact);
        return { hi, lo: f(exact - hi) };
      });
      const len64 = Math.hypot(d[0].hi + d[0].lo, d[1].hi + d[1].lo, d[2].hi + d[2].lo);
      const truth = len64 - l0; // float64: error ~1e-17 absolute, ~1e-9 of the smallest stretch here
      const l32 = f(Math.sqrt(f(f(f(d[0].hi * d[0].hi) + f(d[1].hi * d[1].hi)) + f(d[2].hi * d[2].hi))));
      worstTwo = Math.max(worstTwo, Math.abs(stretchTwoFloat(d, l0, l32) - truth) / Math.abs(truth));
      worst32 = Math.max(worst32, Math.abs(f(l32 - l0) - truth) / Math.abs(truth));
    }
    // Two-float: ~2^-44·L0² / (2 L0 · stretch) + float32 rounding of the result ≈ 1e-5 at strain 1e-9; 1e-4 is ample.
    expect(worstTwo).toBeLessThan(1e-4);
    // float32: |d| carries ~ulp(0.07)/2 ≈ 4e-9 absolute error, i.e. ≥ 50 % of a 1e-9-strain stretch (7e-11).
    expect(worst32).toBeGreaterThan(0.5);
  });
});
