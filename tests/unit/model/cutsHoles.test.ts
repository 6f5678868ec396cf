// Patterns with a cut and with a hole fold without NaN; a U hinge has no restoring force.
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { evaluate } from '../../../app/model/forces.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../../../app/model/types.ts';
import type { Assignment } from '../../../app/fold/types.ts';
import { fromTriangles, singleCrease } from './patterns.ts';

/** n×n grid of unit squares, each split along its (i+j)-parity diagonal; `skip` squares left out (holes). */
function grid(n: number, skip: (i: number, j: number) => boolean = () => false) {
  const coords: number[][] = [];
  for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) coords.push([i, j]);
  const id = (i: number, j: number) => j * (n + 1) + i;
  const faces: number[][] = [];
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      if (skip(i, j)) continue;
      const [a, b, c, d] = [id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)];
      faces.push(...((i + j) % 2 ? [[a, b, c], [a, c, d]] : [[a, b, d], [b, c, d]]));
    }
  }
  return { coords, faces, id };
}

/** Every interior edge on the vertical grid lines x = 1…n−1 a valley of `angle`, the rest J. */
function creases(faces: number[][], coords: number[][], angle: number) {
  const out: Record<string, { assignment: Assignment; angle: number | null }> = {};
  for (const f of faces) {
    for (let c = 0; c < 3; c++) {
      const a = f[c], b = f[(c + 1) % 3];
      const key = `${Math.min(a, b)}-${Math.max(a, b)}`;
      const vertical = coords[a][0] === coords[b][0];
      out[key] = vertical ? { assignment: 'V', angle } : { assignment: 'J', angle: 0 };
    }
  }
  return out;
}

/** Folded to 80 %, explicitly (3000 steps) and by Newton: all positions finite, and Newton converged. */
function expectFoldsFinite(model: OrigamiModel): void {
  const s = new CpuSolver();
  s.load(model);
  s.setFoldPercent(80);
  s.step(3000);
  expect(s.positions.every(Number.isFinite)).toBe(true);
  const r = solveStatic(model, DEFAULT_PARAMS, 80);
  expect(r.positions.every(Number.isFinite)).toBe(true);
  expect(r.converged).toBe(true);
}

describe('cuts and holes', () => {
  it('a sheet with a slit folds without NaN (explicit and static)', () => {
    // 3×3 grid; the slit runs up the line x = 1 from the bottom edge to y = 2: nodes on it are duplicated
    // for the squares right of the line.
    const n = 3;
    const { coords, faces, id } = grid(n);
    const dup = new Map<number, number>();
    for (const j of [0, 1]) { dup.set(id(1, j), coords.length); coords.push([...coords[id(1, j)]]); }
    for (const f of faces) {
      const right = f.some((v) => coords[v][0] > 1);
      if (right) for (let c = 0; c < 3; c++) if (dup.has(f[c])) f[c] = dup.get(f[c]) as number;
    }
    const cp = fromTriangles(coords, faces, creases(faces, coords, 90));
    // The slit edges are boundaries now: they sit in one face each.
    const model = compileModel(cp);
    expectFoldsFinite(model);
  });

  it('a sheet with a hole folds without NaN (explicit and static)', () => {
    const { coords, faces } = grid(3, (i, j) => i === 1 && j === 1);
    const model = compileModel(fromTriangles(coords, faces, creases(faces, coords, 90)));
    expectFoldsFinite(model);
  });

  it('an undriven (U) hinge swings free: no energy and no force at any angle', () => {
    const model = compileModel(singleCrease('U', null), { scale: 1 });
    const x = Float64Array.from(model.restPositions);
    const f = new Float64Array(12);
    const y0 = x[7];
    for (const deg of [0, 30, 90, 150, 179]) {
      const t = (deg * Math.PI) / 180;
      x[7] = y0 * Math.cos(t);
      x[8] = y0 * Math.sin(t);
      // Rigid rotation of the flap: bars and face angles unchanged, so the energy is 0 up to round-off.
      const e = evaluate(model, { ...DEFAULT_PARAMS, kFold: 5, kFacet: 5 }, 1, x, f);
      expect(e).toBeLessThan(1e-28);
      expect(Math.max(...f.map(Math.abs))).toBeLessThan(1e-13);
    }
    // While the same geometry with a V crease pulls back toward its target.
    const v = compileModel(singleCrease('V', 0), { scale: 1 });
    expect(evaluate(v, DEFAULT_PARAMS, 1, x, f)).toBeGreaterThan(0.1);
  });
});
