// Stage 1: turn a 2D line soup into a planar straight-line graph. Vertices closer than eps merge, zero-length and
// duplicate edges go, crossings and T-junctions split, isolated vertices go, and (optionally) degree-2 vertices
// between two collinear boundary edges go. Near-linear: every neighbour query goes through a SpatialGrid.
// Indices: a clean input keeps every vertex and edge index; new vertices and edges are appended.

import type { Assignment } from './types.ts';
import { pointSegmentDist2, projectParam, segmentCrossing } from './geometry2d.ts';
import { SpatialGrid, cellSizeFor } from './spatialGrid.ts';

export interface PlanarGraph {
  /** x, y per vertex. */
  xy: number[];
  /** Two vertex indices per edge. */
  ev: number[];
  assignment: Assignment[];
  foldAngle: (number | null)[];
}

export interface PlanarizeStats {
  merged: number;
  zeroLength: number;
  duplicates: number;
  /** Duplicates drawn once as M and once as V. */
  mvConflicts: number;
  crossings: number;
  tJunctions: number;
  isolated: number;
  collinear: number;
  /** False when the split loop hit its iteration cap (pathological near-degenerate input). */
  converged: boolean;
}

/** Which assignment wins when one edge is drawn twice: a cut, then creases, then hinges/facets, then boundary. */
const PRIORITY: Record<Assignment, number> = { C: 6, M: 5, V: 5, U: 4, F: 3, B: 2, J: 1 };
const MAX_ROUNDS = 8;

/** Representatives of points, each at least eps from the others: nearest-within-eps lookups. */
class VertexSet {
  private readonly grid: SpatialGrid;
  constructor(private readonly xy: number[], private readonly eps: number, bbox: number[]) {
    this.grid = new SpatialGrid(bbox[0] - eps, bbox[1] - eps, bbox[2] + eps, bbox[3] + eps, eps);
  }
  /** The nearest representative closer than eps to (x, y), or −1. */
  near(x: number, y: number): number {
    const xy = this.xy;
    let best = -1;
    let bestD = this.eps * this.eps;
    this.grid.forEachNear(x, y, this.eps, (id) => {
      const dx = xy[2 * id] - x;
      const dy = xy[2 * id + 1] - y;
      const d = dx * dx + dy * dy;
      if (d < bestD || (d === bestD && best >= 0 && id < best)) {
        bestD = d;
        best = id;
      }
    });
    return best;
  }
  add(id: number): void {
    this.grid.insertPoint(id, this.xy[2 * id], this.xy[2 * id + 1]);
  }
}

function bboxOf(xy: number[]): number[] {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i < xy.length; i += 2) {
    if (xy[i] < x0) x0 = xy[i];
    if (xy[i] > x1) x1 = xy[i];
    if (xy[i + 1] < y0) y0 = xy[i + 1];
    if (xy[i + 1] > y1) y1 = xy[i + 1];
  }
  if (x0 > x1) return [0, 0, 0, 0];
  return [x0, y0, x1, y1];
}

/**
 * Whose coordinates a merged cluster keeps: 'first', the lowest index (ours); 'original', the endpoint drawn last
 * of the lines in the order B, M, V, F, C, U (the original Origami Simulator's, read off its recorded vertices).
 */
export type MergeSurvivor = 'first' | 'original';
const SURVIVOR_RANK = 'BMVFCU';

/** Moves each cluster representative to the member the 'original' rule keeps; clusters stay as they are. */
function keepOriginalSurvivor(xy: number[], rep: Int32Array, ev: readonly number[], asg: readonly Assignment[]): void {
  const rank = new Int32Array(rep.length).fill(-1);
  for (let e = 0; e < asg.length; e++) {
    const r = SURVIVOR_RANK.indexOf(asg[e]);
    for (const v of [ev[2 * e], ev[2 * e + 1]]) rank[v] = Math.max(rank[v], r);
  }
  const keep = new Int32Array(rep.length).fill(-1);
  for (let v = 0; v < rep.length; v++) {
    const k = keep[rep[v]];
    if (k < 0 || rank[v] >= rank[k]) keep[rep[v]] = v;
  }
  for (let v = 0; v < rep.length; v++) {
    const k = keep[v];
    if (k >= 0 && k !== v) { xy[2 * v] = xy[2 * k]; xy[2 * v + 1] = xy[2 * k + 1]; }
  }
}

export function planarize(
  input: PlanarGraph,
  eps: number,
  opts: { mergeCollinearBoundary?: boolean; survivor?: MergeSurvivor } = {},
): { graph: PlanarGraph; stats: PlanarizeStats } {
  const stats: PlanarizeStats = {
    merged: 0, zeroLength: 0, duplicates: 0, mvConflicts: 0, crossings: 0, tJunctions: 0, isolated: 0,
    collinear: 0, converged: true,
  };
  const xy = input.xy.slice();
  const nv0 = xy.length / 2;
  const bbox = bboxOf(xy);
  const eps2 = eps * eps;
  const set = new VertexSet(xy, eps, bbox);

  // 1. Greedy merge in index order: the lowest index of a cluster is its representative and keeps its coords.
  const rep = new Int32Array(nv0);
  for (let v = 0; v < nv0; v++) {
    const r = set.near(xy[2 * v], xy[2 * v + 1]);
    if (r >= 0) {
      rep[v] = r;
      stats.merged++;
    } else {
      rep[v] = v;
      set.add(v);
    }
  }

  if (opts.survivor === 'original') keepOriginalSurvivor(xy, rep, input.ev, input.assignment);

  // 2. Remap edges; `alive` marks edges kept (index = original edge index, appended ones after).
  let ev = input.ev.slice();
  let asg = input.assignment.slice();
  let ang = input.foldAngle.slice();
  let alive: boolean[] = new Array(ev.length / 2).fill(true);
  for (let e = 0; e < alive.length; e++) {
    const u = rep[ev[2 * e]];
    const v = rep[ev[2 * e + 1]];
    ev[2 * e] = u;
    ev[2 * e + 1] = v;
    if (u === v) {
      alive[e] = false;
      stats.zeroLength++;
    }
  }
  dedupe(ev, asg, ang, alive, stats);

  // 3. Split at T-junctions and crossings until nothing changes.
  const crossing = new Float64Array(2);
  let round = 0;
  for (;;) {
    if (round++ >= MAX_ROUNDS) {
      stats.converged = false;
      break;
    }
    const ne = alive.length;
    const bb = bboxOf(xy);
    let liveCount = 0;
    for (let e = 0; e < ne; e++) if (alive[e]) liveCount++;
    const cell = Math.max(cellSizeFor(bb[0], bb[1], bb[2], bb[3], liveCount + xy.length / 2, 2), eps * 4);
    const pad = eps;
    const egrid = new SpatialGrid(bb[0] - 2 * pad, bb[1] - 2 * pad, bb[2] + 2 * pad, bb[3] + 2 * pad, cell);
    const vgrid = new SpatialGrid(bb[0] - 2 * pad, bb[1] - 2 * pad, bb[2] + 2 * pad, bb[3] + 2 * pad, cell);
    for (let e = 0; e < ne; e++) {
      if (!alive[e]) continue;
      const a = ev[2 * e], b = ev[2 * e + 1];
      egrid.insertSegment(e, xy[2 * a], xy[2 * a + 1], xy[2 * b], xy[2 * b + 1], pad);
    }
    const nvNow = xy.length / 2;
    const used = new Uint8Array(nvNow);
    for (let e = 0; e < ne; e++) if (alive[e]) used[ev[2 * e]] = used[ev[2 * e + 1]] = 1;
    for (let v = 0; v < nvNow; v++) if (used[v]) vgrid.insertPoint(v, xy[2 * v], xy[2 * v + 1]);

    // splits[e] = vertices to insert along e.
    const splits = new Map<number, number[]>();
    const addSplit = (e: number, w: number): void => {
      const l = splits.get(e);
      if (l) {
        if (!l.includes(w)) l.push(w);
      } else splits.set(e, [w]);
    };
    const stamp = new Int32Array(ne).fill(-1);
    const vstamp = new Int32Array(nvNow).fill(-1);
    for (let e = 0; e < ne; e++) {
      if (!alive[e]) continue;
      const a = ev[2 * e], b = ev[2 * e + 1];
      const ax = xy[2 * a], ay = xy[2 * a + 1], bx = xy[2 * b], by = xy[2 * b + 1];
      egrid.forEachSegmentCell(ax, ay, bx, by, pad, (key) => {
        // T-junctions: a vertex closer than eps to the edge's interior.
        const vs = vgrid.cells.get(key);
        if (vs) {
          for (const w of vs) {
            if (w === a || w === b || vstamp[w] === e) continue;
            vstamp[w] = e;
            if (onEdgeInterior(xy[2 * w], xy[2 * w + 1], ax, ay, bx, by, eps, eps2)) {
              addSplit(e, w);
              stats.tJunctions++;
            }
          }
        }
        const es = egrid.cells.get(key);
        if (!es) return;
        for (const f of es) {
          if (!edgeCrossing(xy, ev, e, f, stamp, crossing)) continue;
          const px = crossing[0], py = crossing[1];
          // The crossing snaps to a vertex within eps (maybe an end of one edge: then only the other splits).
          let w = set.near(px, py);
          if (w < 0) {
            w = xy.length / 2;
            xy.push(px, py);
            set.add(w);
            stats.crossings++;
          }
          if (w !== a && w !== b) addSplit(e, w);
          if (w !== ev[2 * f] && w !== ev[2 * f + 1]) addSplit(f, w);
        }
      });
    }
    if (splits.size === 0) break;

    for (const [e, ws] of splits) {
      const a = ev[2 * e], b = ev[2 * e + 1];
      const ax = xy[2 * a], ay = xy[2 * a + 1], bx = xy[2 * b], by = xy[2 * b + 1];
      const ts = ws.map((w) => projectParam(xy[2 * w], xy[2 * w + 1], ax, ay, bx, by));
      const order = ws.map((_, i) => i).sort((i, j) => ts[i] - ts[j]);
      let prev = a;
      let first = true;
      for (const i of order) {
        const w = ws[i];
        if (first) {
          ev[2 * e + 1] = w;
          first = false;
        } else {
          ev.push(prev, w);
          asg.push(asg[e]);
          ang.push(ang[e]);
          alive.push(true);
        }
        prev = w;
      }
      ev.push(prev, b);
      asg.push(asg[e]);
      ang.push(ang[e]);
      alive.push(true);
    }
    dedupe(ev, asg, ang, alive, stats);
  }

  // 4. Collinear degree-2 vertices between two boundary edges.
  const collinear = new Uint8Array(xy.length / 2);
  if (opts.mergeCollinearBoundary) stats.collinear = mergeCollinearBoundary(xy, ev, asg, alive, eps, collinear);

  // 5. Compact: keep live edges in order, drop vertices no edge uses (merged-away and isolated ones).
  const nv = xy.length / 2;
  const used = new Uint8Array(nv);
  for (let e = 0; e < alive.length; e++) if (alive[e]) used[ev[2 * e]] = used[ev[2 * e + 1]] = 1;
  const newIndex = new Int32Array(nv).fill(-1);
  const outXy: number[] = [];
  let k = 0;
  for (let v = 0; v < nv; v++) {
    if (used[v]) {
      newIndex[v] = k++;
      outXy.push(xy[2 * v], xy[2 * v + 1]);
    } else if (v < nv0 && rep[v] === v && !collinear[v]) stats.isolated++;
  }
  const outEv: number[] = [];
  const outAsg: Assignment[] = [];
  const outAng: (number | null)[] = [];
  for (let e = 0; e < alive.length; e++) {
    if (!alive[e]) continue;
    outEv.push(newIndex[ev[2 * e]], newIndex[ev[2 * e + 1]]);
    outAsg.push(asg[e]);
    outAng.push(ang[e]);
  }
  ev = outEv;
  asg = outAsg;
  ang = outAng;
  alive = [];
  return { graph: { xy: outXy, ev, assignment: asg, foldAngle: ang }, stats };
}

/**
 * A T-junction: w within eps of the edge, and its foot at least eps from both ends along it. The margin keeps
 * a small fat triangle (sides ≥ eps, heights < eps: eps near the feature size) from splitting back and forth.
 */
function onEdgeInterior(wx: number, wy: number, ax: number, ay: number, bx: number, by: number, eps: number, eps2: number): boolean {
  if (pointSegmentDist2(wx, wy, ax, ay, bx, by) >= eps2) return false;
  const len = Math.hypot(bx - ax, by - ay);
  const s = projectParam(wx, wy, ax, ay, bx, by) * len;
  return s >= eps && len - s >= eps;
}

/**
 * Where edge f crosses edge e, into p (x, y). False when f ≤ e or f was already tested against e in this sweep
 * (stamp[f] = e: a pair that shares several grid cells is tested once), when they share an end, or do not cross.
 */
function edgeCrossing(xy: number[], ev: number[], e: number, f: number, stamp: Int32Array, p: Float64Array): boolean {
  if (f <= e || stamp[f] === e) return false;
  stamp[f] = e;
  const a = ev[2 * e], b = ev[2 * e + 1], c = ev[2 * f], d = ev[2 * f + 1];
  if (c === a || c === b || d === a || d === b) return false;
  const ax = xy[2 * a], ay = xy[2 * a + 1], bx = xy[2 * b], by = xy[2 * b + 1];
  if (!segmentCrossing(ax, ay, bx, by, xy[2 * c], xy[2 * c + 1], xy[2 * d], xy[2 * d + 1], p)) return false;
  const s = p[0]; // segmentCrossing leaves (s, t) in p; s runs along e
  p[0] = ax + s * (bx - ax);
  p[1] = ay + s * (by - ay);
  return true;
}

function near(px: number, py: number, qx: number, qy: number, eps2: number): boolean {
  const dx = px - qx;
  const dy = py - qy;
  return dx * dx + dy * dy < eps2;
}

/** Drops zero-length and repeated edges; the lowest index survives and takes the winning assignment. */
function dedupe(ev: number[], asg: Assignment[], ang: (number | null)[], alive: boolean[], stats: PlanarizeStats): void {
  const seen = new Map<number, number>();
  let nMax = 0;
  for (let i = 0; i < ev.length; i++) if (ev[i] > nMax) nMax = ev[i];
  const stride = nMax + 1;
  for (let e = 0; e < alive.length; e++) {
    if (!alive[e]) continue;
    const u = ev[2 * e], v = ev[2 * e + 1];
    if (u === v) {
      alive[e] = false;
      stats.zeroLength++;
      continue;
    }
    const key = Math.min(u, v) * stride + Math.max(u, v);
    const keep = seen.get(key);
    if (keep === undefined) {
      seen.set(key, e);
      continue;
    }
    alive[e] = false;
    stats.duplicates++;
    const a = asg[keep], b = asg[e];
    if ((a === 'M' && b === 'V') || (a === 'V' && b === 'M')) stats.mvConflicts++;
    else if (PRIORITY[b] > PRIORITY[a]) {
      asg[keep] = b;
      ang[keep] = ang[e];
    }
  }
}

/**
 * Removes degree-2 vertices between two B edges where the boundary is straight within eps; returns how many, and
 * marks them in `removed`. Each maximal chain of such vertices is walked once and replaced greedily by chords
 * such that every removed vertex lies within eps of the chord that replaces it: the deviation is bounded for the
 * whole chord, not per step (merging one vertex at a time against its current neighbours let a finely sampled
 * circle drift into a sliver). The test is a cone of directions from the chord's start, narrowed by each
 * skipped vertex, so a chain costs O(its length).
 */
function mergeCollinearBoundary(xy: number[], ev: number[], asg: Assignment[], alive: boolean[], eps: number, removed: Uint8Array): number {
  const nv = xy.length / 2;
  const deg = new Uint32Array(nv);
  const inc1 = new Int32Array(nv).fill(-1);
  const inc2 = new Int32Array(nv).fill(-1);
  const keyOf = (u: number, v: number) => Math.min(u, v) * nv + Math.max(u, v);
  const edgeKeys = new Set<number>();
  for (let e = 0; e < alive.length; e++) {
    if (!alive[e]) continue;
    for (let k = 0; k < 2; k++) {
      const u = ev[2 * e + k];
      if (deg[u]++ === 0) inc1[u] = e;
      else inc2[u] = e;
    }
    edgeKeys.add(keyOf(ev[2 * e], ev[2 * e + 1]));
  }
  const inner = (v: number) => deg[v] === 2 && asg[inc1[v]] === 'B' && asg[inc2[v]] === 'B';
  const other = (e: number, v: number) => (ev[2 * e] === v ? ev[2 * e + 1] : ev[2 * e]);
  const visited = new Uint8Array(nv);
  const verts: number[] = [];
  const edges: number[] = [];
  let count = 0;

  // Walks from anchor a along edge e through inner vertices to the next anchor (or back to a on a cycle).
  const chain = (a: number, e: number): void => {
    verts.length = 0;
    edges.length = 0;
    verts.push(a);
    let v = a;
    for (;;) {
      edges.push(e);
      v = other(e, v);
      verts.push(v);
      if (v === a || !inner(v) || visited[v]) break;
      visited[v] = 1;
      e = inc1[v] === e ? inc2[v] : inc1[v];
    }
    const last = verts.length - 1;
    for (let s = 0; s < last; ) {
      const t = farthestChord(s, last);
      if (t > s + 1) {
        const e0 = edges[s];
        edgeKeys.delete(keyOf(ev[2 * e0], ev[2 * e0 + 1]));
        ev[2 * e0] = verts[s];
        ev[2 * e0 + 1] = verts[t];
        edgeKeys.add(keyOf(verts[s], verts[t]));
        for (let j = s + 1; j < t; j++) {
          const ej = edges[j];
          edgeKeys.delete(keyOf(ev[2 * ej], ev[2 * ej + 1]));
          alive[ej] = false;
          removed[verts[j]] = 1;
          count++;
        }
      }
      s = t;
    }
  };

  // The last index t > s such that the chord verts[s]–verts[t] passes within eps of every vertex between.
  const farthestChord = (s: number, last: number): number => {
    const a = verts[s];
    const ax = xy[2 * a], ay = xy[2 * a + 1];
    const r0 = verts[s + 1];
    let rx = xy[2 * r0] - ax, ry = xy[2 * r0 + 1] - ay;
    const rl = Math.hypot(rx, ry);
    if (!(rl > 0)) return s + 1;
    rx /= rl;
    ry /= rl;
    // Directions (angles from r) that keep every skipped vertex within eps: an open interval (lo, hi).
    let lo = -Infinity, hi = Infinity, maxD = 0;
    let best = s + 1;
    for (let j = s + 1; j <= last; j++) {
      const p = verts[j];
      const dx = xy[2 * p] - ax, dy = xy[2 * p + 1] - ay;
      const d = Math.hypot(dx, dy);
      const th = Math.atan2(rx * dy - ry * dx, rx * dx + ry * dy);
      if (j > s + 1) {
        // As the chord's end: inside the cone, ahead (so every skipped vertex projects inside the chord), and a
        // chord that is not an edge already nor a loop back to its start.
        const ok = th > lo && th < hi && Math.abs(th) < Math.PI / 2 && d > maxD && p !== a && !edgeKeys.has(keyOf(a, p));
        if (!ok) break;
        best = j;
      }
      if (j === last) break;
      // Skipping p later needs the chord within eps of it: within asin(eps / d) of its direction.
      const w = d > eps ? Math.asin(eps / d) : Math.PI;
      lo = Math.max(lo, th - w);
      hi = Math.min(hi, th + w);
      if (d > maxD) maxD = d;
      if (!(lo < hi)) break;
    }
    return best;
  };

  for (let e = 0; e < alive.length; e++) {
    if (!alive[e] || asg[e] !== 'B') continue;
    for (const [a, b] of [[ev[2 * e], ev[2 * e + 1]], [ev[2 * e + 1], ev[2 * e]]]) {
      if (!inner(a) && inner(b) && !visited[b]) chain(a, e);
    }
  }
  // What is left unvisited are closed loops of inner vertices (a circle drawn as the whole border).
  for (let v = 0; v < nv; v++) {
    if (!inner(v) || visited[v]) continue;
    visited[v] = 1;
    chain(v, inc1[v]);
  }
  return count;
}

/**
 * Why a graph is not planar at eps (an edge shorter than eps, two edges crossing, a vertex within eps of an
 * edge it is not on), or null. Vertices coincident with an edge's end (the two sides of a cut) are allowed,
 * and `skipNear` edges (triangulation joins) are only checked for crossings.
 */
export function planarityProblem(xy: number[], ev: number[], eps: number, skipNear?: (e: number) => boolean): string | null {
  const ne = ev.length / 2;
  const nv = xy.length / 2;
  if (ne === 0) return null;
  const eps2 = eps * eps;
  const bb = bboxOf(xy);
  const cell = Math.max(cellSizeFor(bb[0], bb[1], bb[2], bb[3], ne + nv, 2), eps * 4);
  const pad = eps;
  const egrid = new SpatialGrid(bb[0] - 2 * pad, bb[1] - 2 * pad, bb[2] + 2 * pad, bb[3] + 2 * pad, cell);
  const vgrid = new SpatialGrid(bb[0] - 2 * pad, bb[1] - 2 * pad, bb[2] + 2 * pad, bb[3] + 2 * pad, cell);
  for (let e = 0; e < ne; e++) {
    const a = ev[2 * e], b = ev[2 * e + 1];
    const ax = xy[2 * a], ay = xy[2 * a + 1], bx = xy[2 * b], by = xy[2 * b + 1];
    if (near(ax, ay, bx, by, eps2)) return `edges_vertices[${e}] is shorter than ${eps}`;
    egrid.insertSegment(e, ax, ay, bx, by, pad);
  }
  for (let v = 0; v < nv; v++) vgrid.insertPoint(v, xy[2 * v], xy[2 * v + 1]);
  const stamp = new Int32Array(ne).fill(-1);
  const vstamp = new Int32Array(nv).fill(-1);
  const crossing = new Float64Array(2);
  let problem: string | null = null;
  for (let e = 0; e < ne && !problem; e++) {
    const a = ev[2 * e], b = ev[2 * e + 1];
    const ax = xy[2 * a], ay = xy[2 * a + 1], bx = xy[2 * b], by = xy[2 * b + 1];
    const checkNear = !skipNear || !skipNear(e);
    egrid.forEachSegmentCell(ax, ay, bx, by, pad, (key) => {
      if (problem) return;
      const vs = checkNear ? vgrid.cells.get(key) : undefined;
      if (vs) {
        for (const w of vs) {
          if (w === a || w === b || vstamp[w] === e) continue;
          vstamp[w] = e;
          const wx = xy[2 * w], wy = xy[2 * w + 1];
          if (near(wx, wy, ax, ay, eps2) || near(wx, wy, bx, by, eps2)) continue;
          if (onEdgeInterior(wx, wy, ax, ay, bx, by, eps, eps2)) {
            problem = `vertex ${w} lies on edges_vertices[${e}]`;
            return;
          }
        }
      }
      const es = egrid.cells.get(key);
      if (!es) return;
      for (const f of es) {
        if (!edgeCrossing(xy, ev, e, f, stamp, crossing)) continue;
        const px = crossing[0], py = crossing[1];
        const c = 2 * ev[2 * f], d = 2 * ev[2 * f + 1];
        if (near(px, py, ax, ay, eps2) || near(px, py, bx, by, eps2) || near(px, py, xy[c], xy[c + 1], eps2) || near(px, py, xy[d], xy[d + 1], eps2)) continue;
        problem = `edges_vertices[${e}] crosses edges_vertices[${f}]`;
        return;
      }
    });
  }
  return problem;
}
