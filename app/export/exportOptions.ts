// Options of the mesh exports (OBJ, STL, GLB) as pure parameters: a scale, the units the file's numbers are in,
// and the file name. Units:
//   'pattern' — the FOLD file's own coordinates (whatever unit its author drew in), times `scale`;
//   'mm', 'm' — the real sheet: the rest sheet's largest side (axis-aligned, as drawn) is `sheetSizeMm`
//               millimetres, and one unit in the file is 1 mm or 1 m; times `scale`.
import type { CreasePattern } from '../fold/types.ts';

export type ExportUnits = 'pattern' | 'mm' | 'm';
export const EXPORT_UNITS: readonly ExportUnits[] = ['pattern', 'mm', 'm'];

export interface ExportOptions {
  /** Multiplies every coordinate (default 1). */
  scale?: number;
  /** Default 'pattern'. */
  units?: ExportUnits;
  /** The real sheet's largest side in mm, for 'mm' and 'm' (default 150, a common kami size). */
  sheetSizeMm?: number;
  /** Base of the file name (no extension); empty or absent: the pattern's name. Sanitised by exportFileBase. */
  filename?: string;
}

export const DEFAULT_SHEET_SIZE_MM = 150;

/** Largest axis-aligned side of the crease pattern as drawn, pattern units. */
export function patternExtent(pattern: CreasePattern): number {
  let ext = 0;
  for (let k = 0; k < 3; k++) {
    let lo = Infinity;
    let hi = -Infinity;
    for (const p of pattern.vertices_coords) {
      const v = p[k] ?? 0;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    if (hi > lo) ext = Math.max(ext, hi - lo);
  }
  return ext;
}

/** What every pattern-frame coordinate is multiplied by. Bad options throw, naming the option. */
export function exportScaleFactor(pattern: CreasePattern, opts: ExportOptions = {}): number {
  const scale = opts.scale ?? 1;
  if (typeof scale !== 'number' || !Number.isFinite(scale) || scale <= 0) {
    throw new Error(`export: scale must be a positive number, got ${String(scale)}`);
  }
  const units = opts.units ?? 'pattern';
  if (!EXPORT_UNITS.includes(units)) throw new Error(`export: units must be one of ${EXPORT_UNITS.join(', ')}, got ${String(units)}`);
  if (units === 'pattern') return scale;
  const sheet = opts.sheetSizeMm ?? DEFAULT_SHEET_SIZE_MM;
  if (typeof sheet !== 'number' || !Number.isFinite(sheet) || sheet <= 0) {
    throw new Error(`export: sheet size must be a positive number of mm, got ${String(sheet)}`);
  }
  const ext = patternExtent(pattern);
  if (!(ext > 0)) throw new Error('export: the pattern has no extent, so it has no real size in mm');
  const mm = (scale * sheet) / ext;
  return units === 'mm' ? mm : mm / 1000;
}

/** Longest base name kept (most file systems allow 255 bytes; the suffix and extension need room). */
export const MAX_FILENAME_CHARS = 100;

/**
 * The rule for file names: every run of characters other than ASCII letters, digits, '.', '-' and '_' (spaces,
 * slashes, accents, control characters…) becomes one '_'; leading and trailing dots and underscores go (no hidden
 * files, no '..'); a trailing `.<ext>` of the file's own kind is dropped (it is added back); at most
 * MAX_FILENAME_CHARS characters. Nothing usable left throws.
 */
export function sanitiseFileBase(name: string, ext = ''): string {
  let base = name.trim();
  if (ext && base.toLowerCase().endsWith(`.${ext}`)) base = base.slice(0, -ext.length - 1);
  base = base
    .replace(/[^A-Za-z0-9._-]+/g, '_')
    .replace(/^[._]+/, '')
    .slice(0, MAX_FILENAME_CHARS)
    .replace(/[._]+$/, '');
  if (!base) throw new Error(`export: the filename "${name}" has no usable characters (letters, digits, '.', '-', '_')`);
  return base;
}
