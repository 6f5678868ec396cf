// Generators: the line-art planarizer, closed-form geometry (Kresling bistability, twist and Yoshimura sectors),
// parameter checks.
import { describe, expect, it } from 'vitest';
import type { FoldFile } from '../../../app/fold/types.ts';
import { flatFoldProblems } from '../../../patterns/generators/flatFoldable.ts';
import { kresling, kreslingGeometry } from '../../../patterns/generators/kresling.ts';
import { clipToRect, line, linesToFold, rectBoundary } from '../../../patterns/generators/lineArt.ts';
import { popupBox } from '../../../patterns/generators/popup.ts';
import { squareTwist } from '../../../patterns/generators/twist.ts';
import { yoshimura } from '../../../patterns/generators/yoshimura.ts';
import { kirigamiLattice } from '../../../patterns/generators/kirigami.ts';

const credit = { title: 't', author: 'a', description: 'd' };
const count = (f: FoldFile, a: string) => f.edges_assignment!.filter((x) => x === a).length;
const len = (f: FoldFile, e: number) => {
  const [p, q] = f.edges_vertices![e];
  const [a, b] = [f.vertices_coords![p], f.vertices_coords![q]];
  return Math.hypot(a[0] - b[0], a[1] - b[1]);
};

describe('linesToFold', () => {
  it('splits crossings and T-junctions, merges shared points', () => {
    // An X in a square plus a line from the centre to an edge midpoint: centre has degree 5, the T on the edge splits it.
    const f = linesToFold(
      [...rectBoundary(0, 0, 2, 2), line([0, 0], [2, 2], 'V'), line([2, 0], [0, 2], 'V'), line([1, 1], [1, 0], 'M')],
      credit,
    );
    expect(f.vertices_coords).toHaveLength(6); // 4 corners, centre, bottom midpoint
    expect(count(f, 'B')).toBe(5);
    expect(count(f, 'V')).toBe(4);
    expect(count(f, 'M')).toBe(1);
    expect(f.edges_foldAngle![f.edges_assignment!.indexOf('M')]).toBe(-180);
  });

  it('a crease drawn along the boundary stays boundary; conflicting creases are an error', () => {
    const f = linesToFold([...rectBoundary(0, 0, 1, 1), line([0, 0], [1, 0], 'V')], credit);
    expect(count(f, 'V')).toBe(0);
    expect(() => linesToFold([line([0, 0], [1, 0], 'V'), line([0.5, 0], [2, 0], 'M')], credit)).toThrow(/overlaps/);
  });

  it('clipToRect', () => {
    const c = clipToRect(line([-1, 0.5], [3, 0.5], 'M'), 0, 0, 2, 1)!;
    expect(c.a).toEqual([0, 0.5]);
    expect(c.b).toEqual([2, 0.5]);
    expect(clipToRect(line([-1, 2], [3, 2], 'M'), 0, 0, 2, 1)).toBeNull();
  });
});

describe('Kresling (Guest & Pellegrino)', () => {
  it('docs/NUMERICS.md §Kresling tower: n 6, R 1, h1 1.6, φ1 80° → φ2 160°, h2 0.577337339079', () => {
    const g = kreslingGeometry({ n: 6, R: 1, h1: 1.6, phi1: (80 * Math.PI) / 180 });
    expect((g.phi2 * 180) / Math.PI).toBeCloseTo(160, 10);
    expect(g.h2).toBeCloseTo(0.577337339079, 11);
  });

  it('the flat strip has the lengths of both stress-free states (independent 3D check)', () => {
    const f = kresling();
    const n = 6, R = 1;
    const states = [[1.6, 80], [0.577337339079, 160]].map(([h, phi]) => {
      const p = (phi * Math.PI) / 180;
      const B0 = [R, 0, 0];
      const T = (k: number) => [R * Math.cos((2 * Math.PI * k) / n + p), R * Math.sin((2 * Math.PI * k) / n + p), h];
      const d = (u: number[], v: number[]) => Math.hypot(u[0] - v[0], u[1] - v[1], u[2] - v[2]);
      // Side b: T0 to B0; diagonal c: T0 to B1 (= T_{-1} to B0).
      return { b: d(T(0), B0), c: d(T(-1), B0) };
    });
    const lensOf = (a: string) => f.edges_assignment!.map((x, e) => (x === a ? len(f, e) : NaN)).filter((x) => !Number.isNaN(x));
    const M = lensOf('M'), V = lensOf('V');
    // Stored coordinates are rounded to 1e-12; h2 is given to 12 digits.
    for (const s of states) {
      for (const l of M) expect(Math.min(Math.abs(l - s.b), Math.abs(l - s.c))).toBeLessThan(1e-9);
      for (const l of V) expect(Math.min(Math.abs(l - s.b), Math.abs(l - s.c))).toBeLessThan(1e-9);
    }
    expect(M.length + V.length).toBe(2 * n - 1); // n diagonals, n − 1 inner sides (the two ends are the seam)
  });
});

describe('twists and rows', () => {
  it('square twist: polygon corners only, no stray crossings; flat-foldable for several twists and n', () => {
    for (const [n, twist] of [[4, 0.2], [4, 0.6], [5, 0.4], [6, 0.3], [8, 0.3]]) {
      const f = squareTwist({ n, radius: 0.3, twist });
      expect(flatFoldProblems(f), `n ${n} τ ${twist}`).toEqual([]);
      // n interior corners; every other vertex on the boundary (two pleat ends per edge plus the 4 sheet corners).
      expect(f.vertices_coords!.length, `n ${n} τ ${twist}`).toBe(n + 2 * n + 4);
    }
    expect(() => squareTwist({ n: 4, twist: 1.2 })).toThrow(/twist/);
  });

  it('Yoshimura is flat-foldable up to α = 60° and not beyond (big-little-big)', () => {
    for (const h of [0.3, 0.5, 0.8, Math.sqrt(3) / 2]) expect(flatFoldProblems(yoshimura({ cols: 4, rows: 3, w: 1, h })), `h ${h}`).toEqual([]);
    const tall = flatFoldProblems(yoshimura({ cols: 4, rows: 3, w: 1, h: 0.9 }));
    expect(tall.length).toBeGreaterThan(0);
    expect(tall.every((p) => p.problem.includes('big-little-big'))).toBe(true);
  });

  it('kirigami cuts end inside the sheet; the pop-up has two cuts and the reversed spine', () => {
    const k = kirigamiLattice();
    const onBoundary = (x: number, y: number) => x === 0 || y === 0 || x === 2 || y === 2;
    k.edges_vertices!.forEach(([p, q], e) => {
      if (k.edges_assignment![e] !== 'C') return;
      for (const v of [p, q]) expect(onBoundary(k.vertices_coords![v][0], k.vertices_coords![v][1])).toBe(false);
    });
    expect(count(k, 'C')).toBeGreaterThan(20);
    const p = popupBox();
    expect(count(p, 'C')).toBe(4); // two cuts, each split by the spine
    expect(count(p, 'M')).toBe(1);
    expect(count(p, 'V')).toBe(4);
  });
});
