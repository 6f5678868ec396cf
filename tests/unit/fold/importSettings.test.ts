// The user's import settings (merge tolerance, SVG curve tolerance) through importPattern and the import worker's
// entry point, and the pattern size line (app/fold/dimensions.ts). Oracles from each fixture's own geometry.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { dimensionsText, patternDimensions } from '../../../app/fold/dimensions.ts';
import { importPattern } from '../../../app/fold/import.ts';
import { curveToleranceFraction, parseMergeTolerance } from '../../../app/ui/importSettings.ts';
import { importAndCompile } from '../../../app/worker/importProtocol.ts';
import { GAP_FOLD } from '../../fixtures/gapFold.ts';

describe('merge tolerance', () => {
  const vertices = (epsilon?: number) => importPattern(GAP_FOLD, { filename: 'gap.fold', epsilon }).fold.vertices_coords.length;
  it('keeps vertices 0.2 apart below 0.2 and merges them above', () => {
    expect(vertices()).toBe(6); // the FOLD default is 1e-6 of the size
    expect(vertices(0.1)).toBe(6);
    expect(vertices(0.3)).toBe(5);
  });
  it('reaches the import worker through its settings', () => {
    expect(importAndCompile(GAP_FOLD, { filename: 'gap.fold', settings: { epsilon: 0.1 } }).model.nodeCount).toBe(6);
    expect(importAndCompile(GAP_FOLD, { filename: 'gap.fold', settings: { epsilon: 0.3 } }).model.nodeCount).toBe(5);
  });
  it('reads "auto" and distances from the panel text, and names a bad one', () => {
    expect(parseMergeTolerance('auto')).toBeUndefined();
    expect(parseMergeTolerance(' ')).toBeUndefined();
    expect(parseMergeTolerance('0.25')).toBe(0.25);
    expect(parseMergeTolerance('0')).toBe(0);
    expect(() => parseMergeTolerance('-1')).toThrow('merge tolerance must be "auto" or a distance ≥ 0 in the file\'s units, got "-1"');
    expect(() => parseMergeTolerance('abc')).toThrow(/got "abc"/);
  });
});

describe('SVG curve tolerance', () => {
  // A circle of radius 100 (a closed boundary): a chord of angle 2π/n is within r(1 − cos(π/n)) of the arc, so
  // within tolerance t·d (d: the drawing's diagonal, 200√2) it needs n ≥ π / acos(1 − t·d/r) segments.
  const R = 100;
  const CIRCLE = `<svg xmlns="http://www.w3.org/2000/svg"><circle cx="0" cy="0" r="${R}" stroke="#000" fill="none"/></svg>`;
  const diag = 2 * R * Math.SQRT2;
  const rim = (t: number) => importPattern(CIRCLE, { filename: 'c.svg', curveTolerance: t, epsilon: 0 }).fold.vertices_coords;
  it('flattens finer for a smaller tolerance, each point on the circle and each chord within it', () => {
    const counts: number[] = [];
    for (const t of [1e-2, 1e-3, 1e-4]) {
      const pts = rim(t).filter((p) => Math.abs(Math.hypot(p[0], p[1]) - R) < 1e-9 * R);
      const minSegments = Math.PI / Math.acos(1 - (t * diag) / R);
      expect(pts.length).toBeGreaterThanOrEqual(Math.floor(minSegments));
      // Largest angular gap between neighbouring rim points: its sagitta is the chord's distance from the arc.
      const ang = pts.map((p) => Math.atan2(p[1], p[0])).sort((a, b) => a - b);
      let gap = ang[0] + 2 * Math.PI - ang[ang.length - 1];
      for (let i = 1; i < ang.length; i++) gap = Math.max(gap, ang[i] - ang[i - 1]);
      expect(R * (1 - Math.cos(gap / 2))).toBeLessThanOrEqual(t * diag * (1 + 1e-9));
      counts.push(pts.length);
    }
    expect(counts[1]).toBeGreaterThan(counts[0]);
    expect(counts[2]).toBeGreaterThan(counts[1]);
  });
  it('takes percent from the panel and refuses outside its range', () => {
    expect(curveToleranceFraction(0.1)).toBeCloseTo(1e-3, 15);
    expect(() => curveToleranceFraction(0)).toThrow(/curve tolerance must be 0\.001 … 10 % of the drawing's size, got 0/);
    expect(() => importPattern(CIRCLE, { filename: 'c.svg', curveTolerance: -1 })).toThrow(/curveTolerance/);
  });
});

describe('patternDimensions', () => {
  it('FOLD with frame_unit: its size in that unit and its counts', () => {
    const text = JSON.stringify({
      frame_unit: 'mm',
      vertices_coords: [[-50, 20], [150, 20], [150, 120], [-50, 120], [50, 20], [50, 120]],
      edges_vertices: [[0, 4], [4, 1], [1, 2], [2, 5], [5, 3], [3, 0], [4, 5]],
      edges_assignment: ['B', 'B', 'B', 'B', 'B', 'B', 'M'],
    });
    const d = patternDimensions(importPattern(text, { filename: 'a.fold' }).fold, 'fold');
    expect(d).toEqual({ width: 200, height: 100, unit: 'mm', vertices: 6, creases: 1 });
    expect(dimensionsText(d)).toBe('200 × 100 mm · 6 vertices · 1 crease');
  });
  it('FOLD without a unit (or "unit") says file units', () => {
    const d = patternDimensions(importPattern(GAP_FOLD, { filename: 'gap.fold' }).fold, 'fold');
    expect(d).toEqual({ width: 10, height: 10, unit: 'file units', vertices: 6, creases: 2 });
    const unit = patternDimensions({ ...importPattern(GAP_FOLD, { filename: 'gap.fold' }).fold, frame_unit: 'unit' }, 'fold');
    expect(unit.unit).toBe('file units');
  });
  it('SVG in px, ORIPA in its units', () => {
    const svg = '<svg xmlns="http://www.w3.org/2000/svg"><rect x="10" y="20" width="300" height="150" stroke="#000" fill="none"/><line x1="10" y1="20" x2="310" y2="170" stroke="#f00"/></svg>';
    expect(patternDimensions(importPattern(svg, { filename: 'r.svg' }).fold, 'svg')).toEqual({ width: 300, height: 150, unit: 'px', vertices: 4, creases: 1 });
    // tests/fixtures/oripa/square-valley.cp: the square ±200 with one valley diagonal.
    const cp = readFileSync('tests/fixtures/oripa/square-valley.cp', 'utf8');
    expect(patternDimensions(importPattern(cp, { filename: 'square-valley.cp' }).fold, 'cp')).toEqual({
      width: 400,
      height: 400,
      unit: 'ORIPA units',
      vertices: 4,
      creases: 1,
    });
  });
});

describe('triangulation rule', () => {
  // One quad (the dart-free convex quad of triangulate.test.ts) whose rules disagree, and the same quad with its
  // longer diagonal drawn as a facet line.
  const quad = (facet: boolean) => JSON.stringify({
    vertices_coords: [[0, 0], [3, 0], [3, 3], [-1, 1]],
    edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], ...(facet ? [[0, 2]] : [])],
    edges_assignment: ['B', 'B', 'B', 'B', ...(facet ? ['F'] : [])],
  });
  const inner = (text: string, triangulation?: 'conditioned' | 'original') => {
    const cp = importPattern(text, { filename: 'q.fold', triangulation }).fold;
    return cp.edges_vertices.filter((_, e) => cp.edges_assignment[e] !== 'B').map((p) => [...p].sort().join('–'));
  };
  it('picks the diagonal by the rule, default conditioned, and reaches the import worker', () => {
    expect(inner(quad(false))).toEqual(['0–2']);
    expect(inner(quad(false), 'original')).toEqual(['1–3']);
    const m = importAndCompile(quad(false), { filename: 'q.fold', settings: { triangulation: 'original' } }).fold;
    expect(m.edges_vertices.some(([a, b]) => (a === 1 && b === 3) || (a === 3 && b === 1))).toBe(true);
  });
  it('keeps a facet line the file draws under either rule', () => {
    expect(inner(quad(true), 'original')).toEqual(['0–2']);
    expect(inner(quad(true), 'conditioned')).toEqual(['0–2']);
  });
  it('names a rule it does not know', () => {
    expect(() => importPattern(quad(false), { filename: 'q.fold', triangulation: 'delaunay' as never }))
      .toThrow('triangulation: must be one of conditioned, original, got "delaunay"');
  });
});
