// Inside the canvas: hands renderer/scene/camera to the desktop UI (screenshots, recording), applies the strain
// clip to the paper material, measures frame time, and (when asked) adapts steps per frame to the frame budget.
// Allocation-free per frame.
import { useFrame, useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import { PerspectiveCamera, type Object3D, type ShaderMaterial } from 'three';
import { useOrigami } from '../store.ts';
import { setCanvasHandle } from '../ui/canvasHandle.ts';
import { liveFigures } from '../ui/liveFigures.ts';
import { useView } from '../ui/viewStore.ts';
import { FrameClock, nextAutoSteps, stepsFollowFrameTime } from '../engine/autoSteps.ts';
import { panelCover } from '../ui/panelCover.ts';
import { useEngine } from './engineContext.tsx';

export function ViewSettings() {
  const simulation = useEngine();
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
      const shift = panelCover(size).shift;
      if (shift > 0) camera.setViewOffset(size.width, size.height, shift, 0, size.width, size.height);
      else camera.clearViewOffset();
      camera.updateProjectionMatrix();
    };
    apply();
    // On a fast start leva mounts its panel after this runs: look for it each animation frame until it is there.
    let ro: ResizeObserver | null = null;
    let raf = 0;
    const watch = () => {
      const root = document.getElementById('leva__root')?.firstElementChild;
      if (!root) {
        raf = requestAnimationFrame(watch);
        return;
      }
      ro = new ResizeObserver(() => {
        apply();
        simulation.requestRender();
      });
      ro.observe(root);
    };
    watch();
    return () => {
      cancelAnimationFrame(raf);
      ro?.disconnect();
    };
  }, [camera, size, simulation]);

  let paper: Object3D | undefined;
  const clock = new FrameClock();
  useFrame((_, delta) => {
    const st = useOrigami.getState();
    // Runs after the simulation's frame (priority −1): does this frame ask for the next one? Only then is the next
    // frame's delta a frame time and not the idle time of a sleeping or paused loop (autoSteps.ts FrameClock).
    const looping = gl.xr.isPresenting || (!st.paused && st.stepsPerFrame > 0 && !simulation.asleep);
    const act = clock.frame(delta, looping);
    liveFigures.frameMs = clock.frameMs;
    if (!paper || !paper.parent) paper = scene.getObjectByName('origami-paper');
    const mat = (paper as { material?: ShaderMaterial } | undefined)?.material;
    if (mat?.uniforms?.uStrainMax) mat.uniforms.uStrainMax.value = useView.getState().strainClip;
    if (act && useView.getState().autoSteps && stepsFollowFrameTime(st.solver)) {
      st.setStepsPerFrame(nextAutoSteps(st.stepsPerFrame, clock.frameMs));
    }
  });
  return null;
}
