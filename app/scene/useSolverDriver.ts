// The per-frame loop: one useFrame that steps the solver (settings read with getState inside) and
// rebinds the position texture the materials sample. Allocation-free per frame.
// With <Canvas frameloop="demand"> the loop runs only while something asks for frames: the simulation asks every
// frame while its solver steps and stops asking once the model is at rest (app/engine/sleep.ts). View settings
// that a useFrame applies (the strain clip) ask for a frame here; camera orbit and resize invalidate in R3F itself.
import { useFrame, useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import { useView } from '../ui/viewStore.ts';
import { useEngine } from './engineContext.tsx';

export function useSolverDriver(): void {
  const simulation = useEngine();
  const invalidate = useThree((s) => s.invalidate);
  useEffect(() => {
    simulation.setFrameRequester(() => invalidate());
    const off = useView.subscribe(() => simulation.requestRender());
    return () => {
      off();
      simulation.setFrameRequester(null);
    };
  }, [invalidate, simulation]);
  // Priority −1: step before anything else reads positions this frame; a negative priority keeps R3F's own render.
  useFrame(() => simulation.frame(), -1);
}

/** Component form, for placing inside <Canvas>. */
export function SolverDriver(): null {
  useSolverDriver();
  return null;
}
