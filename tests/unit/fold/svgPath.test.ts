import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { OP_A, OP_C, OP_L, OP_M, OP_Q, OP_Z, arcCenter, flattenPath, parsePathData } from '../../../app/fold/svgPath.ts';
import type { FlattenBudget, ParsedPath, Polyline } from '../../../app/fold/svgPath.ts';
import { FoldError } from '../../../app/fold/types.ts';

const budget = (): FlattenBudget => ({ pointsLeft: 1e6, capped: false });
const ok = (d: string): ParsedPath => {
  const p = parsePathData(d);
  expect(p.error).toBeNull();
  return p;
};
/** Polyline points as [x, y] pairs. */
const pairs = (pl: Polyline): number[][] => {
  const o: number[][] = [];
  for (let k = 0; k < pl.pts.length; k += 2) o.push([pl.pts[k], pl.pts[k + 1]]);
  return o;
};
const flat = (d: string, tol = 0.01): Polyline[] => flattenPath(ok(d), tol, budget());

/** Distance from (x, y) to the polyline (closing segment included when closed). */
function distToPolyline(pl: Polyline, x: number, y: number): number {
  const p = pl.pts;
  let best = Infinity;
  const m = p.length / 2;
  const segs = pl.closed ? m : m - 1;
  if (m === 1) return Math.hypot(x - p[0], y - p[1]);
  for (let s = 0; s < segs; s++) {
    const ax = p[2 * s];
    const ay = p[2 * s + 1];
    const bx = p[(2 * s + 2) % p.length];
    const by = p[(2 * s + 3) % p.length];
    const dx = bx - ax;
    const dy = by - ay;
    const L = dx * dx + dy * dy;
    const t = L > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / L)) : 0;
    best = Math.min(best, Math.hypot(x - ax - t * dx, y - ay - t * dy));
  }
  return best;
}

describe('parsePathData', () => {
  it('reads absolute and relative M L H V Z', () => {
    const p = ok('M10 20 L30 40 H50 V60 Z m1 1 l2 0 h1 v-3 z');
    expect(p.ops).toEqual([OP_M, OP_L, OP_L, OP_L, OP_Z, OP_M, OP_L, OP_L, OP_L, OP_Z]);
    // After Z the current point is the subpath start (10, 20), so "m1 1" lands on (11, 21).
    expect(p.args).toEqual([10, 20, 30, 40, 50, 40, 50, 60, 11, 21, 13, 21, 14, 21, 14, 18]);
  });

  it('treats extra pairs after M/m as L/l, and packs numbers like "-.5.5" and "1e-3"', () => {
    expect(ok('M0 0 1 1 2 0').ops).toEqual([OP_M, OP_L, OP_L]);
    expect(ok('m1 1 1 1').args).toEqual([1, 1, 2, 2]);
    expect(ok('M-.5.5L1e-3-2E+1').args).toEqual([-0.5, 0.5, 0.001, -20]);
    expect(ok('M1,2,3,4').args).toEqual([1, 2, 3, 4]);
  });

  it('reflects control points for S and T, and not after other commands', () => {
    const c = ok('M0 0 C1 1 2 1 3 0 S5 -1 6 0');
    expect(c.ops).toEqual([OP_M, OP_C, OP_C]);
    expect(c.args.slice(8, 14)).toEqual([4, -1, 5, -1, 6, 0]); // first control = 2·(3,0) − (2,1)
    const q = ok('M0 0 Q1 1 2 0 t2 0');
    expect(q.args.slice(6, 10)).toEqual([3, -1, 4, 0]);
    const s = ok('M0 0 L1 0 S2 1 3 0');
    expect(s.args.slice(4, 6)).toEqual([1, 0]); // no previous curve: first control is the current point
    expect(ok('M0 0 q1 1 2 0').curved).toBe(true);
    expect(ok('M0 0 l1 1').curved).toBe(false);
  });

  it('reads arc flags without separators', () => {
    const p = ok('M0 0a1 1 0 012 0');
    expect(p.ops).toEqual([OP_M, OP_A]);
    expect(p.args.slice(2)).toEqual([1, 1, 0, 0, 1, 2, 0]);
  });

  it('starts a new subpath when a drawing command follows Z', () => {
    const p = ok('M1 1 L2 1 Z L3 3');
    expect(p.ops).toEqual([OP_M, OP_L, OP_Z, OP_M, OP_L]);
    expect(p.args.slice(4)).toEqual([1, 1, 3, 3]);
  });

  it.each([
    ['L1 2', /start with M/, 0],
    ['M1 2 L3', /needs 2 numbers/, 1],
    ['M1 2 X3 4', /unknown path command "X"/, 1],
    ['M1 2 Z 3 4', /after Z/, 2],
    ['M1 2 a1 1 0 2 1 3 3', /arc flag/, 1],
    ['M1 2 L', /"L" has no arguments/, 1],
    ['M1 2 L 1e999 0', /out of range/, 1],
  ])('reports %j and keeps what came before', (d, re, kept) => {
    const p = parsePathData(d, 'path[4] d');
    expect(p.error).toBeInstanceOf(FoldError);
    expect(p.error!.message).toMatch(/^path\[4\] d/);
    expect(p.error!.message).toMatch(re);
    expect(p.ops.length).toBe(kept);
  });

  it('never throws on random path strings; flattening throws only FoldError (property)', () => {
    const tok = fc.constantFrom(...'MmLlHhVvCcSsQqTtAaZz'.split(''), '0', '1', '-', '.', 'e', ' ', ',', '2.5', '-3', '1e2', '9e9', 'X');
    fc.assert(
      fc.property(fc.array(tok, { maxLength: 40 }), fc.double({ min: 1e-6, max: 10, noNaN: true }), (parts, tol) => {
        const p = parsePathData(parts.join(''));
        expect(p.args.every(Number.isFinite)).toBe(true);
        try {
          flattenPath(p, tol, { pointsLeft: 20000, capped: false });
        } catch (e) {
          if (!(e instanceof FoldError)) throw e;
        }
      }),
      { numRuns: 2000 },
    );
  });
});

describe('flattenPath', () => {
  it('keeps straight paths as they are and closes on Z', () => {
    const [a, b] = flat('M0 0 L1 0 L1 1 Z M5 5 L6 6');
    expect(pairs(a)).toEqual([[0, 0], [1, 0], [1, 1]]);
    expect(a.closed).toBe(true);
    expect(pairs(b)).toEqual([[5, 5], [6, 6]]);
    expect(b.closed).toBe(false);
    // An explicit return to the start before Z is dropped: the closing segment draws it.
    expect(pairs(flat('M0 0 L1 0 L1 1 L0 0 Z')[0])).toEqual([[0, 0], [1, 0], [1, 1]]);
  });

  it('flattens cubics within the tolerance of the true curve (property)', () => {
    const coord = fc.double({ min: -100, max: 100, noNaN: true });
    fc.assert(
      fc.property(fc.array(coord, { minLength: 8, maxLength: 8 }), fc.double({ min: 1e-3, max: 5, noNaN: true }), (c, tol) => {
        const [x0, y0, x1, y1, x2, y2, x3, y3] = c;
        const [pl] = flattenPath(ok(`M${x0} ${y0}C${x1} ${y1} ${x2} ${y2} ${x3} ${y3}`), tol, budget());
        // Oracle: the Bernstein form sampled densely; each true point must be within tol of the polyline.
        for (let s = 0; s <= 400; s++) {
          const t = s / 400;
          const u = 1 - t;
          const x = u * u * u * x0 + 3 * u * u * t * x1 + 3 * u * t * t * x2 + t * t * t * x3;
          const y = u * u * u * y0 + 3 * u * u * t * y1 + 3 * u * t * t * y2 + t * t * t * y3;
          expect(distToPolyline(pl, x, y)).toBeLessThanOrEqual(tol * (1 + 1e-9));
        }
      }),
      { numRuns: 60 },
    );
  });

  it('flattens quadratics within the tolerance', () => {
    const tol = 0.05;
    const [pl] = flat('M0 0 Q50 80 100 0', tol);
    for (let s = 0; s <= 1000; s++) {
      const t = s / 1000;
      const u = 1 - t;
      expect(distToPolyline(pl, 2 * u * t * 50 + t * t * 100, 2 * u * t * 80)).toBeLessThanOrEqual(tol);
    }
  });

  it('flattens a circular arc: vertices on the circle, the true arc within tolerance, sweep direction right', () => {
    const tol = 1e-3;
    const [pl] = flat('M0 0 A1 1 0 0 1 2 0', tol);
    for (const [x, y] of pairs(pl)) {
      expect(Math.hypot(x - 1, y)).toBeCloseTo(1, 12);
      expect(y).toBeLessThanOrEqual(1e-12); // sweep 1 = increasing angle: through (1, −1)
    }
    for (let s = 0; s <= 1000; s++) {
      const th = Math.PI + (Math.PI * s) / 1000;
      expect(distToPolyline(pl, 1 + Math.cos(th), Math.sin(th))).toBeLessThanOrEqual(tol);
    }
  });

  it('flattens a rotated elliptical arc, and scales radii that are too small', () => {
    const tol = 1e-3;
    const phi = (30 * Math.PI) / 180;
    const R = (x: number, y: number): [number, number] => [Math.cos(phi) * x - Math.sin(phi) * y, Math.sin(phi) * x + Math.cos(phi) * y];
    const [sx, sy] = R(-2, 0);
    const [ex, ey] = R(2, 0);
    const [pl] = flat(`M${sx} ${sy}A2 1 30 0 1 ${ex} ${ey}`, tol);
    for (let s = 0; s <= 1000; s++) {
      const th = Math.PI + (Math.PI * s) / 1000;
      const [x, y] = R(2 * Math.cos(th), Math.sin(th));
      expect(distToPolyline(pl, x, y)).toBeLessThanOrEqual(tol);
    }
    // Radii 0.1 cannot span 2 units: SVG scales them up to the smallest fitting ellipse (radius 1 here).
    const c = arcCenter(0, 0, 0.1, 0.1, 0, 0, 1, 2, 0)!;
    expect(c.rx).toBeCloseTo(1, 12);
    expect(c.cx).toBeCloseTo(1, 12);
    expect(c.cy).toBeCloseTo(0, 12);
    // Zero radius is a straight line.
    expect(pairs(flat('M0 0 A0 1 0 0 1 2 0')[0])).toEqual([[0, 0], [2, 0]]);
  });

  it('stops with a FoldError when the point budget runs out', () => {
    const d = 'M0 0' + ' A1000 1000 0 1 1 0 1'.repeat(50);
    expect(() => flattenPath(ok(d), 1e-6, { pointsLeft: 1000, capped: false })).toThrow(FoldError);
  });
});
