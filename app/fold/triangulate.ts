// Stage 4: triangulate one face (a CCW ring, maybe with hole rings) with earcut, put back vertices earcut
// dropped as collinear, then, by the default rule ('conditioned'), Lawson-flip the new diagonals toward the largest
// minimum angle. Only diagonals inside the face ever flip, and only when the quad around them is strictly convex,
// so the result stays a triangulation of the same polygon. The 'original' rule is Origami Simulator's: a quad is
// split along its shorter diagonal, any other polygon is earcut's triangulation as it comes (no flips). Both rules
// start a quad from that split, so where both splits are equally well conditioned (a square, a rectangle) the
// default agrees with the original too.

import earcut from 'earcut';
import { orient2d, pointSegmentDist2, triangleMinAngle } from './geometry2d.ts';
import { SpatialGrid, cellSizeFor } from './spatialGrid.ts';

/** How faces with more than three corners are split: see the head of this file and docs/NUMERICS.md. */
export type TriangulationRule = 'conditioned' | 'original';
export const TRIANGULATION_RULES: readonly TriangulationRule[] = ['conditioned', 'original'];

/** Null for a known rule, else the reason (naming `name`, how the caller spells the setting). */
export function triangulationProblem(value: unknown, name = 'triangulation'): string | null {
  if (TRIANGULATION_RULES.includes(value as TriangulationRule)) return null;
  return `${name} must be one of ${TRIANGULATION_RULES.join(', ')}, got ${JSON.stringify(value) ?? String(value)}`;
}

export interface FaceTriangulation {
  /** Three global vertex indices per triangle, CCW in the face's plane. */
  triangles: number[];
  /** False when the triangles do not cover the face's area (earcut failed on a degenerate polygon). */
  areaOk: boolean;
  flips: number;
}

/**
 * `rings[0]` is the face (CCW in `px`), the others are holes; `px` holds 2D coordinates (x, y) for every
 * entry of the concatenated rings, in order (so a vertex repeated in a ring has one entry per occurrence).
 */
export function triangulateFace(
  rings: number[][], px: ArrayLike<number>, rule: TriangulationRule = 'conditioned',
): FaceTriangulation {
  const global: number[] = [];
  const holeStarts: number[] = [];
  for (let r = 0; r < rings.length; r++) {
    if (r > 0) holeStarts.push(global.length);
    for (const v of rings[r]) global.push(v);
  }
  const n = global.length;
  const flat = Array.from({ length: 2 * n }, (_, i) => px[i]);
  let tris: number[];
  const ear = pullApart(rings, global, flat);
  if (rings.length === 1 && n === 3) tris = [0, 1, 2];
  // A quad starts from the original's split; 'conditioned' then flips it only where that is strictly better.
  else if (rings.length === 1 && n === 4 && ear === flat) tris = shorterDiagonal(flat);
  else tris = earcut(ear, holeStarts.length ? holeStarts : undefined, 2);
  // Orient CCW.
  for (let t = 0; t < tris.length; t += 3) {
    const a = tris[t], b = tris[t + 1], c = tris[t + 2];
    if (orient2d(ear[2 * a], ear[2 * a + 1], ear[2 * b], ear[2 * b + 1], ear[2 * c], ear[2 * c + 1]) < 0) {
      tris[t + 1] = c;
      tris[t + 2] = b;
    }
  }
  // Gaps first: a vertex earcut dropped as collinear lies on a side with one triangle, which that repair splits.
  repairGaps(tris, global, flat, rings);
  repairDropped(tris, global, flat);

  // Fixed edges: the sides of the rings, by global key.
  const nvKey = maxOf(global) + 1;
  const key = (u: number, v: number) => Math.min(u, v) * nvKey + Math.max(u, v);
  const fixed = new Set<number>();
  let off = 0;
  for (const r of rings) {
    for (let i = 0; i < r.length; i++) fixed.add(key(r[i], r[(i + 1) % r.length]));
    off += r.length;
  }
  const flips = rule === 'conditioned' ? lawsonFlips(tris, global, flat, fixed, key) : 0;

  let want = 0;
  off = 0;
  for (const r of rings) {
    let a = 0;
    for (let i = 0; i < r.length; i++) {
      const p = off + i, q = off + ((i + 1) % r.length);
      a += flat[2 * p] * flat[2 * q + 1] - flat[2 * q] * flat[2 * p + 1];
    }
    want += r === rings[0] ? Math.abs(a) / 2 : -Math.abs(a) / 2;
    off += r.length;
  }
  let got = 0;
  let scale = 0;
  for (let i = 0; i < n; i++) scale = Math.max(scale, Math.abs(flat[2 * i]), Math.abs(flat[2 * i + 1]));
  for (let t = 0; t < tris.length; t += 3) {
    const a = tris[t], b = tris[t + 1], c = tris[t + 2];
    got += orient2d(flat[2 * a], flat[2 * a + 1], flat[2 * b], flat[2 * b + 1], flat[2 * c], flat[2 * c + 1]) / 2;
  }
  // Area agreement to 1e-9 of the coordinate scale squared: far above round-off, far below any missing triangle.
  const areaOk = Math.abs(got - want) <= 1e-9 * Math.max(scale * scale, 1e-300) + 1e-9 * Math.abs(want);
  return { triangles: tris.map((l) => global[l]), areaOk, flips };
}

/**
 * A CCW quad (corners 0…3) split along its shorter diagonal, on a tie along 0–2; along the other one when the
 * shorter runs outside a non-convex quad.
 */
function shorterDiagonal(p: number[]): number[] {
  const d2 = (i: number, j: number) => (p[2 * i] - p[2 * j]) ** 2 + (p[2 * i + 1] - p[2 * j + 1]) ** 2;
  const inside = (t: number[]) => [0, 3].every((o) => orient2d(
    p[2 * t[o]], p[2 * t[o] + 1], p[2 * t[o + 1]], p[2 * t[o + 1] + 1], p[2 * t[o + 2]], p[2 * t[o + 2] + 1]) > 0);
  const a = [0, 1, 3, 1, 2, 3], b = [0, 1, 2, 0, 2, 3];
  const [first, second] = d2(1, 3) < d2(0, 2) ? [a, b] : [b, a];
  return inside(first) || !inside(second) ? first : second;
}

/** Largest entry, by a loop: a face ring may have 10^6 vertices, too many to spread into Math.max. */
function maxOf(a: readonly number[]): number {
  let m = -Infinity;
  for (const x of a) if (x > m) m = x;
  return m;
}

/**
 * Earcut wants simple rings, but a face ring may be only weakly simple: it runs both ways along a bridge (a crease
 * from the sheet's edge to a floating loop) or passes a pinch vertex twice. For such faces earcut gets each ring
 * corner moved into the face along its bisector by a hair (1e-6 of the shortest ring side), which opens every
 * bridge into a thin corridor; the corridor's triangles join copies of one vertex and are removed afterwards as
 * zero-area in the true coordinates. Faces that visit no vertex twice go to earcut unchanged.
 */
function pullApart(rings: number[][], global: number[], flat: number[]): number[] {
  if (new Set(global).size === global.length) return flat;
  const ear = flat.slice();
  let minSide = Infinity;
  let off = 0;
  for (const r of rings) {
    for (let i = 0; i < r.length; i++) {
      const p = off + i, q = off + ((i + 1) % r.length);
      const d = Math.hypot(flat[2 * q] - flat[2 * p], flat[2 * q + 1] - flat[2 * p + 1]);
      if (d > 0) minSide = Math.min(minSide, d);
    }
    off += r.length;
  }
  if (!Number.isFinite(minSide)) return flat;
  const h = 1e-6 * minSide;
  off = 0;
  for (const r of rings) {
    const m = r.length;
    for (let i = 0; i < m; i++) {
      // The face is on the left of every ring (outer CCW, holes CW): the sum of the two sides' left normals
      // points into the face's corner, convex or reflex; at a spike (a turn of 180°) straight ahead.
      const p = off + ((i + m - 1) % m), c = off + i, q = off + ((i + 1) % m);
      let ax = flat[2 * c] - flat[2 * p], ay = flat[2 * c + 1] - flat[2 * p + 1];
      let bx = flat[2 * q] - flat[2 * c], by = flat[2 * q + 1] - flat[2 * c + 1];
      const la = Math.hypot(ax, ay), lb = Math.hypot(bx, by);
      if (la === 0 || lb === 0) continue;
      ax /= la; ay /= la; bx /= lb; by /= lb;
      let nx = -ay - by, ny = ax + bx;
      let ln = Math.hypot(nx, ny);
      if (ln < 1e-9) { nx = ax; ny = ay; ln = 1; }
      ear[2 * c] += (h * nx) / ln;
      ear[2 * c + 1] += (h * ny) / ln;
    }
    off += m;
  }
  return ear;
}

/** Earcut drops vertices collinear with their ring neighbours; split the triangle side through each one. */
function repairDropped(tris: number[], global: number[], flat: number[]): void {
  const present = new Set<number>();
  for (const l of tris) present.add(global[l]);
  for (let l = 0; l < global.length; l++) {
    if (present.has(global[l])) continue;
    const x = flat[2 * l], y = flat[2 * l + 1];
    // The triangle side nearest to the dropped vertex (it lies on it, up to round-off).
    let best = Infinity, bt = -1, bk = -1;
    for (let t = 0; t < tris.length; t += 3) {
      for (let k = 0; k < 3; k++) {
        const a = tris[t + k], b = tris[t + ((k + 1) % 3)];
        const d = pointSegmentDist2(x, y, flat[2 * a], flat[2 * a + 1], flat[2 * b], flat[2 * b + 1]);
        if (d < best) {
          best = d;
          bt = t;
          bk = k;
        }
      }
    }
    if (bt < 0) continue;
    const a = tris[bt + bk], b = tris[bt + ((bk + 1) % 3)];
    // Split every triangle with side a–b (one or two of them) at l.
    const count = tris.length;
    for (let t = 0; t < count; t += 3) {
      for (let k = 0; k < 3; k++) {
        const p = tris[t + k], q = tris[t + ((k + 1) % 3)];
        if ((p === a && q === b) || (p === b && q === a)) {
          const r = tris[t + ((k + 2) % 3)];
          tris[t] = p;
          tris[t + 1] = l;
          tris[t + 2] = r;
          tris.push(l, q, r);
          break;
        }
      }
    }
    present.add(global[l]);
  }
}

/**
 * Earcut may emit (or silently drop) a zero-area triangle where vertices are collinear, e.g. where a hole ring
 * has a vertex on the line between two others, leaving a diagonal that runs through a vertex and has a triangle
 * on one side only. Zero-area triangles are removed, then every diagonal with a triangle on one side only is
 * split at the vertex lying on it (the far side of the gap), until each diagonal has two triangles.
 */
function repairGaps(tris: number[], global: number[], flat: number[], rings: number[][]): void {
  const n = global.length;
  const nvKey = maxOf(global) + 1;
  const gk = (a: number, b: number) => Math.min(global[a], global[b]) * nvKey + Math.max(global[a], global[b]);
  const area2 = (a: number, b: number, c: number) =>
    orient2d(flat[2 * a], flat[2 * a + 1], flat[2 * b], flat[2 * b + 1], flat[2 * c], flat[2 * c + 1]);
  const len2 = (a: number, b: number) => (flat[2 * b] - flat[2 * a]) ** 2 + (flat[2 * b + 1] - flat[2 * a + 1]) ** 2;
  let w = 0;
  for (let t = 0; t < tris.length; t += 3) {
    const a = tris[t], b = tris[t + 1], c = tris[t + 2];
    // Degenerate to round-off: twice the area below 1e-14 of the longest side squared.
    const l2 = Math.max(len2(a, b), len2(b, c), len2(c, a));
    if (Math.abs(area2(a, b, c)) <= 1e-14 * l2) continue;
    tris[w++] = a; tris[w++] = b; tris[w++] = c;
  }
  const removed = tris.length - w;
  tris.length = w;
  // Ring sides (global keys): their triangles are on the inside only, so they never count as gaps.
  const ringSide = new Set<number>();
  let off = 0;
  for (const r of rings) {
    for (let i = 0; i < r.length; i++) ringSide.add(gk(off + i, off + ((i + 1) % r.length)));
    off += r.length;
  }
  const count = new Map<number, number>();
  for (let t = 0; t < tris.length; t++) {
    const kk = gk(tris[t], tris[t - (t % 3) + ((t % 3) + 1) % 3]);
    count.set(kk, (count.get(kk) ?? 0) + 1);
  }
  if (removed === 0) {
    let gap = false;
    for (const [kk, c] of count) if (c === 1 && !ringSide.has(kk)) gap = true;
    if (!gap) return;
  }
  // Local vertices in a grid, so finding the vertex on a gap side looks only near that side.
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let l = 0; l < n; l++) {
    x0 = Math.min(x0, flat[2 * l]); x1 = Math.max(x1, flat[2 * l]);
    y0 = Math.min(y0, flat[2 * l + 1]); y1 = Math.max(y1, flat[2 * l + 1]);
  }
  const grid = new SpatialGrid(x0, y0, x1, y1, cellSizeFor(x0, y0, x1, y1, n));
  for (let l = 0; l < n; l++) grid.insertPoint(l, flat[2 * l], flat[2 * l + 1]);
  // Bounded: every split adds one triangle and consumes a vertex lying on a gap side.
  for (let guard = 0, t = 0; t < tris.length && guard < 4 * n + 16; ) {
    let split = false;
    for (let k = 0; k < 3 && !split; k++) {
      const a = tris[t + k], b = tris[t + ((k + 1) % 3)], r = tris[t + ((k + 2) % 3)];
      const kk = gk(a, b);
      if (count.get(kk) !== 1 || ringSide.has(kk)) continue;
      // The vertex nearest to side a–b strictly between its ends, within 1e-8 of its length.
      const ax = flat[2 * a], ay = flat[2 * a + 1], bx = flat[2 * b], by = flat[2 * b + 1];
      const l2 = len2(a, b);
      let best = 1e-16 * l2, m = -1;
      const test = (l: number) => {
        if (global[l] === global[a] || global[l] === global[b] || global[l] === global[r]) return;
        const x = flat[2 * l], y = flat[2 * l + 1];
        const s = ((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / l2;
        if (!(s > 1e-9 && s < 1 - 1e-9)) return;
        const d = pointSegmentDist2(x, y, ax, ay, bx, by);
        if (d <= best) { best = d; m = l; }
      };
      grid.forEachSegmentCell(ax, ay, bx, by, 1e-8 * Math.sqrt(l2), (key) => {
        const list = grid.cells.get(key);
        if (list) for (const l of list) test(l);
      });
      if (m < 0) continue;
      tris[t] = a; tris[t + 1] = m; tris[t + 2] = r;
      tris.push(m, b, r);
      count.set(kk, 0);
      for (const kk2 of [gk(a, m), gk(m, b)]) count.set(kk2, (count.get(kk2) ?? 0) + 1);
      const kr = gk(m, r);
      count.set(kr, (count.get(kr) ?? 0) + 2);
      split = true;
      guard++;
    }
    if (!split) t += 3;
  }
}

/** Flips non-fixed diagonals while that raises the smaller minimum angle of the two triangles. */
function lawsonFlips(
  tris: number[], global: number[], flat: number[], fixed: Set<number>, key: (u: number, v: number) => number,
): number {
  const nt = tris.length / 3;
  if (nt < 2) return 0;
  // Local-index edge → the (up to two) triangles on it.
  const n = global.length;
  const lk = (u: number, v: number) => Math.min(u, v) * n + Math.max(u, v);
  const on = new Map<number, number[]>();
  const present = new Set<number>();
  for (let t = 0; t < nt; t++) {
    for (let k = 0; k < 3; k++) {
      const u = tris[3 * t + k], v = tris[3 * t + ((k + 1) % 3)];
      const kk = lk(u, v);
      const l = on.get(kk);
      if (l) l.push(t);
      else on.set(kk, [t]);
      present.add(key(global[u], global[v]));
    }
  }
  const stack: number[] = [];
  for (const [kk, l] of on) if (l.length === 2) stack.push(kk);
  const minA = (a: number, b: number, c: number) =>
    triangleMinAngle(flat[2 * a], flat[2 * a + 1], flat[2 * b], flat[2 * b + 1], flat[2 * c], flat[2 * c + 1]);
  let flips = 0;
  // Each flip raises the sorted angle vector, so this ends; the cap is a guard against round-off cycling.
  const cap = 50 * nt + 100;
  while (stack.length && flips < cap) {
    const kk = stack.pop()!;
    const l = on.get(kk);
    if (!l || l.length !== 2) continue;
    const [t1, t2] = l;
    // Find the shared side a–b with t1 = (a, b, c) and t2 = (b, a, d).
    let a = -1, b = -1, c = -1, d = -1;
    for (let k = 0; k < 3; k++) {
      const u = tris[3 * t1 + k], v = tris[3 * t1 + ((k + 1) % 3)];
      if (lk(u, v) === kk) {
        a = u;
        b = v;
        c = tris[3 * t1 + ((k + 2) % 3)];
      }
    }
    for (let k = 0; k < 3; k++) {
      const w = tris[3 * t2 + k];
      if (w !== a && w !== b) d = w;
    }
    if (a < 0 || d < 0 || fixed.has(key(global[a], global[b]))) continue;
    if (present.has(key(global[c], global[d])) || global[c] === global[d]) continue;
    const ax = flat[2 * a], ay = flat[2 * a + 1], bx = flat[2 * b], by = flat[2 * b + 1];
    const cx = flat[2 * c], cy = flat[2 * c + 1], dx = flat[2 * d], dy = flat[2 * d + 1];
    // Strictly convex quad a, d, b, c (relative to its size) or the new diagonal leaves the face.
    const s2 = (bx - ax) ** 2 + (by - ay) ** 2 + (dx - cx) ** 2 + (dy - cy) ** 2;
    if (orient2d(ax, ay, dx, dy, cx, cy) <= 1e-12 * s2 || orient2d(dx, dy, bx, by, cx, cy) <= 1e-12 * s2) continue;
    const before = Math.min(minA(a, b, c), minA(b, a, d));
    const after = Math.min(minA(a, d, c), minA(d, b, c));
    if (!(after > before + 1e-12)) continue;
    tris[3 * t1] = a; tris[3 * t1 + 1] = d; tris[3 * t1 + 2] = c;
    tris[3 * t2] = d; tris[3 * t2 + 1] = b; tris[3 * t2 + 2] = c;
    on.delete(kk);
    present.delete(key(global[a], global[b]));
    on.set(lk(c, d), [t1, t2]);
    present.add(key(global[c], global[d]));
    const move = (u: number, v: number, from: number, to: number) => {
      const x = on.get(lk(u, v));
      if (x) x[x.indexOf(from)] = to;
    };
    move(a, d, t2, t1);
    move(b, c, t1, t2);
    flips++;
    for (const [u, v] of [[a, d], [d, b], [b, c], [c, a]]) {
      const k2 = lk(u, v);
      if ((on.get(k2)?.length ?? 0) === 2) stack.push(k2);
    }
  }
  return flips;
}
