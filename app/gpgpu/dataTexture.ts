import { DataTexture, FloatType, NearestFilter, RGBAFormat } from 'three';

/** Static RGBA32F input of a pass (model data, pins): nearest, no mipmaps, uploaded once (or on needsUpdate). */
export function dataTexture(data: Float32Array, width: number, height: number): DataTexture {
  const t = new DataTexture(data, width, height, RGBAFormat, FloatType);
  t.minFilter = NearestFilter;
  t.magFilter = NearestFilter;
  t.generateMipmaps = false;
  t.flipY = false;
  t.needsUpdate = true;
  return t;
}
