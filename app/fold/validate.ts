// Validation and normalisation of a parsed FOLD object. Every check is linear in the file's size, so hostile
// sizes cost time in proportion, never more. Errors name the source, the field and the index.
//
// Decisions (documented in the report and here, so importers and the UI agree):
// - Assignments: lower case is accepted and upper-cased silently; anything else is an error.
// - A missing `edges_assignment` is inferred with one warning: edges on exactly one face of `faces_vertices` → B,
//   otherwise from the fold angle's sign (V > 0, M < 0, F = 0) when angles are given, else U.
// - A missing `edges_foldAngle` (or FOLD 1.0's `edges_foldAngles`, renamed) gets M −180, V +180, F/J/B/C 0, U null.
// - A fold angle whose sign contradicts its assignment (valley < 0, mountain > 0) is flipped, with a warning:
//   the assignment is what people author and editors show, the magnitude is kept. F/J with a non-zero angle
//   are set to 0 (they are driven flat by definition), with a warning. M/V with null get ±180, with a warning.
//   B, C and U keep whatever angle the file gives.
// - A self-loop edge (both ends the same vertex) is dropped with a warning, and every edge-indexed field
//   (edges_*, faces_edges, vertices_edges, edgeOrders) follows the renumbering.
// - Missing `edges_vertices` with `faces_vertices` present: edges are built from the face boundaries
//   (one face → B, two or more → U), with a warning.
// - No top-level geometry but `file_frames`: the first frame with `vertices_coords` (following frame_inherit)
//   becomes the top level, field names in errors say `file_frames[k].…`; file_frames itself is kept as is.

import { ASSIGNMENTS, FoldError } from './types.ts';
import type { Assignment, FoldFile, FoldFrame, ImportResult } from './types.ts';

/** What `validateFold` guarantees beyond FoldFile: geometry and one assignment and angle per edge. */
export interface ValidatedFold extends FoldFile {
  vertices_coords: number[][];
  edges_vertices: [number, number][];
  edges_assignment: Assignment[];
  edges_foldAngle: (number | null)[];
}

/** Per-element fields of FOLD whose entries are index lists: which element kind they index, and null allowed. */
const INDEX_LISTS: readonly [field: string, owner: 'vertices' | 'edges' | 'faces', target: 'vertices' | 'edges' | 'faces', nullable: boolean][] = [
  ['vertices_vertices', 'vertices', 'vertices', false],
  ['vertices_edges', 'vertices', 'edges', false],
  ['vertices_faces', 'vertices', 'faces', true],
  ['edges_faces', 'edges', 'faces', true],
  ['faces_edges', 'faces', 'edges', false],
  ['faces_faces', 'faces', 'faces', true],
];

const DEFAULT_ANGLE: Record<Assignment, number | null> = { M: -180, V: 180, F: 0, J: 0, B: 0, C: 0, U: null };
const UPPER = new Map<string, Assignment>(ASSIGNMENTS.flatMap((a) => [[a, a], [a.toLowerCase(), a]]));
/** Slack on |angle| ≤ 180 for writers that round (180.00000000000003); such angles are clamped to ±180. */
const ANGLE_SLACK = 1e-9;

/** Validates and normalises a parsed FOLD value. Throws FoldError naming `source`, field and index. */
export function validateFold(input: unknown, source = 'input.fold'): ImportResult<ValidatedFold> {
  const warnings: string[] = [];
  if (typeof input !== 'object' || input === null || Array.isArray(input)) {
    throw new FoldError(source, `top level must be a JSON object, got ${kindOf(input)}`);
  }
  let fold: FoldFile = { ...(input as FoldFile) };
  let prefix = '';
  const err = (where: string, problem: string) => new FoldError(`${source}: ${prefix}${where}`, problem);

  if (fold.file_frames !== undefined) {
    if (!Array.isArray(fold.file_frames)) throw err('file_frames', `must be an array, got ${kindOf(fold.file_frames)}`);
    fold.file_frames.forEach((f, i) => {
      if (typeof f !== 'object' || f === null || Array.isArray(f)) {
        throw err(`file_frames[${i}]`, `must be an object, got ${kindOf(f)}`);
      }
    });
    if (fold.vertices_coords === undefined) {
      const k = firstFrameWithCoords(fold, source);
      if (k >= 0) {
        const { frame_inherit: _i, frame_parent: _p, ...frame } = resolveFrame(fold, k + 1, source);
        fold = { ...fold, ...frame };
        prefix = `file_frames[${k}].`;
        warnings.push(`the top level has no vertices_coords: using file_frames[${k}]`);
      }
    }
  }

  checkCoords(fold.vertices_coords, err);
  const nv = (fold.vertices_coords as number[][]).length;

  if (fold.edges_foldAngles !== undefined) {
    if (fold.edges_foldAngle === undefined) fold.edges_foldAngle = fold.edges_foldAngles as (number | null)[];
    else warnings.push('both edges_foldAngle and edges_foldAngles (FOLD 1.0) are given: edges_foldAngles ignored');
    delete fold.edges_foldAngles;
  }

  const nf = checkFaces(fold.faces_vertices, nv, err);

  if (fold.edges_vertices === undefined) {
    const stray = Object.keys(fold).find(
      (k) => fold[k] !== undefined && (k.startsWith('edges_') || k === 'faces_edges' || k === 'vertices_edges' || k === 'edgeOrders'),
    );
    if (stray) throw err(stray, 'is given but edges_vertices is missing');
    if (fold.faces_vertices === undefined) throw err('edges_vertices', 'missing (and no faces_vertices to build edges from)');
    deriveEdges(fold, nv);
    warnings.push(`edges_vertices missing: built ${fold.edges_vertices!.length} edges from faces_vertices (one face → B, shared → U)`);
  }

  const edges = fold.edges_vertices;
  if (!Array.isArray(edges)) throw err('edges_vertices', `must be an array, got ${kindOf(edges)}`);
  const ne = edges.length;
  for (const field of ['edges_assignment', 'edges_foldAngle', 'edges_faces', 'edges_length'] as const) {
    const a = fold[field];
    if (a === undefined) continue;
    if (!Array.isArray(a)) throw err(field, `must be an array, got ${kindOf(a)}`);
    if (a.length !== ne) throw err(field, `has ${a.length} entries but edges_vertices has ${ne}`);
  }
  const counts = { vertices: nv, edges: ne, faces: nf };
  for (const [field, owner, target, nullable] of INDEX_LISTS) {
    checkIndexLists(fold[field], field, counts[owner], counts[target], target, nullable, err);
  }
  checkOrders(fold.faceOrders, 'faceOrders', nf, 'faces', err);
  checkOrders(fold.edgeOrders, 'edgeOrders', ne, 'edges', err);

  let loops = 0;
  let firstLoop = -1;
  for (let i = 0; i < ne; i++) {
    const e = edges[i] as unknown;
    if (!Array.isArray(e) || e.length !== 2) {
      throw err(`edges_vertices[${i}]`, `must be a pair of vertex indices, got ${preview(e)}`);
    }
    checkIndex(e[0], nv, 'vertex', 'edges_vertices', i, 0, err);
    checkIndex(e[1], nv, 'vertex', 'edges_vertices', i, 1, err);
    if (e[0] === e[1]) {
      if (loops++ === 0) firstLoop = i;
    }
  }

  const assignment = normaliseAssignments(fold, ne, nf, err, warnings);
  fold.edges_assignment = assignment;
  fold.edges_foldAngle = normaliseAngles(fold.edges_foldAngle, assignment, err, warnings);

  if (loops > 0) {
    dropEdges(fold, (i) => edges[i][0] === edges[i][1]);
    warnings.push(`edges_vertices: dropped ${loops} self-loop edge${loops > 1 ? 's' : ''} (first: edges_vertices[${firstLoop}])`);
  }
  return { fold: fold as ValidatedFold, warnings };
}

type MakeError = (where: string, problem: string) => FoldError;

/**
 * Index in file_frames of the first frame whose resolved form (frame_inherit followed) has vertices_coords, or
 * -1. Memoised along the frame_parent chains, so each frame is visited once: 20,000 frames each inheriting from
 * the previous cost 20,000 steps, not 20,000² (resolving each frame from scratch). Errors (bad parent, cycle)
 * are the ones resolveFrame would report for the first frame that has them.
 */
function firstFrameWithCoords(fold: FoldFile, source: string): number {
  const frames = fold.file_frames ?? [];
  // 0 unknown, 1 on the current walk, 2 has coords, 3 has none. Frame j (1-based) is file_frames[j - 1].
  const state = new Uint8Array(frames.length + 1);
  state[0] = 3; // the top level has no vertices_coords here (else no frame is looked at)
  const walk: number[] = [];
  for (let k = 1; k <= frames.length; k++) {
    let j = k;
    let verdict = 0;
    while (verdict === 0) {
      if (state[j] >= 2) {
        verdict = state[j];
        break;
      }
      if (state[j] === 1) throw new FoldError(`${source}: file_frames[${k - 1}]`, 'frame_parent chain has a cycle');
      state[j] = 1;
      walk.push(j);
      const f = frames[j - 1];
      if (Object.hasOwn(f, 'vertices_coords')) verdict = f.vertices_coords !== undefined ? 2 : 3;
      else if (f.frame_inherit !== true) verdict = 3;
      else {
        const p = f.frame_parent;
        if (!Number.isInteger(p) || (p as number) < 0 || (p as number) > frames.length) {
          throw new FoldError(`${source}: file_frames[${j - 1}].frame_parent`, `must be a frame index 0…${frames.length}, got ${preview(p)}`);
        }
        j = p as number;
      }
    }
    for (const w of walk) state[w] = verdict;
    walk.length = 0;
    if (verdict === 2) return k - 1;
  }
  return -1;
}

/** Frame k of the file (0 = top level), with frame_inherit followed through frame_parent. */
function resolveFrame(fold: FoldFile, k: number, source: string): FoldFrame {
  const frames = fold.file_frames ?? [];
  const chain: FoldFrame[] = [];
  const seen = new Set<number>();
  for (let j = k; j > 0; ) {
    if (seen.has(j)) throw new FoldError(`${source}: file_frames[${k - 1}]`, 'frame_parent chain has a cycle');
    seen.add(j);
    const f = frames[j - 1];
    chain.push(f);
    if (f.frame_inherit !== true) return merge(chain);
    const p = f.frame_parent;
    if (!Number.isInteger(p) || (p as number) < 0 || (p as number) > frames.length) {
      throw new FoldError(`${source}: file_frames[${j - 1}].frame_parent`, `must be a frame index 0…${frames.length}, got ${preview(p)}`);
    }
    j = p as number;
  }
  const { file_frames: _f, ...top } = fold;
  chain.push(top);
  return merge(chain);
}

function merge(chainChildFirst: FoldFrame[]): FoldFrame {
  const out: FoldFrame = {};
  for (let i = chainChildFirst.length - 1; i >= 0; i--) Object.assign(out, chainChildFirst[i]);
  return out;
}

/** 2 or 3 finite numbers per vertex, the same count for all. Returns the dimension. */
function checkCoords(coords: unknown, err: MakeError): number {
  if (coords === undefined) throw err('vertices_coords', 'missing');
  if (!Array.isArray(coords)) throw err('vertices_coords', `must be an array, got ${kindOf(coords)}`);
  if (coords.length === 0) throw err('vertices_coords', 'is empty');
  let dim = 0;
  for (let i = 0; i < coords.length; i++) {
    const c = coords[i] as unknown;
    if (!Array.isArray(c)) throw err(`vertices_coords[${i}]`, `must be an array of 2 or 3 numbers, got ${preview(c)}`);
    if (i === 0) {
      if (c.length !== 2 && c.length !== 3) throw err('vertices_coords[0]', `has ${c.length} coordinates (expected 2 or 3)`);
      dim = c.length;
    } else if (c.length !== dim) {
      throw err(`vertices_coords[${i}]`, `has ${c.length} coordinates but vertices_coords[0] has ${dim}`);
    }
    for (let j = 0; j < dim; j++) {
      const x = c[j] as unknown;
      if (typeof x !== 'number' || !Number.isFinite(x)) {
        throw err(`vertices_coords[${i}][${j}]`, `${preview(x)} is not a finite number`);
      }
    }
  }
  return dim;
}

/** Faces: arrays of ≥ 3 vertex indices in range. Returns the face count (0 when absent). */
function checkFaces(faces: unknown, nv: number, err: MakeError): number {
  if (faces === undefined) return 0;
  if (!Array.isArray(faces)) throw err('faces_vertices', `must be an array, got ${kindOf(faces)}`);
  for (let i = 0; i < faces.length; i++) {
    const f = faces[i] as unknown;
    if (!Array.isArray(f)) throw err(`faces_vertices[${i}]`, `must be an array of vertex indices, got ${preview(f)}`);
    if (f.length < 3) throw err(`faces_vertices[${i}]`, `has ${f.length} vertices (a face needs at least 3)`);
    for (let j = 0; j < f.length; j++) checkIndex(f[j], nv, 'vertex', 'faces_vertices', i, j, err);
  }
  return faces.length;
}

/** `field[i][j]` must be an integer in [0, n). The location string is built only on failure (hot loop). */
function checkIndex(v: unknown, n: number, kind: string, field: string, i: number, j: number, err: MakeError): void {
  if (typeof v === 'number' && Number.isInteger(v) && v >= 0 && v < n) return;
  const where = `${field}[${i}][${j}]`;
  if (typeof v !== 'number' || !Number.isInteger(v)) throw err(where, `${preview(v)} is not a ${kind} index`);
  throw err(where, `refers to ${kind} ${v} of ${n}${n > 0 ? ` (indices 0–${n - 1})` : ''}`);
}

function checkIndexLists(
  lists: unknown, field: string, owners: number, targets: number, target: string, nullable: boolean, err: MakeError,
): void {
  if (lists === undefined) return;
  if (!Array.isArray(lists)) throw err(field, `must be an array, got ${kindOf(lists)}`);
  const ownerField = field.slice(0, field.indexOf('_'));
  if (lists.length !== owners) throw err(field, `has ${lists.length} entries but there are ${owners} ${ownerField}`);
  const kind = target.slice(0, -1).replace(/ice$/, 'ex');
  for (let i = 0; i < lists.length; i++) {
    const l = lists[i] as unknown;
    if (!Array.isArray(l)) throw err(`${field}[${i}]`, `must be an array of ${kind} indices, got ${preview(l)}`);
    for (let j = 0; j < l.length; j++) {
      if (nullable && l[j] === null) continue;
      checkIndex(l[j], targets, kind, field, i, j, err);
    }
  }
}

/** faceOrders / edgeOrders: [a, b, ±1 or 0] triples. */
function checkOrders(orders: unknown, field: string, n: number, target: string, err: MakeError): void {
  if (orders === undefined) return;
  if (!Array.isArray(orders)) throw err(field, `must be an array, got ${kindOf(orders)}`);
  const kind = target.slice(0, -1);
  for (let i = 0; i < orders.length; i++) {
    const o = orders[i] as unknown;
    if (!Array.isArray(o) || o.length !== 3) throw err(`${field}[${i}]`, `must be [${kind}, ${kind}, order], got ${preview(o)}`);
    checkIndex(o[0], n, kind, field, i, 0, err);
    checkIndex(o[1], n, kind, field, i, 1, err);
    if (o[2] !== 1 && o[2] !== -1 && o[2] !== 0) throw err(`${field}[${i}][2]`, `must be 1, -1 or 0, got ${preview(o[2])}`);
  }
}

/** Edges from face boundaries, in order of first appearance: one face → B (angle 0), shared → U (null). */
function deriveEdges(fold: FoldFile, nv: number): void {
  const index = new Map<number, number>();
  const edges: [number, number][] = [];
  const uses: number[] = [];
  for (const f of fold.faces_vertices!) {
    for (let j = 0; j < f.length; j++) {
      const a = f[j];
      const b = f[(j + 1) % f.length];
      if (a === b) continue;
      const key = Math.min(a, b) * nv + Math.max(a, b);
      const e = index.get(key);
      if (e === undefined) {
        index.set(key, edges.length);
        edges.push([a, b]);
        uses.push(1);
      } else uses[e]++;
    }
  }
  fold.edges_vertices = edges;
  fold.edges_assignment = uses.map((u) => (u === 1 ? 'B' : 'U'));
  fold.edges_foldAngle = uses.map((u) => (u === 1 ? 0 : null));
}

/** Upper-cased assignments, or inferred ones when the field is missing. */
function normaliseAssignments(fold: FoldFile, ne: number, nf: number, err: MakeError, warnings: string[]): Assignment[] {
  const given = fold.edges_assignment as unknown[] | undefined;
  const out: Assignment[] = new Array(ne);
  if (given !== undefined) {
    for (let i = 0; i < ne; i++) {
      const a = typeof given[i] === 'string' ? UPPER.get(given[i] as string) : undefined;
      if (a === undefined) {
        throw err(`edges_assignment[${i}]`, `unknown assignment ${preview(given[i])} (expected one of ${ASSIGNMENTS.join(' ')})`);
      }
      out[i] = a;
    }
    return out;
  }
  const onFaces = nf > 0 ? edgeFaceCounts(fold, ne) : undefined;
  const angles = fold.edges_foldAngle as unknown[] | undefined;
  for (let i = 0; i < ne; i++) {
    const t = angles?.[i];
    if (onFaces && onFaces[i] === 1) out[i] = 'B';
    else if (typeof t === 'number') out[i] = t > 0 ? 'V' : t < 0 ? 'M' : 'F';
    else out[i] = 'U';
  }
  warnings.push(
    `edges_assignment missing: ${nf > 0 ? 'edges of one face set to B, ' : ''}` +
      (angles ? 'others from the fold angle sign (V > 0, M < 0, F = 0, U null)' : 'others set to U'),
  );
  return out;
}

/** How many faces of faces_vertices each edge borders (by its two endpoints). Linear with a hash map. */
function edgeFaceCounts(fold: FoldFile, ne: number): Uint32Array {
  const nv = fold.vertices_coords!.length;
  const edgeOf = new Map<number, number>();
  const ev = fold.edges_vertices!;
  for (let i = 0; i < ne; i++) edgeOf.set(Math.min(ev[i][0], ev[i][1]) * nv + Math.max(ev[i][0], ev[i][1]), i);
  const counts = new Uint32Array(ne);
  for (const f of fold.faces_vertices!) {
    for (let j = 0; j < f.length; j++) {
      const a = f[j];
      const b = f[(j + 1) % f.length];
      const e = edgeOf.get(Math.min(a, b) * nv + Math.max(a, b));
      if (e !== undefined) counts[e]++;
    }
  }
  return counts;
}

/** Fold angles checked (finite, |θ| ≤ 180, or null), filled where missing and made to agree with assignments. */
function normaliseAngles(
  given: unknown[] | undefined, assignment: Assignment[], err: MakeError, warnings: string[],
): (number | null)[] {
  const ne = assignment.length;
  const out: (number | null)[] = new Array(ne);
  if (given === undefined) {
    for (let i = 0; i < ne; i++) out[i] = DEFAULT_ANGLE[assignment[i]];
    return out;
  }
  const fixes = new Map<string, { count: number; first: number; value: number | null }>();
  const note = (what: string, i: number, value: number | null) => {
    const f = fixes.get(what);
    if (f) f.count++;
    else fixes.set(what, { count: 1, first: i, value });
  };
  for (let i = 0; i < ne; i++) {
    const t = given[i];
    const a = assignment[i];
    if (t === null) {
      if (a === 'M' || a === 'V') {
        note(`${a === 'M' ? 'mountain' : 'valley'} with a null angle, set to ${DEFAULT_ANGLE[a]}`, i, null);
        out[i] = DEFAULT_ANGLE[a];
      } else out[i] = null;
      continue;
    }
    if (typeof t !== 'number' || !Number.isFinite(t)) {
      throw err(`edges_foldAngle[${i}]`, `${preview(t)} is not a finite number or null`);
    }
    if (Math.abs(t) > 180 + ANGLE_SLACK) throw err(`edges_foldAngle[${i}]`, `${t} is outside [-180, 180] degrees`);
    let v = Math.max(-180, Math.min(180, t));
    if ((a === 'V' && v < 0) || (a === 'M' && v > 0)) {
      note(`${a === 'M' ? 'mountain with a positive' : 'valley with a negative'} angle, sign flipped`, i, v);
      v = -v;
    } else if ((a === 'F' || a === 'J') && v !== 0) {
      note(`${a} (driven flat) with a non-zero angle, set to 0`, i, v);
      v = 0;
    }
    out[i] = v;
  }
  for (const [what, f] of fixes) {
    warnings.push(`edges_foldAngle: ${f.count} edge${f.count > 1 ? 's' : ''} ${what} (first: edges_foldAngle[${f.first}] = ${f.value})`);
  }
  return out;
}

/** Removes edges for which `drop(i)` holds from every edge-indexed field, renumbering references. */
function dropEdges(fold: FoldFile, drop: (i: number) => boolean): void {
  const ne = fold.edges_vertices!.length;
  const newIndex = new Int32Array(ne);
  let n = 0;
  for (let i = 0; i < ne; i++) newIndex[i] = drop(i) ? -1 : n++;
  for (const key of Object.keys(fold)) {
    const a = fold[key];
    if (key.startsWith('edges_') && Array.isArray(a) && a.length === ne) fold[key] = a.filter((_, i) => newIndex[i] >= 0);
  }
  const remap = (l: number[]) => l.filter((e) => newIndex[e] >= 0).map((e) => newIndex[e]);
  if (fold.faces_edges) fold.faces_edges = fold.faces_edges.map(remap);
  if (fold.vertices_edges) fold.vertices_edges = (fold.vertices_edges as number[][]).map(remap);
  if (fold.edgeOrders) {
    fold.edgeOrders = fold.edgeOrders
      .filter((o) => newIndex[o[0]] >= 0 && newIndex[o[1]] >= 0)
      .map((o) => [newIndex[o[0]], newIndex[o[1]], o[2]]);
  }
}

function kindOf(v: unknown): string {
  return v === null ? 'null' : Array.isArray(v) ? 'an array' : typeof v === 'object' ? 'an object' : `a ${typeof v}`;
}

/** A short, safe rendering of a bad value for a message (never the whole of a huge array). */
function preview(v: unknown): string {
  if (v === undefined) return 'nothing';
  if (typeof v === 'number') return String(v); // JSON would write NaN and Infinity as null
  let s: string;
  try {
    s = JSON.stringify(v) ?? String(v);
  } catch {
    s = kindOf(v);
  }
  return s.length > 40 ? `${s.slice(0, 37)}...` : s;
}
