// Mounts immersive mode's per-frame work inside <XR>: session start/end hooks, the XR frame step (hands →
// grabs → pins, adaptive steps per frame) and the reach markers (a small sphere on the node a hand would
// grab, a brighter one on a held node). Renders nothing outside a session.
import { useFrame } from '@react-three/fiber';
import { useXR } from '@react-three/xr';
import { useEffect, useRef } from 'react';
import type { Mesh } from 'three';
import { HAND_IDS, type HandId } from './grabLogic.ts';
import { xrRuntime } from './xrRuntime.ts';

const MARKER_RADIUS_M = 0.008;
const HOVER_COLOR = '#ffd54a';
const HELD_COLOR = '#ff5a36';

export function XrInteraction() {
  const session = useXR((s) => s.session);
  const markers = useRef<Record<HandId, Mesh | null>>({ left: null, right: null });

  useEffect(() => {
    if (!session) return;
    xrRuntime.sessionStarted(session);
    return () => xrRuntime.sessionEnded();
  }, [session]);

  // Priority −2: before the solver driver (−1), so this frame's pins are in before it steps.
  useFrame((state, _dt, frame?: XRFrame) => {
    if (frame && xrRuntime.presenting) xrRuntime.frame(frame, state.gl.xr.getReferenceSpace(), state.gl.xr.getCamera().cameras);
    for (const id of HAND_IDS) {
      const m = markers.current[id];
      if (!m) continue;
      const h = xrRuntime.grab.hands[id];
      const held = h.kind === 'pin' || h.kind === 'pull';
      m.visible = xrRuntime.presenting && (held || h.hover >= 0);
      if (!m.visible) continue;
      m.position.copy(h.marker);
      m.scale.setScalar(held ? 1.4 : 1);
      const mat = m.material as { color?: { set(c: string): void } };
      mat.color?.set(held ? HELD_COLOR : HOVER_COLOR);
    }
  }, -2);

  return (
    <>
      {HAND_IDS.map((id) => (
        <mesh
          key={id}
          name={`xr-reach-marker-${id}`}
          visible={false}
          ref={(m) => {
            markers.current[id] = m;
          }}
          renderOrder={10}
        >
          <sphereGeometry args={[MARKER_RADIUS_M, 16, 12]} />
          <meshBasicMaterial color={HOVER_COLOR} depthTest={false} transparent opacity={0.9} />
        </mesh>
      ))}
    </>
  );
}
