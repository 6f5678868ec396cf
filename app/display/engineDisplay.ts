// Where the engine's state is drawn: the uniforms every material that samples positions shares, the CPU paths'
// upload textures (cpuPositionSource.ts), and the renderer's counters for stats(). The engine drives it through
// app/engine/engine.ts EngineDisplay; a GPU backend's own textures are bound instead of the uploads.
import type { WebGLRenderer } from 'three';
import type { EngineDisplay } from '../engine/engine.ts';
import type { PositionSource } from '../gpgpu/types.ts';
import { CpuPositionSource } from './cpuPositionSource.ts';

/** Uniforms shared (same objects) by every material that draws from the solver's position texture. */
export interface PositionUniforms {
  uPositions: { value: PositionSource['positionTexture'] | null };
  uTexWidth: { value: number };
  uStrain: { value: PositionSource['strainTexture'] };
  uStrainOn: { value: boolean };
}

export class SceneDisplay implements EngineDisplay {
  readonly uniforms: PositionUniforms = {
    uPositions: { value: null },
    uTexWidth: { value: 1 },
    uStrain: { value: null },
    uStrainOn: { value: false },
  };
  private readonly cpuSource = new CpuPositionSource();
  private gl: WebGLRenderer | null = null;

  /** The WebGL renderer (Canvas onCreated); GPU backends are built on it. */
  setRenderer(renderer: WebGLRenderer): void {
    this.gl = renderer;
  }

  get renderer(): WebGLRenderer {
    if (!this.gl) throw new Error('no WebGL renderer yet');
    return this.gl;
  }

  resize(nodeCount: number): void {
    this.cpuSource.resize(nodeCount);
  }
  upload(positions: ArrayLike<number>): void {
    this.cpuSource.upload(positions);
  }
  uploadStrain(strain: ArrayLike<number> | null): void {
    this.cpuSource.uploadStrain(strain);
  }
  get hasUploadStrain(): boolean {
    return this.cpuSource.strainTexture !== null;
  }
  bind(textures: object | null, strainOn: boolean): void {
    const src = (textures as PositionSource | null) ?? this.cpuSource;
    const u = this.uniforms;
    u.uPositions.value = src.positionTexture;
    u.uTexWidth.value = src.textureWidth;
    u.uStrain.value = src.strainTexture;
    u.uStrainOn.value = strainOn && src.strainTexture !== null;
  }
  releaseUploads(): void {
    this.cpuSource.dispose();
  }
  renderCalls(): number {
    return this.gl?.info.render.frame ?? 0;
  }
  memory(): { textures: number; geometries: number } {
    return { textures: this.gl?.info.memory.textures ?? 0, geometries: this.gl?.info.memory.geometries ?? 0 };
  }
}
