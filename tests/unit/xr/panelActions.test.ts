import { describe, expect, it } from 'vitest';
import { DEFAULT_YIELD_DEG } from '../../../app/model/plasticity.ts';
import { useOrigami } from '../../../app/store.ts';
import { nextExampleId, runPanelAction, sliderFraction, sliderPercent } from '../../../app/xr/panelActions.ts';

describe('nextExampleId', () => {
  it('steps through the catalogue and wraps; an unknown or missing current starts at the first', () => {
    const ids = ['a', 'b', 'c'];
    expect(nextExampleId(ids, 'a')).toBe('b');
    expect(nextExampleId(ids, 'c')).toBe('a');
    expect(nextExampleId(ids, null)).toBe('a');
    expect(nextExampleId(ids, 'zzz')).toBe('a');
    expect(() => nextExampleId([], 'a')).toThrow(/empty/);
  });
  it('steps back with step −1, wrapping from the first to the last', () => {
    const ids = ['a', 'b', 'c'];
    expect(nextExampleId(ids, 'b', -1)).toBe('a');
    expect(nextExampleId(ids, 'a', -1)).toBe('c');
  });
});

describe('fold slider', () => {
  it('maps the track linearly onto −100 … 100: ends, middle, quarter points; clamps past the ends', () => {
    expect(sliderPercent(0)).toBe(-100);
    expect(sliderPercent(0.5)).toBe(0);
    expect(sliderPercent(0.75)).toBe(50);
    expect(sliderPercent(0.25)).toBe(-50);
    expect(sliderPercent(1)).toBe(100);
    expect(sliderPercent(-0.2)).toBe(-100);
    expect(sliderPercent(1.3)).toBe(100);
    expect(sliderPercent(0.4999)).toBe(0); // +0, not −0 (toBe is Object.is)
  });
  it('the knob position is the inverse map', () => {
    for (const p of [-100, -37, 0, 12, 100]) expect(sliderPercent(sliderFraction(p))).toBe(p);
  });
  it('refuses a non-finite fraction, naming it', () => {
    expect(() => sliderPercent(NaN)).toThrow(/fold slider: fraction must be a finite number, got NaN/);
  });
});

describe('the Mode button', () => {
  it('turns plastic hand folding on at the store\'s yield (the default), and back to the elastic pattern drive', () => {
    expect(useOrigami.getState().plasticity).toEqual({ mode: 'off', yieldDeg: DEFAULT_YIELD_DEG });
    runPanelAction('mode');
    expect(useOrigami.getState().plasticity).toEqual({ mode: 'hand', yieldDeg: DEFAULT_YIELD_DEG });
    expect(useOrigami.getState().foldMode).toBe('hand');
    runPanelAction('mode');
    expect(useOrigami.getState().plasticity).toEqual({ mode: 'off', yieldDeg: DEFAULT_YIELD_DEG });
    expect(useOrigami.getState().foldMode).toBe('pattern');
    // A yield the API set is kept.
    useOrigami.getState().setPlasticity({ mode: 'pattern', yieldDeg: 7 });
    runPanelAction('mode');
    expect(useOrigami.getState().plasticity).toEqual({ mode: 'hand', yieldDeg: 7 });
  });
});
