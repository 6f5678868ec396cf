// The per-frame loop: one useFrame that steps the solver (settings read with getState inside) and
// rebinds the position texture the materials sample. Allocation-free per frame.
import { useFrame } from '@react-three/fiber';
import { simulation } from './simulation';

export function useSolverDriver(): void {
  // Priority −1: step before anything else reads positions this frame; a negative priority keeps R3F's own render.
  useFrame(() => simulation.frame(), -1);
}

/** Component form, for placing inside <Canvas>. */
export function SolverDriver(): null {
  useSolverDriver();
  return null;
}
