// Stage 2: faces of a planar straight-line graph. Half-edges are sorted by angle around each vertex and traced
// into cycles: positive-area cycles are bounded faces, each connected component has one outer cycle. Outer cycles
// are nested by ray casting, so a component inside a face becomes a hole ring of that face. A bounded face with
// only boundary (B) edges and paper around it is a hole. Dangling tips inside paper get a 'J' chord to a visible
// vertex (so faces are simple polygons earcut can take); edges with no paper on either side are dropped.

import type { Assignment } from './types.ts';
import { orient2d, pointSegmentDist2, polygonArea, segmentCrossing } from './geometry2d.ts';
import type { PlanarGraph } from './planarize.ts';
import { SpatialGrid, cellSizeFor } from './spatialGrid.ts';
import { DisjointSets } from './disjointSets.ts';

export interface Tracing {
  /** next[h]: the half-edge after h around the face on h's left. Half-edge 2e runs ev[2e]→ev[2e+1]. */
  next: Int32Array;
  /** Cycle id of each half-edge. */
  cycleOf: Int32Array;
  /** Half-edges of each cycle, in order. */
  cycles: number[][];
  area: number[];
}

/** Traces all face cycles of the graph (every half-edge is in exactly one). */
export function traceCycles(xy: readonly number[], ev: readonly number[]): Tracing {
  const nv = xy.length / 2;
  const nh = ev.length;
  const deg = new Int32Array(nv + 1);
  for (let h = 0; h < nh; h++) deg[ev[h] + 1]++; // origin of half-edge h is ev[h] (2e: ev[2e], 2e+1: ev[2e+1])
  for (let v = 0; v < nv; v++) deg[v + 1] += deg[v];
  const start = deg;
  const out = new Int32Array(nh);
  const fill = start.slice(0, nv);
  const angle = new Float64Array(nh);
  for (let h = 0; h < nh; h++) {
    const o = ev[h];
    const t = ev[h ^ 1];
    angle[h] = Math.atan2(xy[2 * t + 1] - xy[2 * o + 1], xy[2 * t] - xy[2 * o]);
    out[fill[o]++] = h;
  }
  const pos = new Int32Array(nh);
  for (let v = 0; v < nv; v++) {
    const s = start[v], e = start[v + 1];
    const sub = Array.from(out.subarray(s, e)).sort((a, b) => angle[a] - angle[b]);
    for (let i = 0; i < sub.length; i++) {
      out[s + i] = sub[i];
      pos[sub[i]] = i;
    }
  }
  const next = new Int32Array(nh);
  for (let h = 0; h < nh; h++) {
    const tw = h ^ 1; // leaves the head of h
    const v = ev[tw];
    const s = start[v];
    const d = start[v + 1] - s;
    next[h] = out[s + ((pos[tw] - 1 + d) % d)];
  }
  const cycleOf = new Int32Array(nh).fill(-1);
  const cycles: number[][] = [];
  const area: number[] = [];
  for (let h0 = 0; h0 < nh; h0++) {
    if (cycleOf[h0] >= 0) continue;
    const id = cycles.length;
    const cyc: number[] = [];
    let a = 0;
    let h = h0;
    // Bounded: each half-edge is visited once, so the loop ends after at most nh steps.
    for (let guard = 0; guard <= nh && cycleOf[h] < 0; guard++) {
      cycleOf[h] = id;
      cyc.push(h);
      const p = ev[h], q = ev[h ^ 1];
      a += xy[2 * p] * xy[2 * q + 1] - xy[2 * q] * xy[2 * p + 1];
      h = next[h];
    }
    cycles.push(cyc);
    area.push(a / 2);
  }
  return { next, cycleOf, cycles, area };
}

export interface FaceSet {
  /** Paper faces, CCW vertex rings. */
  faces: number[][];
  /** Per face, the rings of components nested inside it (vertex rings). */
  holes: number[][][];
  /** All-B faces with paper around them plus nested components whose inside is not paper. */
  holeCount: number;
}

interface Classified {
  tracing: Tracing;
  /** Per cycle: true for a paper face. */
  paper: boolean[];
  /** Per cycle: for outer cycles, the bounded cycle that contains them (or −1); for bounded cycles, itself. */
  region: number[];
  outer: boolean[];
  holeCount: number;
}

function ringOf(cycle: number[], ev: readonly number[]): number[] {
  return cycle.map((h) => ev[h]);
}

function classify(xy: readonly number[], ev: readonly number[], asg: readonly Assignment[]): Classified {
  const tracing = traceCycles(xy, ev);
  const { cycles, area, cycleOf } = tracing;
  const ne = ev.length / 2;
  const nv = xy.length / 2;
  // Components by union-find over edges.
  const components = new DisjointSets(nv);
  for (let e = 0; e < ne; e++) components.union(ev[2 * e], ev[2 * e + 1]);
  // The outer cycle of a component is its smallest-area cycle.
  const outerOf = new Map<number, number>();
  for (let c = 0; c < cycles.length; c++) {
    const comp = components.find(ev[cycles[c][0]]);
    const o = outerOf.get(comp);
    if (o === undefined || area[c] < area[o]) outerOf.set(comp, c);
  }
  const outer = new Array<boolean>(cycles.length).fill(false);
  for (const c of outerOf.values()) outer[c] = true;

  // Container of each outer cycle: cast a ray +x from one of its vertices, against edges of other components.
  const region = new Array<number>(cycles.length).fill(-1);
  for (let c = 0; c < cycles.length; c++) if (!outer[c]) region[c] = c;
  let rayGrid: SpatialGrid | null = null;
  const rawHit = new Map<number, number>(); // outer cycle → cycle directly hit (bounded or outer of other comp)
  if (outerOf.size > 1) {
    // Edges in a grid, so each ray looks only at the cells it passes (not every edge per component).
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (let v = 0; v < nv; v++) {
      x0 = Math.min(x0, xy[2 * v]); x1 = Math.max(x1, xy[2 * v]);
      y0 = Math.min(y0, xy[2 * v + 1]); y1 = Math.max(y1, xy[2 * v + 1]);
    }
    const grid = new SpatialGrid(x0, y0, x1, y1, cellSizeFor(x0, y0, x1, y1, ne));
    // Padded by a sliver of the cell so an edge through a cell corner is filed in the cells on both sides.
    const pad = 1e-9 * Math.max(x1 - x0, y1 - y0);
    for (let e = 0; e < ne; e++) {
      const a = ev[2 * e], b = ev[2 * e + 1];
      grid.insertSegment(e, xy[2 * a], xy[2 * a + 1], xy[2 * b], xy[2 * b + 1], pad);
    }
    rayGrid = grid;
    for (const c of outerOf.values()) {
      const comp = components.find(ev[cycles[c][0]]);
      // The lowest-then-leftmost vertex: its +x ray starts outside its own component's interior.
      let p = ev[cycles[c][0]];
      for (const h of cycles[c]) {
        const v = ev[h];
        if (xy[2 * v] < xy[2 * p] || (xy[2 * v] === xy[2 * p] && xy[2 * v + 1] < xy[2 * p + 1])) p = v;
      }
      const px = xy[2 * p], py = xy[2 * p + 1];
      let best = Infinity;
      let bestH = -1;
      let hitV = -1;
      const tryEdge = (e: number) => {
        const a = ev[2 * e], b = ev[2 * e + 1];
        const ay = xy[2 * a + 1], by = xy[2 * b + 1];
        if (ay > py === by > py) return;
        if (components.find(a) === comp) return;
        const ax = xy[2 * a], bx = xy[2 * b];
        const x = ax + ((py - ay) * (bx - ax)) / (by - ay);
        if (x <= px || x >= best) return;
        best = x;
        bestH = orient2d(ax, ay, bx, by, px, py) > 0 ? 2 * e : 2 * e + 1;
        // Through a vertex (the half-open rule counts edges rising from it): that edge's side says nothing.
        hitV = ay === py ? a : by === py ? b : -1;
      };
      // Cells along the ray, nearest first; done once a hit lies within the cells already seen.
      rayGrid!.forEachRightward(px, py, (items, right) => {
        if (items) for (let k = 0; k < items.length; k++) tryEdge(items[k]);
        return best <= right;
      });
      if (hitV >= 0) bestH = sectorToward(xy, ev, hitV, Math.PI);
      if (bestH >= 0) rawHit.set(c, cycleOf[bestH]);
    }
    const resolving = new Set<number>();
    const resolve = (c: number): number => {
      if (!outer[c]) return c;
      if (region[c] !== -1 || !rawHit.has(c) || resolving.has(c)) return region[c];
      resolving.add(c);
      region[c] = resolve(rawHit.get(c)!);
      resolving.delete(c);
      return region[c];
    };
    for (const c of outerOf.values()) resolve(c);
  }

  // Paper: a bounded face is paper unless all its edges are B and the region across them is paper.
  const paper = new Array<boolean>(cycles.length).fill(false);
  const allB = cycles.map((cyc, c) => !outer[c] && cyc.every((h) => asg[h >> 1] === 'B'));
  // A bounded cycle of zero (or round-off negative) area is degenerate (overlapping edges), never paper.
  for (let c = 0; c < cycles.length; c++) if (!outer[c] && !allB[c] && area[c] > 0) paper[c] = true;
  let holeCount = 0;
  // All-B faces with paper all around are holes; the rest (a bare sheet, a sheet drawn all in B) are paper.
  const state = new Int8Array(cycles.length); // 0 unknown, 1 paper, 2 not paper, 3 in progress
  const isPaper = (c: number): boolean => {
    if (c < 0) return false;
    if (!outer[c] && !allB[c]) return true;
    if (outer[c]) return isPaper(region[c]);
    if (state[c] === 1) return true;
    if (state[c] === 2 || state[c] === 3) return false;
    state[c] = 3;
    // A hole is enclosed by paper on every side; one side on the open outside makes it paper.
    let across = true;
    for (const h of cycles[c]) {
      if (!isPaper(cycleOf[h ^ 1])) {
        across = false;
        break;
      }
    }
    state[c] = across ? 2 : 1;
    return !across;
  };
  for (let c = 0; c < cycles.length; c++) {
    if (allB[c]) {
      paper[c] = isPaper(c);
      if (!paper[c] && area[c] > 0) holeCount++;
    }
  }
  return { tracing, paper, region, outer, holeCount };
}

/**
 * The half-edge out of v whose left face holds the direction just clockwise of angle `dir` (radians, atan2
 * range): the out-edge with the largest angle below `dir`, or failing that the largest of all. A ray that meets
 * a vertex at the half-open rule's height (just above it) enters the face of that sector.
 */
function sectorToward(xy: readonly number[], ev: readonly number[], v: number, dir: number): number {
  let below = -1, belowA = -Infinity, top = -1, topA = -Infinity;
  for (let h = 0; h < ev.length; h++) {
    if (ev[h] !== v) continue;
    const w = ev[h ^ 1];
    const a = Math.atan2(xy[2 * w + 1] - xy[2 * v + 1], xy[2 * w] - xy[2 * v]);
    if (a < dir && a > belowA) { belowA = a; below = h; }
    if (a > topA) { topA = a; top = h; }
  }
  return below >= 0 ? below : top;
}

/**
 * Faces of a planar graph; adds J chords at dangling tips and removes edges with no paper on either side,
 * modifying `g` in place (appends edges, compacts when it removes some). Returns the faces and warnings.
 */
export function buildFaces(
  g: PlanarGraph,
  eps: number,
): FaceSet & { chords: number; removedEdges: number; toB: number; toF: number } {
  let chords = 0;
  let removedEdges = 0;
  for (let round = 0; ; round++) {
    const cl = classify(g.xy, g.ev, g.assignment);
    const { tracing, paper, region, outer } = cl;
    const { cycles, cycleOf } = tracing;
    const ne = g.ev.length / 2;
    // Region (face cycle) on each side of every edge.
    const side = (h: number): number => {
      const c = cycleOf[h];
      return outer[c] ? region[c] : c;
    };
    const isPaperRegion = (r: number) => r >= 0 && paper[r];
    const drop: number[] = [];
    for (let e = 0; e < ne; e++) if (!isPaperRegion(side(2 * e)) && !isPaperRegion(side(2 * e + 1))) drop.push(e);

    // Hole rings per paper face.
    const holesOf = new Map<number, number[][]>();
    for (let c = 0; c < cycles.length; c++) {
      if (!outer[c] || region[c] < 0 || !paper[region[c]]) continue;
      const l = holesOf.get(region[c]);
      const ring = ringOf(cycles[c], g.ev);
      if (l) l.push(ring);
      else holesOf.set(region[c], [ring]);
    }

    const nv = g.xy.length / 2;
    const degree = new Int32Array(nv);
    for (let i = 0; i < g.ev.length; i++) degree[g.ev[i]]++;
    const newChords: number[] = [];
    // Chords accepted this round, per region: later tips in the same face must not cross them.
    const chordsIn = new Map<number, number[]>();
    // Ring vertices of each paper region with a tip, and grids for the visibility search (built on first use).
    const ringVerts = new Map<number, Set<number>>();
    let vis: Visibility | undefined;
    if (drop.length === 0 && round < 6) {
      for (let h = 0; h < g.ev.length; h++) {
        const t = g.ev[h];
        if (degree[t] !== 1) continue;
        const r = side(h);
        if (!isPaperRegion(r)) continue;
        let verts = ringVerts.get(r);
        if (!verts) {
          verts = new Set(ringOf(cycles[r], g.ev));
          for (const hr of holesOf.get(r) ?? []) for (const v of hr) verts.add(v);
          ringVerts.set(r, verts);
        }
        const taken = chordsIn.get(r) ?? [];
        vis ??= new Visibility(g.xy, g.ev, eps);
        const c = vis.nearestVisible(t, g.ev[h ^ 1], verts, taken);
        if (c >= 0) {
          newChords.push(t, c);
          taken.push(t, c);
          chordsIn.set(r, taken);
          degree[t] = 2;
          degree[c]++;
        }
      }
    }
    if (drop.length > 0) {
      removedEdges += drop.length;
      removeEdges(g, drop);
      continue;
    }
    if (newChords.length > 0) {
      for (let i = 0; i < newChords.length; i += 2) {
        g.ev.push(newChords[i], newChords[i + 1]);
        g.assignment.push('J');
        g.foldAngle.push(0);
        chords++;
      }
      continue;
    }
    // An edge with paper on one side only is the sheet's edge, whatever it was drawn as; a B line with paper on
    // both sides is inside the sheet and joins its two faces as a flat facet edge.
    let toB = 0, toF = 0;
    for (let e = 0; e < ne; e++) {
      const p1 = isPaperRegion(side(2 * e)), p2 = isPaperRegion(side(2 * e + 1));
      const a = g.assignment[e];
      if (p1 !== p2 && a !== 'B') {
        g.assignment[e] = 'B';
        g.foldAngle[e] = 0;
        toB++;
      } else if (p1 && p2 && a === 'B') {
        g.assignment[e] = 'F';
        g.foldAngle[e] = 0;
        toF++;
      }
    }
    const faces: number[][] = [];
    const holes: number[][][] = [];
    for (let c = 0; c < cycles.length; c++) {
      if (outer[c] || !paper[c]) continue;
      faces.push(ringOf(cycles[c], g.ev));
      holes.push(holesOf.get(c) ?? []);
    }
    return { faces, holes, holeCount: cl.holeCount, chords, removedEdges, toB, toF };
  }
}

/**
 * Visibility from crease tips, in grids of the vertices and edges: candidates come nearest first from squares of
 * doubling size, and a sight line is tested only against the edges filed in the cells it passes. Testing every
 * nearby edge, not only the face's own, is the same test: an edge crossing a sight line inside the face would be
 * one of the face's ring edges, and a sight line that leaves the face crosses one.
 */
class Visibility {
  private readonly points: SpatialGrid;
  private readonly edges: SpatialGrid;
  private readonly cell: number;
  private readonly span: number;
  private readonly stamp: Int32Array;
  private query = 0;
  private readonly st = new Float64Array(2);

  constructor(private readonly xy: readonly number[], private readonly ev: readonly number[], private readonly eps: number) {
    const nv = xy.length / 2, ne = ev.length / 2;
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (let v = 0; v < nv; v++) {
      x0 = Math.min(x0, xy[2 * v]); x1 = Math.max(x1, xy[2 * v]);
      y0 = Math.min(y0, xy[2 * v + 1]); y1 = Math.max(y1, xy[2 * v + 1]);
    }
    this.cell = cellSizeFor(x0, y0, x1, y1, Math.max(nv, ne));
    this.span = Math.hypot(x1 - x0, y1 - y0);
    this.points = new SpatialGrid(x0, y0, x1, y1, this.cell);
    this.edges = new SpatialGrid(x0, y0, x1, y1, this.cell);
    for (let v = 0; v < nv; v++) this.points.insertPoint(v, xy[2 * v], xy[2 * v + 1]);
    for (let e = 0; e < ne; e++) {
      const a = ev[2 * e], b = ev[2 * e + 1];
      this.edges.insertSegment(e, xy[2 * a], xy[2 * a + 1], xy[2 * b], xy[2 * b + 1], eps);
    }
    this.stamp = new Int32Array(ne);
  }

  /** Nearest vertex of `verts` that tip t sees without crossing an edge or a chord in `taken` (vertex pairs) or
   * passing within eps of a vertex; −1 if none. `nb` is the tip's neighbour. */
  nearestVisible(t: number, nb: number, verts: ReadonlySet<number>, taken: readonly number[]): number {
    const xy = this.xy;
    const tx = xy[2 * t], ty = xy[2 * t + 1];
    const d = (v: number) => Math.hypot(xy[2 * v] - tx, xy[2 * v + 1] - ty);
    // Every candidate within `lo` has been tried; each pass tries those in (lo, r], nearest first.
    let lo = -1;
    for (let r = 2 * this.cell; ; r *= 2) {
      const batch: number[] = [];
      this.points.forEachNear(tx, ty, r, (v) => {
        if (v === t || v === nb || !verts.has(v)) return;
        const dv = d(v);
        if (dv > lo && dv <= r) batch.push(v);
      });
      batch.sort((a, b) => d(a) - d(b));
      for (const c of batch) if (this.sees(t, c, taken)) return c;
      if (r > this.span) return -1;
      lo = r;
    }
  }

  private sees(t: number, c: number, taken: readonly number[]): boolean {
    const { xy, ev, st } = this;
    const tx = xy[2 * t], ty = xy[2 * t + 1], cx = xy[2 * c], cy = xy[2 * c + 1];
    const eps2 = this.eps * this.eps;
    const q = ++this.query;
    let ok = true;
    const near = (w: number) =>
      w !== t && w !== c && pointSegmentDist2(xy[2 * w], xy[2 * w + 1], tx, ty, cx, cy) < eps2;
    this.edges.forEachSegmentCell(tx, ty, cx, cy, this.eps, (key) => {
      const list = ok ? this.edges.cells.get(key) : undefined;
      if (!list) return;
      for (let k = 0; k < list.length && ok; k++) {
        const e = list[k];
        if (this.stamp[e] === q) continue;
        this.stamp[e] = q;
        const a = ev[2 * e], b = ev[2 * e + 1];
        if (near(a) || near(b)) ok = false;
        else if (a === t || a === c || b === t || b === c) continue;
        else if (segmentCrossing(tx, ty, cx, cy, xy[2 * a], xy[2 * a + 1], xy[2 * b], xy[2 * b + 1], st)) ok = false;
      }
    });
    for (let i = 0; i < taken.length && ok; i += 2) {
      const a = taken[i], b = taken[i + 1];
      if (a === t || a === c || b === t || b === c) continue;
      if (segmentCrossing(tx, ty, cx, cy, xy[2 * a], xy[2 * a + 1], xy[2 * b], xy[2 * b + 1], st)) ok = false;
    }
    return ok;
  }
}

/** Removes the listed edges and then every vertex left without an edge, keeping the order of the rest. */
export function removeEdges(g: PlanarGraph, drop: number[]): void {
  const dead = new Set(drop);
  const ev: number[] = [];
  const asg: Assignment[] = [];
  const ang: (number | null)[] = [];
  for (let e = 0; e < g.ev.length / 2; e++) {
    if (dead.has(e)) continue;
    ev.push(g.ev[2 * e], g.ev[2 * e + 1]);
    asg.push(g.assignment[e]);
    ang.push(g.foldAngle[e]);
  }
  const nv = g.xy.length / 2;
  const idx = new Int32Array(nv).fill(-1);
  for (const v of ev) idx[v] = 0;
  const xy: number[] = [];
  let k = 0;
  for (let v = 0; v < nv; v++) {
    if (idx[v] < 0) continue;
    idx[v] = k++;
    xy.push(g.xy[2 * v], g.xy[2 * v + 1]);
  }
  g.xy = xy;
  g.ev = ev.map((v) => idx[v]);
  g.assignment = asg;
  g.foldAngle = ang;
}

export { polygonArea };
