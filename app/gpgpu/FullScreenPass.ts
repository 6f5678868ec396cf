import {
  BufferAttribute,
  BufferGeometry,
  GLSL3,
  Mesh,
  OrthographicCamera,
  RawShaderMaterial,
  type IUniform,
  type WebGLRenderer,
  type WebGLRenderTarget,
} from 'three';
import vertexShader from '../shaders/fullscreen.vert.glsl?raw';

// One triangle that covers the viewport: every texel of the target runs the fragment shader once.
let sharedGeometry: BufferGeometry | null = null;
function triangle(): BufferGeometry {
  if (!sharedGeometry) {
    sharedGeometry = new BufferGeometry();
    sharedGeometry.setAttribute('position', new BufferAttribute(new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]), 3));
  }
  return sharedGeometry;
}
const camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);

/** A fragment shader run over a whole render target. The caller owns renderer state (see GpuSolver.compute). */
export class FullScreenPass {
  readonly material: RawShaderMaterial;
  private readonly mesh: Mesh;

  constructor(fragmentShader: string, uniforms: Record<string, IUniform>, defines: Record<string, string | number> = {}) {
    this.material = new RawShaderMaterial({
      glslVersion: GLSL3,
      vertexShader,
      fragmentShader,
      uniforms,
      defines,
      depthTest: false,
      depthWrite: false,
    });
    this.mesh = new Mesh(triangle(), this.material);
    this.mesh.frustumCulled = false;
    this.mesh.matrixAutoUpdate = false;
  }

  get uniforms(): Record<string, IUniform> {
    return this.material.uniforms;
  }

  run(renderer: WebGLRenderer, target: WebGLRenderTarget): void {
    renderer.setRenderTarget(target);
    renderer.render(this.mesh, camera);
  }

  dispose(): void {
    this.material.dispose();
  }
}
