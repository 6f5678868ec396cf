// Frames the camera on the model: it looks at it from the view preset's direction (viewStore; by default from the
// front, ~37° above the horizon; top, bottom, front edge-on, iso from the panel), from the distance at which
// the bounds of its CURRENT shape fill the part of the canvas beside the panel (framing.ts). The current shape comes
// from an asynchronous positions read (never a synchronous readback); the rest bounds are the fallback.
//  - On load: the rest bounds at once (the shape is the rest shape then), and once more when the new model first comes
//    to rest (the folded shape is usually much smaller than the flat sheet), unless the user has moved the camera.
//  - On re-centre (`recentre`, a remount; a preset is a re-centre from its direction): the current shape's bounds.
import { useFrame, useThree } from '@react-three/fiber';
import { useEffect, useRef } from 'react';
import { Matrix4, PerspectiveCamera, Vector3 } from 'three';
import type { OrigamiModel } from '../model/types.ts';
import { useView } from '../ui/viewStore.ts';
import { frameBox, VIEW_PRESETS, worldBounds, type Box3Like } from '../engine/framing.ts';
import { panelCover } from '../ui/panelCover.ts';
import { useEngine } from './engineContext.tsx';
import { internalToWorld, patternToWorld } from '../display/worldFrame.ts';

type ControlsLike = {
  target: Vector3;
  update(): void;
  addEventListener?(type: 'start', f: () => void): void;
  removeEventListener?(type: 'start', f: () => void): void;
};

export function CameraFraming({
  model,
  center = [0, 0, 0],
  recentre = false,
}: {
  model: OrigamiModel;
  center?: readonly number[];
  recentre?: boolean;
}) {
  const simulation = useEngine();
  const camera = useThree((s) => s.camera);
  const get = useThree((s) => s.get);
  const controls = useThree((s) => s.controls) as unknown as ControlsLike | null;
  /** A function that frames the current shape, armed until the model first sleeps after a load (null otherwise). */
  const onSettle = useRef<(() => void) | null>(null);

  useEffect(() => {
    let alive = true;
    const offset = [center[0], center[1], center[2]];
    const apply = (box: Box3Like) => {
      const size = get().size;
      const fov = camera instanceof PerspectiveCamera ? (camera.fov * Math.PI) / 180 : Math.PI / 4;
      const aspect = size.height > 0 ? panelCover(size).freeWidth / size.height : 1;
      const dir = VIEW_PRESETS[useView.getState().viewPreset];
      const { target, distance } = frameBox(box, fov, aspect, dir);
      const t = new Vector3(target[0], target[1], target[2]);
      camera.position.set(target[0] + dir[0] * distance, target[1] + dir[1] * distance, target[2] + dir[2] * distance);
      camera.near = distance / 100;
      camera.far = distance * 100;
      camera.lookAt(t);
      camera.updateProjectionMatrix();
      if (controls) {
        controls.target.copy(t);
        controls.update();
      }
      simulation.requestRender();
    };
    const rest = () => worldBounds(model.restPositions, internalToWorld(model, new Matrix4(), offset).elements);
    const frameCurrent = () => {
      simulation.positions().then(
        (pts) => {
          if (!alive || simulation.currentModel !== model) return;
          const flat = new Float64Array(3 * pts.length);
          for (let i = 0; i < pts.length; i++) flat.set(pts[i], 3 * i);
          const box = worldBounds(flat, patternToWorld(model, new Matrix4(), offset).elements) ?? rest();
          if (box) apply(box);
        },
        () => {
          // No solver or renderer yet: the rest bounds.
          const box = rest();
          if (alive && box) apply(box);
        },
      );
    };
    if (recentre) {
      onSettle.current = null;
      frameCurrent();
    } else {
      const box = rest();
      if (box) apply(box);
      onSettle.current = frameCurrent;
    }
    // The user took the camera: leave it where they put it.
    const userMoved = () => {
      onSettle.current = null;
    };
    controls?.addEventListener?.('start', userMoved);
    return () => {
      alive = false;
      onSettle.current = null;
      controls?.removeEventListener?.('start', userMoved);
    };
    // Re-frame on a new model, placement or re-centre only, not on every render.
  }, [model, camera, controls, get, recentre, center[0], center[1], center[2]]);

  // Runs after the simulation's frame (priority −1), so it sees the frame in which the model fell asleep.
  useFrame(() => {
    const f = onSettle.current;
    if (f && simulation.asleep) {
      onSettle.current = null;
      f();
    }
  });
  return null;
}
