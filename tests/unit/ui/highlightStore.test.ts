// The highlight store's crease-grab entry: set and cleared on its own (the 2D view closing leaves it), bad edges named.
import { describe, expect, it } from 'vitest';
import { useHighlight } from '../../../app/ui/highlightStore.ts';

describe('highlight store: active (XR crease grab)', () => {
  it('holds the grabbed edge independently of the 2D view', () => {
    const s = useHighlight.getState();
    s.setViewOpen(true);
    s.select(3);
    s.setActive(7);
    s.setViewOpen(false); // clears hover and selection, not the grab's crease
    expect(useHighlight.getState()).toMatchObject({ active: 7, selected: null, viewOpen: false });
    useHighlight.getState().setActive(null);
    expect(useHighlight.getState().active).toBeNull();
  });

  it('refuses an edge that is not a non-negative integer, naming it', () => {
    expect(() => useHighlight.getState().setActive(-1)).toThrow(/crease grab: edge must be a non-negative integer, got -1/);
    expect(() => useHighlight.getState().setActive(1.5)).toThrow(/got 1\.5/);
    expect(useHighlight.getState().active).toBeNull();
  });
});
