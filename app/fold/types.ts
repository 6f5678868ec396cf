// FOLD 1.2 (https://github.com/edemaine/fold/blob/main/doc/spec.md): the internal and exchange format.
// Field names are the spec's own. Fold angles are degrees, valley positive, mountain negative.

/** B boundary, M mountain, V valley, F flat facet, U undriven hinge, C cut, J triangulation join. */
export type Assignment = 'B' | 'M' | 'V' | 'F' | 'U' | 'C' | 'J';
export const ASSIGNMENTS: readonly Assignment[] = ['B', 'M', 'V', 'F', 'U', 'C', 'J'];

/** Fields that may appear both at file level and in each of `file_frames`. */
export interface FoldFrame {
  frame_author?: string;
  frame_title?: string;
  frame_description?: string;
  frame_classes?: string[];
  frame_attributes?: string[];
  frame_unit?: string;
  frame_parent?: number;
  frame_inherit?: boolean;

  vertices_coords?: number[][];
  vertices_vertices?: number[][];
  vertices_faces?: (number | null)[][];

  edges_vertices?: [number, number][];
  edges_faces?: (number | null)[][];
  edges_assignment?: Assignment[];
  /** Degrees; `null` is a free (undriven) hinge. */
  edges_foldAngle?: (number | null)[];
  edges_length?: number[];

  faces_vertices?: number[][];
  faces_edges?: number[][];
  faces_faces?: (number | null)[][];

  faceOrders?: [number, number, number][];
  edgeOrders?: [number, number, number][];

  /** Custom properties (FOLD allows any namespaced key). */
  [key: string]: unknown;
}

export interface FoldFile extends FoldFrame {
  file_spec?: number;
  file_creator?: string;
  file_author?: string;
  file_title?: string;
  file_description?: string;
  file_classes?: string[];
  file_frames?: FoldFrame[];
}

/**
 * A crease pattern every later stage may rely on: 2D or 3D coords, edges with an assignment and an angle each,
 * faces present (CCW seen from +z for flat patterns). Produced by `importPattern`.
 */
export interface CreasePattern extends FoldFile {
  vertices_coords: number[][];
  edges_vertices: [number, number][];
  edges_assignment: Assignment[];
  edges_foldAngle: (number | null)[];
  faces_vertices: number[][];
}

/** Supported input formats. */
export type PatternFormat = 'fold' | 'svg' | 'cp' | 'opx';

/** What every importer returns: the pattern and the non-fatal problems found on the way. */
export interface ImportResult<T extends FoldFile = CreasePattern> {
  fold: T;
  warnings: string[];
}

/**
 * The one error type of the file layer. `where` names the file, field or element and index,
 * e.g. "edges_vertices[12]". The message is complete on its own (it already contains `where`).
 */
export class FoldError extends Error {
  readonly where: string;
  constructor(where: string, problem: string) {
    super(where ? `${where}: ${problem}` : problem);
    this.name = 'FoldError';
    this.where = where;
  }
}
