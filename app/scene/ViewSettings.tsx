// Inside the canvas: hands renderer/scene/camera to the desktop UI (screenshots, recording), applies the strain
// clip to the paper material, measures frame time, and (when asked) adapts steps per frame to the frame budget.
// Allocation-free per frame.
import { useFrame, useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import type { Object3D, ShaderMaterial } from 'three';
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
  useEffect(() => {
    setCanvasHandle({ gl, scene, camera });
    return () => setCanvasHandle(null);
  }, [gl, scene, camera]);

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
