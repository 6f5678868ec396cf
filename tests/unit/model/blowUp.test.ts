// The blow-up bound the CPU paths share with the GPU (app/model/blowUp.ts): |x| beyond 1e3 × max(1, extent).
import { describe, expect, it } from 'vitest';
import { blowUpBound, extentOf, firstOutOfBound } from '../../../app/model/blowUp.ts';
import { packModel } from '../../../app/gpgpu/packModel.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { singleCrease } from './patterns.ts';

describe('blow-up bound', () => {
  it('is 1e3 × the extent, at least 1e3, and the GPU packs the same extent', () => {
    expect(blowUpBound(0.5)).toBe(1e3);
    expect(blowUpBound(3)).toBe(3e3);
    const model = compileModel(singleCrease('V', 90), { scale: 1 });
    expect(extentOf(model.restPositions)).toBe(packModel(model).extent);
  });

  it('finds the first non-finite or out-of-bound coordinate', () => {
    const p = new Float64Array([0.1, -0.2, 0.3, 999, -1000, 0]);
    expect(firstOutOfBound(p, 1e3)).toBe(-1);
    p[4] = -1000.001;
    expect(firstOutOfBound(p, 1e3)).toBe(4);
    p[1] = NaN;
    expect(firstOutOfBound(p, 1e3)).toBe(1);
    expect(firstOutOfBound(new Float64Array([Infinity]), 1e3)).toBe(0);
    expect(firstOutOfBound(new Float64Array([-Infinity]), Infinity)).toBe(-1); // no bound: Inf is ≤ Inf
  });
});
