// FIRE with Gershgorin masses converges to the Newton reference (staticSolver.ts) on a Miura-ori (default and
// stiff material), a waterbomb base and a kirigami sheet with an interior cut; heavy ball on the Miura too.
//
// Tolerances. FIRE stops on the relative residual (metrics.ts `residual`) at 1e-9, the Newton reference's own
// default: float64 round-off floors that residual near 1e-10 at EA 1e5. Positions are then compared after rigid
// alignment (Kabsch) in internal units (model size 1). At a residual r the position error is about r·‖F‖/λ_min;
// measured: 3e-9 (Miura), 5e-13 (stiff Miura: its soft modes carry little force), 3e-10 (waterbomb), so 1e-6
// leaves ≥ 300× margin for a different path through round-off, and sits far below what a wrong fold branch or an
// unconverged solve gives (the references are 0.17–0.37 away from the flat start; asserted > 0.05).
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { FireSolver } from '../../../app/model/fireSolver.ts';
import { HeavyBallSolver } from '../../../app/model/heavyBall.ts';
import { alignedError, residual } from '../../../app/model/metrics.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type SolverParams } from '../../../app/model/types.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { waterbombBase } from '../../../patterns/generators/bases.ts';
import { cleanPattern } from '../../../app/fold/clean.ts';
import type { Assignment } from '../../../app/fold/types.ts';
import { fromTriangles } from './patterns.ts';

const STIFF: SolverParams = { ...DEFAULT_PARAMS, EA: 1e5, kFold: 0.1, kFacet: 1e4 };
const TOL = 1e-9;
const POS_TOL = 1e-6;

function miura(cells: number) {
  return compileModel(miuraOri({ cellsX: cells, cellsY: cells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
}

/** Relaxes with FIRE and with Newton from flat; returns the FIRE result, its residual and the aligned error. */
function compare(model: OrigamiModel, params: SolverParams, percent: number, maxSteps: number) {
  const ref = solveStatic(model, params, percent);
  expect(ref.converged).toBe(true);
  const s = new FireSolver();
  s.load(model);
  s.setParams(params);
  s.setFoldPercent(percent);
  const r = s.relax(TOL, maxSteps);
  // The residual is recomputed here from the positions alone, not taken from the solver's own report.
  const check = residual(model, params, percent / 100, s.positions, { state: { creaseAngle: s.creaseAngles } });
  const err = alignedError(s.positions, ref.positions).max;
  const moved = alignedError(model.restPositions, ref.positions).max;
  return { r, check, err, moved, solver: s };
}

describe('FIRE converges to the Newton reference', () => {
  it('Miura-ori 3×3, default material, 50 %', () => {
    const { r, check, err, moved } = compare(miura(3), DEFAULT_PARAMS, 50, 20_000);
    expect(r.converged).toBe(true);
    expect(check.relative).toBeLessThanOrEqual(TOL * 1.0001);
    expect(moved).toBeGreaterThan(0.05); // the reference is far from flat: the comparison means something
    expect(err).toBeLessThan(POS_TOL);
  });

  it('Miura-ori 3×3, stiff material (EA 1e5, kFold 0.1, kFacet 1e4), 50 %', () => {
    const { r, check, err, moved } = compare(miura(3), STIFF, 50, 60_000);
    expect(r.converged).toBe(true);
    expect(check.relative).toBeLessThanOrEqual(TOL * 1.0001);
    expect(moved).toBeGreaterThan(0.05);
    expect(err).toBeLessThan(POS_TOL);
  });

  it('waterbomb base, 60 %', () => {
    const cp = cleanPattern(waterbombBase(), { source: 'waterbomb.fold' }).fold;
    const { r, err, moved } = compare(compileModel(cp), DEFAULT_PARAMS, 60, 20_000);
    expect(r.converged).toBe(true);
    expect(moved).toBeGreaterThan(0.05);
    expect(err).toBeLessThan(POS_TOL);
  });

  it('kirigami: an interior slit lets the two halves of a crease line fold opposite ways', () => {
    const { model, slit } = slitSheet();
    const { r, err, moved, solver } = compare(model, DEFAULT_PARAMS, 60, 30_000);
    expect(r.converged).toBe(true);
    expect(moved).toBeGreaterThan(0.05);
    expect(err).toBeLessThan(POS_TOL);
    // The cut opens: its two copies of the middle node part (they start coincident).
    const [a, b] = slit;
    const x = solver.positions;
    expect(Math.hypot(x[3 * a] - x[3 * b], x[3 * a + 1] - x[3 * b + 1], x[3 * a + 2] - x[3 * b + 2])).toBeGreaterThan(0.02);
  });
});

describe('heavy ball (β 0.99, same masses) converges to the Newton reference', () => {
  it('Miura-ori 3×3, default material, 50 %', () => {
    const model = miura(3);
    const ref = solveStatic(model, DEFAULT_PARAMS, 50);
    const s = new HeavyBallSolver(0.99);
    s.load(model);
    s.setFoldPercent(50);
    const r = s.relax(TOL, 40_000);
    expect(r.converged).toBe(true);
    expect(alignedError(s.positions, ref.positions).max).toBeLessThan(POS_TOL);
  });
});

/**
 * 4×4 unit squares. Valleys (90°) on x = 1 and x = 3; on x = 2 a valley below y = 2 and a mountain above. A slit
 * along y = 2 from x = 1 to x = 3 (node (2, 2) doubled for the squares above) separates the two halves of x = 2,
 * which could not fold opposite ways across an uncut sheet. Other interior edges are J (kept flat).
 */
function slitSheet() {
  const n = 4;
  const coords: number[][] = [];
  for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) coords.push([i, j]);
  const id = (i: number, j: number) => j * (n + 1) + i;
  const twin = coords.length;
  coords.push([2, 2]);
  const faces: number[][] = [];
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const corner = (ii: number, jj: number) => (ii === 2 && jj === 2 && j >= 2 && (i === 1 || i === 2) ? twin : id(ii, jj));
      const [a, b, c, d] = [corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)];
      faces.push(...((i + j) % 2 ? [[a, b, c], [a, c, d]] : [[a, b, d], [b, c, d]]));
    }
  }
  const creases: Record<string, { assignment: Assignment; angle: number | null }> = {};
  for (const f of faces) {
    for (let c = 0; c < 3; c++) {
      const u = f[c], v = f[(c + 1) % 3];
      const [x0, y0] = coords[u], [x1, y1] = coords[v];
      const key = `${Math.min(u, v)}-${Math.max(u, v)}`;
      if (x0 === x1 && x0 > 0 && x0 < n) {
        const mountain = x0 === 2 && Math.min(y0, y1) >= 2;
        creases[key] = mountain ? { assignment: 'M', angle: -90 } : { assignment: 'V', angle: 90 };
      } else {
        creases[key] = { assignment: 'J', angle: 0 };
      }
    }
  }
  const model = compileModel(fromTriangles(coords, faces, creases));
  return { model, slit: [id(2, 2), twin] as const };
}
