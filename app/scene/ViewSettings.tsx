// Inside the canvas: hands renderer/scene/camera to the desktop UI (screenshots, recording), applies the strain
// clip to the paper material, measures frame time, and (when asked) adapts steps per frame to the frame budget.
// Allocation-free per frame.
import { useFrame, useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import { PerspectiveCamera, type Object3D, type ShaderMaterial } from 'three';
import { useOrigami } from '../store';
import { setCanvasHandle } from '../ui/canvasHandle';
import { liveFigures } from '../ui/liveFigures';
import { useView } from '../ui/viewStore';

/** Auto steps: back off above this frame interval (ms), grow below the lower one; 60 Hz frames are ~16.7 ms. */
const SLOW_MS = 21;
const FAST_MS = 18;
const AUTO_MIN = 5;
const AUTO_MAX = 5000;

export function ViewSettings() {
  const gl = useThree((s) => s.gl);
  const scene = useThree((s) => s.scene);
  const camera = useThree((s) => s.camera);
  const size = useThree((s) => s.size);
  useEffect(() => {
    setCanvasHandle({ gl, scene, camera });
    return () => setCanvasHandle(null);
  }, [gl, scene, camera]);

  // The panel floats over the right of the canvas; shift the image left by half its width so the framed model
  // sits in the middle of the part of the window one can see. Re-applied when the panel or the window resizes.
  useEffect(() => {
    if (!(camera instanceof PerspectiveCamera)) return;
    const apply = () => {
      const panel = document.getElementById('leva__root')?.firstElementChild?.getBoundingClientRect();
      const covered = panel && panel.width > 0 ? Math.max(0, size.left + size.width - panel.left) : 0;
      // Only when there is room beside the panel; a narrow window keeps the plain centred view.
      const shift = covered > 0 && size.width > 2.5 * covered ? covered / 2 : 0;
      if (shift > 0) camera.setViewOffset(size.width, size.height, shift, 0, size.width, size.height);
      else camera.clearViewOffset();
      camera.updateProjectionMatrix();
    };
    apply();
    const root = document.getElementById('leva__root')?.firstElementChild;
    const ro = root ? new ResizeObserver(apply) : null;
    if (root && ro) ro.observe(root);
    return () => ro?.disconnect();
  }, [camera, size]);

  let paper: Object3D | undefined;
  let frames = 0;
  useFrame((_, delta) => {
    const ms = delta * 1000;
    // EMA over ~20 frames: steady enough to read, quick enough to follow a change of pattern.
    liveFigures.frameMs = liveFigures.frameMs === 0 ? ms : liveFigures.frameMs + 0.05 * (ms - liveFigures.frameMs);
    if (!paper || !paper.parent) paper = scene.getObjectByName('origami-paper');
    const mat = (paper as { material?: ShaderMaterial } | undefined)?.material;
    if (mat?.uniforms?.uStrainMax) mat.uniforms.uStrainMax.value = useView.getState().strainClip;
    if (useView.getState().autoSteps && ++frames % 10 === 0) {
      const st = useOrigami.getState();
      const f = liveFigures.frameMs;
      const n = st.stepsPerFrame;
      if (f > SLOW_MS && n > AUTO_MIN) st.setStepsPerFrame(Math.max(AUTO_MIN, n * 0.85));
      else if (f < FAST_MS && n < AUTO_MAX) st.setStepsPerFrame(Math.min(AUTO_MAX, Math.ceil(n * 1.05)));
    }
  });
  return null;
}
