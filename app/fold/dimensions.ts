// The size of a crease pattern in its file's own units, and what those units are, for the desktop's pattern line.
// Pure: no DOM.
import type { CreasePattern, PatternFormat } from './types.ts';

export interface PatternDimensions {
  /** Extent of the x and y coordinates (the file's frame, after cleaning). */
  width: number;
  height: number;
  /** FOLD frame_unit when the file names one, else the format's own unit words. */
  unit: string;
  vertices: number;
  /** Edges that fold or hinge: M, V, F and U (not boundaries, cuts or the triangulation's J joins). */
  creases: number;
}

const CREASE_KINDS: ReadonlySet<string> = new Set(['M', 'V', 'F', 'U']);

/** Units of a format's coordinates: SVG user units are CSS px; ORIPA has no unit of its own. */
const FORMAT_UNIT: Record<PatternFormat, string> = { fold: 'file units', svg: 'px', cp: 'ORIPA units', opx: 'ORIPA units' };

export function patternDimensions(cp: CreasePattern, format: PatternFormat | undefined): PatternDimensions {
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (const v of cp.vertices_coords) {
    if (v[0] < minX) minX = v[0];
    if (v[0] > maxX) maxX = v[0];
    if (v[1] < minY) minY = v[1];
    if (v[1] > maxY) maxY = v[1];
  }
  const n = cp.vertices_coords.length;
  let creases = 0;
  for (const a of cp.edges_assignment) if (CREASE_KINDS.has(a)) creases++;
  // FOLD's "unit" is its spelling of "no particular unit".
  const named = typeof cp.frame_unit === 'string' && cp.frame_unit !== '' && cp.frame_unit !== 'unit' ? cp.frame_unit : null;
  return {
    width: n ? maxX - minX : 0,
    height: n ? maxY - minY : 0,
    unit: named ?? FORMAT_UNIT[format ?? 'fold'],
    vertices: n,
    creases,
  };
}

/** "200 × 100 mm · 9 vertices · 1 crease", with up to 4 significant digits. */
export function dimensionsText(d: PatternDimensions): string {
  const num = (x: number) => String(+x.toPrecision(4));
  const count = (n: number, one: string, many: string) => `${n} ${n === 1 ? one : many}`;
  return `${num(d.width)} × ${num(d.height)} ${d.unit} · ${count(d.vertices, 'vertex', 'vertices')} · ${count(d.creases, 'crease', 'creases')}`;
}
