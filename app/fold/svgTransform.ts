// SVG `transform` attribute: matrix, translate, scale, rotate, skewX, skewY, composed left to right
// (SVG 1.1 §7.6). A matrix [a, b, c, d, e, f] maps (x, y) to (a·x + c·y + e, b·x + d·y + f).

import { scanNumber } from './number.ts';
import { FoldError } from './types.ts';

export type Mat2D = [number, number, number, number, number, number];

export const IDENTITY: Readonly<Mat2D> = [1, 0, 0, 1, 0, 0];

/**
 * Whether m collapses the plane onto a line or a point (its linear part has rank < 2), so that what it draws
 * would vanish. The determinant is taken after scaling the entries to at most 1, so a tiny but regular scale
 * (1e-300) is not singular; entries that underflowed to 0 (1e-200 · 1e-200) are.
 */
export function isSingular(m: Readonly<Mat2D>): boolean {
  const s = Math.max(Math.abs(m[0]), Math.abs(m[1]), Math.abs(m[2]), Math.abs(m[3]));
  if (s === Infinity) return false; // overflow, not collapse: those points are dropped as non-finite
  if (!(s > 0)) return true;
  const a = m[0] / s, b = m[1] / s, c = m[2] / s, d = m[3] / s;
  // Round-off on a rank-1 product of rotations leaves a determinant of a few ulps.
  return Math.abs(a * d - b * c) <= 4 * Number.EPSILON;
}

/** m1 · m2: apply m2 first, then m1. */
export function multiply(m1: Readonly<Mat2D>, m2: Readonly<Mat2D>): Mat2D {
  const [a, b, c, d, e, f] = m1;
  const [A, B, C, D, E, F] = m2;
  return [a * A + c * B, b * A + d * B, a * C + c * D, b * C + d * D, a * E + c * F + e, b * E + d * F + f];
}

/** Applies m to (x, y), writing into out[k], out[k+1]. */
export function applyInto(m: Readonly<Mat2D>, x: number, y: number, out: number[] | Float64Array, k: number): void {
  out[k] = m[0] * x + m[2] * y + m[4];
  out[k + 1] = m[1] * x + m[3] * y + m[5];
}

/** Largest factor by which m stretches a length (largest singular value of its linear part). */
export function maxScale(m: Readonly<Mat2D>): number {
  const [a, b, c, d] = m;
  // Singular values of [[a c][b d]]: sqrt of the eigenvalues of MᵀM, in closed form.
  const s = a * a + b * b + c * c + d * d;
  const det = a * d - b * c;
  const disc = Math.sqrt(Math.max(0, s * s - 4 * det * det));
  return Math.sqrt((s + disc) / 2);
}

/**
 * Parses a transform list. Throws FoldError (with `where`) on any syntax error or non-finite number,
 * since a silently wrong transform would put creases in the wrong place.
 */
export function parseTransform(text: string, where = 'transform'): Mat2D {
  let m: Mat2D = [1, 0, 0, 1, 0, 0];
  let i = 0;
  const s = text;
  const n = s.length;
  const skipWs = (): void => {
    while (i < n && /[\s,]/.test(s[i])) i++;
  };
  const fail = (problem: string): never => {
    throw new FoldError(where, `${problem} at character ${i} of "${s.length > 80 ? s.slice(0, 80) + '…' : s}"`);
  };
  skipWs();
  while (i < n) {
    const nm = /^(matrix|translate|scale|rotate|skewX|skewY)\s*\(/.exec(s.slice(i, i + 16));
    if (!nm) fail('expected matrix, translate, scale, rotate, skewX or skewY');
    const name = nm![1];
    i += nm![0].length;
    const args: number[] = [];
    for (;;) {
      while (i < n && /\s/.test(s[i])) i++;
      if (s[i] === ')') {
        i++;
        break;
      }
      if (args.length && s[i] === ',') {
        i++;
        while (i < n && /\s/.test(s[i])) i++;
      }
      // Scanned in full (a long number is one argument, never split), in one pass.
      const end = scanNumber(s, i);
      if (end < 0) fail(`bad number in ${name}()`);
      const v = parseFloat(s.slice(i, end));
      if (!Number.isFinite(v)) fail(`number out of range in ${name}()`);
      args.push(v);
      i = end;
      if (args.length > 6) fail(`too many arguments to ${name}()`);
    }
    const k = args.length;
    let t: Mat2D;
    const bad = (): never => fail(`${name}() does not take ${k} argument(s)`);
    switch (name) {
      case 'matrix':
        if (k !== 6) bad();
        t = args as Mat2D;
        break;
      case 'translate':
        if (k !== 1 && k !== 2) bad();
        t = [1, 0, 0, 1, args[0], k === 2 ? args[1] : 0];
        break;
      case 'scale':
        if (k !== 1 && k !== 2) bad();
        t = [args[0], 0, 0, k === 2 ? args[1] : args[0], 0, 0];
        break;
      case 'rotate': {
        if (k !== 1 && k !== 3) bad();
        const r = (args[0] * Math.PI) / 180;
        const co = Math.cos(r);
        const si = Math.sin(r);
        t = [co, si, -si, co, 0, 0];
        if (k === 3) {
          // rotate(a, cx, cy) = translate(cx, cy) rotate(a) translate(-cx, -cy)
          const [cx, cy] = [args[1], args[2]];
          t = multiply(multiply([1, 0, 0, 1, cx, cy], t), [1, 0, 0, 1, -cx, -cy]);
        }
        break;
      }
      case 'skewX':
        if (k !== 1) bad();
        t = [1, 0, Math.tan((args[0] * Math.PI) / 180), 1, 0, 0];
        break;
      default:
        if (k !== 1) bad();
        t = [1, Math.tan((args[0] * Math.PI) / 180), 0, 1, 0, 0];
    }
    m = multiply(m, t!);
    skipWs();
  }
  return m;
}
