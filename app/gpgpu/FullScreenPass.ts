import {
  BufferAttribute,
  BufferGeometry,
  GLSL3,
  Mesh,
  OrthographicCamera,
  RawShaderMaterial,
  Scene,
  type GeometryGroup,
  type IUniform,
  type WebGLRenderer,
  type WebGLRenderTarget,
} from 'three';
import vertexShader from '../shaders/fullscreen.vert.glsl?raw';
import { withChunks } from './shaderChunks.ts';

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
/** No lights, fog or environment: what three's program cache sees for every pass. */
const emptyScene = new Scene();
emptyScene.matrixWorldAutoUpdate = false;
/** renderBufferDirect's "no group": draw the whole geometry (its typings want a group). */
const NO_GROUP = null as unknown as GeometryGroup;

/**
 * Per renderer: the value of `info.render.frame` after our last direct pass; absent until the first pass has gone
 * through render() (which uploads the triangle's vertex buffer: renderBufferDirect expects it uploaded). A different
 * value means a render() ran since, and three clears its current render state at the end of one (see `run`).
 */
const primedAt = new WeakMap<WebGLRenderer, number>();

/** A fragment shader run over a whole render target. The caller owns renderer state (see GpuSolver.compute). */
export class FullScreenPass {
  readonly material: RawShaderMaterial;
  private readonly mesh: Mesh;

  constructor(fragmentShader: string, uniforms: Record<string, IUniform>, defines: Record<string, string | number> = {}) {
    this.material = new RawShaderMaterial({
      glslVersion: GLSL3,
      vertexShader,
      fragmentShader: withChunks(fragmentShader),
      uniforms,
      defines,
      // Targets have no depth buffer (makeFloatTarget; run() refuses others), so GL's depth test passes and depth
      // writes go nowhere: these are no-ops here. Left at three's between-renders values (test and mask on), no
      // pass toggles them and the scene render after the passes finds them as three left them.
      depthTest: true,
      depthWrite: true,
    });
    this.mesh = new Mesh(triangle(), this.material);
    this.mesh.frustumCulled = false;
    this.mesh.matrixAutoUpdate = false;
  }

  get uniforms(): Record<string, IUniform> {
    return this.material.uniforms;
  }

  /**
   * One draw into `target` through three's own draw path (`renderBufferDirect`: program cache, uniform upload,
   * texture units, state cache), without `render()`'s per-call scene work — matrix updates, projection of the
   * scene, render lists, sorting, lights, background, the state resets at its end — none of which a full-screen
   * triangle needs. renderBufferDirect reads three's current render state (lights: none for a RawShaderMaterial),
   * which only exists during render() and after compile() (three r187 leaves compile()'s state current); so after
   * any render() (the app's scene) the first pass re-creates it with compile() on an empty scene, a few µs. Hence
   * passes must not run from inside a render() (an onBeforeRender): that compile() would replace the outer one's
   * state. Why: docs/decisions/gpu-direct-pass.md.
   */
  run(renderer: WebGLRenderer, target: WebGLRenderTarget): void {
    if (target.depthBuffer) throw new Error('FullScreenPass: targets must have no depth buffer (makeFloatTarget)');
    const info = renderer.info.render;
    renderer.setRenderTarget(target);
    const primed = primedAt.get(renderer);
    if (primed === undefined) {
      renderer.render(this.mesh, camera); // once per renderer: compiles, uploads the shared triangle
      primedAt.set(renderer, -1);
      return;
    }
    if (primed !== info.frame) renderer.compile(emptyScene, camera);
    renderer.renderBufferDirect(camera, emptyScene, this.mesh.geometry, this.material, this.mesh, NO_GROUP);
    // One more "render call", as render() counted them: the app's pass counter (simulation.ts) reads this.
    primedAt.set(renderer, ++info.frame);
  }

  dispose(): void {
    this.material.dispose();
  }
}
