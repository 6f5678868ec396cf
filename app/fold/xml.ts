// A small, safe XML parser: elements, attributes, text. Enough for SVG and Java XMLEncoder (.opx) files.
// Safety first: one linear pass with indexOf scans (no backtracking regexes), an explicit stack (no recursion,
// so 10^5 nested elements are fine), and the DOCTYPE is skipped, never interpreted: only the five predefined
// entities and numeric character references are expanded, so "billion laughs" files cost nothing.

import { FoldError } from './types.ts';

export interface XmlElement {
  /** Qualified name as written, e.g. "svg", "sodipodi:namedview". */
  name: string;
  /** Attribute values with entities decoded. Null prototype, so "__proto__" is just a name. */
  attrs: Record<string, string>;
  /** Child elements and text (text with entities decoded, CDATA as is). */
  children: XmlNode[];
  /** 1-based position of the '<' that opens the element. */
  line: number;
  col: number;
}

export type XmlNode = XmlElement | string;

export interface XmlDocument {
  root: XmlElement;
  /** Non-fatal problems, e.g. entity references left unexpanded. */
  warnings: string[];
}

export interface XmlOptions {
  /** File name used in error messages. */
  source?: string;
}

const PREDEFINED: Record<string, string> = { lt: '<', gt: '>', amp: '&', quot: '"', apos: "'" };

function isSpace(c: number): boolean {
  return c === 0x20 || c === 0x09 || c === 0x0a || c === 0x0d;
}

/** Characters that end a tag or attribute name. */
function endsName(c: number): boolean {
  return isSpace(c) || c === 0x2f /* / */ || c === 0x3e /* > */ || c === 0x3d /* = */ || c === 0x3c /* < */;
}

/** Maps string offsets to 1-based line and column, for error messages. */
class Locator {
  private starts: number[] | null = null;
  constructor(private readonly text: string) {}
  at(pos: number): { line: number; col: number } {
    if (!this.starts) {
      const s = [0];
      for (let i = this.text.indexOf('\n'); i !== -1; i = this.text.indexOf('\n', i + 1)) s.push(i + 1);
      this.starts = s;
    }
    const s = this.starts;
    let lo = 0;
    let hi = s.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (s[mid] <= pos) lo = mid;
      else hi = mid - 1;
    }
    return { line: lo + 1, col: pos - s[lo] + 1 };
  }
}

/** Parses a whole XML document. Throws FoldError naming line and column on malformed input. */
export function parseXml(text: string, opts: XmlOptions = {}): XmlDocument {
  const source = opts.source ?? 'XML';
  const loc = new Locator(text);
  const warnings: string[] = [];
  const fail = (pos: number, problem: string): never => {
    const { line, col } = loc.at(pos);
    throw new FoldError(`${source} line ${line} column ${col}`, problem);
  };

  let unexpanded = 0;
  const unexpandedNames = new Set<string>();
  // Decodes the five predefined entities and numeric references; anything else is kept as written.
  const decode = (s: string, base: number): string => {
    if (s.indexOf('&') === -1) return s;
    let out = '';
    let last = 0;
    // The next ';' at or after the current '&', found once and reused until passed: the whole decode is one pass
    // (searching from every '&' was quadratic for a run of bare '&'s).
    let semi = -1;
    for (let i = s.indexOf('&'); i !== -1; i = s.indexOf('&', i + 1)) {
      if (semi !== Infinity && semi <= i) {
        semi = s.indexOf(';', i + 1);
        if (semi === -1) semi = Infinity;
      }
      // Entity names are short; a far-away ';' means a bare '&', kept literally (lenient, like HTML).
      if (semi === Infinity || semi - i > 40) continue;
      const name = s.slice(i + 1, semi);
      let rep: string | undefined;
      if (name.charCodeAt(0) === 0x23 /* # */) {
        const hex = name[1] === 'x' || name[1] === 'X';
        const digits = name.slice(hex ? 2 : 1);
        const ok = digits.length > 0 && (hex ? /^[0-9a-fA-F]+$/ : /^[0-9]+$/).test(digits);
        const cp = ok ? parseInt(digits, hex ? 16 : 10) : NaN;
        if (!(cp > 0 && cp <= 0x10ffff) || (cp >= 0xd800 && cp <= 0xdfff)) {
          fail(base + i, `invalid character reference "&${name};"`);
        }
        rep = String.fromCodePoint(cp);
      } else {
        rep = PREDEFINED[name];
        if (rep === undefined) {
          if (/^[A-Za-z_:][\w.:-]*$/.test(name)) {
            unexpanded++;
            if (unexpandedNames.size < 5) unexpandedNames.add(name);
          }
          continue;
        }
      }
      out += s.slice(last, i) + rep;
      last = semi + 1;
      i = semi;
    }
    return out + s.slice(last);
  };

  const stack: XmlElement[] = [];
  let root: XmlElement | null = null;
  let entityDecls = 0;
  const n = text.length;
  let i = text.charCodeAt(0) === 0xfeff ? 1 : 0;

  const addText = (s: string, at: number): void => {
    const top = stack[stack.length - 1];
    if (top) {
      top.children.push(s);
    } else if (/\S/.test(s)) {
      fail(at, root ? 'text after the root element' : 'text before the root element');
    }
  };

  while (i < n) {
    const lt = text.indexOf('<', i);
    if (lt === -1) {
      addText(decode(text.slice(i), i), i);
      break;
    }
    if (lt > i) addText(decode(text.slice(i, lt), i), i);
    i = lt;
    if (text.startsWith('<!--', i)) {
      const end = text.indexOf('-->', i + 4);
      if (end === -1) fail(i, 'unclosed comment "<!--"');
      i = end + 3;
    } else if (text.startsWith('<![CDATA[', i)) {
      const end = text.indexOf(']]>', i + 9);
      if (end === -1) fail(i, 'unclosed CDATA section');
      if (!stack.length) fail(i, 'CDATA outside the root element');
      addText(text.slice(i + 9, end), i);
      i = end + 3;
    } else if (text.startsWith('<?', i)) {
      const end = text.indexOf('?>', i + 2);
      if (end === -1) fail(i, 'unclosed processing instruction "<?"');
      i = end + 2;
    } else if (text.startsWith('<!DOCTYPE', i) || text.startsWith('<!doctype', i)) {
      // Skip to the '>' that is outside quotes and outside the internal subset [...]; count ENTITY decls.
      const start = i;
      let depth = 0;
      let j = i + 9;
      for (;;) {
        if (j >= n) fail(start, 'unclosed DOCTYPE');
        const c = text.charCodeAt(j);
        if (c === 0x22 || c === 0x27) {
          const q = text.indexOf(text[j], j + 1);
          if (q === -1) fail(j, 'unclosed quote in DOCTYPE');
          j = q + 1;
        } else if (c === 0x5b /* [ */) {
          depth++;
          j++;
        } else if (c === 0x5d /* ] */) {
          depth--;
          j++;
        } else if (c === 0x3e /* > */ && depth <= 0) {
          break;
        } else if (c === 0x3c && text.startsWith('<!--', j)) {
          const e = text.indexOf('-->', j + 4);
          if (e === -1) fail(j, 'unclosed comment in DOCTYPE');
          j = e + 3;
        } else {
          if (c === 0x3c && text.startsWith('<!ENTITY', j)) entityDecls++;
          j++;
        }
      }
      i = j + 1;
    } else if (text.startsWith('<!', i)) {
      fail(i, 'unsupported markup declaration "<!" (only comments, CDATA and DOCTYPE are allowed)');
    } else if (text.charCodeAt(i + 1) === 0x2f /* </ */) {
      let j = i + 2;
      while (j < n && !endsName(text.charCodeAt(j))) j++;
      const name = text.slice(i + 2, j);
      while (j < n && isSpace(text.charCodeAt(j))) j++;
      if (text.charCodeAt(j) !== 0x3e) fail(i, `malformed closing tag "</${name}"`);
      const top = stack.pop();
      if (!top) fail(i, `closing tag </${name}> without an open element`);
      else if (top.name !== name) {
        fail(i, `closing tag </${name}> does not match <${top.name}> opened at line ${top.line} column ${top.col}`);
      }
      i = j + 1;
    } else {
      // Start tag.
      const start = i;
      let j = i + 1;
      while (j < n && !endsName(text.charCodeAt(j))) j++;
      const name = text.slice(i + 1, j);
      if (!name || /^[\d.-]/.test(name)) fail(start, `invalid tag name "<${name}"`);
      const { line, col } = loc.at(start);
      const el: XmlElement = { name, attrs: Object.create(null) as Record<string, string>, children: [], line, col };
      let selfClosing = false;
      for (;;) {
        while (j < n && isSpace(text.charCodeAt(j))) j++;
        if (j >= n) fail(start, `unclosed tag <${name}>`);
        const c = text.charCodeAt(j);
        if (c === 0x3e) {
          j++;
          break;
        }
        if (c === 0x2f) {
          if (text.charCodeAt(j + 1) !== 0x3e) fail(j, `expected "/>" in tag <${name}>`);
          selfClosing = true;
          j += 2;
          break;
        }
        const a0 = j;
        while (j < n && !endsName(text.charCodeAt(j))) j++;
        const an = text.slice(a0, j);
        if (!an) fail(j, `unexpected character "${text[j]}" in tag <${name}>`);
        while (j < n && isSpace(text.charCodeAt(j))) j++;
        if (j >= n) fail(start, `unclosed tag <${name}>`);
        if (text.charCodeAt(j) !== 0x3d) fail(j, `attribute "${an}" of <${name}> has no value`);
        j++;
        while (j < n && isSpace(text.charCodeAt(j))) j++;
        const q = text.charCodeAt(j);
        if (q !== 0x22 && q !== 0x27) fail(j, `attribute "${an}" of <${name}> needs a quoted value`);
        const close = text.indexOf(text[j], j + 1);
        if (close === -1) fail(j, `unclosed value of attribute "${an}" of <${name}>`);
        if (Object.prototype.hasOwnProperty.call(el.attrs, an)) fail(a0, `duplicate attribute "${an}" in <${name}>`);
        el.attrs[an] = decode(text.slice(j + 1, close), j + 1);
        j = close + 1;
        if (j < n && !isSpace(text.charCodeAt(j)) && text.charCodeAt(j) !== 0x3e && text.charCodeAt(j) !== 0x2f) {
          fail(j, `expected whitespace after attribute "${an}" of <${name}>`);
        }
      }
      const parent = stack[stack.length - 1];
      if (parent) parent.children.push(el);
      else if (root) fail(start, `second root element <${name}> (the root is <${root.name}>)`);
      else root = el;
      if (!selfClosing) stack.push(el);
      i = j;
    }
  }
  if (stack.length) {
    const top = stack[stack.length - 1];
    throw new FoldError(`${source} line ${top.line} column ${top.col}`, `element <${top.name}> is never closed`);
  }
  if (!root) throw new FoldError(source, 'no root element (empty or not XML)');
  if (unexpanded) {
    warnings.push(
      `${source}: ${unexpanded} reference(s) to entities that are not expanded (${[...unexpandedNames]
        .map((e) => `&${e};`)
        .join(', ')}); DOCTYPE entities are never expanded`,
    );
  } else if (entityDecls) {
    warnings.push(`${source}: ignored ${entityDecls} DOCTYPE entity declaration(s)`);
  }
  return { root, warnings };
}

/** Concatenated text content of an element's direct text children (CDATA included). */
export function textOf(el: XmlElement): string {
  let s = '';
  for (const c of el.children) if (typeof c === 'string') s += c;
  return s;
}

/** Name without its namespace prefix: "svg:path" → "path". */
export function localName(name: string): string {
  const k = name.indexOf(':');
  return k === -1 ? name : name.slice(k + 1);
}
