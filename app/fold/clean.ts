// The cleaning pipeline: any imported drawing or FOLD file → a planar, triangulated CreasePattern.
//
//   2D line soup (no faces) ─ planarize ─ faces ─ cuts ─ triangulate ─ fold angles
//   2D FOLD with faces that is already planar at eps: keep the faces (made CCW) ─ cuts ─ triangulate
//   3D FOLD with faces (not flat), or any FOLD folded form with faces: only cuts ─ triangulate (each face in
//   its own best-fit plane, winding kept)
//
// Epsilon rule (opts.epsilon overrides it), from the bounding-box diagonal d: SVG sources merge at
// min(3.5e-3·d, 3 user units) (≈ 3 px on a 600 × 600 px drawing, what SVG authors expect; never more than 3 px on
// big drawings whose details are small); everything else (FOLD, .cp, .opx: coordinates are meant exactly) at
// 1e-6·d, so that only round-off merges.
// A 3D file whose z is constant (within eps) counts as 2D; its z is kept in the output.

import type { Assignment, CreasePattern, FoldFile, ImportResult } from './types.ts';
import { ASSIGNMENTS, FoldError } from './types.ts';
import { planarize, planarityProblem, type PlanarGraph } from './planarize.ts';
import { buildFaces } from './faces.ts';
import { applyCuts } from './cuts.ts';
import { triangulateFace, triangulationProblem, type TriangulationRule } from './triangulate.ts';
import { polygonArea } from './geometry2d.ts';

export const EPSILON_SVG = 3.5e-3;
export const EPSILON_EXACT = 1e-6;
/**
 * Coordinates beyond this size are refused: areas and cross products multiply two coordinates, and above ~1e154
 * those overflow to Infinity (a ±1e308 square's diagonal already does), so edges would be dropped silently.
 */
export const MAX_COORDINATE = 1e150;
/**
 * Patterns smaller than this across are refused: squared lengths and the merge distance squared (1e-6 of the
 * size, squared) would underflow to 0 or to denormals, and every vertex would merge (a 1e-300 scale does).
 */
export const MIN_EXTENT = 1e-100;

/** SVG merge distance cap in user units (px): large drawings merge at 3 px, not at 0.35 % of their size. */
export const SVG_CAP = 3;

/** The merge distance when none is given: see the rule at the top of this file. */
export function defaultEpsilon(ext: string, diag: number): number {
  if (ext !== 'svg') return EPSILON_EXACT * diag;
  return Math.min(EPSILON_SVG * diag, SVG_CAP);
}

export interface CleanOptions {
  epsilon?: number;
  /** File name (or format) of the input: its extension picks the default epsilon. */
  source?: string;
  /** How faces of four or more corners are split (triangulate.ts; default 'conditioned'). Drawn facets stay. */
  triangulation?: TriangulationRule;
}

/** Per-element fields that cleaning makes stale (renumbered or re-derived), dropped from the output. */
const STALE = /^(vertices_|edges_|faces_)|^(faceOrders|edgeOrders)$/;

export function cleanPattern(fold: FoldFile, opts: CleanOptions = {}): ImportResult<CreasePattern> {
  const ruleProblem = opts.triangulation === undefined ? null : triangulationProblem(opts.triangulation);
  if (ruleProblem) throw new FoldError('triangulation', ruleProblem.slice('triangulation '.length));
  const warnings: string[] = [];
  const { coords, dim, ev, asg, ang } = readInput(fold);
  const nv = coords.length;

  // Epsilon from the x–y bounding box.
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity, z0 = Infinity, z1 = -Infinity;
  for (const c of coords) {
    x0 = Math.min(x0, c[0]); x1 = Math.max(x1, c[0]);
    y0 = Math.min(y0, c[1]); y1 = Math.max(y1, c[1]);
    const z = c[2] ?? 0;
    z0 = Math.min(z0, z); z1 = Math.max(z1, z);
  }
  const diag = Math.hypot(x1 - x0, y1 - y0, z1 - z0);
  checkExtent(x0, x1, y0, y1, z0, z1, diag);
  const ext = (opts.source ?? '').toLowerCase().split('.').pop() ?? '';
  let eps: number;
  if (opts.epsilon !== undefined) {
    if (!(Number.isFinite(opts.epsilon) && opts.epsilon >= 0)) throw new FoldError('epsilon', `must be a finite number ≥ 0, got ${opts.epsilon}`);
    eps = opts.epsilon;
  } else eps = defaultEpsilon(ext, diag);
  // Never below round-off of the coordinates themselves.
  const mag = Math.max(Math.abs(x0), Math.abs(x1), Math.abs(y0), Math.abs(y1), 1e-300);
  eps = Math.max(eps, 1e-13 * mag);

  // A folded form (FOLD frame class) keeps its faces as given: overlapping layers are not to be planarized.
  const folded = Array.isArray(fold.frame_classes) && fold.frame_classes.includes('foldedForm');
  const flat = (dim === 2 || z1 - z0 <= eps) && !(folded && fold.faces_vertices?.length);
  const given = fold.faces_vertices;
  let faces: number[][] | null = null;
  let holes: number[][][] = [];
  let outCoords: number[][];
  let outEv = ev;
  let outAsg = asg;
  let outAng = ang;

  if (given && given.length > 0) faces = readFaces(given, nv);
  if (!flat && !faces) {
    throw new FoldError('vertices_coords', 'the pattern is not flat (z varies) and has no faces_vertices to triangulate');
  }
  if (!flat) {
    outCoords = coords.map((c) => c.slice());
  } else {
    const xy: number[] = [];
    for (const c of coords) xy.push(c[0], c[1]);
    if (faces) {
      const why = facesProblem(faces, xy) ?? planarityProblem(xy, ev, eps, (e) => asg[e] === 'J');
      if (why) {
        warnings.push(`faces_vertices ignored and recomputed from the edges: ${why}`);
        faces = null;
      } else {
        const areas = faces.map((f) => polygonArea(f, xy));
        const cw = areas.filter((a) => a < 0).length;
        if (cw > 0 && cw < faces.length) warnings.push(`${cw} of ${faces.length} faces were clockwise: made counter-clockwise`);
        faces = faces.map((f, i) => (areas[i] < 0 ? f.slice().reverse() : f));
      }
    }
    if (faces) {
      outCoords = coords.map((c) => c.slice());
    } else {
      const g: PlanarGraph = { xy, ev, assignment: asg, foldAngle: ang };
      const { graph, stats } = planarize(g, eps, { mergeCollinearBoundary: true, survivor: opts.triangulation === 'original' ? 'original' : 'first' });
      report(warnings, stats.merged, `merged ${stats.merged} vertices closer than ${fmt(eps)}`);
      report(warnings, stats.zeroLength, `removed ${stats.zeroLength} zero-length edges`);
      report(warnings, stats.duplicates, `removed ${stats.duplicates} duplicate or overlapping edges`);
      report(warnings, stats.mvConflicts, `${stats.mvConflicts} edges drawn both as mountain and valley: kept the first`);
      report(warnings, stats.crossings, `split ${stats.crossings} crossings`);
      report(warnings, stats.tJunctions, `split ${stats.tJunctions} edges at T-junctions`);
      report(warnings, stats.isolated, `removed ${stats.isolated} isolated vertices`);
      report(warnings, stats.collinear, `merged ${stats.collinear} collinear boundary vertices`);
      if (!stats.converged) warnings.push('planarizing did not settle (near-degenerate geometry): some crossings may remain');
      const fs = buildFaces(graph, eps);
      report(warnings, fs.removedEdges, `removed ${fs.removedEdges} edges outside the sheet`);
      report(warnings, fs.chords, `added ${fs.chords} joins (J) at crease ends inside faces`);
      report(warnings, fs.holeCount, `found ${fs.holeCount} holes`);
      report(warnings, fs.toB, `${fs.toB} creases on the sheet's edge became boundary (B)`);
      report(warnings, fs.toF, `${fs.toF} boundary lines inside the sheet became flat facet edges (F)`);
      if (fs.faces.length === 0) throw new FoldError('edges_vertices', 'the edges enclose no face (no closed boundary)');
      faces = fs.faces;
      holes = fs.holes;
      const zc = dim === 3 ? (z0 + z1) / 2 : null;
      outCoords = [];
      for (let i = 0; i < graph.xy.length; i += 2) {
        outCoords.push(zc === null ? [graph.xy[i], graph.xy[i + 1]] : [graph.xy[i], graph.xy[i + 1], zc]);
      }
      outEv = graph.ev;
      outAsg = graph.assignment;
      outAng = graph.foldAngle;
    }
  }

  // Face sides without an edge get one: B on one face, F between two.
  const added = addMissingEdges(faces!, outCoords.length, outEv, outAsg, outAng);
  report(warnings, added, `added ${added} edges for face sides that had none`);

  // Cuts. Holes are rings of the faces around them, so they are passed as extra faces and split off after.
  // Appended by a loop: holes has one entry per face (10^5 and more), too many to spread into concat's arguments.
  const withHoles = faces!.slice();
  for (const hs of holes) for (const h of hs) withHoles.push(h);
  const m = { coords: outCoords, ev: outEv, assignment: outAsg, foldAngle: outAng, faces: withHoles };
  const cut = applyCuts(m);
  report(warnings, cut.cutEdges, `cut ${cut.cutEdges} edges (${cut.duplicated} vertices duplicated)`);
  report(warnings, cut.closedSlits, `${cut.closedSlits} one-segment cuts with both ends inside the sheet cannot open: kept as free hinges (U); draw them in two pieces to open them`);
  const nf = faces!.length;
  faces = m.faces.slice(0, nf);
  let k = nf;
  holes = holes.map((hs) => hs.map(() => m.faces[k++]));

  // Triangulate.
  const nvOut = m.coords.length;
  const edgeKey = new Set<number>();
  for (let e = 0; e < m.ev.length / 2; e++) edgeKey.add(key(m.ev[2 * e], m.ev[2 * e + 1], nvOut));
  const tris: number[][] = [];
  let split = 0, joins = 0, bad = 0;
  for (let f = 0; f < faces.length; f++) {
    const rings = [faces[f], ...(holes[f] ?? [])];
    if (rings.length === 1 && rings[0].length === 3) {
      tris.push(rings[0].slice());
      continue;
    }
    const px = project(rings, m.coords, flat);
    const t = triangulateFace(rings, px, opts.triangulation);
    if (!t.areaOk) bad++;
    split++;
    for (let i = 0; i < t.triangles.length; i += 3) {
      const tri = [t.triangles[i], t.triangles[i + 1], t.triangles[i + 2]];
      tris.push(tri);
      for (let s = 0; s < 3; s++) {
        const kk = key(tri[s], tri[(s + 1) % 3], nvOut);
        if (edgeKey.has(kk)) continue;
        edgeKey.add(kk);
        m.ev.push(tri[s], tri[(s + 1) % 3]);
        m.assignment.push('J');
        m.foldAngle.push(0);
        joins++;
      }
    }
  }
  report(warnings, split, `triangulated ${split} faces (${joins} joins added)`);
  report(warnings, bad, `${bad} faces could not be fully triangulated (degenerate polygons)`);

  // Fold angles: flat kinds are 0; M/V without one fold fully.
  const foldAngle = m.foldAngle.map((a, e) => fillAngle(m.assignment[e], a));

  const out: CreasePattern = {
    ...stripStale(fold),
    vertices_coords: m.coords,
    edges_vertices: pairs(m.ev),
    edges_assignment: m.assignment,
    edges_foldAngle: foldAngle,
    faces_vertices: tris,
  };
  return { fold: out, warnings };
}

/** Refuses coordinates whose products overflow or whose extent underflows double precision (see the limits). */
function checkExtent(x0: number, x1: number, y0: number, y1: number, z0: number, z1: number, diag: number): void {
  const mag = Math.max(Math.abs(x0), Math.abs(x1), Math.abs(y0), Math.abs(y1), Math.abs(z0), Math.abs(z1));
  if (!(mag <= MAX_COORDINATE) || !Number.isFinite(diag)) {
    throw new FoldError(
      'vertices_coords',
      `coordinates reach ${mag.toPrecision(3)}, beyond the ${MAX_COORDINATE} that double precision can multiply ` +
        '(areas and lengths would overflow): scale the pattern down',
    );
  }
  if (diag > 0 && diag < MIN_EXTENT) {
    throw new FoldError(
      'vertices_coords',
      `the pattern is only ${diag.toPrecision(3)} across, below the ${MIN_EXTENT} that double precision can resolve ` +
        '(squared lengths would underflow): scale the pattern up',
    );
  }
}

function fmt(x: number): string {
  return Number(x.toPrecision(3)).toString();
}

function report(w: string[], n: number, msg: string): void {
  if (n > 0) w.push(msg);
}

function key(u: number, v: number, n: number): number {
  return Math.min(u, v) * n + Math.max(u, v);
}

function pairs(ev: number[]): [number, number][] {
  const out: [number, number][] = [];
  for (let i = 0; i < ev.length; i += 2) out.push([ev[i], ev[i + 1]]);
  return out;
}

function stripStale(fold: FoldFile): FoldFile {
  const out: FoldFile = {};
  for (const [k, v] of Object.entries(fold)) if (!STALE.test(k)) out[k] = v;
  return out;
}

function fillAngle(a: Assignment, given: number | null): number | null {
  if (a === 'B' || a === 'F' || a === 'J' || a === 'C') return 0;
  if (given === null) return null;
  if (Number.isFinite(given)) return given;
  return a === 'M' ? -180 : a === 'V' ? 180 : 0;
}

/** Reads and checks the fields cleaning needs; bad input is a FoldError naming the element. */
function readInput(fold: FoldFile) {
  const vc = fold.vertices_coords;
  if (!Array.isArray(vc) || vc.length === 0) throw new FoldError('vertices_coords', 'missing or empty');
  let dim = 2;
  const coords: number[][] = vc.map((c, i) => {
    if (!Array.isArray(c) || c.length < 2 || c.length > 3) throw new FoldError(`vertices_coords[${i}]`, 'must have 2 or 3 numbers');
    for (const x of c) if (typeof x !== 'number' || !Number.isFinite(x)) throw new FoldError(`vertices_coords[${i}]`, `not a finite number: ${String(x)}`);
    if (c.length === 3) dim = 3;
    return c.slice();
  });
  const evIn = fold.edges_vertices ?? [];
  if (!Array.isArray(evIn)) throw new FoldError('edges_vertices', 'must be an array');
  const ev: number[] = [];
  evIn.forEach((p, i) => {
    if (!Array.isArray(p) || p.length !== 2) throw new FoldError(`edges_vertices[${i}]`, 'must be a pair of vertex indices');
    for (const v of p) {
      if (!Number.isInteger(v) || v < 0 || v >= coords.length) throw new FoldError(`edges_vertices[${i}]`, `vertex index ${String(v)} out of range 0…${coords.length - 1}`);
    }
    ev.push(p[0], p[1]);
  });
  const ne = evIn.length;
  const asgIn = fold.edges_assignment;
  if (asgIn !== undefined && (!Array.isArray(asgIn) || asgIn.length !== ne)) throw new FoldError('edges_assignment', `must have one entry per edge (${ne})`);
  const asg: Assignment[] = [];
  for (let i = 0; i < ne; i++) {
    const a = asgIn ? String(asgIn[i]).toUpperCase() : 'U';
    if (!(ASSIGNMENTS as readonly string[]).includes(a)) throw new FoldError(`edges_assignment[${i}]`, `unknown assignment "${String(asgIn![i])}"`);
    asg.push(a as Assignment);
  }
  const angIn = fold.edges_foldAngle;
  if (angIn !== undefined && (!Array.isArray(angIn) || angIn.length !== ne)) throw new FoldError('edges_foldAngle', `must have one entry per edge (${ne})`);
  const ang: (number | null)[] = [];
  for (let i = 0; i < ne; i++) {
    const a = angIn ? angIn[i] : undefined;
    if (a !== undefined && a !== null && (typeof a !== 'number' || !Number.isFinite(a))) throw new FoldError(`edges_foldAngle[${i}]`, `not a finite number: ${String(a)}`);
    // NaN marks "not given" until fillAngle.
    ang.push(a === undefined ? NaN : a);
  }
  return { coords, dim, ev, asg, ang };
}

function readFaces(given: unknown, nv: number): number[][] {
  if (!Array.isArray(given)) throw new FoldError('faces_vertices', 'must be an array');
  return given.map((f, i) => {
    if (!Array.isArray(f) || f.length < 3) throw new FoldError(`faces_vertices[${i}]`, 'must list at least 3 vertices');
    for (const v of f) if (!Number.isInteger(v) || v < 0 || v >= nv) throw new FoldError(`faces_vertices[${i}]`, `vertex index ${String(v)} out of range 0…${nv - 1}`);
    return (f as number[]).slice();
  });
}

/** A reason the given 2D faces cannot be used as they are, or null. */
function facesProblem(faces: number[][], xy: number[]): string | null {
  for (let i = 0; i < faces.length; i++) {
    const f = faces[i];
    if (new Set(f).size !== f.length) return `faces_vertices[${i}] repeats a vertex`;
    if (polygonArea(f, xy) === 0) return `faces_vertices[${i}] has zero area`;
  }
  return null;
}

function addMissingEdges(faces: number[][], nv: number, ev: number[], asg: Assignment[], ang: (number | null)[]): number {
  const have = new Set<number>();
  for (let e = 0; e < ev.length / 2; e++) have.add(key(ev[2 * e], ev[2 * e + 1], nv));
  const uses = new Map<number, [number, number, number]>();
  for (const f of faces) {
    for (let i = 0; i < f.length; i++) {
      const u = f[i], v = f[(i + 1) % f.length];
      const k = key(u, v, nv);
      if (have.has(k)) continue;
      const x = uses.get(k);
      if (x) x[2]++;
      else uses.set(k, [u, v, 1]);
    }
  }
  for (const [u, v, n] of uses.values()) {
    ev.push(u, v);
    asg.push(n === 1 ? 'B' : 'F');
    ang.push(0);
  }
  return uses.size;
}

/** 2D coordinates for every entry of the rings: x–y for flat patterns, else the face's Newell plane. */
function project(rings: number[][], coords: number[][], flat: boolean): number[] {
  const px: number[] = [];
  if (flat) {
    for (const r of rings) for (const v of r) px.push(coords[v][0], coords[v][1]);
    return px;
  }
  const ring = rings[0];
  let nx = 0, ny = 0, nz = 0;
  for (let i = 0; i < ring.length; i++) {
    const p = coords[ring[i]], q = coords[ring[(i + 1) % ring.length]];
    const pz = p[2] ?? 0, qz = q[2] ?? 0;
    nx += (p[1] - q[1]) * (pz + qz);
    ny += (pz - qz) * (p[0] + q[0]);
    nz += (p[0] - q[0]) * (p[1] + q[1]);
  }
  const nl = Math.hypot(nx, ny, nz);
  if (nl === 0) {
    for (const r of rings) for (const v of r) px.push(coords[v][0], coords[v][1]);
    return px;
  }
  nx /= nl; ny /= nl; nz /= nl;
  // u ⟂ n, w = n × u: (u, w, n) right-handed, so a ring CCW about n is CCW in (u, w).
  let ux: number, uy: number, uz: number;
  if (Math.abs(nx) < 0.9) { ux = 0; uy = -nz; uz = ny; } else { ux = nz; uy = 0; uz = -nx; }
  const ul = Math.hypot(ux, uy, uz);
  ux /= ul; uy /= ul; uz /= ul;
  const wx = ny * uz - nz * uy, wy = nz * ux - nx * uz, wz = nx * uy - ny * ux;
  for (const r of rings) {
    for (const v of r) {
      const c = coords[v];
      const z = c[2] ?? 0;
      px.push(c[0] * ux + c[1] * uy + z * uz, c[0] * wx + c[1] * wy + z * wz);
    }
  }
  return px;
}
