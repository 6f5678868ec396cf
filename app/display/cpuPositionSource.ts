// The CPU solver's side of PositionSource: its float64 positions UPLOADED into a float texture with the same
// layout the GPU solver uses (node n at texel (n % width, floor(n / width))), so the mesh has one shader.
import { DataTexture, FloatType, NearestFilter, RGBAFormat } from 'three';
import type { PositionSource } from '../gpgpu/types.ts';

export class CpuPositionSource implements PositionSource {
  positionTexture: DataTexture;
  strainTexture: DataTexture | null = null;
  textureWidth = 1;
  textureHeight = 1;
  private data: Float32Array<ArrayBuffer> = new Float32Array(4);
  private strainData: Float32Array<ArrayBuffer> | null = null;

  constructor() {
    this.positionTexture = this.makeTexture(this.data);
  }

  /** Sizes the textures for `nodeCount` nodes (near-square); reallocates only when the size changes. */
  resize(nodeCount: number): void {
    const w = Math.max(1, Math.ceil(Math.sqrt(nodeCount)));
    const h = Math.max(1, Math.ceil(nodeCount / w));
    if (w === this.textureWidth && h === this.textureHeight) return;
    this.textureWidth = w;
    this.textureHeight = h;
    this.positionTexture.dispose();
    this.data = new Float32Array(4 * w * h);
    this.positionTexture = this.makeTexture(this.data);
    if (this.strainTexture) {
      this.strainTexture.dispose();
      this.strainData = new Float32Array(4 * w * h);
      this.strainTexture = this.makeTexture(this.strainData);
    }
  }

  /** Copies xyz per node (internal frame) into the texture; no allocation. */
  upload(positions: ArrayLike<number>): void {
    const d = this.data;
    const n = Math.min(positions.length / 3, d.length / 4);
    for (let i = 0; i < n; i++) {
      d[4 * i] = positions[3 * i];
      d[4 * i + 1] = positions[3 * i + 1];
      d[4 * i + 2] = positions[3 * i + 2];
      d[4 * i + 3] = 1;
    }
    this.positionTexture.needsUpdate = true;
  }

  /** Per-node strain into .r; `null` turns the strain texture off. */
  uploadStrain(strain: ArrayLike<number> | null): void {
    if (!strain) {
      this.strainTexture?.dispose();
      this.strainTexture = null;
      this.strainData = null;
      return;
    }
    if (!this.strainData || !this.strainTexture) {
      this.strainData = new Float32Array(4 * this.textureWidth * this.textureHeight);
      this.strainTexture = this.makeTexture(this.strainData);
    }
    const d = this.strainData;
    const n = Math.min(strain.length, d.length / 4);
    for (let i = 0; i < n; i++) d[4 * i] = strain[i];
    this.strainTexture.needsUpdate = true;
  }

  /** Frees the GPU copies; the objects stay usable (three uploads a disposed texture again when it is next drawn). */
  dispose(): void {
    this.positionTexture.dispose();
    this.strainTexture?.dispose();
  }

  private makeTexture(data: Float32Array<ArrayBuffer>): DataTexture {
    const t = new DataTexture(data, this.textureWidth, this.textureHeight, RGBAFormat, FloatType);
    t.minFilter = NearestFilter;
    t.magFilter = NearestFilter;
    t.generateMipmaps = false;
    t.needsUpdate = true;
    return t;
  }
}
