// The one placement of the model in the scene, shared by the desktop view, the API and (later) XR.
// Solver positions are in the model's internal frame (pattern − center) / scale, z along the sheet normal;
// the scene is y-up with the flat sheet in the x–z plane, so: world = T · Rx(−90°) · S(k) · internal,
// with k chosen so the rest sheet is SHEET_SIZE_M across whatever the pattern's units.
import { Matrix4 } from 'three';
import type { OrigamiModel } from '../model/types.ts';

/** Largest rest extent of the sheet in the world, metres (hand-sized in XR, fills the desktop view). */
export const SHEET_SIZE_M = 0.4;

/** Largest axis-aligned extent of the rest positions, internal units (1 when compile scales by the bbox). */
export function internalExtent(model: OrigamiModel): number {
  const p = model.restPositions;
  let ext = 0;
  for (let k = 0; k < 3; k++) {
    let lo = Infinity;
    let hi = -Infinity;
    for (let i = k; i < p.length; i += 3) {
      if (p[i] < lo) lo = p[i];
      if (p[i] > hi) hi = p[i];
    }
    if (hi > lo) ext = Math.max(ext, hi - lo);
  }
  return ext > 0 ? ext : 1;
}

/** Internal frame → world: what the mesh group's matrix is. `offset` is the world position of the sheet centre. */
export function internalToWorld(model: OrigamiModel, out = new Matrix4(), offset: readonly number[] = [0, 0, 0]): Matrix4 {
  const k = SHEET_SIZE_M / internalExtent(model);
  // Columns of T·Rx(−90°)·S(k): internal x → world x, internal y → world −z, internal z → world y.
  return out.set(k, 0, 0, offset[0], 0, 0, k, offset[1], 0, -k, 0, offset[2], 0, 0, 0, 1);
}

/** Pattern frame (FOLD coordinates, the file's units) → world: internalToWorld · S(1/scale) · T(−center). */
export function patternToWorld(model: OrigamiModel, out = new Matrix4(), offset: readonly number[] = [0, 0, 0]): Matrix4 {
  internalToWorld(model, out, offset);
  const s = 1 / model.scale;
  const [cx, cy, cz] = model.center;
  const toInternal = new Matrix4().set(s, 0, 0, -cx * s, 0, s, 0, -cy * s, 0, 0, s, -cz * s, 0, 0, 0, 1);
  return out.multiply(toInternal);
}
