// The contact setting's thickness at load (app/store.ts setCurrent): each pattern starts at its model's default
// thickness (a quarter of the mean bar, at most 0.5 % of the sheet), until a person or the API sets one.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import type { CreasePattern } from '../../../app/fold/types.ts';
import type { OrigamiModel } from '../../../app/model/types.ts';
import { useOrigami } from '../../../app/store.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';

const load = ([pattern, model]: [CreasePattern, OrigamiModel]) => useOrigami.getState().setCurrent({ id: null, name: 'test', pattern, model, warnings: [] });
/** The rule, computed here from the bars: min(0.005, mean beam rest length / 4). */
const expected = (m: OrigamiModel) => Math.min(0.005, m.beamRestLength.reduce((a, b) => a + b, 0) / m.beamCount / 4);

const finePattern = miuraOri({ cellsX: 40, cellsY: 40, a: 1, b: 1, gamma: Math.PI / 3 }).pattern;
const birdPattern = importPattern(readFileSync(new URL('../../../patterns/library/bird-base.fold', import.meta.url), 'utf8'), { format: 'fold' }).fold;
const fine: [CreasePattern, OrigamiModel] = [finePattern, compileModel(finePattern)];
const bird: [CreasePattern, OrigamiModel] = [birdPattern, compileModel(birdPattern)];

describe('contact thickness at load', () => {
  it('a fine mesh starts at a quarter of its mean bar, a coarse one at 0.5 % of the sheet', () => {
    // The fine Miura's quarter bar is well under 0.5 %: a fixed 0.5 % default fails here.
    expect(expected(fine[1])).toBeLessThan(0.004);
    load(fine);
    expect(useOrigami.getState().contact.thickness).toBeCloseTo(expected(fine[1]), 15);
    load(bird);
    expect(expected(bird[1])).toBe(0.005);
    expect(useOrigami.getState().contact.thickness).toBe(0.005);
  });

  it('turning contact on keeps following the model; a thickness set by hand is kept across loads', () => {
    useOrigami.getState().setContact({ enabled: true });
    load(fine);
    expect(useOrigami.getState().contact).toEqual({ enabled: true, thickness: expected(fine[1]) });
    useOrigami.getState().setContact({ thickness: 0.01 });
    load(bird);
    load(fine);
    expect(useOrigami.getState().contact).toEqual({ enabled: true, thickness: 0.01 });
  });
});
