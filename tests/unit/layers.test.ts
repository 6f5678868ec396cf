// Layers import downward only (fold → model → engine/solvers/display → scene/xr/ui): a scan of every import in app/
// with the TypeScript parser. The solver-side folders never import scene/, ui/ or xr/, and the pure ones (fold, model,
// engine) use neither three.js, React nor the DOM, so node runs them as they are. app/scene/ holds React only.
import { readdirSync, readFileSync } from 'node:fs';
import { join, posix } from 'node:path';
import ts from 'typescript';
import { describe, expect, test } from 'vitest';
import { specifiers } from './sourceScan.ts';

const ROOT = join(import.meta.dirname, '../..');

/** Folders below the app's view layers, and the view layers they must not import. */
const LOWER = new Set(['fold', 'model', 'gpgpu', 'worker', 'engine', 'display', 'export']);
const UPPER = new Set(['scene', 'ui', 'xr']);
/** Framework-free folders: no renderer, UI framework or state library, and no browser globals. */
const PURE = new Set(['fold', 'model', 'engine']);
const FRAMEWORK = /^(three|react|react-dom|@react-three\/[^/]+|zustand|leva)(\/|$)/;
const DOM_GLOBALS = new Set(['document', 'window', 'navigator', 'localStorage', 'DOMParser', 'HTMLElement', 'HTMLCanvasElement', 'requestAnimationFrame']);

/** The folder under app/ a repository path is in ('' for app/*.ts itself or outside app/). */
function layerOf(path: string): string {
  const m = /^app\/([^/]+)\//.exec(path);
  return m ? m[1] : '';
}

/** Browser globals the file reads (an identifier used as itself, not a property name like `x.window`). */
function domGlobals(src: ts.SourceFile): string[] {
  const out = new Set<string>();
  const visit = (n: ts.Node): void => {
    if (ts.isIdentifier(n) && DOM_GLOBALS.has(n.text)) {
      const p = n.parent;
      const isName = (ts.isPropertyAccessExpression(p) || ts.isPropertyAssignment(p) || ts.isPropertySignature(p) || ts.isPropertyDeclaration(p) || ts.isMethodDeclaration(p)) && p.name === n;
      if (!isName) out.add(n.text);
    }
    ts.forEachChild(n, visit);
  };
  visit(src);
  return [...out];
}

/** The layer rules broken by one file (`path` relative to the repository, posix), one line each. */
export function layerViolations(path: string, text: string): string[] {
  const layer = layerOf(path);
  if (!LOWER.has(layer)) return [];
  const src = ts.createSourceFile(path, text, ts.ScriptTarget.Latest, true, path.endsWith('x') ? ts.ScriptKind.TSX : ts.ScriptKind.TS);
  const found: string[] = [];
  for (const spec of specifiers(src)) {
    const target = spec.startsWith('.') ? posix.normalize(posix.join(posix.dirname(path), spec)) : spec;
    const up = layerOf(`${target}/`);
    if (spec.startsWith('.') && UPPER.has(up)) found.push(`${path} imports ${spec} (app/${layer} must not import app/${up})`);
    if (PURE.has(layer) && FRAMEWORK.test(spec)) found.push(`${path} imports ${spec} (app/${layer} is framework-free)`);
  }
  if (PURE.has(layer)) for (const g of domGlobals(src)) found.push(`${path} reads the DOM global ${g} (app/${layer} is framework-free)`);
  return found;
}

/** A React hook's name (`use` and a capital) and a component's (PascalCase, not ALL_CAPS). */
const HOOK = /^use[A-Z]/;
const COMPONENT = /^[A-Z][A-Za-z0-9]*[a-z][A-Za-z0-9]*$/;

/**
 * Why a file in app/scene/ is not a React component or hook module, or null. A `.tsx` file is a component module; a
 * `.ts` file (no JSX) must import React or R3F and export only hooks (`use…` functions) and components (PascalCase
 * functions): no constants, classes or plain functions, which belong in a lower layer.
 */
export function sceneViolation(path: string, text: string): string | null {
  if (layerOf(path) !== 'scene' || !path.endsWith('.ts')) return null;
  const src = ts.createSourceFile(path, text, ts.ScriptTarget.Latest, true, ts.ScriptKind.TS);
  const bad: string[] = [];
  const isExported = (n: ts.Node): boolean => ts.canHaveModifiers(n) && (ts.getModifiers(n) ?? []).some((m) => m.kind === ts.SyntaxKind.ExportKeyword);
  const isFunction = (e: ts.Expression | undefined): boolean => !!e && (ts.isArrowFunction(e) || ts.isFunctionExpression(e));
  const check = (name: string, fn: boolean): void => {
    if (!(fn && (HOOK.test(name) || COMPONENT.test(name)))) bad.push(name);
  };
  for (const st of src.statements) {
    if (ts.isFunctionDeclaration(st) && isExported(st)) check(st.name?.text ?? 'default', true);
    else if ((ts.isClassDeclaration(st) || ts.isEnumDeclaration(st)) && isExported(st)) bad.push(st.name?.text ?? 'default');
    else if (ts.isVariableStatement(st) && isExported(st)) for (const d of st.declarationList.declarations) check(d.name.getText(src), isFunction(d.initializer));
    else if (ts.isExportAssignment(st)) bad.push('default');
    else if (ts.isExportDeclaration(st) && !st.isTypeOnly) {
      // A re-export is not a hook or component defined here: the scan cannot tell, so it is refused.
      if (!st.exportClause) bad.push('*');
      else if (ts.isNamedExports(st.exportClause)) bad.push(...st.exportClause.elements.filter((e) => !e.isTypeOnly).map((e) => e.name.text));
      else bad.push(st.exportClause.name.text);
    }
  }
  if (bad.length > 0) return `${path} exports ${bad.join(', ')}: app/scene/ holds React components and hooks only`;
  if (!specifiers(src).some((s) => /^(react|@react-three\/)/.test(s))) return `${path} uses neither React nor R3F: app/scene/ holds React components and hooks only`;
  return null;
}

describe('import layers', () => {
  test('the scan catches each kind of violation and passes what is allowed', () => {
    expect(layerViolations('app/worker/w.ts', "import { cpuRestSample } from '../scene/sleep';")).toEqual([
      'app/worker/w.ts imports ../scene/sleep (app/worker must not import app/scene)',
    ]);
    expect(layerViolations('app/export/glb.ts', "import type { X } from '../ui/x';\nexport { y } from '../xr/y';")).toHaveLength(2);
    expect(layerViolations('app/gpgpu/a/b.ts', "type T = import('../../scene/simulation').Simulation;")).toHaveLength(1);
    expect(layerViolations('app/engine/e.ts', "import { Matrix4 } from 'three';\nconst r = await import('react');")).toEqual([
      'app/engine/e.ts imports three (app/engine is framework-free)',
      'app/engine/e.ts imports react (app/engine is framework-free)',
    ]);
    expect(layerViolations('app/model/m.ts', "import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';")).toHaveLength(1);
    expect(layerViolations('app/fold/f.ts', 'const c = document.createElement("canvas");')).toEqual([
      'app/fold/f.ts reads the DOM global document (app/fold is framework-free)',
    ]);
    // Allowed: a property named like a global, three.js below the pure layers, and anything in the view layers.
    expect(layerViolations('app/engine/e.ts', "const o = { window: 1 }; o.window; import { x } from './threeish';")).toEqual([]);
    expect(layerViolations('app/gpgpu/g.ts', "import { DataTexture } from 'three';")).toEqual([]);
    expect(layerViolations('app/export/x.ts', "import { Mesh } from 'three';\nimport { f } from '../model/forces';")).toEqual([]);
    expect(layerViolations('app/scene/s.ts', "import { useView } from '../ui/viewStore';\nimport { Mesh } from 'three';")).toEqual([]);
    expect(layerViolations('app/display/d.ts', "import { appEngine } from '../scene/engineContext.tsx';")).toHaveLength(1);
  });

  test('the scene rule flags a .ts module that is not hooks and passes hooks and components', () => {
    expect(sceneViolation('app/scene/frame.ts', "import { Matrix4 } from 'three';\nexport const SIZE = 1;\nexport function toWorld() {}")).toBe(
      'app/scene/frame.ts exports SIZE, toWorld: app/scene/ holds React components and hooks only',
    );
    expect(sceneViolation('app/scene/rule.ts', 'export function useRule() {}')).toMatch(/uses neither React nor R3F/);
    expect(sceneViolation('app/scene/src.ts', "import { useMemo } from 'react';\nexport class Source {}\nexport const Factor = 2;")).toMatch(/exports Source, Factor:/);
    expect(sceneViolation('app/scene/x.ts', "import { useFrame } from '@react-three/fiber';\nexport { helper } from './h.ts';")).toMatch(/exports helper/);
    // Allowed: hooks (with types beside them), any .tsx component module, and files outside scene/.
    expect(sceneViolation('app/scene/useX.ts', "import { useEffect } from 'react';\nexport type T = number;\nexport function useX(): void { useEffect(() => {}); }\nexport const Driver = () => null;")).toBeNull();
    expect(sceneViolation('app/scene/Mesh.tsx', 'export const RADIUS = 1;\nexport function Mesh() { return null; }')).toBeNull();
    expect(sceneViolation('app/display/frame.ts', 'export const SIZE = 1;')).toBeNull();
  });

  test('app/ keeps the layers', () => {
    const files = readdirSync(join(ROOT, 'app'), { recursive: true, encoding: 'utf8' })
      .filter((f) => /\.tsx?$/.test(f))
      .map((f) => `app/${f.split('\\').join('/')}`);
    expect(files).toContain('app/engine/sleep.ts');
    const found = files.flatMap((f) => {
      const text = readFileSync(join(ROOT, f), 'utf8');
      return [...layerViolations(f, text), sceneViolation(f, text) ?? []].flat();
    });
    expect(found).toEqual([]);
  });
});
