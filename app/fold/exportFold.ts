// CreasePattern → FOLD 1.2 objects (the crease pattern alone, or with a folded state as a second frame), and a
// JSON layout that stays readable for big files: one array element per line, short arrays on one line.

import { FoldError } from './types.ts';
import type { CreasePattern, FoldFile, FoldFrame } from './types.ts';

export const FILE_CREATOR = 'Origami XR';

export interface FoldMeta {
  title?: string;
  author?: string;
  description?: string;
  /** Unit of the coordinates (FOLD frame_unit), e.g. "mm"; defaults to the pattern's own. */
  unit?: string;
}

/** One folded state for a file frame: xyz per vertex in the pattern's frame, and the measured angles if known. */
export interface FoldedState {
  /** x, y, z per vertex (x, y as in the file, z along the normal of CCW faces). */
  coords: ArrayLike<number>;
  /** Measured fold angle of every edge, degrees (valley +, mountain −), in edge order. */
  edgesFoldAngle?: ArrayLike<number>;
  title?: string;
  /** Whether two faces intersect (the caller's exact test); the frame says so in `frame_attributes` when known. */
  selfIntersecting?: boolean;
}

/**
 * The crease pattern as a FOLD 1.2 file (file class singleModel; frame class creasePattern, or foldedForm when the
 * input was one):
 * geometry, assignments, angles and faces only (derived fields and
 * custom ones are not carried: after cleaning they may no longer match the geometry).
 */
export function creasePatternToFold(cp: CreasePattern, meta: FoldMeta = {}): FoldFile {
  const fold: FoldFile = {
    file_spec: 1.2,
    file_creator: FILE_CREATOR,
    file_classes: ['singleModel'],
  };
  const title = meta.title ?? cp.file_title ?? cp.frame_title;
  const author = meta.author ?? cp.file_author;
  const description = meta.description ?? cp.file_description;
  const unit = meta.unit ?? cp.frame_unit;
  if (title !== undefined) fold.file_title = title;
  if (author !== undefined) fold.file_author = author;
  if (description !== undefined) fold.file_description = description;
  // A folded form that came in (3D FOLD with frame class foldedForm) stays one: calling it a crease pattern
  // would tell other tools to flat-fold it again.
  fold.frame_classes = cp.frame_classes?.includes('foldedForm') ? ['foldedForm'] : ['creasePattern'];
  if (unit !== undefined) fold.frame_unit = unit;
  fold.vertices_coords = cp.vertices_coords.map((c) => c.slice());
  fold.edges_vertices = cp.edges_vertices.map((e) => [e[0], e[1]]);
  fold.edges_assignment = cp.edges_assignment.slice();
  fold.edges_foldAngle = cp.edges_foldAngle.slice();
  fold.faces_vertices = cp.faces_vertices.map((f) => f.slice());
  return fold;
}

/**
 * The crease pattern as the key frame plus one folded state as `file_frames[0]` (foldedStatesToFold). `coords3d`:
 * x, y, z per vertex in the pattern's frame; `edgesFoldAngle`: the measured angles, degrees, when known.
 */
export function foldedStateToFold(cp: CreasePattern, coords3d: ArrayLike<number>, meta: FoldMeta = {}, edgesFoldAngle?: ArrayLike<number>): FoldFile {
  return foldedStatesToFold(cp, [{ coords: coords3d, edgesFoldAngle }], meta);
}

/**
 * The crease pattern as the key frame plus each folded state as a file frame, in order: frame class foldedForm,
 * attribute 3D, edges and faces inherited from frame 0, its own vertices_coords and (when given) edges_foldAngle.
 */
export function foldedStatesToFold(cp: CreasePattern, states: readonly FoldedState[], meta: FoldMeta = {}): FoldFile {
  const nv = cp.vertices_coords.length;
  const ne = cp.edges_vertices.length;
  const fold = creasePatternToFold(cp, meta);
  fold.file_frames = states.map((state, k) => {
    const where = states.length > 1 ? `states[${k}].` : '';
    const c = state.coords;
    if (c.length !== 3 * nv) throw new FoldError(`${where}coords3d`, `has ${c.length} numbers, expected 3 per vertex (${3 * nv})`);
    const folded: number[][] = new Array(nv);
    for (let i = 0; i < nv; i++) {
      const x = c[3 * i];
      const y = c[3 * i + 1];
      const z = c[3 * i + 2];
      if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) {
        throw new FoldError(`${where}coords3d[${i}]`, `vertex ${i} has a non-finite position (${x}, ${y}, ${z})`);
      }
      folded[i] = [x, y, z];
    }
    const frame: FoldFrame = {
      frame_classes: ['foldedForm'],
      frame_attributes: ['3D'],
      frame_inherit: true,
      frame_parent: 0,
      vertices_coords: folded,
    };
    if (state.title !== undefined) frame.frame_title = state.title;
    if (state.selfIntersecting !== undefined) frame.frame_attributes!.push(state.selfIntersecting ? 'selfIntersecting' : 'nonSelfIntersecting');
    const a = state.edgesFoldAngle;
    if (a !== undefined) {
      if (a.length !== ne) throw new FoldError(`${where}edgesFoldAngle`, `has ${a.length} angles, expected one per edge (${ne})`);
      frame.edges_foldAngle = Array.from(a);
    }
    return frame;
  });
  return fold;
}

/** Arrays whose one-line JSON is at most this long stay on one line. */
const INLINE_WIDTH = 100;

/**
 * FOLD JSON with one property per line and one element per line for long arrays; short arrays (a vertex,
 * an edge, a face) on one line. `parseFold(stringifyFold(f))` gives back `f` (JSON numbers round-trip exactly;
 * −0 is written 0, as JSON.stringify does).
 */
export function stringifyFold(fold: FoldFile): string {
  const out: string[] = [];
  write(fold, '', out);
  out.push('\n');
  return out.join('');
}

function write(v: unknown, indent: string, out: string[]): void {
  if (typeof v !== 'object' || v === null || (!Array.isArray(v) && typeof (v as { toJSON?: unknown }).toJSON === 'function')) {
    out.push(JSON.stringify(v) ?? 'null');
    return;
  }
  const inner = indent + '  ';
  if (Array.isArray(v)) {
    if (v.length === 0) return void out.push('[]');
    // Each element takes at least 2 characters, so longer arrays cannot fit: skip the trial stringify.
    if (v.length <= INLINE_WIDTH / 2 && isFlat(v)) {
      const s = JSON.stringify(v);
      if (s.length <= INLINE_WIDTH) return void out.push(s);
    }
    out.push('[\n');
    for (let i = 0; i < v.length; i++) {
      out.push(inner);
      // Undefined and functions become null inside arrays, as in JSON.stringify.
      const e = v[i] === undefined || typeof v[i] === 'function' ? null : v[i];
      write(e, inner, out);
      out.push(i + 1 < v.length ? ',\n' : '\n');
    }
    out.push(indent, ']');
    return;
  }
  const keys = Object.keys(v).filter((k) => {
    const x = (v as Record<string, unknown>)[k];
    return x !== undefined && typeof x !== 'function';
  });
  if (keys.length === 0) return void out.push('{}');
  out.push('{\n');
  keys.forEach((k, i) => {
    out.push(inner, JSON.stringify(k), ': ');
    write((v as Record<string, unknown>)[k], inner, out);
    out.push(i + 1 < keys.length ? ',\n' : '\n');
  });
  out.push(indent, '}');
}

/** Primitives, or arrays of primitives (a face's transform [[1,0,0],[0,1,0]] is still flat). */
function isFlat(a: unknown[]): boolean {
  for (const e of a) {
    if (Array.isArray(e)) {
      for (const x of e) if (typeof x === 'object' && x !== null) return false;
    } else if (typeof e === 'object' && e !== null) return false;
  }
  return true;
}
