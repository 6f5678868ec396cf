// Triangulation quality: earcut + Lawson flips toward the largest minimum angle, inside the face only.
import { describe, expect, it } from 'vitest';
import earcut from 'earcut';
import { triangulateFace } from '../../../app/fold/triangulate.ts';

const minAngle = (px: number[], tris: number[], ring: number[]) => {
  const pos = new Map(ring.map((v, i) => [v, i]));
  let m = Infinity;
  for (let t = 0; t < tris.length; t += 3) {
    const p = [0, 1, 2].map((k) => pos.get(tris[t + k])!).map((i) => [px[2 * i], px[2 * i + 1]]);
    for (let k = 0; k < 3; k++) {
      const a = p[k], b = p[(k + 1) % 3], c = p[(k + 2) % 3];
      const u = [b[0] - a[0], b[1] - a[1]], v = [c[0] - a[0], c[1] - a[1]];
      m = Math.min(m, Math.acos((u[0] * v[0] + u[1] * v[1]) / Math.hypot(...u) / Math.hypot(...v)));
    }
  }
  return m;
};
const triArea = (px: number[], tris: number[], ring: number[]) => {
  const pos = new Map(ring.map((v, i) => [v, i]));
  let s = 0;
  for (let t = 0; t < tris.length; t += 3) {
    const [a, b, c] = [0, 1, 2].map((k) => pos.get(tris[t + k])!);
    const o = (px[2 * b] - px[2 * a]) * (px[2 * c + 1] - px[2 * a + 1]) - (px[2 * b + 1] - px[2 * a + 1]) * (px[2 * c] - px[2 * a]);
    expect(o).toBeGreaterThan(0);
    s += o / 2;
  }
  return s;
};
const shoelace = (px: number[]) => {
  let s = 0;
  const n = px.length / 2;
  for (let i = 0; i < n; i++) { const j = (i + 1) % n; s += px[2 * i] * px[2 * j + 1] - px[2 * j] * px[2 * i + 1]; }
  return s / 2;
};

describe('triangulateFace', () => {
  it('a long thin quad splits along its shorter diagonal', () => {
    // Parallelogram 10 × 1 sheared by 3: diagonals 0–2 and 1–3 have lengths √(13²+1) and √(7²+1).
    const px = [0, 0, 10, 0, 13, 1, 3, 1];
    const ring = [0, 1, 2, 3];
    for (let rot = 0; rot < 4; rot++) {
      const r = ring.map((_, i) => ring[(i + rot) % 4]);
      const p = r.flatMap((v) => [px[2 * v], px[2 * v + 1]]);
      const t = triangulateFace([r], p);
      const diag = [0, 1, 2].map((k) => [t.triangles[k], t.triangles[(k + 1) % 3]]).find(([a, b]) => Math.abs(a - b) === 2)!;
      expect(diag.sort()).toEqual([1, 3]); // the shorter one, √50 < √170
    }
  });

  it('a concave quad keeps its only valid diagonal', () => {
    // Dart: vertex 3 is reflex, only diagonal 1–3 lies inside.
    const px = [0, 0, 2, 1, 0, 2, 0.5, 1];
    const t = triangulateFace([[0, 1, 2, 3]], px);
    expect(triArea(px, t.triangles, [0, 1, 2, 3])).toBeCloseTo(shoelace(px), 12);
    expect(t.triangles.filter((v) => v === 3).length).toBe(2);
  });

  it('flips never lower the minimum angle on convex polygons, and reach the Delaunay optimum on a regular one', () => {
    let seed = 7;
    const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    for (let trial = 0; trial < 40; trial++) {
      // Random convex polygon: sorted random angles on an ellipse.
      const n = 5 + Math.floor(rnd() * 10);
      const angles = Array.from({ length: n }, () => rnd() * 2 * Math.PI).sort((a, b) => a - b);
      const px = angles.flatMap((a) => [3 * Math.cos(a), Math.sin(a)]);
      const ring = angles.map((_, i) => i);
      // Baseline: a fan from vertex 0 (a valid triangulation of a convex polygon), flips off.
      const fan: number[] = [];
      for (let i = 1; i + 1 < n; i++) fan.push(0, i, i + 1);
      // Before flips: earcut's own triangulation of the same polygon (all vertices kept: strictly convex).
      const before = Math.max(minAngle(px, earcut(px), ring), minAngle(px, fan, ring));
      const t = triangulateFace([ring], px);
      const after = minAngle(px, t.triangles, ring);
      expect(t.triangles.length).toBe(3 * (n - 2));
      expect(triArea(px, t.triangles, ring)).toBeCloseTo(shoelace(px), 10);
      // Lawson flips reach the max-min-angle triangulation of a convex polygon, so beat both baselines.
      expect(after).toBeGreaterThanOrEqual(before - 1e-12);
    }
    for (const n of [5, 6, 8, 12]) {
      const px = Array.from({ length: n }, (_, i) => [Math.cos((2 * Math.PI * i) / n), Math.sin((2 * Math.PI * i) / n)]).flat();
      const ring = Array.from({ length: n }, (_, i) => i);
      const t = triangulateFace([ring], px);
      // Any triangulation of a regular n-gon (cocircular) has min angle π/n: the optimum, each corner angle
      // (n−2)π/n split into n−2 parts of π/n by the diagonals from it.
      expect(minAngle(px, t.triangles, ring)).toBeCloseTo(Math.PI / n, 9);
    }
  });

  it('a rectangle with collinear points on its sides keeps every vertex (earcut would drop them)', () => {
    // 4 × 1 with vertices every 1 along the long sides.
    const pts = [[0, 0], [1, 0], [2, 0], [3, 0], [4, 0], [4, 1], [3, 1], [2, 1], [1, 1], [0, 1]];
    const px = pts.flat();
    const ring = pts.map((_, i) => i);
    const t = triangulateFace([ring], px);
    expect(new Set(t.triangles).size).toBe(10);
    expect(t.triangles.length).toBe(3 * 8);
    expect(triArea(px, t.triangles, ring)).toBeCloseTo(4, 12);
    expect(t.areaOk).toBe(true);
    // Unit squares split by a diagonal: 45° is the best possible minimum angle here.
    expect(minAngle(px, t.triangles, ring)).toBeCloseTo(Math.PI / 4, 9);
  });

  it('a face with a hole', () => {
    const outer = [[0, 0], [4, 0], [4, 4], [0, 4]];
    const hole = [[1, 1], [1, 3], [3, 3], [3, 1]];
    const px = [...outer, ...hole].flat();
    const t = triangulateFace([[0, 1, 2, 3], [4, 5, 6, 7]], px);
    expect(t.areaOk).toBe(true);
    expect(triArea(px, t.triangles, [0, 1, 2, 3, 4, 5, 6, 7])).toBeCloseTo(12, 12);
    expect(t.triangles.length).toBe(3 * 8);
  });
});

describe('triangulation rules', () => {
  // A convex quad whose shorter diagonal (1–3, √17 against √18) makes the smaller smallest angle (14.0° against
  // 18.4°): the rules split it apart.
  const px = [0, 0, 3, 0, 3, 3, -1, 1];
  const ring = [0, 1, 2, 3];
  const diagonalOf = (tris: number[]) => {
    const shared = tris.slice(0, 3).filter((v) => tris.slice(3).includes(v));
    return shared.sort().join('–');
  };
  const split = (a: number, b: number) => {
    const [c, d] = ring.filter((v) => v !== a && v !== b);
    return [a, b, c, b, a, d];
  };
  it("'original' takes the shorter diagonal, 'conditioned' the larger smallest angle", () => {
    const d = (i: number, j: number) => Math.hypot(px[2 * i] - px[2 * j], px[2 * i + 1] - px[2 * j + 1]);
    expect(d(1, 3)).toBeLessThan(d(0, 2));
    expect(minAngle(px, split(0, 2), ring)).toBeGreaterThan(minAngle(px, split(1, 3), ring));
    const original = triangulateFace([ring], px, 'original');
    const conditioned = triangulateFace([ring], px, 'conditioned');
    expect(diagonalOf(original.triangles)).toBe('1–3');
    expect(diagonalOf(conditioned.triangles)).toBe('0–2');
    for (const t of [original, conditioned]) expect(triArea(px, t.triangles, ring)).toBeCloseTo(shoelace(px), 12);
    expect(triangulateFace([ring], px).triangles).toEqual(conditioned.triangles); // the default
  });
  it('a tie (a rectangle: both splits equally conditioned) goes the original\'s way in both rules', () => {
    // Equal diagonals and equal smallest angles: the original splits along the diagonal from the ring's first
    // corner, so rotating the ring's start alternates the diagonal; 'conditioned' must follow it.
    const rect = [0, 0, 2, 0, 2, 1, 0, 1];
    for (let start = 0; start < 4; start++) {
      const rot = [0, 1, 2, 3].map((k) => (k + start) % 4);
      const px = rot.flatMap((v) => [rect[2 * v], rect[2 * v + 1]]);
      const want = start % 2 === 0 ? '0–2' : '1–3'; // in vertex names of `rect`
      for (const rule of ['original', 'conditioned'] as const) {
        const t = triangulateFace([rot], px, rule);
        expect(diagonalOf(t.triangles), `${rule}, ring from corner ${start}`).toBe(want);
        expect(t.flips).toBe(0);
      }
    }
  });
  it("'original' never puts a dart's diagonal outside it", () => {
    // Dart with reflex corner 3 at (1, 1): its shorter diagonal 0–2 (length 2) runs outside, so 1–3 (√82) is taken.
    const dart = [0, 0, 10, 1, 0, 2, 1, 1];
    const t = triangulateFace([ring], dart, 'original');
    expect(diagonalOf(t.triangles)).toBe('1–3');
    expect(triArea(dart, t.triangles, ring)).toBeCloseTo(shoelace(dart), 12);
  });
});
