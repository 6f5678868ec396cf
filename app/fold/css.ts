// CSS colours (CSS Color 4 syntax, the 148 named keywords) and a minimal style-sheet reader for SVG files:
// declarations, and rules whose selectors are type / .class / #id compounds in comma lists. Anything fancier
// (combinators, attribute selectors, pseudo-classes, at-rules) is skipped and reported, never guessed.

import { isNumber, scanNumber } from './number.ts';

/** r, g, b in 0..255 (may be fractional), a in 0..1. */
export interface Rgba {
  r: number;
  g: number;
  b: number;
  a: number;
}

// The CSS named colours, name → 0xRRGGBB (CSS Color 4 §6.1; "grey" spellings included).
const NAMED_HEX =
  'aliceblue f0f8ff antiquewhite faebd7 aqua 00ffff aquamarine 7fffd4 azure f0ffff beige f5f5dc bisque ffe4c4 ' +
  'black 000000 blanchedalmond ffebcd blue 0000ff blueviolet 8a2be2 brown a52a2a burlywood deb887 ' +
  'cadetblue 5f9ea0 chartreuse 7fff00 chocolate d2691e coral ff7f50 cornflowerblue 6495ed cornsilk fff8dc ' +
  'crimson dc143c cyan 00ffff darkblue 00008b darkcyan 008b8b darkgoldenrod b8860b darkgray a9a9a9 ' +
  'darkgreen 006400 darkgrey a9a9a9 darkkhaki bdb76b darkmagenta 8b008b darkolivegreen 556b2f ' +
  'darkorange ff8c00 darkorchid 9932cc darkred 8b0000 darksalmon e9967a darkseagreen 8fbc8f ' +
  'darkslateblue 483d8b darkslategray 2f4f4f darkslategrey 2f4f4f darkturquoise 00ced1 darkviolet 9400d3 ' +
  'deeppink ff1493 deepskyblue 00bfff dimgray 696969 dimgrey 696969 dodgerblue 1e90ff firebrick b22222 ' +
  'floralwhite fffaf0 forestgreen 228b22 fuchsia ff00ff gainsboro dcdcdc ghostwhite f8f8ff gold ffd700 ' +
  'goldenrod daa520 gray 808080 green 008000 greenyellow adff2f grey 808080 honeydew f0fff0 hotpink ff69b4 ' +
  'indianred cd5c5c indigo 4b0082 ivory fffff0 khaki f0e68c lavender e6e6fa lavenderblush fff0f5 ' +
  'lawngreen 7cfc00 lemonchiffon fffacd lightblue add8e6 lightcoral f08080 lightcyan e0ffff ' +
  'lightgoldenrodyellow fafad2 lightgray d3d3d3 lightgreen 90ee90 lightgrey d3d3d3 lightpink ffb6c1 ' +
  'lightsalmon ffa07a lightseagreen 20b2aa lightskyblue 87cefa lightslategray 778899 lightslategrey 778899 ' +
  'lightsteelblue b0c4de lightyellow ffffe0 lime 00ff00 limegreen 32cd32 linen faf0e6 magenta ff00ff ' +
  'maroon 800000 mediumaquamarine 66cdaa mediumblue 0000cd mediumorchid ba55d3 mediumpurple 9370db ' +
  'mediumseagreen 3cb371 mediumslateblue 7b68ee mediumspringgreen 00fa9a mediumturquoise 48d1cc ' +
  'mediumvioletred c71585 midnightblue 191970 mintcream f5fffa mistyrose ffe4e1 moccasin ffe4b5 ' +
  'navajowhite ffdead navy 000080 oldlace fdf5e6 olive 808000 olivedrab 6b8e23 orange ffa500 ' +
  'orangered ff4500 orchid da70d6 palegoldenrod eee8aa palegreen 98fb98 paleturquoise afeeee ' +
  'palevioletred db7093 papayawhip ffefd5 peachpuff ffdab9 peru cd853f pink ffc0cb plum dda0dd ' +
  'powderblue b0e0e6 purple 800080 rebeccapurple 663399 red ff0000 rosybrown bc8f8f royalblue 4169e1 ' +
  'saddlebrown 8b4513 salmon fa8072 sandybrown f4a460 seagreen 2e8b57 seashell fff5ee sienna a0522d ' +
  'silver c0c0c0 skyblue 87ceeb slateblue 6a5acd slategray 708090 slategrey 708090 snow fffafa ' +
  'springgreen 00ff7f steelblue 4682b4 tan d2b48c teal 008080 thistle d8bfd8 tomato ff6347 ' +
  'turquoise 40e0d0 violet ee82ee wheat f5deb3 white ffffff whitesmoke f5f5f5 yellow ffff00 yellowgreen 9acd32';

/** Named colour keywords, lower case → 0xRRGGBB. */
export const NAMED_COLORS: ReadonlyMap<string, number> = (() => {
  const m = new Map<string, number>();
  const t = NAMED_HEX.split(' ');
  for (let k = 0; k + 1 < t.length; k += 2) m.set(t[k], parseInt(t[k + 1], 16));
  return m;
})();


function clamp(x: number, lo: number, hi: number): number {
  return x < lo ? lo : x > hi ? hi : x;
}

/** A number or percentage; `pctOf` is what 100% means. NaN when malformed. */
function numOrPct(s: string, pctOf: number): number {
  if (s.endsWith('%')) {
    const v = s.slice(0, -1);
    return isNumber(v) ? (parseFloat(v) / 100) * pctOf : NaN;
  }
  return isNumber(s) ? parseFloat(s) : NaN;
}

function hue(s: string): number {
  const end = scanNumber(s, 0);
  const unit = end < 0 ? '' : s.slice(end).toLowerCase();
  if (end < 0 || !(unit === '' || unit === 'deg' || unit === 'grad' || unit === 'rad' || unit === 'turn')) return NaN;
  const v = parseFloat(s.slice(0, end));
  switch (unit || 'deg') {
    case 'grad':
      return v * 0.9;
    case 'rad':
      return (v * 180) / Math.PI;
    case 'turn':
      return v * 360;
    default:
      return v;
  }
}

function hslToRgb(h: number, s: number, l: number): [number, number, number] {
  // CSS Color 4 §7.1 closed form: each channel from its own phase of the hue.
  const f = (n: number): number => {
    const k = (n + h / 30) % 12;
    const a = s * Math.min(l, 1 - l);
    return 255 * (l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1)));
  };
  return [f(0), f(8), f(4)];
}

/** Splits "a, b, c" or "a b c / d" function arguments; null when the form is mixed or empty. */
function fnArgs(inner: string): string[] | null {
  const s = inner.trim();
  if (!s) return null;
  if (s.includes(',')) {
    const parts = s.split(',').map((p) => p.trim());
    return parts.every((p) => p.length > 0 && !/\s/.test(p)) ? parts : null;
  }
  const slash = s.split('/');
  if (slash.length > 2) return null;
  const parts = slash[0].trim().split(/\s+/);
  if (slash.length === 2) {
    const a = slash[1].trim();
    if (!a || /\s/.test(a)) return null;
    parts.push(a);
  }
  return parts;
}

/**
 * Parses a CSS colour value. Returns 'none', 'currentColor', an Rgba, or null for anything it does not know
 * (including 'inherit', which callers resolve before asking).
 */
export function parseColor(value: string): Rgba | 'none' | 'currentColor' | null {
  const s = value.trim().toLowerCase();
  if (!s) return null;
  if (s === 'none') return 'none';
  if (s === 'currentcolor') return 'currentColor';
  if (s === 'transparent') return { r: 0, g: 0, b: 0, a: 0 };
  if (s[0] === '#') {
    const h = s.slice(1);
    if (!/^[0-9a-f]+$/.test(h)) return null;
    if (h.length === 3 || h.length === 4) {
      const d = (k: number): number => parseInt(h[k] + h[k], 16);
      return { r: d(0), g: d(1), b: d(2), a: h.length === 4 ? d(3) / 255 : 1 };
    }
    if (h.length === 6 || h.length === 8) {
      const d = (k: number): number => parseInt(h.slice(2 * k, 2 * k + 2), 16);
      return { r: d(0), g: d(1), b: d(2), a: h.length === 8 ? d(3) / 255 : 1 };
    }
    return null;
  }
  const named = NAMED_COLORS.get(s);
  if (named !== undefined) return { r: (named >> 16) & 255, g: (named >> 8) & 255, b: named & 255, a: 1 };
  const m = /^(rgba?|hsla?)\(([^()]*)\)$/.exec(s);
  if (!m) return null;
  const args = fnArgs(m[2]);
  if (!args || (args.length !== 3 && args.length !== 4)) return null;
  const alpha = args.length === 4 ? numOrPct(args[3], 1) : 1;
  if (!Number.isFinite(alpha)) return null;
  const a = clamp(alpha, 0, 1);
  if (m[1].startsWith('rgb')) {
    const c = args.slice(0, 3).map((x) => numOrPct(x, 255));
    if (!c.every(Number.isFinite)) return null;
    return { r: clamp(c[0], 0, 255), g: clamp(c[1], 0, 255), b: clamp(c[2], 0, 255), a };
  }
  const h = hue(args[0]);
  // hsl(): saturation and lightness are percentages (CSS Color 4 also allows bare numbers meaning %).
  const pct = (x: string): number => (x.endsWith('%') ? numOrPct(x, 1) : numOrPct(x, 1) / 100);
  const sat = pct(args[1]);
  const lig = pct(args[2]);
  if (!Number.isFinite(h) || !Number.isFinite(sat) || !Number.isFinite(lig)) return null;
  const [r, g, b] = hslToRgb(((h % 360) + 360) % 360, clamp(sat, 0, 1), clamp(lig, 0, 1));
  return { r, g, b, a };
}

export interface Declaration {
  /** Property name, lower case. */
  prop: string;
  value: string;
  important: boolean;
}

function stripComments(s: string): string {
  let out = '';
  let last = 0;
  for (let i = s.indexOf('/*'); i !== -1; i = s.indexOf('/*', last)) {
    const end = s.indexOf('*/', i + 2);
    out += s.slice(last, i) + ' ';
    if (end === -1) return out;
    last = end + 2;
  }
  return out + s.slice(last);
}

/** Parses a declaration list such as a `style` attribute: "stroke: red; opacity: .5 !important". */
export function parseDeclarations(text: string): Declaration[] {
  const out: Declaration[] = [];
  for (const part of stripComments(text).split(';')) {
    const k = part.indexOf(':');
    if (k === -1) continue;
    const prop = part.slice(0, k).trim().toLowerCase();
    let value = part.slice(k + 1).trim();
    let important = false;
    const bang = /!\s*important\s*$/i.exec(value);
    if (bang) {
      important = true;
      value = value.slice(0, bang.index).trim();
    }
    if (prop && value) out.push({ prop, value, important });
  }
  return out;
}

/** A compound selector: optional type, optional id, any number of classes. */
export interface Selector {
  type: string | null;
  id: string | null;
  classes: string[];
  /** CSS specificity packed as id·10000 + class·100 + type. */
  specificity: number;
}

export interface StyleRule {
  selectors: Selector[];
  decls: Declaration[];
  /** Position in the sheet; later rules win ties. */
  order: number;
}

export interface StyleSheet {
  rules: StyleRule[];
  warnings: string[];
}

const IDENT = '-?[_a-zA-Z\\u00a0-\\uffff][-_a-zA-Z0-9\\u00a0-\\uffff]*';
const COMPOUND = new RegExp(`^(\\*|${IDENT})?((?:[.#]${IDENT})*)$`);
const PART = new RegExp(`[.#]${IDENT}`, 'g');

/** Parses one compound selector, or null when it uses anything beyond type/.class/#id. */
export function parseSelector(text: string): Selector | null {
  const s = text.trim();
  if (!s) return null;
  const m = COMPOUND.exec(s);
  if (!m) return null;
  const type = m[1] && m[1] !== '*' ? m[1].toLowerCase() : null;
  let id: string | null = null;
  const classes: string[] = [];
  for (const p of m[2].match(PART) ?? []) {
    if (p[0] === '#') {
      if (id !== null && id !== p.slice(1)) return null; // two different ids never match; treat as unsupported
      id = p.slice(1);
    } else classes.push(p.slice(1));
  }
  const specificity = (id ? 10000 : 0) + classes.length * 100 + (type ? 1 : 0);
  return { type, id, classes, specificity };
}

/** Whether a selector matches an element with this local name, id and class list. */
export function selectorMatches(sel: Selector, name: string, id: string | null, classes: readonly string[]): boolean {
  if (sel.type !== null && sel.type !== name.toLowerCase()) return false;
  if (sel.id !== null && sel.id !== id) return false;
  for (const c of sel.classes) if (!classes.includes(c)) return false;
  return true;
}

/** Reads a `<style>` sheet. Unsupported rules and at-rules are skipped with one warning each kind. */
export function parseStyleSheet(text: string): StyleSheet {
  const s = stripComments(text);
  const rules: StyleRule[] = [];
  let skippedSelectors = 0;
  let skippedAt = 0;
  let i = 0;
  const n = s.length;
  while (i < n) {
    const open = s.indexOf('{', i);
    if (open === -1) break;
    const prelude = s.slice(i, open).trim();
    // Find the matching '}' (at-rules like @media nest blocks).
    let depth = 1;
    let j = open + 1;
    while (j < n && depth > 0) {
      const c = s.charCodeAt(j);
      if (c === 0x7b) depth++;
      else if (c === 0x7d) depth--;
      j++;
    }
    const body = s.slice(open + 1, depth === 0 ? j - 1 : j);
    i = j;
    // Leading at-statements without a block (e.g. "@import url(x);") precede the prelude; drop them.
    const lastSemi = prelude.lastIndexOf(';');
    const sel = lastSemi === -1 ? prelude : prelude.slice(lastSemi + 1).trim();
    if (sel.startsWith('@')) {
      skippedAt++;
      continue;
    }
    const selectors: Selector[] = [];
    for (const part of sel.split(',')) {
      const p = parseSelector(part);
      if (p) selectors.push(p);
      else skippedSelectors++;
    }
    if (selectors.length) rules.push({ selectors, decls: parseDeclarations(body), order: rules.length });
  }
  const warnings: string[] = [];
  if (skippedSelectors) {
    warnings.push(`style sheet: ignored ${skippedSelectors} selector(s) beyond type, .class and #id`);
  }
  if (skippedAt) warnings.push(`style sheet: ignored ${skippedAt} at-rule(s)`);
  return { rules, warnings };
}
