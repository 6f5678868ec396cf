// creaseInfo: one crease's kind, target, measured angle and stiffness against closed forms on a single hinge whose
// flap is turned by a known angle; edgeCreaseIndex maps FOLD edges to creases.
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { creaseInfo, edgeCreaseIndex } from '../../../app/model/creaseInfo.ts';
import { DEFAULT_PARAMS } from '../../../app/model/types.ts';
import { singleCrease } from './patterns.ts';

const DEG = Math.PI / 180;

/** Pattern-frame positions with the flap tip (node 2, height h over the hinge on the x axis) turned by θ about it. */
function turned(len: number, h: number, thetaDeg: number): number[] {
  const t = thetaDeg * DEG;
  return [0, 0, 0, len, 0, 0, len / 2, h * Math.cos(t), h * Math.sin(t), len / 2, -1, 0];
}

describe('creaseInfo', () => {
  it('a valley: target = fraction × file angle, measured = the turn, stiffness = kFold × L0 / scale', () => {
    const len = 2, h = 1;
    const cp = singleCrease('V', 120, h, len);
    const model = compileModel(cp);
    const map = edgeCreaseIndex(model, cp.edges_vertices.length);
    const hinge = cp.edges_vertices.findIndex(([a, b]) => a + b === 1);
    expect(map[hinge]).toBe(0);
    expect(Array.from(map).filter((c) => c < 0).length).toBe(cp.edges_vertices.length - 1);
    const info = creaseInfo(model, { ...DEFAULT_PARAMS, kFold: 0.9 }, 0.5, turned(len, h, 37), 0);
    expect(info.kind).toBe('fold');
    expect(info.targetDeg).toBeCloseTo(60, 12);
    expect(info.measuredDeg).toBeCloseTo(37, 10);
    // Internal frame: scale = the bounding box's largest side, max(len, h + 1) = 2, so L0 = 1.
    expect(info.restLength).toBeCloseTo(len / 2, 14);
    expect(info.stiffness).toBeCloseTo(0.9 * (len / 2), 14);
    expect(info.perLength).toBeCloseTo(0.9, 14);
  });

  it('a mountain turned the other way reads negative, and a scaled, shifted frame reads the same', () => {
    const cp = singleCrease('M', -90);
    const model = compileModel(cp);
    const p = turned(1, 1, -50).map((x, i) => 3 * x + [5, -2, 1][i % 3]);
    const info = creaseInfo(model, DEFAULT_PARAMS, -0.25, p, 0);
    expect(info.measuredDeg).toBeCloseTo(-50, 10);
    // Negative fold percent swaps M and V: −0.25 × −90.
    expect(info.targetDeg).toBeCloseTo(22.5, 12);
  });

  it('a free hinge has no target and no stiffness; bad input is named', () => {
    const model = compileModel(singleCrease('U', null));
    const info = creaseInfo(model, DEFAULT_PARAMS, 1, turned(1, 1, 10), 0);
    expect(info.kind).toBe('free');
    expect(info.targetDeg).toBeNull();
    expect(info.stiffness).toBe(0);
    expect(() => creaseInfo(model, DEFAULT_PARAMS, 1, turned(1, 1, 10), 1)).toThrow(/crease must be an integer in \[0, 1\)/);
    expect(() => creaseInfo(model, DEFAULT_PARAMS, 1, [0, 0, 0], 0)).toThrow(/positions must hold 3 × 4/);
  });
});
