// Mouse/touch pulling on the desktop: press near a vertex of the sheet and drag; the vertex is pinned to the
// point under the pointer on a camera-facing plane through it, and released on pointer up.
// Picking uses positions read back (async) while the pointer hovers, at most every HOVER_READ_MS: no
// per-frame readback. The press is caught in the capture phase, before the orbit controls see it. While the
// crease-pattern view is open the same positions pick the vertex or crease under the pointer for its highlight.
import { useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import { Matrix4, Plane, Raycaster, Vector2, Vector3 } from 'three';
import { useOrigami } from '../store.ts';
import { useHighlight } from '../ui/highlightStore.ts';
import { listenAll } from '../ui/listenAll.ts';
import { recordUndo } from '../ui/undo.ts';
import { useView } from '../ui/viewStore.ts';
import { pickNearest } from '../engine/hoverPick.ts';
import { useEngine } from './engineContext.tsx';
import { patternToWorld } from '../display/worldFrame.ts';

/** How close (CSS px) a press must be to a vertex to grab it. */
export const PICK_RADIUS_PX = 18;
const HOVER_READ_MS = 120;
/** How close (CSS px) the pointer must be to a crease to highlight it (a vertex: PICK_RADIUS_PX). */
const EDGE_HOVER_PX = 6;

type Enableable = { enabled: boolean };

export function DesktopDrag() {
  const simulation = useEngine();
  const gl = useThree((s) => s.gl);
  const camera = useThree((s) => s.camera);
  const controls = useThree((s) => s.controls) as unknown as Enableable | null;

  useEffect(() => {
    const el = gl.domElement;
    const toWorld = new Matrix4();
    const toPattern = new Matrix4();
    const v = new Vector3();
    const ndc = new Vector2();
    const ray = new Raycaster();
    const plane = new Plane();
    const hit = new Vector3();
    let cache: number[][] | null = null;
    let cacheModel: unknown = null;
    let lastRead = 0;
    let reading = false;
    let grabbed: number | null = null;
    let screen = new Float64Array(0);
    let downX = NaN;
    let downY = NaN;

    const refresh = () => {
      const now = performance.now();
      if (reading || now - lastRead < HOVER_READ_MS || !simulation.currentModel) return;
      reading = true;
      const model = simulation.currentModel;
      simulation.positions().then(
        (p) => {
          cache = p;
          cacheModel = model;
          lastRead = performance.now();
          reading = false;
        },
        () => {
          reading = false;
        },
      );
    };

    let rect = el.getBoundingClientRect();
    /** Reads the frame transform and the canvas box once for a batch of projectPrepared calls. */
    const prepare = () => {
      patternToWorld(simulation.currentModel!, toWorld, useOrigami.getState().placement);
      rect = el.getBoundingClientRect();
    };
    /** Screen position (CSS px, relative to the page) of a point in the pattern frame, into out[at], out[at + 1]. */
    const projectPrepared = (p: readonly number[], out: Float64Array | number[], at: number): void => {
      v.set(p[0], p[1], p[2]).applyMatrix4(toWorld).project(camera);
      out[at] = rect.left + ((v.x + 1) / 2) * rect.width;
      out[at + 1] = rect.top + ((1 - v.y) / 2) * rect.height;
    };
    const project = (p: readonly number[]): [number, number] => {
      const out: [number, number] = [0, 0];
      prepare();
      projectPrepared(p, out, 0);
      return out;
    };

    /** The crease-pattern view's highlight from the 3D side: the vertex, else the crease, under the pointer. */
    const hover = (e: PointerEvent) => {
      const hl = useHighlight.getState();
      const pattern = useOrigami.getState().current?.pattern;
      if (!hl.viewOpen || !cache || cacheModel !== simulation.currentModel || !pattern) return;
      if (screen.length < 2 * cache.length) screen = new Float64Array(2 * cache.length);
      prepare();
      for (let i = 0; i < cache.length; i++) projectPrepared(cache[i], screen, 2 * i);
      const hit = pickNearest(screen, cache.length, pattern.edges_vertices, e.clientX, e.clientY, PICK_RADIUS_PX, EDGE_HOVER_PX);
      if (hit) hl.setHover({ ...hit, from: '3d' });
      else hl.clearHover('3d');
    };
    simulation.setProjector((vertex) => {
      const model = simulation.currentModel;
      if (!model) throw new Error('screenPoint: no model loaded yet');
      const p = cache && cacheModel === model ? cache[vertex] : null;
      if (!p) throw new Error('screenPoint: positions not read yet; move the pointer over the canvas or call positions() first');
      return project(p);
    });

    const pointerRay = (e: PointerEvent) => {
      const r = el.getBoundingClientRect();
      ndc.set(((e.clientX - r.left) / r.width) * 2 - 1, 1 - ((e.clientY - r.top) / r.height) * 2);
      ray.setFromCamera(ndc, camera);
    };

    const onDown = (e: PointerEvent) => {
      downX = e.clientX;
      downY = e.clientY;
      // Shift, or the panel's "mouse: orbit" mode, leaves every press to the camera controls.
      if (e.shiftKey || useView.getState().mouseMode === 'orbit') return;
      if (e.target !== el || e.button !== 0 || !cache || cacheModel !== simulation.currentModel) return;
      let best = -1;
      let bestD = PICK_RADIUS_PX;
      for (let i = 0; i < cache.length; i++) {
        const [x, y] = project(cache[i]);
        const d = Math.hypot(x - e.clientX, y - e.clientY);
        if (d < bestD) {
          bestD = d;
          best = i;
        }
      }
      if (best < 0) return; // not on a vertex: let the orbit controls have it
      grabbed = best;
      if (controls) controls.enabled = false;
      el.setPointerCapture(e.pointerId);
      const model = simulation.currentModel!;
      patternToWorld(model, toWorld, useOrigami.getState().placement);
      const p = cache[best];
      v.set(p[0], p[1], p[2]).applyMatrix4(toWorld);
      plane.setFromNormalAndCoplanarPoint(camera.getWorldDirection(hit).negate(), v);
      simulation.pin(best, p);
    };

    const onMove = (e: PointerEvent) => {
      if (grabbed === null) {
        refresh();
        hover(e);
        return;
      }
      pointerRay(e);
      if (!ray.ray.intersectPlane(plane, hit)) return;
      toPattern.copy(toWorld).invert();
      hit.applyMatrix4(toPattern);
      simulation.pin(grabbed, [hit.x, hit.y, hit.z]);
    };

    const onUp = (e: PointerEvent) => {
      if (grabbed === null) return;
      if (simulation.currentModel && grabbed < simulation.currentModel.nodeCount) simulation.unpin(grabbed);
      grabbed = null;
      if (controls) controls.enabled = true;
      if (el.hasPointerCapture(e.pointerId)) el.releasePointerCapture(e.pointerId);
      lastRead = 0;
      void recordUndo('grab');
    };

    // A click (no drag) on a highlighted crease opens its info box in the crease-pattern view.
    const onClick = (e: MouseEvent) => {
      const h = useHighlight.getState();
      if (h.hover?.from === '3d' && h.hover.kind === 'edge' && Math.hypot(e.clientX - downX, e.clientY - downY) < 4) h.select(h.hover.index);
    };
    const onLeave = () => useHighlight.getState().clearHover('3d');

    const unlisten = listenAll([
      [window, 'pointerdown', onDown, { capture: true }],
      [el, 'pointermove', onMove],
      [el, 'click', onClick],
      [el, 'pointerleave', onLeave],
      [window, 'pointerup', onUp],
      [window, 'pointercancel', onUp],
    ]);
    return () => {
      unlisten();
      simulation.setProjector(null);
    };
  }, [gl, camera, controls]);
  return null;
}
