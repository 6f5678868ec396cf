// Which crease kinds get the two-float hinge (app/gpgpu/twoFloat.ts): the rule's cases, including the edges.
import { describe, expect, it } from 'vitest';
import { needsTwoFloatHinge } from '../../../app/gpgpu/twoFloat.ts';

describe('needsTwoFloatHinge', () => {
  it('stiff paper (kFold 0.1, kFacet 1e4): facets yes, folds no', () => {
    expect(needsTwoFloatHinge(1e4, 0.1)).toBe(true);
    expect(needsTwoFloatHinge(0.1, 1e4)).toBe(false);
  });
  it('default material (0.7, 0.7) and ratios up to 100: neither', () => {
    expect(needsTwoFloatHinge(0.7, 0.7)).toBe(false);
    expect(needsTwoFloatHinge(70, 0.7)).toBe(false); // exactly 100×: the bound itself is not above it
    expect(needsTwoFloatHinge(70.1, 0.7)).toBe(true);
  });
  it('a zero or negative other stiffness: no softer kind to protect', () => {
    expect(needsTwoFloatHinge(1e4, 0)).toBe(false);
    expect(needsTwoFloatHinge(0, 1e4)).toBe(false);
    expect(needsTwoFloatHinge(-1e4, 0.1)).toBe(true); // magnitudes, as the masses take them
  });
});
