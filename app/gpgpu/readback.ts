// Every CPU readback of a GPU solver goes through one counter, by purpose, so the app can show (stats().gpuReadback)
// and a test can assert what it reads: nothing while asleep; while awake only 1×1 flags and reductions
// (tests/browser/readback.test.ts). The reads are async (pixel-pack buffer + fence, three r187).
import type { WebGLRenderer, WebGLRenderTarget } from 'three';

/** Why a solver read texels back. */
export type ReadPurpose = 'health' | 'rest' | 'figures' | 'positions' | 'creases' | 'strain' | 'fence' | 'fire' | 'contact' | 'finish';

export const READ_PURPOSES: readonly ReadPurpose[] = ['health', 'rest', 'figures', 'positions', 'creases', 'strain', 'fence', 'fire', 'contact', 'finish'];

export interface ReadbackCounts {
  /** Reads issued, all purposes. */
  reads: number;
  /** Texels those reads asked for (width × height), all purposes. */
  texels: number;
  /** Texels by purpose. */
  byPurpose: Record<ReadPurpose, number>;
}

export function emptyReadbackCounts(): ReadbackCounts {
  const byPurpose = {} as Record<ReadPurpose, number>;
  for (const p of READ_PURPOSES) byPurpose[p] = 0;
  return { reads: 0, texels: 0, byPurpose };
}

/** Counts, then issues, async reads of a render target's first attachment. */
export class ReadbackCounter {
  readonly counts: ReadbackCounts = emptyReadbackCounts();

  constructor(private readonly renderer: WebGLRenderer) {}

  read(target: WebGLRenderTarget, width: number, height: number, out: Float32Array, purpose: ReadPurpose): Promise<unknown> {
    if (!(Number.isInteger(width) && Number.isInteger(height) && width > 0 && height > 0)) {
      throw new Error(`readback (${purpose}): width and height must be positive integers, got ${width}×${height}`);
    }
    if (out.length < 4 * width * height) {
      throw new Error(`readback (${purpose}): buffer of ${out.length} floats is too small for ${width}×${height} RGBA texels`);
    }
    const c = this.counts;
    c.reads++;
    c.texels += width * height;
    c.byPurpose[purpose] += width * height;
    return this.renderer.readRenderTargetPixelsAsync(target, 0, 0, width, height, out, undefined, 0);
  }

  /** A copy of the counts (for stats()). */
  snapshot(): ReadbackCounts {
    return { reads: this.counts.reads, texels: this.counts.texels, byPurpose: { ...this.counts.byPurpose } };
  }
}
