// immersive-ar: a hit-test ray from each controller; where it meets a real surface a reticle (a ring lying on
// it) shows, and select (trigger) there places the sheet's centre on that point (arPlacement.ts). Not mounted
// in VR. Uses @react-three/xr's hit-test hooks (the session's optional 'hit-test' feature).
import { useFrame } from '@react-three/fiber';
import { useXR, useXRHitTest, useXRInputSourceEvent, useXRInputSourceState } from '@react-three/xr';
import { useEffect, useMemo, useRef } from 'react';
import type { Group } from 'three';
import { Matrix4 } from 'three';
import { arPlacement } from './arPlacement.ts';
import { HAND_IDS, type HandId } from './grabLogic.ts';
import { xrRuntime } from './xrRuntime.ts';

const RETICLE_COLOR = '#7fe3ff';

function HitRay({ hand, space }: { hand: HandId; space: XRSpace }) {
  const world = useMemo(() => new Matrix4(), []);
  useXRHitTest(
    (results, getWorldMatrix) => {
      const ok = results.length > 0 && getWorldMatrix(world, results[0]);
      arPlacement.setHit(hand, ok ? world : null);
    },
    space,
  );
  useEffect(() => () => arPlacement.setHit(hand, null), [hand]);
  return null;
}

function ControllerHitRay({ hand }: { hand: HandId }) {
  const space = useXRInputSourceState('controller', hand)?.inputSource.targetRaySpace;
  return space ? <HitRay key={hand} hand={hand} space={space} /> : null;
}

function Reticle({ hand }: { hand: HandId }) {
  const ref = useRef<Group>(null);
  useFrame(() => {
    const g = ref.current;
    if (!g) return;
    const h = arPlacement.hits[hand];
    g.visible = h.valid;
    if (h.valid) g.matrix.copy(h.matrix);
  });
  return (
    <group ref={ref} name={`xr-reticle-${hand}`} matrixAutoUpdate={false} visible={false}>
      {/* The ring lies in the hit's x–z plane (its y axis is the surface normal). */}
      <mesh rotation-x={-Math.PI / 2}>
        <ringGeometry args={[0.03, 0.04, 32]} />
        <meshBasicMaterial color={RETICLE_COLOR} transparent opacity={0.9} depthTest={false} />
      </mesh>
    </group>
  );
}

function Placement() {
  useXRInputSourceEvent(
    'all',
    'select',
    (e) => {
      const hand = e.inputSource.handedness;
      if (hand !== 'left' && hand !== 'right') return;
      const g = xrRuntime.grab.hands[hand];
      arPlacement.select(hand, g.hover >= 0 || g.kind !== null);
    },
    [],
  );
  useEffect(() => () => arPlacement.reset(), []);
  return (
    <>
      {HAND_IDS.map((id) => (
        <group key={id}>
          <ControllerHitRay hand={id} />
          <Reticle hand={id} />
        </group>
      ))}
    </>
  );
}

export function ArPlacement() {
  const mode = useXR((s) => s.mode);
  return mode === 'immersive-ar' ? <Placement /> : null;
}
