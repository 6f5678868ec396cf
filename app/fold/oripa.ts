// ORIPA / Orihime / Oriedita crease patterns → line-soup FOLD.
//   .cp:  one segment a line, "type x1 y1 x2 y2".
//   .opx: ORIPA's oripa.DataSet written by java.beans.XMLEncoder; each crease an oripa.OriLineProxy object with
//         int/double properties type, x0, y0, x1, y1. XMLEncoder omits properties equal to their default, so a
//         missing property means 0 (a type-0 line may have no properties at all).
// Type codes: 1 paper edge (B), 2 mountain (M, −180°), 3 valley (V, +180°), 0 auxiliary (skipped and counted).
// Oriedita's .cp also writes 4..11 for its auxiliary line colours; those are skipped the same way.
//
// Frames: both editors draw in a Java AWT window, where y points down, and store those coordinates. We emit
// (x, −y), as for SVG, so the pattern reads the way it did on the editor's screen with +z toward the viewer.

import { FoldError } from './types.ts';
import type { Assignment, FoldFile, ImportResult } from './types.ts';
import { parseXml, textOf } from './xml.ts';
import { isInteger, isNumber } from './number.ts';
import type { XmlElement } from './xml.ts';

export interface OripaImportOptions {
  source?: string;
}

const ASSIGN: Record<number, Assignment> = { 1: 'B', 2: 'M', 3: 'V' };
const ANGLE: Record<number, number> = { 1: 0, 2: -180, 3: 180 };
const AUX_MAX = 11;

/** Java's Double.toString and printf forms: "-0.0", "9.094947017729283E-15", "200", ".5". No hex, no "Infinity". */
const isJavaNumber = isNumber;


/** Accumulates segments into a line-soup FOLD, sharing exactly equal endpoints. */
class SoupBuilder {
  readonly coords: number[][] = [];
  readonly edges: [number, number][] = [];
  readonly assignment: Assignment[] = [];
  readonly angle: number[] = [];
  private index = new Map<string, number>();
  aux = 0;
  degenerate = 0;

  private vertex(x: number, y: number): number {
    // y flip (see the header comment); "+ 0" turns −0 into 0 so equal points share one key.
    const X = x + 0;
    const Y = -y + 0;
    const key = `${X},${Y}`;
    let k = this.index.get(key);
    if (k === undefined) {
      k = this.coords.length;
      this.coords.push([X, Y]);
      this.index.set(key, k);
    }
    return k;
  }

  add(type: number, x0: number, y0: number, x1: number, y1: number): void {
    const a = ASSIGN[type];
    if (!a) {
      this.aux++;
      return;
    }
    if (x0 === x1 && y0 === y1) {
      this.degenerate++;
      return;
    }
    this.edges.push([this.vertex(x0, y0), this.vertex(x1, y1)]);
    this.assignment.push(a);
    this.angle.push(ANGLE[type]);
  }

  finish(source: string, creator: string): ImportResult<FoldFile> {
    const warnings: string[] = [];
    if (this.aux) warnings.push(`${source}: skipped ${this.aux} auxiliary line(s) (type 0 or 4–11)`);
    if (this.degenerate) warnings.push(`${source}: skipped ${this.degenerate} zero-length segment(s)`);
    if (!this.edges.length) {
      throw new FoldError(source, 'no creases or paper edges found (types 1, 2, 3)');
    }
    const fold: FoldFile = {
      file_spec: 1.2,
      file_creator: creator,
      file_classes: ['singleModel'],
      frame_classes: ['creasePattern'],
      frame_attributes: ['2D'],
      vertices_coords: this.coords,
      edges_vertices: this.edges,
      edges_assignment: this.assignment,
      edges_foldAngle: this.angle,
    };
    return { fold, warnings };
  }
}

/** Imports an ORIPA/Orihime/Oriedita `.cp` file. Any malformed line is a FoldError naming its line number. */
export function cpToFold(text: string, opts: OripaImportOptions = {}): ImportResult<FoldFile> {
  const source = opts.source ?? 'CP';
  const out = new SoupBuilder();
  const lines = text.split(/\r\n|\r|\n/);
  for (let ln = 0; ln < lines.length; ln++) {
    let line = lines[ln];
    if (ln === 0 && line.charCodeAt(0) === 0xfeff) line = line.slice(1);
    line = line.trim();
    if (!line) continue;
    const where = `${source} line ${ln + 1}`;
    const tok = line.split(/\s+/);
    if (tok.length !== 5) {
      throw new FoldError(where, `expected "type x1 y1 x2 y2" (5 numbers), found ${tok.length} field(s): "${clip(line)}"`);
    }
    if (!isInteger(tok[0]) || Number(tok[0]) > AUX_MAX) {
      throw new FoldError(where, `line type must be 0, 1 (edge), 2 (mountain), 3 (valley) or 4–11 (auxiliary), not "${clip(tok[0])}"`);
    }
    const v = [0, 0, 0, 0];
    for (let k = 0; k < 4; k++) {
      const t = tok[k + 1];
      const x = isJavaNumber(t) ? Number(t) : NaN;
      if (!Number.isFinite(x)) {
        throw new FoldError(where, `${['x1', 'y1', 'x2', 'y2'][k]} is not a finite number: "${clip(t)}"`);
      }
      v[k] = x;
    }
    out.add(Number(tok[0]), v[0], v[1], v[2], v[3]);
  }
  return out.finish(source, 'Origami XR .cp import');
}

function clip(s: string): string {
  return s.length > 60 ? s.slice(0, 60) + '…' : s;
}

const NUMERIC_TAGS = new Set(['int', 'double', 'float', 'long', 'short', 'byte']);
const PROPS = ['type', 'x0', 'y0', 'x1', 'y1'] as const;

/** Imports an ORIPA `.opx` file (XMLEncoder XML). Finds every oripa.OriLineProxy object, whatever wraps it. */
export function opxToFold(text: string, opts: OripaImportOptions = {}): ImportResult<FoldFile> {
  const source = opts.source ?? 'OPX';
  const doc = parseXml(text, { source });
  if (doc.root.name !== 'java') {
    throw new FoldError(`${source} line ${doc.root.line}`, `root element is <${doc.root.name}>, expected <java> (XMLEncoder)`);
  }
  const out = new SoupBuilder();
  let found = 0;
  // Iterative walk in document order; the two XMLEncoder dialects differ only in what wraps the lines.
  const stack: XmlElement[] = [doc.root];
  while (stack.length) {
    const el = stack.pop()!;
    if (el.name === 'object' && el.attrs.class === 'oripa.OriLineProxy') {
      const where = `${source} OriLineProxy[${found}] (line ${el.line})`;
      found++;
      const v: Record<(typeof PROPS)[number], number> = { type: 0, x0: 0, y0: 0, x1: 0, y1: 0 };
      for (const c of el.children) {
        if (typeof c === 'string') continue;
        const prop = c.attrs.property;
        if (c.name !== 'void' || !(PROPS as readonly string[]).includes(prop)) continue;
        const valEl = c.children.find((k): k is XmlElement => typeof k !== 'string');
        if (!valEl || !NUMERIC_TAGS.has(valEl.name)) {
          throw new FoldError(`${where} ${prop}`, 'expected an <int> or <double> value');
        }
        const t = textOf(valEl).trim();
        const x = isJavaNumber(t) ? Number(t) : NaN;
        if (!Number.isFinite(x)) throw new FoldError(`${where} ${prop}`, `not a finite number: "${clip(t)}"`);
        v[prop as (typeof PROPS)[number]] = x;
      }
      if (!Number.isInteger(v.type) || v.type < 0 || v.type > 3) {
        throw new FoldError(`${where} type`, `line type must be 0 (auxiliary), 1 (edge), 2 (mountain) or 3 (valley), not ${v.type}`);
      }
      out.add(v.type, v.x0, v.y0, v.x1, v.y1);
      continue;
    }
    for (let k = el.children.length - 1; k >= 0; k--) {
      const c = el.children[k];
      if (typeof c !== 'string') stack.push(c);
    }
  }
  if (!found) throw new FoldError(source, 'no oripa.OriLineProxy objects found: not an ORIPA file?');
  const r = out.finish(source, 'Origami XR .opx import');
  r.warnings = doc.warnings.concat(r.warnings);
  return r;
}
