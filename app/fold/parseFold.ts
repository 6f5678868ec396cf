// FOLD text → validated FOLD object. JSON syntax errors are located by our own scanner (V8's messages name no
// position for truncated input and quote the whole text for others), and nesting depth is bounded before
// JSON.parse so that a hostile `[[[[…]]]]` is refused up front rather than overflowing a stack later.

import { FoldError } from './types.ts';
import type { ImportResult } from './types.ts';
import { validateFold } from './validate.ts';
import type { ValidatedFold } from './validate.ts';

/** FOLD needs about 6 levels (file → file_frames → frame → field → element → value); custom data gets room. */
export const MAX_JSON_DEPTH = 512;

/** Parses and validates FOLD text. Throws FoldError naming `source` and the line:column or field and index. */
export function parseFold(text: string, source = 'input.fold'): ImportResult<ValidatedFold> {
  if (text.charCodeAt(0) === 0xfeff) text = text.slice(1); // a UTF-8 byte-order mark is not JSON
  checkDepth(text, source);
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (e) {
    if (e instanceof SyntaxError) throw syntaxError(text, source, e);
    if (e instanceof RangeError) throw new FoldError(source, `JSON too deeply nested to parse (${e.message})`);
    throw e;
  }
  return validateFold(value, source);
}

/** Throws when brackets nest deeper than MAX_JSON_DEPTH (strings are skipped; one linear pass). */
function checkDepth(text: string, source: string): void {
  let depth = 0;
  let inString = false;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (inString) {
      if (c === 0x5c) i++; // backslash: skip the escaped character
      else if (c === 0x22) inString = false;
    } else if (c === 0x22) inString = true;
    else if (c === 0x5b || c === 0x7b) {
      if (++depth > MAX_JSON_DEPTH) {
        throw new FoldError(at(text, source, i), `JSON nested deeper than ${MAX_JSON_DEPTH} levels`);
      }
    } else if (c === 0x5d || c === 0x7d) depth--;
  }
}

function syntaxError(text: string, source: string, e: SyntaxError): FoldError {
  const found = locateJsonError(text);
  if (found) return new FoldError(at(text, source, found.offset), `invalid JSON: ${found.problem}`);
  // Not expected (our scanner accepts exactly JSON); keep V8's first sentence, without the quoted text.
  return new FoldError(source, `invalid JSON: ${e.message.split(/,\s*"/)[0]}`);
}

/** `source:line:column` (1-based) of a character offset. */
function at(text: string, source: string, offset: number): string {
  let line = 1;
  let lineStart = 0;
  for (let i = 0; i < offset && i < text.length; i++) {
    if (text.charCodeAt(i) === 0x0a) {
      line++;
      lineStart = i + 1;
    }
  }
  return `${source}:${line}:${offset - lineStart + 1}`;
}

/**
 * The first JSON syntax error in `text` (RFC 8259), or null if there is none. Iterative, with an explicit
 * stack of open containers, so it cannot overflow.
 */
export function locateJsonError(text: string): { offset: number; problem: string } | null {
  const n = text.length;
  const stack: number[] = []; // 0x5b '[' or 0x7b '{'
  let i = 0;
  const ws = () => {
    while (i < n) {
      const c = text.charCodeAt(i);
      if (c !== 0x20 && c !== 0x0a && c !== 0x0d && c !== 0x09) break;
      i++;
    }
  };
  const fail = (expected: string) => ({
    offset: i,
    problem: i >= n ? `the input ends early (truncated?): expected ${expected}` : `expected ${expected}, got ${showChar(text, i)}`,
  });
  type Mode = 'value' | 'key' | 'after';
  let mode: Mode = 'value';
  for (;;) {
    ws();
    if (mode === 'value') {
      const c = text.charCodeAt(i);
      if (c === 0x5b || c === 0x7b) {
        stack.push(c);
        i++;
        ws();
        if (text.charCodeAt(i) === c + 2) { // ']' is '[' + 2, '}' is '{' + 2
          stack.pop();
          i++;
          mode = 'after';
        } else mode = c === 0x7b ? 'key' : 'value';
        continue;
      }
      const bad = c === 0x22 ? scanString() : c === 0x2d || (c >= 0x30 && c <= 0x39) ? scanNumber() : scanLiteral();
      if (bad) return bad;
      mode = 'after';
    } else if (mode === 'key') {
      if (text.charCodeAt(i) !== 0x22) return fail('a property name in double quotes');
      const bad = scanString();
      if (bad) return bad;
      ws();
      if (text.charCodeAt(i) !== 0x3a) return fail("':' after a property name");
      i++;
      mode = 'value';
    } else {
      const top = stack[stack.length - 1];
      if (top === undefined) return i < n ? { offset: i, problem: `unexpected ${showChar(text, i)} after the end of the JSON value` } : null;
      const c = text.charCodeAt(i);
      if (c === 0x2c) {
        i++;
        mode = top === 0x7b ? 'key' : 'value';
      } else if (c === top + 2) {
        stack.pop();
        i++;
      } else return fail(top === 0x7b ? "',' or '}' after a property value" : "',' or ']' after an array element");
    }
  }

  function scanString() {
    const start = i++;
    while (i < n) {
      const c = text.charCodeAt(i);
      if (c === 0x22) {
        i++;
        return null;
      }
      if (c < 0x20) return { offset: i, problem: 'control character inside a string (escape it)' };
      if (c === 0x5c) {
        const e = text[i + 1];
        if (e === 'u') {
          if (!/^[0-9a-fA-F]{4}$/.test(text.slice(i + 2, i + 6))) return { offset: i, problem: 'bad \\u escape in a string' };
          i += 6;
        } else if (e !== undefined && '"\\/bfnrt'.includes(e)) i += 2;
        else return { offset: i, problem: 'bad escape in a string' };
      } else i++;
    }
    return { offset: start, problem: 'string not closed before the end of the input' };
  }

  function scanNumber() {
    const m = /-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?/y;
    m.lastIndex = i;
    const r = m.exec(text);
    if (!r || r[0] === '-') return fail('a number');
    i += r[0].length;
    return null;
  }

  function scanLiteral() {
    for (const word of ['true', 'false', 'null']) {
      if (text.startsWith(word, i)) {
        i += word.length;
        return null;
      }
    }
    return fail('a JSON value');
  }
}

/** A character for a message: quoted when printable, else its code point (a NUL or a newline would garble it). */
function showChar(text: string, i: number): string {
  const c = text.codePointAt(i)!;
  return c >= 0x20 && c !== 0x7f && !(c >= 0x80 && c < 0xa0) ? `'${String.fromCodePoint(c)}'` : `U+${c.toString(16).toUpperCase().padStart(4, '0')}`;
}
