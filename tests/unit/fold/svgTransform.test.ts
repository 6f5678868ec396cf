import { describe, expect, it } from 'vitest';
import { applyInto, maxScale, multiply, parseTransform } from '../../../app/fold/svgTransform.ts';
import type { Mat2D } from '../../../app/fold/svgTransform.ts';
import { FoldError } from '../../../app/fold/types.ts';

const ap = (m: Mat2D, x: number, y: number): number[] => {
  const o = [0, 0];
  applyInto(m, x, y, o, 0);
  return o;
};
// Trig of round angles is exact to ~1e-16; 1e-12 leaves room for composition.
const close = (a: number[], b: number[]): void => a.forEach((v, k) => expect(v).toBeCloseTo(b[k], 12));

describe('parseTransform', () => {
  it('reads each primitive in closed form', () => {
    close(ap(parseTransform('translate(3 4)'), 1, 1), [4, 5]);
    close(ap(parseTransform('translate(3)'), 1, 1), [4, 1]);
    close(ap(parseTransform('scale(2,3)'), 1, 1), [2, 3]);
    close(ap(parseTransform('scale(2)'), 1, 1), [2, 2]);
    close(ap(parseTransform('rotate(90)'), 1, 0), [0, 1]);
    close(ap(parseTransform('rotate(30)'), 2, 0), [2 * Math.cos(Math.PI / 6), 2 * Math.sin(Math.PI / 6)]);
    close(ap(parseTransform('skewX(45)'), 0, 1), [1, 1]);
    close(ap(parseTransform('skewY(45)'), 1, 0), [1, 1]);
    close(ap(parseTransform('matrix(1 2 3 4 5 6)'), 1, 1), [1 + 3 + 5, 2 + 4 + 6]);
  });

  it('rotate(a, cx, cy) keeps its centre fixed', () => {
    const m = parseTransform('rotate(37, 10, -4)');
    close(ap(m, 10, -4), [10, -4]);
    const r = (37 * Math.PI) / 180;
    close(ap(m, 11, -4), [10 + Math.cos(r), -4 + Math.sin(r)]);
  });

  it('composes left to right: the rightmost applies first', () => {
    close(ap(parseTransform('translate(10,0) scale(2)'), 1, 0), [12, 0]);
    close(ap(parseTransform('scale(2),translate(10,0)'), 1, 0), [22, 0]);
    const a = parseTransform('rotate(20) translate(1 2)');
    const b = multiply(parseTransform('rotate(20)'), parseTransform('translate(1 2)'));
    close(a, b);
    close(ap(parseTransform(''), 5, 6), [5, 6]);
  });

  it('maxScale is the largest singular value', () => {
    expect(maxScale(parseTransform('scale(3, 2)'))).toBeCloseTo(3, 12);
    expect(maxScale(parseTransform('rotate(33) scale(-5, 0.5) rotate(-70)'))).toBeCloseTo(5, 12);
    // skewX(45) = [[1 1][0 1]]: singular values are the golden ratio and its inverse.
    expect(maxScale(parseTransform('skewX(45)'))).toBeCloseTo((1 + Math.sqrt(5)) / 2, 12);
  });

  it.each(['rotate(1,2)', 'foo(1)', 'translate(1e999)', 'matrix(1 2 3)', 'scale()', 'translate(1 2', 'translate(a)'])(
    'rejects %j with a FoldError naming the attribute',
    (s) => {
      expect(() => parseTransform(s, 'g[3] transform')).toThrow(FoldError);
      expect(() => parseTransform(s, 'g[3] transform')).toThrow(/^g\[3\] transform/);
    },
  );
});
