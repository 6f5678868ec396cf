// The panel's import settings as text and numbers: the merge tolerance ("auto" or a distance in file units) and the
// SVG curve tolerance (percent of the drawing's size). Pure, so unit tests read it without React.
import { DEFAULT_CURVE_TOLERANCE } from '../fold/svg.ts';
import { TRIANGULATION_RULES } from '../fold/triangulate.ts';

/** Triangulation row: the rules by name (app/fold/triangulate.ts), the default first. */
export const TRIANGULATION_OPTIONS: readonly string[] = TRIANGULATION_RULES;

/** Curve tolerance row: percent of the drawing's diagonal (the importer takes a fraction). */
export const CURVE_TOLERANCE_PERCENT = { min: 0.001, max: 10, step: 0.001, default: DEFAULT_CURVE_TOLERANCE * 100 } as const;

/** "auto" (or empty) → undefined: the importer's default; else a finite distance ≥ 0. Throws naming what is wrong. */
export function parseMergeTolerance(text: string): number | undefined {
  const t = text.trim();
  if (t === '' || t.toLowerCase() === 'auto') return undefined;
  const v = Number(t);
  if (!Number.isFinite(v) || v < 0) throw new Error(`merge tolerance must be "auto" or a distance ≥ 0 in the file's units, got "${text}"`);
  return v;
}

/** Percent (the panel) → fraction (the importer); throws outside the row's range. */
export function curveToleranceFraction(percent: number): number {
  const { min, max } = CURVE_TOLERANCE_PERCENT;
  if (!(Number.isFinite(percent) && percent >= min && percent <= max)) {
    throw new Error(`curve tolerance must be ${min} … ${max} % of the drawing's size, got ${String(percent)}`);
  }
  return percent / 100;
}
