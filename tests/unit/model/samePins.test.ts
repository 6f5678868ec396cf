import { describe, expect, it } from 'vitest';
import { samePins } from '../../../app/model/samePins.ts';

describe('samePins', () => {
  const a = [{ node: 1, x: 0, y: 1, z: 2 }, { node: 3, x: 0.5, y: 0, z: 0, stiffness: 10 }];

  it('is true for equal lists, even as copies', () => {
    expect(samePins(a, a.map((p) => ({ ...p })))).toBe(true);
    expect(samePins([], [])).toBe(true);
  });

  it('treats an absent stiffness as Infinity (fixed)', () => {
    expect(samePins([{ node: 1, x: 0, y: 0, z: 0 }], [{ node: 1, x: 0, y: 0, z: 0, stiffness: Infinity }])).toBe(true);
  });

  it('sees any changed field, length or order', () => {
    expect(samePins(a, a.slice(0, 1))).toBe(false);
    expect(samePins(a, [a[1], a[0]])).toBe(false);
    for (const key of ['node', 'x', 'y', 'z', 'stiffness'] as const) {
      const b = a.map((p) => ({ ...p }));
      b[1][key] = (b[1][key] ?? 0) + 1;
      expect(samePins(a, b), key).toBe(false);
    }
  });
});
