import { FloatType, NearestFilter, RGBAFormat, WebGLRenderTarget } from 'three';

/** Two render targets of one layout: passes read `read` and write `write`, then `swap()`. */
export class PingPong {
  read: WebGLRenderTarget;
  write: WebGLRenderTarget;

  constructor(width: number, height: number, attachments = 1) {
    this.read = makeFloatTarget(width, height, attachments);
    this.write = makeFloatTarget(width, height, attachments);
  }

  swap(): void {
    const t = this.read;
    this.read = this.write;
    this.write = t;
  }

  dispose(): void {
    this.read.dispose();
    this.write.dispose();
  }
}

/** RGBA32F, nearest, no depth: a plain array of vec4 that fragment passes write. */
export function makeFloatTarget(width: number, height: number, attachments = 1): WebGLRenderTarget {
  return new WebGLRenderTarget(width, height, {
    count: attachments,
    type: FloatType,
    format: RGBAFormat,
    minFilter: NearestFilter,
    magFilter: NearestFilter,
    depthBuffer: false,
    stencilBuffer: false,
    generateMipmaps: false,
  });
}
