import { describe, expect, it } from 'vitest';
import { nextExampleId } from '../../../app/xr/panelActions';

describe('nextExampleId', () => {
  it('steps through the catalogue and wraps; an unknown or missing current starts at the first', () => {
    const ids = ['a', 'b', 'c'];
    expect(nextExampleId(ids, 'a')).toBe('b');
    expect(nextExampleId(ids, 'c')).toBe('a');
    expect(nextExampleId(ids, null)).toBe('a');
    expect(nextExampleId(ids, 'zzz')).toBe('a');
    expect(() => nextExampleId([], 'a')).toThrow(/empty/);
  });
});
