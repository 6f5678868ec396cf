// Every SVG of the Origami Simulator's example library (tests/fixtures/reference/origamisimulator/) must import;
// for the files made only of <line> and <rect> elements, counts and angles are checked against a regex reading of
// the file that shares no code with the importer.
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { svgToFold } from '../../../app/fold/svg.ts';
import { ORIGAMI_SIMULATOR_DIR } from '../../fixtures/reference.ts';

const ROOT = ORIGAMI_SIMULATOR_DIR;

function svgFiles(dir: string): string[] {
  const out: string[] = [];
  for (const f of readdirSync(dir).sort()) {
    const p = join(dir, f);
    if (statSync(p).isDirectory()) out.push(...svgFiles(p));
    else if (f.endsWith('.svg')) out.push(p);
  }
  return out;
}

const files = existsSync(ROOT) ? svgFiles(ROOT) : [];
const rel = (p: string): string => p.slice(ROOT.length);
const KNOWN = new Set(['B', 'M', 'V', 'C', 'F', 'U']);

describe('Origami Simulator reference SVGs', () => {
  it('are all present (78 files)', () => {
    expect(files.length).toBe(78);
  });

  it.each(files.map((f) => [rel(f), f]))('%s imports with known assignments and consistent angles', (_name, path) => {
    const { fold } = svgToFold(readFileSync(path, 'utf8'), { source: rel(path) });
    const n = fold.vertices_coords!.length;
    const m = fold.edges_vertices!.length;
    expect(m).toBeGreaterThan(0);
    expect(fold.edges_assignment!.length).toBe(m);
    expect(fold.edges_foldAngle!.length).toBe(m);
    // Plain checks collected into one assertion (tens of thousands of expect() calls would be slow).
    const bad: string[] = [];
    fold.vertices_coords!.forEach((c, k) => {
      if (!(c.length === 2 && Number.isFinite(c[0]) && Number.isFinite(c[1]))) bad.push(`vertex ${k}`);
    });
    for (let k = 0; k < m; k++) {
      const [a, b] = fold.edges_vertices![k];
      if (!(a >= 0 && a < n && b >= 0 && b < n && a !== b)) bad.push(`edge ${k} vertices`);
      const s = fold.edges_assignment![k];
      const t = fold.edges_foldAngle![k];
      if (!KNOWN.has(s)) bad.push(`edge ${k} assignment ${s}`);
      // Sign convention: mountains in [−180, 0], valleys in [0, 180], U undriven (null), the rest flat.
      const okAngle =
        s === 'U' ? t === null : s === 'M' ? t !== null && t <= 0 && t >= -180 : s === 'V' ? t !== null && t >= 0 && t <= 180 : t === 0;
      if (!okAngle) bad.push(`edge ${k} ${s} angle ${t}`);
    }
    expect(bad.slice(0, 5)).toEqual([]);
  });

  // Independent oracle: a regex over <line …> and <rect …> tags and a hand-written colour table.
  const ORACLE_COLORS: Record<string, string> = {
    '#f00': 'M', '#ff0000': 'M', red: 'M', '#00f': 'V', '#0000ff': 'V', blue: 'V', '#000': 'B', '#000000': 'B',
    black: 'B', '#0f0': 'C', '#00ff00': 'C', '#ff0': 'F', '#ffff00': 'F', '#f0f': 'U', '#ff00ff': 'U',
  };
  const attr = (tag: string, name: string): string | undefined => new RegExp(`\\s${name}="([^"]*)"`).exec(tag)?.[1];
  const LINE_ONLY = [
    'Bases/birdBase.svg', 'Bases/boatBase.svg', 'Bases/frogBase.svg', 'Bases/openSinkBase.svg', 'Bases/pinwheelBase.svg',
    'Bases/squareBase.svg', 'Bases/waterbombBase.svg', 'Origami/flappingBird.svg', 'Origami/traditionalCrane.svg',
    'Origami/6ptHypar-anti.svg', 'Popup/castlePopup.svg', 'Kirigami/honeycombKiri.svg', 'Tessellations/FTpoly7.svg',
    'Curved/shell6.svg', 'Squaremaze/cross.svg',
  ];

  it.each(LINE_ONLY)('%s: counts and |angle| sums match a regex count of its <line> and <rect> tags', (name) => {
    const text = readFileSync(join(ROOT, name), 'utf8');
    // The oracle assumes the file has no other shapes, groups, transforms, styles or stroke-opacity.
    expect(/<(path|polyline|polygon|circle|ellipse|g|style|use)\b|transform=|style=|stroke-opacity/.test(text)).toBe(false);
    const count: Record<string, number> = {};
    const angleSum: Record<string, number> = {};
    for (const tag of text.match(/<line\b[^>]*>/g) ?? []) {
      const a = ORACLE_COLORS[attr(tag, 'stroke')!.trim().toLowerCase()];
      expect(a).toBeDefined();
      const [x1, y1, x2, y2] = ['x1', 'y1', 'x2', 'y2'].map((k) => Number(attr(tag, k) ?? 0));
      if (x1 === x2 && y1 === y2) continue; // zero-length: draws nothing
      count[a] = (count[a] ?? 0) + 1;
      angleSum[a] = (angleSum[a] ?? 0) + 180 * Number(attr(tag, 'opacity') ?? 1);
    }
    for (const tag of text.match(/<rect\b[^>]*>/g) ?? []) {
      const a = ORACLE_COLORS[attr(tag, 'stroke')!.toLowerCase()];
      count[a] = (count[a] ?? 0) + 4;
    }
    const { fold } = svgToFold(text, { source: name });
    const got: Record<string, number> = {};
    const gotSum: Record<string, number> = {};
    fold.edges_assignment!.forEach((s, k) => {
      got[s] = (got[s] ?? 0) + 1;
      gotSum[s] = (gotSum[s] ?? 0) + Math.abs(fold.edges_foldAngle![k] ?? 0);
    });
    expect(got).toEqual(count);
    // Sums of a few thousand products of short decimals: 1e-6 relative is far above round-off.
    for (const s of ['M', 'V']) if (count[s]) expect(gotSum[s]).toBeCloseTo(angleSum[s], Math.max(0, 6 - Math.ceil(Math.log10(angleSum[s]))));
  });

  it('waterbombBase: the exact geometry, y flipped', () => {
    const { fold } = svgToFold(readFileSync(join(ROOT, 'Bases/waterbombBase.svg'), 'utf8'));
    const e = fold.edges_vertices!.map(([a, b], k) => [fold.vertices_coords![a], fold.vertices_coords![b], fold.edges_assignment![k], fold.edges_foldAngle![k]]);
    // From the file: rect 432,288 2016×2016; red diagonals; blue midlines at opacity 0.5.
    expect(e).toEqual([
      [[432, -288], [2448, -288], 'B', 0],
      [[2448, -288], [2448, -2304], 'B', 0],
      [[2448, -2304], [432, -2304], 'B', 0],
      [[432, -2304], [432, -288], 'B', 0],
      [[432, -288], [2448, -2304], 'M', -180],
      [[2448, -288], [432, -2304], 'M', -180],
      [[432, -1296], [2448, -1296], 'V', 90],
      [[1440, -288], [1440, -2304], 'V', 90],
    ]);
  });
});
