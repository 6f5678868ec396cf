// The hand-written number scanner that replaced the importers' backtracking regexes: the same language as
// [+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?, found in one pass.
import { describe, expect, it } from 'vitest';
import { isInteger, isNumber, scanNumber } from '../../../app/fold/number.ts';

const OLD = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;

describe('scanNumber / isNumber', () => {
  it('accepts the CSS/SVG/Java forms and nothing else', () => {
    for (const s of ['0', '-0.0', '+5', '1.', '.5', '-.5', '1e5', '1E-5', '9.094947017729283E-15', '007']) expect(isNumber(s)).toBe(true);
    for (const s of ['', '+', '-', '.', 'e5', '1e', '1e+', '1.2.3', '--1', ' 1', '1 ', '0x10', 'Infinity', 'NaN', '1,5', '١']) {
      expect(isNumber(s), s).toBe(false);
    }
  });
  it('agrees with the old regex on every string over a small alphabet (up to 5 characters)', () => {
    const alphabet = ['1', '.', 'e', '-', '+', 'x'];
    let strings = [''];
    for (let len = 1; len <= 5; len++) {
      strings = strings.flatMap((s) => alphabet.map((c) => s + c));
      for (const s of strings) expect(isNumber(s), s).toBe(OLD.test(s));
    }
  });
  it('stops where the number ends: "-.5.5" is two numbers, an exponent without digits is not part of it', () => {
    expect(scanNumber('-.5.5', 0)).toBe(3);
    expect(scanNumber('-.5.5', 3)).toBe(5);
    expect(scanNumber('2em', 0)).toBe(1);
    expect(scanNumber('1e+x', 0)).toBe(1);
    expect(scanNumber('x1', 0)).toBe(-1);
    expect(scanNumber('x12', 1)).toBe(3);
  });
  it('integers', () => {
    expect(isInteger('12')).toBe(true);
    expect(isInteger('-12')).toBe(false);
    expect(isInteger('-12', true)).toBe(true);
    expect(isInteger('-', true)).toBe(false);
    expect(isInteger('')).toBe(false);
    expect(isInteger('1.0')).toBe(false);
  });
});
