// Two-float ("double-float") arithmetic in emulated float32 (Math.fround after every operation), as a fragment
// shader would do it: a value is an unevaluated sum hi + lo of two float32 numbers, ~48 significant bits. Used by
// bench/experiments/f32Forces.ts to find how much precision the GPU FIRE's beam strain needs; the GLSL twin is in
// app/shaders/node.frag.glsl (beamStretch). Algorithms: Knuth's TwoSum, Dekker's split and TwoProduct.
const f = Math.fround;

/** A two-float value hi + lo, |lo| ≤ ½ ulp(hi). */
export interface TwoFloat {
  hi: number;
  lo: number;
}

/** Dekker's split constant for a 24-bit significand: 2^12 + 1 (a uniform in the shader, so it is not folded). */
export const SPLIT32 = 4097;

/** a + b exactly as s + e (Knuth; no condition on |a|, |b|). */
export function twoSum(a: number, b: number): TwoFloat {
  const s = f(a + b);
  const bb = f(s - a);
  const e = f(f(a - f(s - bb)) + f(b - bb));
  return { hi: s, lo: e };
}

/** a · b exactly as p + e (Dekker; no FMA). */
export function twoProd(a: number, b: number): TwoFloat {
  const p = f(a * b);
  const [ah, al] = split(a);
  const [bh, bl] = split(b);
  const e = f(f(f(f(f(ah * bh) - p) + f(ah * bl)) + f(al * bh)) + f(al * bl));
  return { hi: p, lo: e };
}

/** a = hi + lo with hi holding at most 12 significant bits, so products of halves are exact in float32. */
export function split(a: number): [number, number] {
  const c = f(SPLIT32 * a);
  const hi = f(c - f(c - a));
  return [hi, f(a - hi)];
}

/** (a.hi + a.lo) + (b.hi + b.lo), relative error ~2^-44. */
export function add(a: TwoFloat, b: TwoFloat): TwoFloat {
  const s = twoSum(a.hi, b.hi);
  const t = f(f(a.lo + b.lo) + s.lo);
  return quickTwoSum(s.hi, t);
}

/** (a.hi + a.lo)², relative error ~2^-44. */
export function square(a: TwoFloat): TwoFloat {
  const p = twoProd(a.hi, a.hi);
  const t = f(p.lo + f(f(2 * a.hi) * a.lo));
  return quickTwoSum(p.hi, t);
}

/** (a.hi + a.lo) · (b.hi + b.lo), relative error ~2^-44. */
export function mul(a: TwoFloat, b: TwoFloat): TwoFloat {
  const p = twoProd(a.hi, b.hi);
  const t = f(p.lo + f(f(a.hi * b.lo) + f(a.lo * b.hi)));
  return quickTwoSum(p.hi, t);
}

/** a − b. */
export function sub(a: TwoFloat, b: TwoFloat): TwoFloat {
  return add(a, { hi: -b.hi, lo: -b.lo });
}

/** a + b as s + e when |a| ≥ |b| (or a = 0). */
export function quickTwoSum(a: number, b: number): TwoFloat {
  const s = f(a + b);
  return { hi: s, lo: f(b - f(s - a)) };
}
