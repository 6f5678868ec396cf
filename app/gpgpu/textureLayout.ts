// How a list of `count` items maps onto a 2D float texture: item n at texel (n % width, floor(n / width)).
// Near-square textures keep both sides far below MAX_TEXTURE_SIZE (8192 under SwiftShader), so
// millions of nodes fit; float indices stay exact up to 2^24.

export interface TextureLayout {
  readonly count: number;
  readonly width: number;
  readonly height: number;
}

export function layoutFor(count: number, maxSize = 8192): TextureLayout {
  if (!Number.isInteger(count) || count < 0) throw new Error(`layoutFor: bad count ${count}`);
  if (count > 2 ** 24) throw new Error(`layoutFor: ${count} items exceed 2^24 (float indices would not be exact)`);
  const width = Math.max(1, Math.ceil(Math.sqrt(count)));
  const height = Math.max(1, Math.ceil(count / width));
  if (width > maxSize || height > maxSize) {
    throw new Error(`layoutFor: ${count} items need a ${width}×${height} texture, over the limit ${maxSize}`);
  }
  return { count, width, height };
}
