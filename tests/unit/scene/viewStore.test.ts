// app/ui/viewStore.ts view-folder settings: a preset is a re-centre from its direction, bad values are refused
// with a message naming them, and colours are kept as lower-case '#rrggbb'.
import { describe, expect, it } from 'vitest';
import { PAPER_BACK_HEX, PAPER_FRONT_HEX } from '../../../app/model/paperColors.ts';
import { useView } from '../../../app/ui/viewStore.ts';

describe('viewStore: presets, auto-rotate, paper colours', () => {
  it('a preset sets the direction and asks for a re-centre', () => {
    const tick = useView.getState().recenterTick;
    useView.getState().setViewPreset('top');
    expect(useView.getState().viewPreset).toBe('top');
    expect(useView.getState().recenterTick).toBe(tick + 1);
    expect(() => useView.getState().setViewPreset('side' as never)).toThrow(/view preset must be one of top, bottom, front, iso, default, got "side"/);
    expect(useView.getState().viewPreset).toBe('top');
  });
  it('auto-rotate speed must be finite', () => {
    useView.getState().setAutoRotateSpeed(-4);
    expect(useView.getState().autoRotateSpeed).toBe(-4);
    expect(() => useView.getState().setAutoRotateSpeed(NaN)).toThrow(/auto-rotate speed must be a finite number, got NaN/);
  });
  it('colours: defaults, one side at a time, bad hex named', () => {
    expect(useView.getState().paperFront).toBe(PAPER_FRONT_HEX);
    expect(useView.getState().paperBack).toBe(PAPER_BACK_HEX);
    useView.getState().setPaperColors({ back: '#00FF00' });
    expect(useView.getState().paperBack).toBe('#00ff00');
    expect(useView.getState().paperFront).toBe(PAPER_FRONT_HEX);
    expect(() => useView.getState().setPaperColors({ front: 'red' })).toThrow(/the paper front colour must be a colour like '#rrggbb', got "red"/);
    expect(useView.getState().paperFront).toBe(PAPER_FRONT_HEX);
  });
});
