// Any supported pattern file → a clean, triangulated CreasePattern: detect the format, run its importer,
// check the importer's FOLD with the same validator as FOLD files, then clean (planarize, faces, cuts, triangles).

import { cleanPattern } from './clean.ts';
import { detectFormat } from './format.ts';
import { cpToFold, opxToFold } from './oripa.ts';
import { parseFold } from './parseFold.ts';
import { svgToFold } from './svg.ts';
import { FoldError } from './types.ts';
import type { TriangulationRule } from './triangulate.ts';
import type { CreasePattern, FoldFile, ImportResult, PatternFormat } from './types.ts';
import { validateFold } from './validate.ts';

export interface ImportOptions {
  /** Names the file in messages and picks the format by extension. */
  filename?: string;
  /** Overrides detection. */
  format?: PatternFormat;
  /** Merge distance for the cleaning stage, in the file's units (its default when absent). */
  epsilon?: number;
  /** SVG curves: largest curve-to-polyline distance as a fraction of the drawing's diagonal (svg.ts default). */
  curveTolerance?: number;
  /** How faces of four or more corners become triangles (triangulate.ts; default 'conditioned'). */
  triangulation?: TriangulationRule;
  /** Told as each stage starts (progress for a long import). */
  onStage?: (stage: ImportStage) => void;
}

/** The import settings a user may change (the panel's "import" folder): both default when absent. */
export type ImportSettings = Pick<ImportOptions, 'epsilon' | 'curveTolerance' | 'triangulation'>;

/** The stages of an import, in order: the format's reader and the FOLD checks, then cleaning. */
export type ImportStage = 'parse' | 'clean';

const IMPORTERS: Record<PatternFormat, (text: string, source: string, opts: ImportOptions) => ImportResult<FoldFile>> = {
  fold: (text, source) => parseFold(text, source),
  svg: (text, source, opts) => svgToFold(text, { source, curveTolerance: opts.curveTolerance }),
  cp: (text, source) => cpToFold(text, { source }),
  opx: (text, source) => opxToFold(text, { source }),
};

/**
 * Imports a pattern of any supported format. Throws FoldError (naming the file, field or element, index);
 * every warning starts with the file's name.
 */
export function importPattern(text: string, opts: ImportOptions = {}): ImportResult<CreasePattern> {
  const format = opts.format ?? detectFormat(text, opts.filename);
  const source = opts.filename ?? `input.${format}`;
  opts.onStage?.('parse');
  const imported = IMPORTERS[format](text, source, opts);
  const checked = format === 'fold' ? imported : validateFold(imported.fold, source);
  // cleanPattern picks its default merge distance by the source's extension: give it the detected format's
  // when the name says otherwise (a sniffed "drawing.txt", or "stdin").
  const cleanSource = source.toLowerCase().endsWith(`.${format}`) ? source : format;
  opts.onStage?.('clean');
  let cleaned: ImportResult<CreasePattern>;
  try {
    cleaned = cleanPattern(checked.fold, { epsilon: opts.epsilon, source: cleanSource, triangulation: opts.triangulation });
  } catch (e) {
    // The cleaning stage names the field; the message also names the file.
    if (e instanceof FoldError && !e.where.startsWith(source)) {
      throw new FoldError(e.where ? `${source}: ${e.where}` : source, e.where ? e.message.slice(e.where.length + 2) : e.message);
    }
    throw e;
  }
  const warnings = [...imported.warnings, ...(checked === imported ? [] : checked.warnings), ...cleaned.warnings];
  return { fold: cleaned.fold, warnings: warnings.map((w) => (w.startsWith(source) ? w : `${source}: ${w}`)) };
}
