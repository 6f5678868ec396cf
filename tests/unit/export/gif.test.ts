// The GIF writer (gifenc) read back by an independent GIF89a reader: size, frame count, delays, and pixels equal to
// the input where the frame has at most 256 colours (quantisation then loses nothing).
import { describe, expect, it } from 'vitest';
import { createGifWriter } from '../../../app/export/gif.ts';
import { parseGif } from './mediaParse.ts';

/** A w×h RGBA frame: a `fg` square of side s at (x0, y0) on a `bg` background. */
function squareFrame(w: number, h: number, x0: number, y0: number, s: number, fg: number[], bg: number[]): Uint8Array {
  const out = new Uint8Array(4 * w * h);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const c = x >= x0 && x < x0 + s && y >= y0 && y < y0 + s ? fg : bg;
      out.set([c[0], c[1], c[2], 255], 4 * (y * w + x));
    }
  }
  return out;
}

const rgbOf = (rgba: Uint8Array) => Uint8Array.from(rgba.filter((_, i) => i % 4 !== 3));

describe('createGifWriter', () => {
  it('writes one frame per call, of the asked size and delay, whose pixels decode to the input', () => {
    const [w, h] = [23, 17];
    const frames = [0, 3, 6, 9].map((x) => squareFrame(w, h, x, 2 + x / 3, 7, [200, 40, 30], [250, 240, 220]));
    const gif = createGifWriter(w, h);
    frames.forEach((f) => gif.addFrame(f, 40));
    const parsed = parseGif(gif.finish());
    expect(parsed.version).toBe('GIF89a');
    expect([parsed.width, parsed.height]).toEqual([w, h]);
    expect(parsed.frames.length).toBe(4);
    expect(parsed.graphicControlCount).toBe(4);
    expect(parsed.trailer).toBe(true);
    parsed.frames.forEach((f, i) => {
      expect([f.left, f.top, f.width, f.height]).toEqual([0, 0, w, h]);
      expect(f.delayCs).toBe(4);
      expect(f.rgb).toEqual(rgbOf(frames[i]));
    });
    // The square moved: consecutive frames differ.
    expect(parsed.frames[0].rgb).not.toEqual(parsed.frames[1].rgb);
  });

  it('refuses a frame of the wrong size and a file with no frames, naming the problem', () => {
    const gif = createGifWriter(4, 4);
    expect(() => gif.addFrame(new Uint8Array(4 * 4 * 3), 10)).toThrow(/frame 0 has 48 bytes, expected 64 \(4×4 RGBA\)/);
    expect(() => gif.finish()).toThrow(/no frames/);
    expect(() => createGifWriter(0, 4)).toThrow(/size must be whole pixels/);
    expect(() => createGifWriter(2.5, 4)).toThrow(/size must be whole pixels/);
  });
});
