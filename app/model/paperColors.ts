// The paper's default colours as sRGB hex strings, shared by the view (app/display/paperMaterial.ts) and the
// exporters (app/export): a pure module, so the export layer does not reach up into the scene for them.

/** Cream front: the CCW side, +z of the pattern, world +y at rest. */
export const PAPER_FRONT_HEX = '#f4efe4';
/** Kami orange back. */
export const PAPER_BACK_HEX = '#e39a2d';

/** The two sides' colours of one export or view (sRGB hex, '#rrggbb'). */
export interface PaperColors {
  front: string;
  back: string;
}

export const DEFAULT_PAPER_COLORS: PaperColors = { front: PAPER_FRONT_HEX, back: PAPER_BACK_HEX };

/** Throws a message naming `what` unless `hex` is '#rrggbb'. */
export function checkHexColor(hex: unknown, what: string): string {
  if (typeof hex !== 'string' || !/^#[0-9a-f]{6}$/i.test(hex)) {
    throw new Error(`${what} must be a colour like '#rrggbb', got ${JSON.stringify(hex)}`);
  }
  return hex;
}
