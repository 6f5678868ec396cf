// One import-specifier style: a relative import names its file with the extension (`./sleep.ts`), as node's own
// TypeScript loader and `tsx` both resolve, so any pure module runs in node without a bundler's guessing.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import ts from 'typescript';
import { describe, expect, test } from 'vitest';
import { specifiers } from './sourceScan.ts';

const ROOT = join(import.meta.dirname, '../..');
const FOLDERS = ['app', 'tests', 'bench', 'patterns', 'docs'];
/** A relative specifier that names a file: a source extension, or an asset Vite imports (`?raw` queries allowed). */
const NAMED = /\.(ts|tsx|mjs|js|json|css|glsl|html|svg|png)(\?[a-z]+)?$/;

/** The relative specifiers of one file that leave out the file's extension. */
export function bareSpecifiers(path: string, text: string): string[] {
  const src = ts.createSourceFile(path, text, ts.ScriptTarget.Latest, true, path.endsWith('x') ? ts.ScriptKind.TSX : ts.ScriptKind.TS);
  return specifiers(src).filter((s) => s.startsWith('.') && !NAMED.test(s)).map((s) => `${path}: ${s}`);
}

describe('import specifiers', () => {
  test('the scan flags a bare relative specifier and passes named ones and packages', () => {
    expect(bareSpecifiers('app/a.ts', "import { x } from './x';\nexport * from '../y/z';")).toEqual(['app/a.ts: ./x', 'app/a.ts: ../y/z']);
    expect(bareSpecifiers('app/a.tsx', "import { x } from './x.ts';\nimport s from './s.glsl?raw';\nimport * as T from 'three';\nconst m = import('./m.tsx');")).toEqual([]);
    expect(bareSpecifiers('app/a.ts', "type T = import('./t').T;")).toEqual(['app/a.ts: ./t']);
  });

  test('every relative import in the repository names its file', () => {
    const files = FOLDERS.flatMap((d) =>
      readdirSync(join(ROOT, d), { recursive: true, encoding: 'utf8' })
        .map((f) => `${d}/${f.split('\\').join('/')}`)
        .filter((f) => /\.tsx?$/.test(f) && !f.includes('node_modules/')),
    );
    expect(files.length).toBeGreaterThan(300);
    const found = files.flatMap((f) => bareSpecifiers(f, readFileSync(join(ROOT, f), 'utf8')));
    expect(found).toEqual([]);
  });
});
