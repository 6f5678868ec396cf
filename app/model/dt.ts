// The paper's time-step rule (eqs. 7–8): dt = dtFactor / (2π ω_max), ω_max = √(k_max / m_min).
import type { OrigamiModel, SolverParams } from './types.ts';
import { creaseStiffness } from './forces.ts';
import { foldAngle } from './creaseForces.ts';

const g = new Float64Array(12);

/**
 * Largest nodal stiffness the explicit scheme must resolve. The paper takes the axial beams (k = EA/L0);
 * creases are included too, as k·|∇ρ|² = k/h² per flap (NUMERICS.md: slivers), which only matters when a flap is
 * so thin that its hinge spring outruns the bars.
 */
export function maxStiffness(model: OrigamiModel, params: SolverParams): number {
  let kmax = 0;
  for (let b = 0; b < model.beamCount; b++) kmax = Math.max(kmax, params.EA / model.beamRestLength[b]);
  for (let c = 0; c < model.creaseCount; c++) {
    const k = creaseStiffness(model, params, c);
    if (k === 0) continue;
    const o = 4 * c;
    foldAngle(model.restPositions, model.creases[o], model.creases[o + 1], model.creases[o + 2], model.creases[o + 3], g);
    const gi = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
    const gl = g[9] * g[9] + g[10] * g[10] + g[11] * g[11];
    kmax = Math.max(kmax, k * Math.max(gi, gl));
  }
  return kmax;
}

export function timeStep(model: OrigamiModel, params: SolverParams): number {
  let mmin = Infinity;
  for (let v = 0; v < model.nodeCount; v++) mmin = Math.min(mmin, model.nodeMass[v]);
  const omegaMax = Math.sqrt(maxStiffness(model, params) / mmin);
  return params.dtFactor / (2 * Math.PI * omegaMax);
}
