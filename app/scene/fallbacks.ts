// TEMPORARY stand-in so the shell builds and renders before the real importer (app/fold/import.ts) lands:
// reads an already-triangulated FOLD only. deps.ts picks the real one as soon as it exists.
import { FoldError, type CreasePattern, type ImportResult } from '../fold/types';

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

export function fallbackImport(text: string, opts: { filename?: string } = {}): ImportResult<CreasePattern> {
  const src = opts.filename ?? 'input.fold';
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    throw new FoldError(src, `not valid JSON (${(e as Error).message})`);
  }
  const f = raw as Partial<CreasePattern>;
  if (typeof raw !== 'object' || raw === null) throw new FoldError(src, 'a FOLD file must be a JSON object');
  for (const key of ['vertices_coords', 'edges_vertices', 'faces_vertices'] as const) {
    if (!Array.isArray(f[key])) throw new FoldError(`${src}: ${key}`, 'missing or not an array');
  }
  const nv = f.vertices_coords!.length;
  const faces: number[][] = [];
  f.faces_vertices!.forEach((face, i) => {
    face.forEach((v, k) => {
      if (!Number.isInteger(v) || v < 0 || v >= nv) {
        throw new FoldError(`${src}: faces_vertices[${i}][${k}]`, `refers to vertex ${v} of ${nv}`);
      }
    });
    for (let k = 1; k + 1 < face.length; k++) faces.push([face[0], face[k], face[k + 1]]);
  });
  const ne = f.edges_vertices!.length;
  return {
    fold: {
      ...f,
      vertices_coords: f.vertices_coords!,
      edges_vertices: f.edges_vertices!,
      edges_assignment: f.edges_assignment ?? new Array(ne).fill('U'),
      edges_foldAngle: f.edges_foldAngle ?? new Array(ne).fill(null),
      faces_vertices: faces,
    },
    warnings: ['using the built-in fallback importer (app/fold/import.ts not present yet)'],
  };
}
