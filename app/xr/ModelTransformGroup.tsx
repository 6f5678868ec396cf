// A group whose matrix follows modelTransform every frame (no React re-render per frame).
import { useFrame } from '@react-three/fiber';
import { useRef, type ReactNode } from 'react';
import type { Group } from 'three';
import { modelTransform } from './modelTransform.ts';

export function ModelTransformGroup({ children }: { children: ReactNode }) {
  const ref = useRef<Group>(null);
  useFrame(() => {
    const g = ref.current;
    if (!g || g.matrix.equals(modelTransform)) return;
    g.matrix.copy(modelTransform);
    g.matrixWorldNeedsUpdate = true;
  }, -1.5);
  return (
    <group ref={ref} name="xr-model-transform" matrixAutoUpdate={false}>
      {children}
    </group>
  );
}
