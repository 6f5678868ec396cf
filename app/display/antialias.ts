// Whether the canvas asks for MSAA. On a software rasterizer (SwiftShader, llvmpipe: headless browsers, machines
// without a GPU driver) 4× MSAA is a large share of every frame — measured under SwiftShader on the 2,704-node box
// pleat at 800×600: ~30–45 ms of an ~85 ms frame — so the app draws without it there. `?aa=1` / `?aa=0` override.
import { isSoftwareRenderer } from '../engine/softwareRenderer.ts';

/** The decision, pure: an explicit `aa` query parameter wins, else MSAA except on a software rasterizer. */
export function wantAntialias(search: string, rendererName: string): boolean {
  const q = new URLSearchParams(search).get('aa');
  if (q === '1') return true;
  if (q === '0') return false;
  return !isSoftwareRenderer(rendererName);
}

/** The WebGL2 renderer's name from a throwaway context (released at once); '' when there is none. */
export function probeRendererName(): string {
  try {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (!gl) return '';
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return name;
  } catch {
    return '';
  }
}
