// Strain vertex colours of the GLB export against closed forms: the rest sheet has zero strain (the ramp's low end),
// the sheet scaled by 1 + e about any point strains every beam by exactly e (the high end when e is the clip, the
// middle at half the clip).
import { readFileSync } from 'node:fs';
import { Color, SRGBColorSpace } from 'three';
import { describe, expect, it } from 'vitest';
import { strainVertexColors } from '../../../app/export/strainColors.ts';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';

const text = readFileSync(new URL('../../../patterns/library/waterbomb-base.fold', import.meta.url), 'utf8');
const cp = importPattern(text, { filename: 'waterbomb-base.fold' }).fold;
const model = compileModel(cp);
/** Pattern-frame positions of the flat sheet scaled by s about (0.3, −0.2, 0). */
const scaled = (s: number) => cp.vertices_coords.flatMap(([x, y]) => [0.3 + s * (x - 0.3), -0.2 + s * (y + 0.2), 0]);
const srgb = (r: number, g: number, b: number) => new Color().setRGB(r, g, b, SRGBColorSpace);

function expectAll(colors: Float32Array, want: Color): void {
  // float32 storage: 6e-8 below 1; the strain itself is exact to ~1e-15, far inside the ramp.
  for (let v = 0; v < model.nodeCount; v++) {
    expect(Math.abs(colors[3 * v] - want.r)).toBeLessThan(1e-6);
    expect(Math.abs(colors[3 * v + 1] - want.g)).toBeLessThan(1e-6);
    expect(Math.abs(colors[3 * v + 2] - want.b)).toBeLessThan(1e-6);
  }
}

describe('strainVertexColors', () => {
  it('rest sheet: every vertex the low end of the ramp', () => {
    expectAll(strainVertexColors(model, scaled(1), 0.01), srgb(0.85, 0.88, 0.95));
  });
  it('uniform stretch by the clip: every vertex the high end; by half the clip: the sRGB midpoint', () => {
    expectAll(strainVertexColors(model, scaled(1.01), 0.01), srgb(0.85, 0.1, 0.1));
    expectAll(strainVertexColors(model, scaled(1.005), 0.01), srgb(0.85, 0.49, 0.525));
    // Beyond the clip the ramp saturates; a shrink strains as much as a stretch (|Δl|).
    expectAll(strainVertexColors(model, scaled(1.05), 0.01), srgb(0.85, 0.1, 0.1));
    expectAll(strainVertexColors(model, scaled(0.99), 0.01), srgb(0.85, 0.1, 0.1));
  });
  it('names a wrong vertex count', () => {
    expect(() => strainVertexColors(model, scaled(1).slice(3), 0.01)).toThrow(/positions for/);
  });
});
