// Animated GIF from RGBA frames through gifenc: each frame quantised to its own 256-colour palette (the
// paper's shading needs more shades than one palette for the whole fold would keep), looping forever.
import { applyPalette, GIFEncoder, quantize } from 'gifenc';

export interface GifWriter {
  /** One frame, `width`×`height` RGBA (row 0 at the top), shown for `delayMs`. */
  addFrame(rgba: Uint8Array | Uint8ClampedArray, delayMs: number): void;
  /** The file; the writer is done after this. */
  finish(): Uint8Array;
}

export function createGifWriter(width: number, height: number): GifWriter {
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1 || width > 65535 || height > 65535) {
    throw new Error(`GIF: size must be whole pixels in 1…65535, got ${String(width)}×${String(height)}`);
  }
  const gif = GIFEncoder();
  let frames = 0;
  return {
    addFrame(rgba, delayMs) {
      if (rgba.length !== 4 * width * height) {
        throw new Error(`GIF: frame ${frames} has ${rgba.length} bytes, expected ${4 * width * height} (${width}×${height} RGBA)`);
      }
      const palette = quantize(rgba, 256);
      gif.writeFrame(applyPalette(rgba, palette), width, height, { palette, delay: delayMs, repeat: 0 });
      frames++;
    },
    finish() {
      if (frames === 0) throw new Error('GIF: no frames were added');
      gif.finish();
      return gif.bytes();
    },
  };
}
