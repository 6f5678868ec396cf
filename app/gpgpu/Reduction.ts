// Sum (or max) of every texel of a float texture, four channels at once, on the GPU: a pyramid of passes ending in
// a 1×1 target that later passes texelFetch — no CPU readback. Each level reads tiles of at most `maxBlock`²
// texels, and the block is chosen so the pyramid has as few levels as that allows (one for inputs up to
// maxBlock × maxBlock: the per-pass overhead, not the reads, dominates small models).
import type { Texture, WebGLRenderer, WebGLRenderTarget } from 'three';
import reduceShader from '../shaders/reduce.frag.glsl?raw';
import { FullScreenPass } from './FullScreenPass.ts';
import { makeFloatTarget } from './PingPong.ts';

export type ReduceOp = 'sum' | 'max';

/** Tile side per level: the fewest levels with tiles ≤ maxBlock, then the smallest block that still covers the input. */
export function reductionPlan(width: number, height: number, maxBlock = 32): { block: number; sizes: [number, number][] } {
  if (!(width >= 1 && height >= 1 && maxBlock >= 2)) throw new Error(`reductionPlan: bad size ${width}×${height}`);
  const side = Math.max(width, height);
  let levels = 1;
  while (maxBlock ** levels < side) levels++;
  let block = Math.max(2, Math.ceil(side ** (1 / levels)));
  while (block ** levels < side) block++; // guard the float root
  const sizes: [number, number][] = [];
  let w = width, h = height;
  do {
    w = Math.ceil(w / block);
    h = Math.ceil(h / block);
    sizes.push([w, h]);
  } while (w > 1 || h > 1);
  return { block, sizes };
}

export class Reduction {
  private readonly levels: WebGLRenderTarget[];
  private readonly pass: FullScreenPass;
  readonly block: number;

  constructor(width: number, height: number, op: ReduceOp = 'sum', maxBlock = 32) {
    const plan = reductionPlan(width, height, maxBlock);
    this.block = plan.block;
    this.levels = plan.sizes.map(([w, h]) => makeFloatTarget(w, h));
    this.pass = new FullScreenPass(
      reduceShader,
      { uSrc: { value: null }, uBlock: { value: plan.block } },
      op === 'max' ? { OP_MAX: 1 } : {},
    );
  }

  /** The 1×1 result of the last run(). */
  get result(): Texture {
    return this.levels[this.levels.length - 1].texture;
  }
  get resultTarget(): WebGLRenderTarget {
    return this.levels[this.levels.length - 1];
  }
  get passes(): number {
    return this.levels.length;
  }

  /** Reduces `src` (the size given to the constructor). The caller owns renderer state (GpuSolver.compute). */
  run(renderer: WebGLRenderer, src: Texture): Texture {
    let input = src;
    for (const level of this.levels) {
      this.pass.uniforms.uSrc.value = input;
      this.pass.run(renderer, level);
      input = level.texture;
    }
    return input;
  }

  dispose(): void {
    for (const t of this.levels) t.dispose();
    this.pass.dispose();
  }
}
