// Degree-4 flat-foldable vertex (docs/NUMERICS.md §Degree-4 vertex): with creases 1 and 3 driven to ρ1 and 2, 4
// free hinges, the equilibrium is rigid branch A:
//   ρ3 = ρ1, ρ4 = −ρ2, tan(ρ2/2) = −[cos((α+β)/2)/cos((α−β)/2)] tan(ρ1/2).
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { DEFAULT_PARAMS } from '../../../app/model/types.ts';
import { beamStrain, maxMean } from '../../../app/model/metrics.ts';
import { fromTriangles } from './patterns.ts';
import type { Assignment } from '../../../app/fold/types.ts';

const DEG = Math.PI / 180;

function vertex(alpha: number, beta: number, rho1: number, free: Assignment) {
  // Creases 1…4 on rays at 0, α, α+β, π+β (sectors α, β, π−α, π−β, counter-clockwise); node 0 the vertex.
  const rays = [0, alpha, alpha + beta, Math.PI + beta];
  const coords = [[0, 0], ...rays.map((t) => [Math.cos(t), Math.sin(t)])];
  const faces = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]];
  const a = (rho1 * 180) / Math.PI;
  return fromTriangles(coords, faces, {
    '0-1': { assignment: 'V', angle: a },
    '0-2': { assignment: free, angle: null },
    '0-3': { assignment: 'V', angle: a },
    '0-4': { assignment: free, angle: null },
  });
}

describe('degree-4 vertex', () => {
  for (const [alphaDeg, betaDeg, rho1Deg] of [[70, 50, 60], [80, 40, 90], [60, 45, 30]]) {
    it(`α ${alphaDeg}°, β ${betaDeg}°, ρ1 ${rho1Deg}°: branch A angles at equilibrium`, () => {
      const alpha = alphaDeg * DEG, beta = betaDeg * DEG, rho1 = rho1Deg * DEG;
      const model = compileModel(vertex(alpha, beta, rho1, 'U'));
      // Start slightly off flat so that the free hinges are not at the singular flat point.
      const start = Float64Array.from(model.restPositions);
      for (let v = 1; v <= 4; v++) start[3 * v + 2] = 1e-3 * Math.sin(3 * v);
      const r = solveStatic(model, DEFAULT_PARAMS, 100, { initial: start });
      expect(r.converged).toBe(true);
      const byEdge = new Map<string, number>();
      for (let c = 0; c < model.creaseCount; c++) {
        const e = model.creaseEdge[c];
        const [p, q] = [model.beams[2 * e], model.beams[2 * e + 1]];
        byEdge.set(`${Math.min(p, q)}-${Math.max(p, q)}`, r.creaseAngles[c]);
      }
      const [r1, r2, r3, r4] = ['0-1', '0-2', '0-3', '0-4'].map((k) => byEdge.get(k) as number);
      const rho2 = 2 * Math.atan(-(Math.cos((alpha + beta) / 2) / Math.cos((alpha - beta) / 2)) * Math.tan(rho1 / 2));
      if (alphaDeg === 70) expect(rho2 / DEG).toBeCloseTo(-32.67472, 4);
      // Stress-free rigid state, residual 1e-9: angles to ~1e-9 rad; 1e-7 leaves margin.
      expect(Math.abs(r1 - rho1)).toBeLessThan(1e-7);
      expect(Math.abs(r3 - rho1)).toBeLessThan(1e-7);
      expect(Math.abs(r2 - rho2)).toBeLessThan(1e-7);
      expect(Math.abs(r4 + rho2)).toBeLessThan(1e-7);
      expect(maxMean(beamStrain(model, r.positions)).max).toBeLessThan(1e-9);
    });
  }
});
