// Per-node masses from a block Gershgorin bound of the stiffness (docs/NUMERICS.md §Gershgorin masses): with
// m_n = Σ_e Σ_n' ‖H_e,nn'‖, every eigenvalue of M⁻¹H is ≤ 1, so ω_max ≤ 1 and a unit time step is stable for every
// node at once, however stiff or thin its elements. Used by the momentum solvers (FIRE, heavy ball), not by the
// paper's scheme.
//
// H_e is the Gauss–Newton part of each element's Hessian, k ∇φ ∇φᵀ: its (n, n') block has spectral norm
// k |∇_n φ| |∇_n' φ|. Beams: φ = length, |∇φ| = 1 per end, so 2k per end. Creases: φ = fold angle, k = L0·kFold,
// |∇_i ρ| = 1/h_i (k/h², the sliver term). Faces: φ = corner angle. The geometric terms (tension × curvature)
// are left out: they are small next to these near equilibrium, and FIRE's restart on P ≤ 0 absorbs the rest.
import type { OrigamiModel, Pin, SolverParams } from './types.ts';
import { creaseStiffness } from './forces.ts';
import { foldAngle } from './creaseForces.ts';
import { faceStiffness } from './creaseConstants.ts';
import { cornerAngle } from './faceForces.ts';

const g12 = new Float64Array(12);
const g9 = new Float64Array(9);
const norms = new Float64Array(4);

/**
 * Gershgorin masses at `positions` (default: the rest state, where the bound is taken once per load/params).
 * Pulls (finite-stiffness pins) add their spring constant to their node. A node with no stiffness at all gets
 * the smallest positive mass of the model (or 1 when there is none), so that dt/m stays finite.
 */
export function gershgorinMasses(
  model: OrigamiModel,
  params: SolverParams,
  positions: Float64Array = model.restPositions,
  pins: readonly Pin[] = [],
  out: Float64Array = new Float64Array(model.nodeCount),
): Float64Array {
  out.fill(0);
  const { beams } = model;
  for (let b = 0; b < model.beamCount; b++) {
    const k = Math.abs(params.EA) / model.beamRestLength[b];
    out[beams[2 * b]] += 2 * k;
    out[beams[2 * b + 1]] += 2 * k;
  }
  const { creases } = model;
  for (let c = 0; c < model.creaseCount; c++) {
    const k = Math.abs(creaseStiffness(model, params, c));
    if (k === 0) continue;
    const o = 4 * c;
    foldAngle(positions, creases[o], creases[o + 1], creases[o + 2], creases[o + 3], g12);
    addRows(out, creases, o, 4, k, g12);
  }
  const kFace = Math.abs(faceStiffness(model, params));
  if (kFace !== 0) {
    const { faces } = model;
    const idx = new Uint32Array(3);
    for (let t = 0; t < model.faceCount; t++) {
      for (let corner = 0; corner < 3; corner++) {
        idx[0] = faces[3 * t + corner];
        idx[1] = faces[3 * t + ((corner + 1) % 3)];
        idx[2] = faces[3 * t + ((corner + 2) % 3)];
        cornerAngle(positions, idx[0], idx[1], idx[2], g9);
        addRows(out, idx, 0, 3, kFace, g9);
      }
    }
  }
  for (const p of pins) {
    const k = p.stiffness ?? Infinity;
    if (Number.isFinite(k) && p.node >= 0 && p.node < model.nodeCount) out[p.node] += Math.abs(k);
  }
  let floor = Infinity;
  for (let v = 0; v < model.nodeCount; v++) if (out[v] > 0 && out[v] < floor) floor = out[v];
  if (!Number.isFinite(floor)) floor = 1;
  for (let v = 0; v < model.nodeCount; v++) if (!(out[v] > 0) || !Number.isFinite(out[v])) out[v] = floor;
  return out;
}

/** Adds k |g_a| Σ_b |g_b| to each of the `count` nodes a of one element (its block row sums). */
function addRows(out: Float64Array, nodes: Uint32Array, off: number, count: number, k: number, g: Float64Array): void {
  let sum = 0;
  for (let a = 0; a < count; a++) {
    const x = g[3 * a], y = g[3 * a + 1], z = g[3 * a + 2];
    norms[a] = Math.sqrt(x * x + y * y + z * z);
    sum += norms[a];
  }
  for (let a = 0; a < count; a++) out[nodes[off + a]] += k * norms[a] * sum;
}
