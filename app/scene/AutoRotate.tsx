// Applies viewStore's auto-rotation to the default OrbitControls. The controls turn the camera a little on each
// update and announce the change, which asks for the next frame, so one frame starts a loop that runs while it is on.
import { useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import { useView } from '../ui/viewStore.ts';
import { useEngine } from './engineContext.tsx';

type RotatingControls = { autoRotate: boolean; autoRotateSpeed: number };

export function AutoRotate() {
  const simulation = useEngine();
  const controls = useThree((s) => s.controls) as unknown as RotatingControls | null;
  useEffect(() => {
    if (!controls) return;
    const apply = () => {
      const v = useView.getState();
      controls.autoRotate = v.autoRotate;
      controls.autoRotateSpeed = v.autoRotateSpeed;
      if (v.autoRotate) simulation.requestRender();
    };
    apply();
    const unsub = useView.subscribe((st, prev) => {
      if (st.autoRotate !== prev.autoRotate || st.autoRotateSpeed !== prev.autoRotateSpeed) apply();
    });
    return () => {
      unsub();
      controls.autoRotate = false;
    };
  }, [controls]);
  return null;
}
