// The in-headset panel: five text-free 3D buttons behind the sheet, facing the user, pressed with a
// controller ray (trigger) or a hand's pinch ray: fold −, fold +, strain on/off, reset, next example.
// Shown only in an immersive session.
import type { ThreeEvent } from '@react-three/fiber';
import { useXR } from '@react-three/xr';
import { useState, type ReactNode } from 'react';
import { useOrigami } from '../store';
import { runPanelAction, type PanelAction } from './panelActions';
import { XR_PLACEMENT } from './xrRuntime';

const SIZE = 0.07;
const GAP = 0.015;
const ICON = '#f4f1ea';
/** Behind the sheet's far edge, a little above it, tilted toward the user's eyes. */
const PANEL_POSITION: [number, number, number] = [XR_PLACEMENT[0], XR_PLACEMENT[1] + 0.12, XR_PLACEMENT[2] - 0.3];
const PANEL_TILT = -0.35;

function Bar({ w, h, x = 0, y = 0, rot = 0, color = ICON }: { w: number; h: number; x?: number; y?: number; rot?: number; color?: string }) {
  return (
    <mesh position={[x, y, 0.009]} rotation={[0, 0, rot]}>
      <boxGeometry args={[w, h, 0.004]} />
      <meshBasicMaterial color={color} />
    </mesh>
  );
}

function Button({ action, x, active = false, children }: { action: PanelAction; x: number; active?: boolean; children: ReactNode }) {
  const [hover, setHover] = useState(false);
  const color = active ? '#3e7d5a' : hover ? '#56657c' : '#38414f';
  return (
    <group position={[x, 0, 0]}>
      <mesh
        name={`xr-button-${action}`}
        onClick={(e: ThreeEvent<MouseEvent>) => {
          e.stopPropagation();
          runPanelAction(action);
        }}
        onPointerOver={() => setHover(true)}
        onPointerOut={() => setHover(false)}
      >
        <boxGeometry args={[SIZE, SIZE, 0.014]} />
        <meshStandardMaterial color={color} roughness={0.8} />
      </mesh>
      {children}
    </group>
  );
}

export function XrPanel() {
  const session = useXR((s) => s.session);
  const strain = useOrigami((s) => s.strain);
  if (!session) return null;
  const step = SIZE + GAP;
  const x0 = -2 * step;
  return (
    <group name="xr-panel" position={PANEL_POSITION} rotation={[PANEL_TILT, 0, 0]}>
      <Button action="fold-" x={x0}>
        <Bar w={0.04} h={0.008} />
      </Button>
      <Button action="fold+" x={x0 + step}>
        <Bar w={0.04} h={0.008} />
        <Bar w={0.008} h={0.04} />
      </Button>
      <Button action="strain" x={x0 + 2 * step} active={strain}>
        <Bar w={0.014} h={0.04} x={-0.014} color="#3b6fd8" />
        <Bar w={0.014} h={0.04} color="#e8e0a0" />
        <Bar w={0.014} h={0.04} x={0.014} color="#d8413b" />
      </Button>
      <Button action="reset" x={x0 + 3 * step}>
        <mesh position={[0, 0, 0.009]}>
          <torusGeometry args={[0.017, 0.004, 8, 24, Math.PI * 1.6]} />
          <meshBasicMaterial color={ICON} />
        </mesh>
      </Button>
      <Button action="next" x={x0 + 4 * step}>
        <mesh position={[0, 0, 0.009]} rotation={[0, 0, -Math.PI / 2]}>
          <coneGeometry args={[0.018, 0.036, 3]} />
          <meshBasicMaterial color={ICON} />
        </mesh>
      </Button>
    </group>
  );
}
