// SVG crease patterns → line-soup FOLD, with the Origami Simulator's conventions: the stroke colour gives the
// assignment (black border, red mountain, blue valley, green cut, yellow facet, magenta undriven), and
// opacity × stroke-opacity × 180° gives the fold angle. Faces are not built here (that is the cleaning stage).
//
// Frames: SVG's y axis points down. We emit (x, −y) so the FOLD frame is right-handed with +z toward the
// person looking at the drawing, and a valley (positive angle) folds toward that person.

import { parseColor, parseDeclarations, parseStyleSheet, selectorMatches } from './css.ts';
import type { Declaration, Rgba, Selector, StyleRule } from './css.ts';
import { flattenPath, parsePathData, pathExtentPoints } from './svgPath.ts';
import type { FlattenBudget, ParsedPath } from './svgPath.ts';
import { IDENTITY, isSingular, maxScale, multiply, parseTransform } from './svgTransform.ts';
import type { Mat2D } from './svgTransform.ts';
import { FoldError } from './types.ts';
import type { Assignment, FoldFile, ImportResult } from './types.ts';
import { localName, parseXml, textOf } from './xml.ts';
import { isSpaceCode, scanNumber } from './number.ts';
import type { XmlElement } from './xml.ts';

export interface SvgImportOptions {
  /** File name for messages. */
  source?: string;
  /**
   * Largest allowed distance between a curve and its polyline, as a fraction of the drawing's size
   * (the diagonal of the bounding box of all shapes). Default 1e-3.
   */
  curveTolerance?: number;
}

export const DEFAULT_CURVE_TOLERANCE = 1e-3;

/** The six crease colours, in RGB 0..255. */
const CREASE_COLORS: readonly { rgb: [number, number, number]; assignment: Assignment }[] = [
  { rgb: [0, 0, 0], assignment: 'B' },
  { rgb: [255, 0, 0], assignment: 'M' },
  { rgb: [0, 0, 255], assignment: 'V' },
  { rgb: [0, 255, 0], assignment: 'C' },
  { rgb: [255, 255, 0], assignment: 'F' },
  { rgb: [255, 0, 255], assignment: 'U' },
];

/**
 * Accept a colour within this RGB distance (0..255 channels) of one of the six. Any two of them are ≥ 255 apart,
 * so this is well under half the spacing and a match is never ambiguous. It admits near-blacks such as
 * Illustrator's #231F20 (56 away) and small drifts, but not other hues: CSS "green" (#008000, 127 from #0f0)
 * or "navy" are reported as unknown rather than guessed.
 */
export const MAX_COLOR_DISTANCE = 100;

/** Nearest crease colour within MAX_COLOR_DISTANCE, or null. */
export function classifyColor(c: Rgba): Assignment | null {
  let best: Assignment | null = null;
  let bestD = MAX_COLOR_DISTANCE;
  for (const k of CREASE_COLORS) {
    const d = Math.hypot(c.r - k.rgb[0], c.g - k.rgb[1], c.b - k.rgb[2]);
    if (d < bestD) {
      bestD = d;
      best = k.assignment;
    }
  }
  return best;
}

/** Fold angle in degrees from assignment and effective opacity (FOLD: valley positive, mountain negative). */
export function foldAngleFor(a: Assignment, opacity: number): number | null {
  if (a === 'M') return -180 * opacity;
  if (a === 'V') return 180 * opacity;
  if (a === 'U') return null;
  return 0;
}

const SHAPES = new Set(['line', 'polyline', 'polygon', 'rect', 'circle', 'ellipse', 'path']);
const GROUPS = new Set(['g', 'a', 'switch', 'svg']);
// Resources and metadata: not drawn where they stand, skipped without a word.
const SILENT = new Set([
  'title', 'desc', 'metadata', 'style', 'script', 'linearGradient', 'radialGradient', 'filter', 'clipPath',
  'mask', 'pattern', 'marker', 'font', 'font-face', 'cursor', 'view', 'animate', 'set', 'animateTransform',
  'animateMotion', 'meshgradient', 'solidcolor', 'hatch',
]);
// Not drawn by us; mentioned in one warning (defs/symbol only when they hold shapes).
const REFERENCED = new Set(['defs', 'symbol']);

const PROPS = ['stroke', 'stroke-opacity', 'opacity', 'display', 'visibility', 'color'] as const;
type Prop = (typeof PROPS)[number];
const PROP_SET = new Set<string>(PROPS);

interface Ctx {
  ctm: Mat2D;
  stroke: string | null;
  strokeOpacity: number;
  color: string | null;
  visibility: string;
  /** Product of the `opacity` of this element's ancestors. */
  opacity: number;
}

interface Shape {
  path: ParsedPath;
  ctm: Mat2D;
  assignment: Assignment;
  angle: number | null;
}

/** Numbers of a `points` list, or of `viewBox`. */
function numberList(s: string): number[] {
  const out: number[] = [];
  let i = 0;
  const n = s.length;
  for (;;) {
    while (i < n && (isSpaceCode(s.charCodeAt(i)) || s[i] === ',')) i++;
    if (i >= n) break;
    const end = scanNumber(s, i);
    if (end < 0) return [NaN];
    out.push(parseFloat(s.slice(i, end)));
    i = end;
  }
  return out;
}

const UNIT_PX: Record<string, number> = { '': 1, px: 1, in: 96, cm: 96 / 2.54, mm: 96 / 25.4, pt: 4 / 3, pc: 16, q: 96 / 101.6 };

/** A length in user units, or NaN when malformed or relative (%, em, ex). Scanned by hand: linear. */
function parseLength(v: string | undefined, dflt: number): number {
  if (v === undefined) return dflt;
  const s = v.trim();
  const end = scanNumber(s, 0);
  if (end < 0) return NaN;
  // Units are at most two letters; anything longer is not one.
  const unit = s.slice(end).trimStart();
  const u = unit.length <= 2 ? unit.toLowerCase() : '?';
  return Object.hasOwn(UNIT_PX, u) ? parseFloat(s.slice(0, end)) * UNIT_PX[u] : NaN;
}

function parseOpacity(v: string): number {
  const s = v.trim();
  const pct = s.endsWith('%');
  const x = Number(pct ? s.slice(0, -1) : s);
  if (!s || !Number.isFinite(x)) return NaN;
  const a = pct ? x / 100 : x;
  return a < 0 ? 0 : a > 1 ? 1 : a;
}

/** Viewport transform of a nested <svg> (x, y, width, height, viewBox, preserveAspectRatio). */
function nestedSvgTransform(el: XmlElement): Mat2D {
  const x = parseLength(el.attrs.x, 0) || 0;
  const y = parseLength(el.attrs.y, 0) || 0;
  let m: Mat2D = [1, 0, 0, 1, x, y];
  const vb = el.attrs.viewBox !== undefined ? numberList(el.attrs.viewBox) : null;
  const w = parseLength(el.attrs.width, NaN);
  const h = parseLength(el.attrs.height, NaN);
  if (vb && vb.length === 4 && vb[2] > 0 && vb[3] > 0 && w > 0 && h > 0) {
    const par = (el.attrs.preserveAspectRatio ?? 'xMidYMid meet').trim().split(/\s+/);
    let sx = w / vb[2];
    let sy = h / vb[3];
    let tx = 0;
    let ty = 0;
    if (par[0] !== 'none') {
      const s = par[1] === 'slice' ? Math.max(sx, sy) : Math.min(sx, sy);
      sx = sy = s;
      const al = par[0] ?? 'xMidYMid';
      const fx = al.includes('xMid') ? 0.5 : al.includes('xMax') ? 1 : 0;
      const fy = al.includes('YMid') ? 0.5 : al.includes('YMax') ? 1 : 0;
      tx = fx * (w - vb[2] * s);
      ty = fy * (h - vb[3] * s);
    }
    m = multiply(m, [sx, 0, 0, sy, tx - vb[0] * sx, ty - vb[1] * sy]);
  }
  return m;
}

/** A declaration of one of PROPS with the cascade position of the rule it came from. */
interface SheetDecl extends Declaration {
  spec: number;
  order: number;
}

/**
 * Style rules for the cascade, built so that matching costs O(distinct selectors that could match), never
 * O(rules): rules with the same selector (50,000 `*{}`, say) are merged into one entry that keeps only the last
 * declaration of each property we read (normal and !important apart), entries without any are dropped, and the
 * entries are indexed by the most specific part of the selector. Results are memoised per (name, id, classes).
 */
class RuleIndex {
  private byKey = new Map<string, { sel: Selector; decls: SheetDecl[] }[]>();
  private memo = new Map<string, Declaration[][]>();
  constructor(rules: StyleRule[]) {
    const bySelector = new Map<string, { sel: Selector; last: Map<string, SheetDecl> }>();
    for (const rule of rules) {
      for (const sel of rule.selectors) {
        // Class order does not matter, repeats do (.a.a outranks .a).
        const canon = `${sel.type ?? '*'}#${sel.id ?? ''}.${sel.classes.slice().sort().join('.')}`;
        let entry = bySelector.get(canon);
        for (const d of rule.decls) {
          if (!PROP_SET.has(d.prop)) continue;
          if (!entry) bySelector.set(canon, (entry = { sel, last: new Map() }));
          // Later rules win among equal selectors: a Map keeps the first insertion's position, so re-insert.
          const k = (d.important ? '!' : '') + d.prop;
          entry.last.delete(k);
          entry.last.set(k, { ...d, spec: sel.specificity, order: rule.order });
        }
      }
    }
    for (const { sel, last } of bySelector.values()) {
      const key = sel.id !== null ? '#' + sel.id : sel.classes.length ? '.' + sel.classes[0] : (sel.type ?? '*');
      let list = this.byKey.get(key);
      if (!list) this.byKey.set(key, (list = []));
      list.push({ sel, decls: [...last.values()] });
    }
  }
  get empty(): boolean {
    return this.byKey.size === 0;
  }
  /** Declarations of matching rules, in increasing cascade priority (specificity, then source order). */
  match(name: string, id: string | null, classes: string[]): Declaration[][] {
    const sig = `${name}\0${id ?? ''}\0${classes.join(' ')}`;
    const known = this.memo.get(sig);
    if (known) return known;
    const hits: SheetDecl[] = [];
    const keys = ['*', name.toLowerCase()];
    if (id !== null) keys.push('#' + id);
    for (const c of classes) keys.push('.' + c);
    const seen = new Set<string>();
    for (const key of keys) {
      if (seen.has(key)) continue;
      seen.add(key);
      for (const { sel, decls } of this.byKey.get(key) ?? []) {
        if (!selectorMatches(sel, name, id, classes)) continue;
        for (const d of decls) hits.push(d);
      }
    }
    hits.sort((a, b) => a.spec - b.spec || a.order - b.order);
    const out = [hits];
    this.memo.set(sig, out);
    return out;
  }
}

/** Counts by key, for one summarising warning. */
class Tally {
  private m = new Map<string, number>();
  total = 0;
  add(key: string): void {
    this.m.set(key, (this.m.get(key) ?? 0) + 1);
    this.total++;
  }
  describe(limit = 12): string {
    const e = [...this.m].sort((a, b) => b[1] - a[1]);
    const s = e.slice(0, limit).map(([k, n]) => `${k} ×${n}`).join(', ');
    return e.length > limit ? `${s}, and ${e.length - limit} more` : s;
  }
}

/** Imports an SVG crease pattern as a line-soup FOLD (2D vertices, edges, assignments, angles; no faces). */
export function svgToFold(text: string, opts: SvgImportOptions = {}): ImportResult<FoldFile> {
  const source = opts.source ?? 'SVG';
  const relTol = opts.curveTolerance ?? DEFAULT_CURVE_TOLERANCE;
  if (!(relTol > 0) || !Number.isFinite(relTol)) {
    throw new FoldError(`${source} curveTolerance`, `must be a positive number, got ${relTol}`);
  }
  const doc = parseXml(text, { source });
  const warnings = [...doc.warnings];
  const root = doc.root;
  if (localName(root.name) !== 'svg') {
    throw new FoldError(`${source} line ${root.line}`, `root element is <${root.name}>, expected <svg>`);
  }
  const elWhere = (el: XmlElement): string => `${source} <${el.name}> at line ${el.line}`;
  const problems: string[] = [];
  const problem = (msg: string): void => {
    problems.push(msg);
  };

  // Style sheets may sit anywhere (usually in <defs>); gather them first.
  const sheetRules: StyleRule[] = [];
  {
    const stack: XmlElement[] = [root];
    while (stack.length) {
      const el = stack.pop()!;
      if (localName(el.name) === 'style' && (!el.attrs.type || /css/i.test(el.attrs.type))) {
        const sheet = parseStyleSheet(textOf(el));
        for (const r of sheet.rules) sheetRules.push({ ...r, order: sheetRules.length });
        for (const w of sheet.warnings) warnings.push(`${elWhere(el)}: ${w}`);
      }
      for (let k = el.children.length - 1; k >= 0; k--) {
        const c = el.children[k];
        if (typeof c !== 'string') stack.push(c);
      }
    }
  }
  const rules = new RuleIndex(sheetRules);

  const unknownColors = new Tally();
  const unsupported = new Tally();
  let noStroke = 0;
  let hidden = 0;
  let referencedShapes = 0;
  let useCount = 0;
  const shapes: Shape[] = [];

  /** Cascaded values of the properties we read: attributes < sheet < inline style, !important on top. */
  const cascade = (el: XmlElement, name: string): Partial<Record<Prop, string>> => {
    const v: Partial<Record<Prop, string>> = {};
    for (const p of PROPS) if (el.attrs[p] !== undefined) v[p] = el.attrs[p];
    const inline = el.attrs.style !== undefined ? parseDeclarations(el.attrs.style) : [];
    const sheet = rules.empty
      ? []
      : rules.match(name, el.attrs.id ?? null, (el.attrs.class ?? '').split(/\s+/).filter(Boolean));
    const apply = (decls: Declaration[], important: boolean): void => {
      for (const d of decls) if (d.important === important && PROP_SET.has(d.prop)) v[d.prop as Prop] = d.value;
    };
    for (const d of sheet) apply(d, false);
    apply(inline, false);
    for (const d of sheet) apply(d, true);
    apply(inline, true);
    return v;
  };

  const countShapesBelow = (el: XmlElement): number => {
    let k = 0;
    const st: XmlElement[] = [el];
    while (st.length) {
      const e = st.pop()!;
      if (SHAPES.has(localName(e.name))) k++;
      for (const c of e.children) if (typeof c !== 'string') st.push(c);
    }
    return k;
  };

  const rootCtx: Ctx = { ctm: [...IDENTITY] as Mat2D, stroke: null, strokeOpacity: 1, color: null, visibility: 'visible', opacity: 1 };
  const stack: { el: XmlElement; ctx: Ctx }[] = [{ el: root, ctx: rootCtx }];
  while (stack.length) {
    const { el, ctx } = stack.pop()!;
    const colon = el.name.indexOf(':');
    if (colon !== -1 && el.name.slice(0, colon) !== 'svg') continue; // foreign namespace (inkscape:, sodipodi:, rdf:)
    const name = localName(el.name);
    if (SILENT.has(name)) continue;
    if (REFERENCED.has(name)) {
      referencedShapes += countShapesBelow(el);
      continue;
    }
    if (name === 'use') {
      useCount++;
      continue;
    }
    const isShape = SHAPES.has(name);
    if (!isShape && !GROUPS.has(name)) {
      unsupported.add(`<${name}>`);
      continue;
    }
    const v = cascade(el, name);
    if (v.display?.trim() === 'none') {
      hidden += isShape ? 1 : countShapesBelow(el);
      continue;
    }
    // Computed values for this element (inherited ones fall back to the parent's).
    let ctm = ctx.ctm;
    if (name === 'svg' && el !== root) ctm = multiply(ctm, nestedSvgTransform(el));
    if (el.attrs.transform !== undefined) {
      try {
        ctm = multiply(ctm, parseTransform(el.attrs.transform, `${elWhere(el)} transform`));
      } catch (e) {
        if (!(e instanceof FoldError)) throw e;
        problem(`${e.message}; element skipped`);
        continue;
      }
    }
    // A singular transform (scale(0), matrix(0 0 0 0 0 0)) squashes the content onto a line or a point, where it
    // draws nothing: say so rather than let its creases vanish.
    if (ctm !== ctx.ctm && isSingular(ctm)) {
      const shapesHere = isShape ? 1 : countShapesBelow(el);
      const what = el.attrs.transform !== undefined ? `transform "${clip(el.attrs.transform)}"` : 'its viewport';
      problem(`${elWhere(el)}: ${what} is singular (collapses to a line or point): ${shapesHere} shape(s) not drawn`);
      continue;
    }
    const inh = (p: 'stroke' | 'color' | 'visibility', parent: string | null): string | null => {
      const x = v[p]?.trim();
      return x === undefined || x === '' || x === 'inherit' ? parent : x;
    };
    let strokeOpacity = ctx.strokeOpacity;
    if (v['stroke-opacity'] !== undefined && v['stroke-opacity'].trim() !== 'inherit') {
      const so = parseOpacity(v['stroke-opacity']);
      if (Number.isNaN(so)) problem(`${elWhere(el)}: stroke-opacity "${v['stroke-opacity']}" is not a number; ignored`);
      else strokeOpacity = so;
    }
    let opacity = ctx.opacity;
    if (v.opacity !== undefined && v.opacity.trim() !== 'inherit') {
      const o = parseOpacity(v.opacity);
      if (Number.isNaN(o)) problem(`${elWhere(el)}: opacity "${v.opacity}" is not a number; ignored`);
      else opacity *= o;
    }
    const here: Ctx = {
      ctm,
      stroke: inh('stroke', ctx.stroke),
      strokeOpacity,
      color: inh('color', ctx.color),
      visibility: inh('visibility', ctx.visibility) ?? 'visible',
      opacity,
    };
    if (!isShape) {
      for (let k = el.children.length - 1; k >= 0; k--) {
        const c = el.children[k];
        if (typeof c !== 'string') stack.push({ el: c, ctx: here });
      }
      continue;
    }
    if (here.visibility === 'hidden' || here.visibility === 'collapse') {
      hidden++;
      continue;
    }
    // Stroke colour → assignment.
    let strokeVal = here.stroke;
    if (strokeVal !== null && strokeVal.toLowerCase() === 'currentcolor') strokeVal = here.color;
    const col = strokeVal === null ? 'none' : parseColor(strokeVal);
    if (col === 'none' || col === 'currentColor') {
      noStroke++;
      continue;
    }
    if (col === null) {
      unknownColors.add(JSON.stringify(strokeVal));
      continue;
    }
    const assignment = classifyColor(col);
    if (!assignment) {
      unknownColors.add(strokeVal!.trim());
      continue;
    }
    const path = shapePath(el, name, elWhere(el), problem);
    if (!path) continue;
    const angle = foldAngleFor(assignment, here.opacity * here.strokeOpacity * col.a);
    shapes.push({ path, ctm: here.ctm, assignment, angle });
  }

  // Tolerance relative to the drawing: bounding box of every (transformed) end and control point.
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  let curved = 0;
  for (const s of shapes) {
    const m = s.ctm;
    if (s.path.curved) curved++;
    pathExtentPoints(s.path, (x, y) => {
      const X = m[0] * x + m[2] * y + m[4];
      const Y = m[1] * x + m[3] * y + m[5];
      if (X < minX) minX = X;
      if (X > maxX) maxX = X;
      if (Y < minY) minY = Y;
      if (Y > maxY) maxY = Y;
    });
  }
  const diag = shapes.length ? Math.hypot(maxX - minX, maxY - minY) : 0;
  const tol = relTol * (diag > 0 && Number.isFinite(diag) ? diag : 1);

  const coords: number[][] = [];
  const edges: [number, number][] = [];
  const assignments: Assignment[] = [];
  const angles: (number | null)[] = [];
  const budget: FlattenBudget = { pointsLeft: 5_000_000, capped: false };
  let nonFinite = 0;
  for (const s of shapes) {
    const m = s.ctm;
    // Flatten in local units with the tolerance shrunk by the transform's largest stretch.
    const scale = maxScale(m);
    const polys = flattenPath(s.path, scale > 0 ? tol / scale : tol, budget);
    for (const poly of polys) {
      const p = poly.pts;
      const first = coords.length;
      let lastX = NaN;
      let lastY = NaN;
      for (let k = 0; k + 1 < p.length; k += 2) {
        const X = m[0] * p[k] + m[2] * p[k + 1] + m[4];
        // y flip: SVG's y points down, FOLD's up (see the header comment).
        const Y = -(m[1] * p[k] + m[3] * p[k + 1] + m[5]) + 0;
        if (!Number.isFinite(X) || !Number.isFinite(Y)) {
          nonFinite++;
          continue;
        }
        if (X === lastX && Y === lastY) continue;
        if (coords.length > first) {
          edges.push([coords.length - 1, coords.length]);
          assignments.push(s.assignment);
          angles.push(s.angle);
        }
        coords.push([X, Y]);
        lastX = X;
        lastY = Y;
      }
      let count = coords.length - first;
      if (poly.closed && count >= 2) {
        const a = coords[first];
        const b = coords[coords.length - 1];
        if (count >= 3 && a[0] === b[0] && a[1] === b[1]) {
          // The last point repeats the first: reuse the first vertex for the closing edge.
          coords.pop();
          edges[edges.length - 1][1] = first;
          count--;
        } else if (count >= 3) {
          edges.push([coords.length - 1, first]);
          assignments.push(s.assignment);
          angles.push(s.angle);
        }
      }
      if (count === 1) coords.pop(); // a lone point draws nothing
    }
  }

  if (unknownColors.total) {
    warnings.push(
      `${source}: skipped ${unknownColors.total} element(s) whose stroke is not a crease colour: ${unknownColors.describe()} ` +
        '(known: black border, red mountain, blue valley, green cut, yellow facet, magenta undriven)',
    );
  }
  if (noStroke) warnings.push(`${source}: skipped ${noStroke} element(s) without a stroke`);
  if (hidden) warnings.push(`${source}: skipped ${hidden} hidden element(s) (display:none or visibility:hidden)`);
  if (useCount || referencedShapes) {
    warnings.push(
      `${source}: ignored ${useCount} <use> element(s) and ${referencedShapes} shape(s) inside <defs>/<symbol> ` +
        '(referenced content is not imported)',
    );
  }
  if (unsupported.total) warnings.push(`${source}: ignored unsupported elements: ${unsupported.describe()}`);
  if (curved) {
    warnings.push(
      `${source}: flattened curves in ${curved} element(s) to polylines within ${+tol.toPrecision(3)} user units` +
        (budget.capped ? ' (some very large curves were sampled more coarsely)' : ''),
    );
  }
  if (nonFinite) warnings.push(`${source}: dropped ${nonFinite} point(s) with non-finite coordinates`);
  if (problems.length) {
    const shown = problems.slice(0, 10);
    if (problems.length > 10) shown.push(`… and ${problems.length - 10} more problem(s)`);
    for (const p of shown) warnings.push(p);
  }
  if (!edges.length) {
    const why = unknownColors.total ? ` (${unknownColors.total} element(s) had other stroke colours)` : '';
    throw new FoldError(source, `no crease lines found${why}; strokes must be black, red, blue, green, yellow or magenta`);
  }

  const fold: FoldFile = {
    file_spec: 1.2,
    file_creator: 'Origami XR SVG import',
    file_classes: ['singleModel'],
    frame_classes: ['creasePattern'],
    frame_attributes: ['2D'],
    vertices_coords: coords,
    edges_vertices: edges,
    edges_assignment: assignments,
    edges_foldAngle: angles,
  };
  return { fold, warnings };
}

function clip(s: string): string {
  return s.length > 60 ? s.slice(0, 60) + '…' : s;
}

function fmt(n: number): string {
  return String(n);
}

/** Path data for a basic shape (or the parsed `d` of a path); null (with a problem noted) when it draws nothing. */
function shapePath(el: XmlElement, name: string, where: string, problem: (m: string) => void): ParsedPath | null {
  const a = el.attrs;
  const len = (k: string, dflt = 0): number => parseLength(a[k], dflt);
  const bad = (what: string): null => {
    problem(`${where}: ${what}; element skipped`);
    return null;
  };
  let d: string;
  switch (name) {
    case 'path': {
      if (a.d === undefined || !a.d.trim()) return null;
      const p = parsePathData(a.d, `${where} d`);
      if (p.error) problem(`${p.error.message}; kept the path up to there`);
      return p.ops.length ? p : null;
    }
    case 'line': {
      const v = [len('x1'), len('y1'), len('x2'), len('y2')];
      if (!v.every(Number.isFinite)) return bad('x1, y1, x2, y2 must be numbers in absolute units');
      return { ops: [0, 1], args: v, curved: false, error: null };
    }
    case 'polyline':
    case 'polygon': {
      const v = numberList(a.points ?? '');
      if (v.some((x) => !Number.isFinite(x))) return bad('points must be a list of numbers');
      if (v.length % 2) problem(`${where}: points has an odd count of numbers; the last one is ignored`);
      const k = v.length >> 1;
      if (k < 2) return null;
      const ops = [0];
      for (let j = 1; j < k; j++) ops.push(1);
      if (name === 'polygon') ops.push(5);
      return { ops, args: v.slice(0, 2 * k), curved: false, error: null };
    }
    case 'rect': {
      const [x, y, w, h] = [len('x'), len('y'), len('width', NaN), len('height', NaN)];
      if (![x, y, w, h].every(Number.isFinite) || w < 0 || h < 0) {
        return bad('x, y, width, height must be non-negative numbers in absolute units');
      }
      if (w === 0 || h === 0) return null;
      let rx = len('rx', NaN);
      let ry = len('ry', NaN);
      if (Number.isNaN(rx)) rx = ry;
      if (Number.isNaN(ry)) ry = rx;
      if (!(rx > 0) || !(ry > 0)) {
        return { ops: [0, 1, 1, 1, 5], args: [x, y, x + w, y, x + w, y + h, x, y + h], curved: false, error: null };
      }
      rx = Math.min(rx, w / 2);
      ry = Math.min(ry, h / 2);
      const A = (ex: number, ey: number): string => `A${fmt(rx)} ${fmt(ry)} 0 0 1 ${fmt(ex)} ${fmt(ey)}`;
      d =
        `M${fmt(x + rx)} ${fmt(y)}H${fmt(x + w - rx)}${A(x + w, y + ry)}V${fmt(y + h - ry)}${A(x + w - rx, y + h)}` +
        `H${fmt(x + rx)}${A(x, y + h - ry)}V${fmt(y + ry)}${A(x + rx, y)}Z`;
      break;
    }
    default: {
      // circle, ellipse: two half arcs.
      const cx = len('cx');
      const cy = len('cy');
      const rx = name === 'circle' ? len('r') : len('rx', NaN);
      const ry = name === 'circle' ? rx : len('ry', NaN);
      const rrx = Number.isNaN(rx) ? ry : rx;
      const rry = Number.isNaN(ry) ? rx : ry;
      if (![cx, cy, rrx, rry].every(Number.isFinite)) return bad('centre and radii must be numbers in absolute units');
      if (!(rrx > 0) || !(rry > 0)) return null;
      d = `M${fmt(cx + rrx)} ${fmt(cy)}A${fmt(rrx)} ${fmt(rry)} 0 0 1 ${fmt(cx - rrx)} ${fmt(cy)}A${fmt(rrx)} ${fmt(rry)} 0 0 1 ${fmt(cx + rrx)} ${fmt(cy)}Z`;
    }
  }
  const p = parsePathData(d, where);
  return p.ops.length ? p : null;
}
