// No data-sized array is spread into a call: `f(...xs)` pushes every element on the stack and throws
// "Maximum call stack size exceeded" somewhere past 10^5 elements (faces.concat(...holes) did on a 400 × 400
// grid). A scan of every call and `new` in app/ with the TypeScript parser; the allow-list holds the spreads of
// small fixed-size tuples, each with its reason.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';

const ROOT = join(import.meta.dirname, '../../..');

/** `file: callee(…argument)` → why it is bounded. */
const ALLOWED: Record<string, string> = {
  'app/model/kabsch.ts: Math.hypot(…q)': 'q is a quaternion: 4 numbers',
};

function sources(dir: string): string[] {
  const out: string[] = [];
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) for (const q of sources(p)) out.push(q);
    else if (/\.tsx?$/.test(name)) out.push(p);
  }
  return out;
}

/** Every spread argument of a call or `new` in the text, as `file: callee(…argument)`. */
export function spreadCalls(file: string, text: string): string[] {
  const src = ts.createSourceFile(file, text, ts.ScriptTarget.Latest, true, file.endsWith('x') ? ts.ScriptKind.TSX : ts.ScriptKind.TS);
  const found: string[] = [];
  const visit = (n: ts.Node): void => {
    if (ts.isSpreadElement(n) && (ts.isCallExpression(n.parent) || ts.isNewExpression(n.parent))) {
      found.push(`${file}: ${n.parent.expression.getText(src)}(…${n.expression.getText(src)})`);
    }
    ts.forEachChild(n, visit);
  };
  visit(src);
  return found;
}

describe('no spread of arrays into calls', () => {
  it('the scan finds the forms that overflow', () => {
    const text = 'a.push(...b); Math.max(...ring); faces.concat(...holes); new Set(...x); const c = [...d]; f({ ...o });';
    expect(spreadCalls('x.ts', text)).toEqual([
      'x.ts: a.push(…b)', 'x.ts: Math.max(…ring)', 'x.ts: faces.concat(…holes)', 'x.ts: Set(…x)',
    ]);
  });
  it('app/ has none outside the allow-list of fixed-size tuples', () => {
    const found = sources(join(ROOT, 'app')).flatMap((p) => spreadCalls(relative(ROOT, p), readFileSync(p, 'utf8')));
    expect(found.filter((f) => !Object.hasOwn(ALLOWED, f))).toEqual([]);
    // Every allow-list entry still exists (so it cannot hide a new spread after the old one is gone).
    expect(Object.keys(ALLOWED).filter((k) => !found.includes(k))).toEqual([]);
  });
});
