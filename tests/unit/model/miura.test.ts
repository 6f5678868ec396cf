// Miura-ori: the generator against Schenk & Guest's closed form, and the static equilibrium with rigid-path
// file angles against the closed-form folded state (docs/NUMERICS.md §Miura-ori folded state).
import { describe, expect, it } from 'vitest';
import { miuraGeometry, miuraOri } from '../../../patterns/generators/miura.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { foldAngle } from '../../../app/model/creaseForces.ts';
import { alignedError } from '../../../app/model/metrics.ts';
import { CREASE_FOLD, DEFAULT_PARAMS } from '../../../app/model/types.ts';

const DEG = Math.PI / 180;
const STIFF = { ...DEFAULT_PARAMS, EA: 1e5, kFold: 0.1, kFacet: 1e4 };

function extent(x: ArrayLike<number>, d: number): number {
  let lo = Infinity, hi = -Infinity;
  for (let t = d; t < x.length; t += 3) { lo = Math.min(lo, x[t]); hi = Math.max(hi, x[t]); }
  return hi - lo;
}

describe('Miura-ori generator', () => {
  it('reproduces the worked example H, S, L, V, ρ_z, ρ_s (a = b = 1, γ 60°, θ 30°)', () => {
    const g = miuraGeometry(1, 1, 60 * DEG, 30 * DEG);
    expect(g.H).toBeCloseTo(0.4330127019, 10);
    expect(g.S).toBeCloseTo(0.8320502943, 10);
    expect(g.L).toBeCloseTo(0.9013878189, 10);
    expect(g.V).toBeCloseTo(0.5547001962, 10);
    expect(g.zigzagAngle / DEG).toBeCloseTo(60, 10);
    expect(g.straightAngle / DEG).toBeCloseTo(32.204227504, 8);
  });

  it('gives a valid triangulated pattern whose folded state is an isometry with the file angles', () => {
    for (const gamma of [60 * DEG, 45 * DEG]) {
      const m = 3, n = 2, theta = 40 * DEG;
      const { pattern, folded } = miuraOri({ cellsX: m, cellsY: n, a: 1.3, b: 0.8, gamma, theta });
      const model = compileModel(pattern); // throws on CW faces, non-manifold or missing edges
      expect(model.faceCount).toBe(2 * 4 * m * n);
      // Every interior edge is a crease (shared by two triangles).
      const boundary = pattern.edges_assignment.filter((a) => a === 'B').length;
      expect(model.creaseCount).toBe(pattern.edges_vertices.length - boundary);
      expect(boundary).toBe(2 * (2 * m) + 2 * (2 * n));
      // Isometry: every edge keeps its flat length in the closed-form state (Schenk & Guest is rigid).
      for (const [u, v] of pattern.edges_vertices) {
        const [x0, y0] = pattern.vertices_coords[u], [x1, y1] = pattern.vertices_coords[v];
        const flat = Math.hypot(x1 - x0, y1 - y0);
        const f = Math.hypot(folded[3 * v] - folded[3 * u], folded[3 * v + 1] - folded[3 * u + 1], folded[3 * v + 2] - folded[3 * u + 2]);
        expect(Math.abs(f - flat)).toBeLessThan(1e-12);
      }
      // Fold angles of the closed-form state equal the file's (signs included); J diagonals stay flat.
      for (let c = 0; c < model.creaseCount; c++) {
        const q = model.creases.subarray(4 * c, 4 * c + 4);
        const rho = foldAngle(folded, q[0], q[1], q[2], q[3]);
        const want = model.creaseKind[c] === CREASE_FOLD ? model.creaseTargetAngle[c] : 0;
        expect(Math.abs(rho - want)).toBeLessThan(1e-12);
      }
      // Maekawa at every interior vertex: |#M − #V| = 2.
      const count = new Map<number, number>();
      pattern.edges_vertices.forEach(([u, v], e) => {
        const a = pattern.edges_assignment[e];
        const s = a === 'M' ? 1 : a === 'V' ? -1 : 0;
        count.set(u, (count.get(u) ?? 0) + s);
        count.set(v, (count.get(v) ?? 0) + s);
      });
      const nx = 2 * m + 1;
      for (let j = 1; j < 2 * n; j++) for (let i = 1; i < 2 * m; i++) expect(Math.abs(count.get(j * nx + i) ?? 0)).toBe(2);
    }
  });
});

describe('Miura-ori static equilibrium with rigid-path targets', () => {
  // With the file's angles on the rigid path the folded sheet is stress-free, so the exact answer is the
  // closed form. Residual 1e-9 relative, smallest restoring stiffness ~k_fold·L0/h² = O(1) in internal units:
  // positions to ~1e-9 of the sheet size; 1e-7 (in panel lengths) leaves margin and is 1e5 below a visible error.
  const cases: [number, number, typeof DEFAULT_PARAMS, string][] = [
    [60, 15, DEFAULT_PARAMS, 'default'],
    [60, 30, DEFAULT_PARAMS, 'default'],
    [60, 60, DEFAULT_PARAMS, 'default'],
    [45, 30, DEFAULT_PARAMS, 'default'],
    [45, 50, DEFAULT_PARAMS, 'default'],
    [60, 30, STIFF, 'stiff'],
  ];
  for (const [gDeg, tDeg, params, name] of cases) {
    it(`γ ${gDeg}°, θ ${tDeg}°, ${name} material: matches Schenk & Guest`, () => {
      const m = 3, n = 3, a = 1, b = 1;
      const gamma = gDeg * DEG, theta = tDeg * DEG;
      const { pattern, folded } = miuraOri({ cellsX: m, cellsY: n, a, b, gamma, theta });
      const model = compileModel(pattern);
      const r = solveStatic(model, params, 100);
      expect(r.converged).toBe(true);
      expect(r.residual).toBeLessThan(1e-9);
      const x = r.positions.map((v) => v * model.scale); // pattern units
      const g = miuraGeometry(a, b, gamma, theta);
      const err = alignedError(x, folded);
      expect(err.max / a).toBeLessThan(1e-7);
      // Overall dimensions, read in the aligned frame: 2mS × (2nL + V) × H.
      expect(Math.abs(extent(err.aligned, 0) - 2 * m * g.S)).toBeLessThan(1e-7);
      expect(Math.abs(extent(err.aligned, 1) - (2 * n * g.L + g.V))).toBeLessThan(1e-7);
      expect(Math.abs(extent(err.aligned, 2) - g.H)).toBeLessThan(1e-7);
    });
  }

  // The 1e-9 residual bounds the position error near 1e-7 (softer face springs in Origami Simulator's units: 2e-7).
  it('10×10, γ 60°, θ 30°, default material: every vertex within 2e-7 panel lengths', () => {
    const { pattern, folded } = miuraOri({ cellsX: 10, cellsY: 10, a: 1, b: 1, gamma: 60 * DEG, theta: 30 * DEG });
    const model = compileModel(pattern);
    const r = solveStatic(model, DEFAULT_PARAMS, 100);
    expect(r.residual).toBeLessThan(1e-9);
    expect(alignedError(r.positions.map((v) => v * model.scale), folded).max).toBeLessThan(2e-7);
  });
});
