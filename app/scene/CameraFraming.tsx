// Frames the camera on the sheet when a model loads: looks down at it from the front at ~40°, far enough
// that the whole rest sheet (and room to fold) fits the vertical field of view.
import { useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import { PerspectiveCamera, Vector3 } from 'three';
import type { OrigamiModel } from '../model/types';
import { SHEET_SIZE_M } from './worldFrame';

type ControlsLike = { target: Vector3; update(): void };

export function CameraFraming({ model, center = [0, 0, 0] }: { model: OrigamiModel; center?: readonly number[] }) {
  const camera = useThree((s) => s.camera);
  const controls = useThree((s) => s.controls) as unknown as ControlsLike | null;
  useEffect(() => {
    const radius = (SHEET_SIZE_M * Math.SQRT2) / 2;
    const fov = camera instanceof PerspectiveCamera ? (camera.fov * Math.PI) / 180 : Math.PI / 4;
    // 0.9: the bounding sphere is loose for a flat sheet seen from above, and folding only shrinks it.
    const dist = (radius / Math.sin(fov / 2)) * 0.9;
    const target = new Vector3(center[0], center[1], center[2]);
    const dir = new Vector3(0, 0.75, 1).normalize();
    camera.position.copy(target).addScaledVector(dir, dist);
    camera.near = dist / 100;
    camera.far = dist * 100;
    camera.lookAt(target);
    camera.updateProjectionMatrix();
    if (controls) {
      controls.target.copy(target);
      controls.update();
    }
    // Re-frame on a new model or placement only, not on every render.
  }, [model, camera, controls, center[0], center[1], center[2]]);
  return null;
}
