import { describe, expect, test } from 'vitest';
import type { WebGLRenderer, WebGLRenderTarget } from 'three';
import { ReadbackCounter, READ_PURPOSES } from '../../../app/gpgpu/readback.ts';

/** A renderer stand-in that records the reads it is asked for. */
function fakeRenderer() {
  const calls: number[][] = [];
  const renderer = {
    readRenderTargetPixelsAsync: (_t: unknown, x: number, y: number, w: number, h: number) => {
      calls.push([x, y, w, h]);
      return Promise.resolve();
    },
  } as unknown as WebGLRenderer;
  return { renderer, calls };
}
const target = {} as WebGLRenderTarget;

describe('ReadbackCounter', () => {
  test('counts reads and texels by purpose and forwards each read whole', async () => {
    const { renderer, calls } = fakeRenderer();
    const c = new ReadbackCounter(renderer);
    await c.read(target, 1, 1, new Float32Array(4), 'health');
    await c.read(target, 1, 1, new Float32Array(4), 'health');
    await c.read(target, 11, 11, new Float32Array(4 * 121), 'positions');
    const s = c.snapshot();
    expect(s.reads).toBe(3);
    expect(s.texels).toBe(1 + 1 + 121);
    const zero = Object.fromEntries(READ_PURPOSES.map((p) => [p, 0]));
    expect(s.byPurpose).toEqual({ ...zero, health: 2, positions: 121 });
    expect(calls).toEqual([[0, 0, 1, 1], [0, 0, 1, 1], [0, 0, 11, 11]]);
  });

  test('a snapshot is a copy: later reads do not change it', async () => {
    const c = new ReadbackCounter(fakeRenderer().renderer);
    const s = c.snapshot();
    await c.read(target, 2, 1, new Float32Array(8), 'rest');
    expect(s.texels).toBe(0);
    expect(s.byPurpose.rest).toBe(0);
    expect(c.snapshot().byPurpose.rest).toBe(2);
  });

  test('bad sizes and short buffers are refused, naming the purpose, and not counted', () => {
    const { renderer, calls } = fakeRenderer();
    const c = new ReadbackCounter(renderer);
    expect(() => c.read(target, 0, 1, new Float32Array(4), 'figures')).toThrow(/readback \(figures\): width and height .* got 0×1/);
    expect(() => c.read(target, 2, 2, new Float32Array(4), 'strain')).toThrow(/readback \(strain\): buffer of 4 floats is too small for 2×2/);
    expect(c.snapshot().reads).toBe(0);
    expect(calls).toEqual([]);
  });
});
