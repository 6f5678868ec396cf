// TEMPORARY stand-in so the shell builds and renders before the full importer can be bundled
// (app/fold/import.ts needs clean.ts and oripa.ts, not committed yet): A's parseFold validates the FOLD
// (its errors name the file, field and index), and faces are fan-triangulated. FOLD only; faces required.
// deps.ts switches to importPattern once its modules are in.
import { parseFold } from '../fold/parseFold';
import { FoldError, type CreasePattern, type ImportResult, type PatternFormat } from '../fold/types';

/** A unit square folded along its diagonal: the smallest pattern with a driven crease. */
export const FIXTURE_FOLD = JSON.stringify({
  file_spec: 1.2,
  file_title: 'diagonal valley (built-in fixture)',
  vertices_coords: [[0, 0], [1, 0], [1, 1], [0, 1]],
  edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
  edges_assignment: ['B', 'B', 'B', 'B', 'V'],
  edges_foldAngle: [0, 0, 0, 0, 180],
  faces_vertices: [[0, 1, 2], [0, 2, 3]],
});

export function fallbackImport(
  text: string,
  opts: { filename?: string; format?: PatternFormat } = {},
): ImportResult<CreasePattern> {
  const src = opts.filename ?? 'input.fold';
  if (opts.format !== undefined && opts.format !== 'fold') {
    throw new FoldError(src, `the ${opts.format.toUpperCase()} importer is not in this build yet; only FOLD files load`);
  }
  const { fold, warnings } = parseFold(text, src);
  if (!Array.isArray(fold.faces_vertices)) {
    throw new FoldError(`${src}: faces_vertices`, 'missing; this build cannot build faces from lines yet');
  }
  const faces: number[][] = [];
  for (const face of fold.faces_vertices) {
    for (let k = 1; k + 1 < face.length; k++) faces.push([face[0], face[k], face[k + 1]]);
  }
  return { fold: { ...fold, faces_vertices: faces }, warnings };
}
