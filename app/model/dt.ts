// The paper's time-step rule (eqs. 7–8): dt = dtFactor / (2π ω_max), ω_max = √(k_max / m_min), capped by the
// stability limit of its explicitly applied damping (which the paper's rule ignores: ζ ≳ 0.7 diverged at dtFactor 1
// in the stress sweep, docs/STRESS.md).
import type { OrigamiModel, SolverParams } from './types.ts';
import { creaseStiffness } from './forces.ts';
import { foldAngle } from './creaseForces.ts';
import { gershgorinMasses } from './nodeMasses.ts';

const g = new Float64Array(12);

/**
 * Largest nodal stiffness the explicit scheme must resolve. The paper takes the axial beams (k = EA/L0);
 * creases are included too, as k·|∇ρ|² = k/h² per flap (docs/NUMERICS.md §Slivers), which only matters when a
 * flap is so thin that its hinge spring outruns the bars.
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
  return params.dtFactor * Math.min(1 / (2 * Math.PI * omegaMax), dampedStepLimit(model, params));
}

/**
 * Largest stable step of semi-implicit Euler with the beams' damping c = 2ζ√(k·m) applied explicitly: per node,
 * ω²dt² + 2γ·dt < 4 with ω² = K/m and γ = C/m, where K and C bound the node's stiffness and damping rows
 * (Gershgorin: 2k and 2c per beam end, plus the crease and face terms in K). Infinite without damping.
 */
export function dampedStepLimit(model: OrigamiModel, params: SolverParams): number {
  if (!(params.damping > 0)) return Infinity;
  const K = gershgorinMasses(model, params);
  const C = new Float64Array(model.nodeCount);
  const { beams, nodeMass } = model;
  for (let b = 0; b < model.beamCount; b++) {
    const i = beams[2 * b], j = beams[2 * b + 1];
    const c = 2 * params.damping * Math.sqrt((params.EA / model.beamRestLength[b]) * Math.min(nodeMass[i], nodeMass[j]));
    C[i] += 2 * c;
    C[j] += 2 * c;
  }
  let limit = Infinity;
  for (let v = 0; v < model.nodeCount; v++) {
    const w2 = K[v] / nodeMass[v], g = C[v] / nodeMass[v];
    if (!(w2 > 0)) continue;
    limit = Math.min(limit, (Math.sqrt(g * g + 4 * w2) - g) / w2);
  }
  return limit;
}
