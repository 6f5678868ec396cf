// What the desktop UI needs from inside the R3F canvas (renderer, scene, camera) without living in it:
// the scene registers itself here (app/scene/ViewSettings.tsx), the export buttons use it.
import type { Camera, Scene, WebGLRenderer } from 'three';

export interface CanvasHandle {
  gl: WebGLRenderer;
  scene: Scene;
  camera: Camera;
}

let handle: CanvasHandle | null = null;

export function setCanvasHandle(h: CanvasHandle | null): void {
  handle = h;
}

export function canvasHandle(): CanvasHandle {
  if (!handle) throw new Error('the 3D view is not ready yet');
  return handle;
}

/** Renders one frame now and encodes it in the same task, so the drawing buffer is still there to read. */
export function captureCanvasPng(): Promise<Blob> {
  const { gl, scene, camera } = canvasHandle();
  gl.render(scene, camera);
  return new Promise((resolve, reject) =>
    gl.domElement.toBlob((b) => (b ? resolve(b) : reject(new Error('the canvas could not be encoded as PNG'))), 'image/png'),
  );
}
