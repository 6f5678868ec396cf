// Closed Kresling tower (patterns/generators/kreslingTower.ts): a closed, consistently oriented surface whose bar
// lengths fit both of Guest & Pellegrino's stress-free states (computed here from the formulas of docs/NUMERICS.md
// §Kresling tower, not the generator's), state 1 stress-free in the model, and a second equilibrium near state 2 at
// the soft-crease material — which the default material does not have.
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel, DEFAULT_PARAMS, evaluate, solveStatic, type OrigamiModel, type Pin, type SolverParams } from '../../../app/model/index.ts';
import { FireSolver } from '../../../app/model/fireSolver.ts';
import { buildLibrary } from '../../../patterns/generators/library.ts';
import { KRESLING_TOWER_PARAMS, kreslingTower } from '../../../patterns/generators/kreslingTower.ts';

const n = 6, R = 1, h1 = 1.6, phi1 = (80 * Math.PI) / 180;
const phi2 = Math.PI + (2 * Math.PI) / n - phi1; // docs/NUMERICS.md §Kresling tower: φ1 + φ2 = π + 2π/n
const h2 = Math.sqrt(h1 * h1 + 2 * R * R * (Math.cos(phi2) - Math.cos(phi1))); // 0.577337339079
const SOFT: SolverParams = { ...DEFAULT_PARAMS, ...KRESLING_TOWER_PARAMS };

const text = buildLibrary().get('kresling-tower.fold')!;
const { fold } = importPattern(text, { filename: 'kresling-tower.fold' });
const model = compileModel(fold);

/** Pattern-frame state: bottom ring at z 0, top ring turned by φ at height h, cap centres on the axis. */
function state(phi: number, h: number): number[][] {
  const out: number[][] = [];
  for (let r = 0; r < 2; r++) {
    for (let j = 0; j < n; j++) {
      const a = (2 * Math.PI * j) / n + r * phi;
      out.push([R * Math.cos(a), R * Math.sin(a), r * h]);
    }
  }
  out.push([0, 0, 0], [0, 0, h]);
  return out;
}
const toInternal = (m: OrigamiModel, p: number[][]) => Float64Array.from(p.flatMap((v) => v.map((x, d) => (x - m.center[d]) / m.scale)));
/** Mean top-ring z minus mean bottom-ring z, pattern units (ring vertices only). */
function height(m: OrigamiModel, x: ArrayLike<number>): number {
  let s = 0;
  for (let j = 0; j < n; j++) s += x[3 * (n + j) + 2] - x[3 * j + 2];
  return (s / n) * m.scale;
}
const dist = (a: number[], b: number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe('closed Kresling tower: the file', () => {
  it('is a closed, consistently oriented surface: every edge in two faces, once each way; Euler 2', () => {
    const V = fold.vertices_coords.length, E = fold.edges_vertices.length, F = fold.faces_vertices.length;
    expect([V, E, F]).toEqual([2 * n + 2, 6 * n, 4 * n]); // rings + cap centres; rings, sides, diagonals, spokes
    expect(V - E + F).toBe(2);
    const directed = new Map<string, number>();
    for (const f of fold.faces_vertices) for (let c = 0; c < 3; c++) {
      const k = `${f[c]},${f[(c + 1) % 3]}`;
      directed.set(k, (directed.get(k) ?? 0) + 1);
    }
    for (const [p, q] of fold.edges_vertices) {
      expect(directed.get(`${p},${q}`), `${p}-${q}`).toBe(1);
      expect(directed.get(`${q},${p}`), `${q}-${p}`).toBe(1);
    }
    // Outward normals: every face's normal points away from the axis point at its height (caps: up/down).
    const c = fold.vertices_coords;
    for (const [p, q, r] of fold.faces_vertices) {
      const u = [0, 1, 2].map((d) => c[q][d] - c[p][d]), w = [0, 1, 2].map((d) => c[r][d] - c[p][d]);
      const nrm = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
      const g = [0, 1, 2].map((d) => (c[p][d] + c[q][d] + c[r][d]) / 3);
      const out = [g[0], g[1], g[2] - h1 / 2];
      expect(nrm[0] * out[0] + nrm[1] * out[1] + nrm[2] * out[2]).toBeGreaterThan(0);
    }
  });

  it('is state 1, and state 2 (closed form) has the same length on every edge', () => {
    const s1 = state(phi1, h1), s2 = state(phi2, h2);
    fold.vertices_coords.forEach((p, v) => expect(dist(p, s1[v]), `vertex ${v}`).toBeLessThan(1e-11)); // stored to 1e-12
    for (const [p, q] of fold.edges_vertices) {
      // h2 is irrational: agreement to round-off says the two states are isometric on the bars.
      expect(Math.abs(dist(s1[p], s1[q]) - dist(s2[p], s2[q])), `${p}-${q}`).toBeLessThan(1e-12);
    }
    const count = (a: string) => fold.edges_assignment.filter((x) => x === a).length;
    expect([count('M'), count('V'), count('F'), count('U'), count('B')]).toEqual([n, n, 2 * n, 2 * n, 0]);
  });

  it('fold angles are the state-1 dihedral angles (targets at 100 % = rest angles)', () => {
    expect(model.creaseCount).toBe(6 * n); // every edge joins two triangles
    for (let c = 0; c < model.creaseCount; c++) {
      // File angles are rounded to 1e-9°.
      if (Number.isFinite(model.creaseTargetAngle[c])) expect(Math.abs(model.creaseTargetAngle[c] - model.creaseRestAngle[c])).toBeLessThan(1e-9);
    }
  });
});

describe('closed Kresling tower: bistability in the model', () => {
  it('(a) state 1 is an equilibrium at fold percent 100, default and soft material', () => {
    const f = new Float64Array(3 * model.nodeCount);
    for (const p of [DEFAULT_PARAMS, SOFT]) {
      const e = evaluate(model, p, 1, model.restPositions, f);
      // Stress-free up to the 1e-12 coordinate and 1e-9° angle rounding: E ~ kFold·L·(1e-11)², |F| ~ k·1e-11.
      expect(e).toBeLessThan(1e-18);
      expect(Math.max(...f.map(Math.abs))).toBeLessThan(1e-8);
    }
  });

  it('(b) from closed-form state 2, soft material: a second equilibrium near h2, a true minimum', () => {
    const start = toInternal(model, state(phi2, h2));
    const r = solveStatic(model, SOFT, 100, { initial: start, maxIter: 200 });
    expect(r.converged).toBe(true);
    const h = height(model, r.positions);
    // Measured 0.59548 (h2 0.57734): the crease springs still aim at state 1's angles and pull it 3 % taller. 5 %.
    expect(Math.abs(h - h2) / h2).toBeLessThan(0.05);
    expect(Math.abs(h - h1)).toBeGreaterThan(0.9);
    expect(r.energy).toBeGreaterThan(1e-3); // not stress-free: 0.0215, the creases' price
    // A minimum, not a saddle: FIRE (a descent method) from a perturbed copy stays there.
    const x = Float64Array.from(r.positions);
    for (let i = 0; i < x.length; i++) x[i] += 0.01 * Math.sin(7.3 * i + 1); // ~1 % of the tower's size
    const fire = new FireSolver();
    fire.load({ ...model, restPositions: x });
    fire.setParams(SOFT);
    fire.setFoldPercent(100);
    fire.relax(1e-8, 20000);
    expect(Math.abs(height(model, fire.positions) - h)).toBeLessThan(1e-4);
  });

  it('control: at the default material state 2 is no equilibrium; it falls back to state 1', () => {
    const r = solveStatic(model, DEFAULT_PARAMS, 100, { initial: toInternal(model, state(phi2, h2)), maxIter: 100 });
    expect(Math.abs(height(model, r.positions) - h1)).toBeLessThan(1e-3);
    expect(r.energy).toBeLessThan(1e-12);
  });

  it('bottom ring held, a spring pull on a top vertex snaps it to state 2 and it stays; a short pull does not', () => {
    const s1 = toInternal(model, state(phi1, h1)), s2 = toInternal(model, state(phi2, h2));
    const bottom: Pin[] = Array.from({ length: n }, (_, v) => ({ node: v, x: s1[3 * v], y: s1[3 * v + 1], z: s1[3 * v + 2] }));
    const top = n; // vertex 0 of the top ring
    const pull: Pin = { node: top, x: s2[3 * top], y: s2[3 * top + 1], z: s2[3 * top + 2], stiffness: 4 }; // PULL_STIFFNESS
    const run = (pullSteps: number) => {
      const fire = new FireSolver();
      fire.load(model);
      fire.setParams(SOFT);
      fire.setFoldPercent(100);
      fire.setPins([...bottom, pull]);
      fire.step(pullSteps);
      fire.setPins(bottom);
      fire.step(3000);
      const h = height(model, fire.positions);
      fire.step(1000);
      return { h, later: height(model, fire.positions) };
    };
    const snapped = run(2000);
    // Measured 0.5938 with the bottom ring pinned (a touch lower than free: the cap's centre cannot bulge).
    expect(Math.abs(snapped.h - h2) / h2).toBeLessThan(0.05);
    expect(Math.abs(snapped.later - snapped.h)).toBeLessThan(1e-4);
    const brief = run(20);
    expect(Math.abs(brief.later - h1)).toBeLessThan(0.01);
  });
});
