// Camera framing maths (app/engine/framing.ts): the box's corners, projected by a pinhole camera placed where
// frameBox says, land inside FILL of the view, and at least one touches that limit (the fit is tight).
import { describe, expect, test } from 'vitest';
import { FILL, frameBox, VIEW_DIR, VIEW_PRESETS, worldBounds, type Box3Like, type Vec3 } from '../../../app/engine/framing.ts';

const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/** Largest |x|/tanH and |y|/tanV of the corners seen from target + dir·distance looking at target (1 = view edge). */
function projectedExtent(box: Box3Like, fovY: number, aspect: number): number {
  const { target, distance } = frameBox(box, fovY, aspect);
  const eye: Vec3 = [0, 1, 2].map((k) => target[k] + VIEW_DIR[k] * distance) as Vec3;
  const f = VIEW_DIR.map((v) => -v) as Vec3;
  const r: Vec3 = [f[1] * 0 - f[2] * 1, f[2] * 0 - f[0] * 0, f[0] * 1 - f[1] * 0];
  const rl = Math.hypot(...r);
  const rr = r.map((v) => v / rl) as Vec3;
  const u: Vec3 = [rr[1] * f[2] - rr[2] * f[1], rr[2] * f[0] - rr[0] * f[2], rr[0] * f[1] - rr[1] * f[0]];
  const tanV = Math.tan(fovY / 2);
  let worst = 0;
  for (let c = 0; c < 8; c++) {
    const p: Vec3 = [c & 1 ? box.max[0] : box.min[0], c & 2 ? box.max[1] : box.min[1], c & 4 ? box.max[2] : box.min[2]];
    const d = [0, 1, 2].map((k) => p[k] - eye[k]);
    const z = d[0] * f[0] + d[1] * f[1] + d[2] * f[2];
    expect(z).toBeGreaterThan(0); // in front of the camera
    const x = (d[0] * rr[0] + d[1] * rr[1] + d[2] * rr[2]) / z;
    const y = (d[0] * u[0] + d[1] * u[1] + d[2] * u[2]) / z;
    worst = Math.max(worst, Math.abs(x) / (tanV * aspect), Math.abs(y) / tanV);
  }
  return worst;
}

describe('frameBox', () => {
  const fov = (45 * Math.PI) / 180;
  test.each([
    ['flat sheet 0.4 m', { min: [-0.2, 0, -0.2], max: [0.2, 0, 0.2] }, 1.0],
    ['tall thin folded strip', { min: [-0.03, 0, -0.2], max: [0.03, 0.1, 0.2] }, 0.9],
    ['wide box, wide view', { min: [-1, -0.1, -0.2], max: [1, 0.1, 0.2] }, 2.0],
    ['offset cube', { min: [4, 5, 6], max: [5, 6, 7] }, 1.33],
  ] as [string, Box3Like, number][])('%s: every corner inside FILL of the view, one on it', (_, box, aspect) => {
    // 1e-9: the fit is closed-form; only rounding separates the tightest corner from FILL.
    const e = projectedExtent(box, fov, aspect);
    expect(e).toBeLessThanOrEqual(FILL + 1e-9);
    expect(e).toBeGreaterThan(FILL - 1e-9);
  });

  test('a smaller shape is framed from closer: distance scales with the box', () => {
    const big = frameBox({ min: [-0.2, 0, -0.2], max: [0.2, 0, 0.2] }, fov, 1);
    const small = frameBox({ min: [-0.05, 0, -0.05], max: [0.05, 0, 0.05] }, fov, 1);
    expect(small.distance / big.distance).toBeCloseTo(0.25, 9);
  });

  test('the target is the box centre; a point still gets a positive distance', () => {
    const f = frameBox({ min: [1, 2, 3], max: [1, 2, 3] }, fov, 1);
    expect(f.target).toEqual([1, 2, 3]);
    expect(f.distance).toBeGreaterThan(0);
  });
});

describe('worldBounds', () => {
  test('bounds of mapped points; non-finite input gives null', () => {
    // Scale 2, translate (1, 0, −1), column-major.
    const m = [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 0, -1, 1];
    expect(worldBounds([0, 0, 0, 1, -1, 0.5], m)).toEqual({ min: [1, -2, -1], max: [3, 0, 0] });
    expect(worldBounds([0, NaN, 0], identity)).toBeNull();
    expect(worldBounds([], identity)).toBeNull();
  });
});

describe('frameBox from the view presets', () => {
  const fov = (45 * Math.PI) / 180;
  const sheet: Box3Like = { min: [-0.2, 0, -0.3], max: [0.2, 0, 0.3] };
  test('top and bottom (looking along world up, where world up cannot be the screen up): the flat sheet fills FILL', () => {
    // Seen straight down, the sheet's half-sizes 0.2 (x, across) and 0.3 (z, up the screen) lie in the image plane at
    // depth 0, so the distance is the larger of 0.2/tanH and 0.3/tanV, with tanV = tan(fov/2)·FILL, tanH = aspect·tanV.
    const tanV = Math.tan(fov / 2) * FILL;
    for (const dir of [VIEW_PRESETS.top, VIEW_PRESETS.bottom]) {
      expect(frameBox(sheet, fov, 1, dir).distance).toBeCloseTo(0.3 / tanV, 12);
      expect(frameBox(sheet, fov, 2, dir).distance).toBeCloseTo(Math.max(0.2 / (2 * tanV), 0.3 / tanV), 12);
    }
  });
  test('front (edge-on): the sheet spans x across the screen and depth z along the view', () => {
    // Nearest corners at depth +0.3 toward the camera and ±0.2 across: D = 0.3 + 0.2/tanH.
    const tanH = Math.tan(fov / 2) * FILL * 1.5;
    expect(frameBox(sheet, fov, 1.5, VIEW_PRESETS.front).distance).toBeCloseTo(0.3 + 0.2 / tanH, 12);
  });
  test('every preset is a unit direction', () => {
    for (const d of Object.values(VIEW_PRESETS)) expect(Math.hypot(...d)).toBeCloseTo(1, 12);
  });
});
