// Frame-free comparison of this app's folded state with a recorded equilibrium of the original Origami Simulator
// (tests/fixtures/original-equilibria.json, bench/experiments/originalEquilibria.ts): vertices matched by rest
// position, shapes compared by distance matrix (a fraction of the sheet diagonal), creases by fold angle.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { run } from '../../../app/cli/simulate.ts';
import { creasePatternToFold, stringifyFold } from '../../../app/fold/exportFold.ts';
import { importPattern } from '../../../app/fold/import.ts';
import type { CreasePattern } from '../../../app/fold/types.ts';
import type { TriangulationRule } from '../../../app/fold/triangulate.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { foldAngle } from '../../../app/model/creaseForces.ts';
import { CREASE_FOLD, type OrigamiModel } from '../../../app/model/types.ts';
import { memoryIo } from '../cli/memoryIo.ts';

export const FIXTURE = 'tests/fixtures/original-equilibria.json';
export const REFERENCE_DIR = 'tests/fixtures/reference/origamisimulator';

/**
 * Folds `file` with the CLI at the original's material and compares every frame with the original's. With
 * `mesh: 'recorded'` the CLI gets the file as our cleaned FOLD with the original's recorded triangles instead.
 */
export async function compareWithOriginal(
  c: OriginalCase, rule: TriangulationRule, kFace: (faceStiffnessScale: number) => number, solver = 'static',
  mesh: 'file' | 'recorded' = 'file',
): Promise<Agreement[]> {
  let name = c.file.split('/').pop()!;
  let text = readFileSync(join(REFERENCE_DIR, c.file), 'utf8');
  let cp = importPattern(text, { filename: name, triangulation: rule }).fold;
  if (mesh === 'recorded') {
    cp = withRecordedTriangles(cp, c);
    name = name.replace(/\.svg$/, '.fold');
    text = stringifyFold(creasePatternToFold(cp));
  }
  const model = compileModel(cp);
  const percents = c.frames.map((f) => f.foldPercent).join(',');
  const { io, out } = memoryIo({ [name]: text });
  const args = [name, '--frames', percents, '--solver', solver, '--out', 'o.fold', '--ea', '20', '--k-fold', '0.7',
    '--k-facet', '0.7', '--k-face', String(kFace(model.faceStiffnessScale)), '--triangulation', rule];
  const code = await run(args, io);
  if (code !== 0) throw new Error(`simulate ${args.join(' ')}: exit ${code}: ${out.stderr}`);
  const fold = JSON.parse(out.written['o.fold']);
  return c.frames.map((_, k) =>
    agreement(model, fold.vertices_coords, Float64Array.from(fold.file_frames[k].vertices_coords.flat()), c, k));
}

/** Our cleaned pattern re-split into the original's triangles: diagonals it lacks become drawn facet lines (F). */
export function withRecordedTriangles(cp: CreasePattern, c: OriginalCase): CreasePattern {
  const { map } = matchRest(cp.vertices_coords, c.rest);
  const ours = new Map(map.map((o, v) => [o, v]));
  const xy = cp.vertices_coords;
  const faces = c.faces.map((t) => {
    const [a, b, d] = t.map((o) => ours.get(o)!);
    const o = (xy[b][0] - xy[a][0]) * (xy[d][1] - xy[a][1]) - (xy[b][1] - xy[a][1]) * (xy[d][0] - xy[a][0]);
    return o > 0 ? [a, b, d] : [a, d, b];
  });
  const key = (a: number, b: number) => `${Math.min(a, b)},${Math.max(a, b)}`;
  const want = new Set<string>();
  for (const t of faces) for (let k = 0; k < 3; k++) want.add(key(t[k], t[(k + 1) % 3]));
  const edges: [number, number][] = [], assignment: CreasePattern['edges_assignment'] = [];
  const angle: CreasePattern['edges_foldAngle'] = [];
  cp.edges_vertices.forEach(([a, b], e) => {
    if (!want.delete(key(a, b))) return;
    edges.push([a, b]);
    assignment.push(cp.edges_assignment[e]);
    angle.push(cp.edges_foldAngle[e]);
  });
  for (const k of want) {
    edges.push(k.split(',').map(Number) as [number, number]);
    assignment.push('F');
    angle.push(0);
  }
  return { ...cp, edges_vertices: edges, edges_assignment: assignment, edges_foldAngle: angle, faces_vertices: faces };
}

export interface OriginalCase {
  file: string;
  /** Rest positions in the original's frame (the sheet in its x–z plane, y up). */
  rest: number[][];
  faces: number[][];
  frames: { foldPercent: number; steps: number; lastMove: number; positions: number[][] }[];
}

export interface Agreement {
  /** Largest |d_ij / D − d'_ij / D'| over vertex pairs, D the rest sheet's diagonal. */
  distanceError: number;
  /** M/V creases folded the other way (of `folds`), and the largest fold-angle difference of any crease. */
  flipped: number;
  folds: number;
  maxAngleDiffDeg: number;
}

/** ours[v] ↔ original[map[v]], by rest position; throws when a vertex has no counterpart within 1e-3 of the diagonal (float32 there; merged vertices may sit apart). */
export function matchRest(oursFlat: readonly number[][], orig: readonly number[][]): { map: number[]; mirror: [number, number] } {
  const a = normalise(oursFlat.map((p) => [p[0], p[1]]));
  if (orig.length !== oursFlat.length) throw new Error(`vertex counts differ: ${oursFlat.length} here, ${orig.length} in the original`);
  let best: { map: number[]; worst: number; mirror: [number, number] } | null = null;
  for (const sx of [1, -1]) {
    for (const sz of [1, -1]) {
      const b = normalise(orig.map((p) => [sx * p[0], sz * p[2]]));
      const map: number[] = [];
      let worst = 0;
      for (const p of a) {
        let d = Infinity, k = -1;
        for (let j = 0; j < b.length; j++) {
          const e = (p[0] - b[j][0]) ** 2 + (p[1] - b[j][1]) ** 2;
          if (e < d) { d = e; k = j; }
        }
        map.push(k);
        worst = Math.max(worst, Math.sqrt(d));
      }
      if (!best || worst < best.worst) best = { map, worst, mirror: [sx, sz] };
    }
  }
  if (!best || best.worst > 1e-3) throw new Error(`rest positions do not match (worst vertex ${best?.worst.toExponential(2)} of the diagonal)`);
  if (new Set(best.map).size !== best.map.length) throw new Error('two vertices match one vertex of the original');
  return { map: best.map, mirror: best.mirror };
}

/** Compares our folded positions (any frame, our vertex order) with one original frame. */
export function agreement(
  model: OrigamiModel, oursFlat: readonly number[][], oursFolded: ArrayLike<number>, orig: OriginalCase, frame: number,
): Agreement {
  const { map, mirror } = matchRest(oursFlat, orig.rest);
  const n = map.length;
  const q = orig.frames[frame].positions;
  // The original's (x, z) ↔ our (x, y), with the signs found by matchRest; its y ↔ our z with the sign that keeps
  // the map a rotation (so fold angles keep their sign up to the side called "front", fixed below by majority).
  const theirs = new Float64Array(3 * n);
  for (let v = 0; v < n; v++) {
    const p = q[map[v]];
    theirs[3 * v] = mirror[0] * p[0];
    theirs[3 * v + 1] = mirror[1] * p[2];
    theirs[3 * v + 2] = -mirror[0] * mirror[1] * p[1];
  }
  const dOurs = diagonal(oursFlat.map((p) => [p[0], p[1]]));
  const dTheirs = diagonal(orig.rest.map((p) => [p[0], p[2]]));
  let distanceError = 0;
  for (let i = 0; i < n; i++) {
    for (let j = i + 1; j < n; j++) {
      const a = dist(oursFolded, i, j) / dOurs, b = dist(theirs, i, j) / dTheirs;
      distanceError = Math.max(distanceError, Math.abs(a - b));
    }
  }
  const ours: number[] = [], them: number[] = [], fold: boolean[] = [];
  for (let c = 0; c < model.creaseCount; c++) {
    const [i, j, k, l] = model.creases.subarray(4 * c, 4 * c + 4);
    ours.push(foldAngle(oursFolded, i, j, k, l));
    them.push(foldAngle(theirs, i, j, k, l));
    fold.push(model.creaseKind[c] === CREASE_FOLD);
  }
  // Which side each app calls the front: the sign that most M/V creases agree on.
  let same = 0;
  for (let c = 0; c < ours.length; c++) if (fold[c]) same += Math.sign(ours[c]) === Math.sign(them[c]) ? 1 : -1;
  const side = same >= 0 ? 1 : -1;
  let flipped = 0, folds = 0, maxAngleDiff = 0;
  for (let c = 0; c < ours.length; c++) {
    const t = side * them[c];
    const d = Math.abs(ours[c] - t); // wrapped: both are in (−π, π]
    maxAngleDiff = Math.max(maxAngleDiff, Math.min(d, 2 * Math.PI - d));
    if (!fold[c]) continue;
    folds++;
    if (Math.sign(ours[c]) !== Math.sign(t)) flipped++;
  }
  return { distanceError, flipped, folds, maxAngleDiffDeg: (maxAngleDiff * 180) / Math.PI };
}

/** Centre and diagonal of the 2D bounding box. */
function box(p: number[][]): { cx: number; cy: number; d: number } {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const [x, y] of p) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
  return { cx: (x0 + x1) / 2, cy: (y0 + y1) / 2, d: Math.hypot(x1 - x0, y1 - y0) };
}

function normalise(p: number[][]): number[][] {
  const { cx, cy, d } = box(p);
  return p.map(([x, y]) => [(x - cx) / d, (y - cy) / d]);
}

function diagonal(p: number[][]): number {
  return box(p).d;
}

function dist(p: ArrayLike<number>, i: number, j: number): number {
  return Math.hypot(p[3 * i] - p[3 * j], p[3 * i + 1] - p[3 * j + 1], p[3 * i + 2] - p[3 * j + 2]);
}
