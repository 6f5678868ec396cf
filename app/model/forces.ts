// Total energy and forces of the bar-and-hinge model (paper §2) for a given position array: the one function
// every solver (explicit, static, FIRE and the GPU parity tests) evaluates. `evaluateReference` states the model
// element by element through the small helpers; `evaluate` is forceKernel.ts's fast form of it (same answers up
// to rounding, tested against it in tests/unit/model/forceKernel.test.ts).
import { CREASE_FOLD, type OrigamiModel, type SolverParams } from './types.ts';
import { creaseStiffness, creaseTarget, faceStiffness } from './creaseConstants.ts';
import { beamLength } from './beamForces.ts';
import { foldAngle, unwrapAngle } from './creaseForces.ts';
import { cornerAngle } from './faceForces.ts';
import { plasticTarget, type PlasticState } from './plasticity.ts';

export { evaluateFast as evaluate } from './forceKernel.ts';
export { creaseStiffness, creaseTarget } from './creaseConstants.ts';

/** Per-crease unwrapped fold angle, carried between evaluations so that angles pass ±π continuously. */
export interface EvalState {
  readonly creaseAngle: Float64Array;
  /** Plastic creases (plasticity.ts): M/V springs act toward θ* of θ_p, read only here. Absent or null: elastic. */
  plastic?: PlasticState | null;
}

export function createEvalState(model: OrigamiModel): EvalState {
  return { creaseAngle: Float64Array.from(model.creaseRestAngle) };
}


const g12 = new Float64Array(12);
const g9 = new Float64Array(9);
const g3 = new Float64Array(3);

/**
 * Energy of `positions` (xyz per node, internal frame); forces (−∇E) are written to `outForces` when given.
 * Fold angles are unwrapped against `state` (and stored back into it); without a state, against the rest angle.
 * Pins and damping are not part of it: solvers add them. The readable statement of the model and the oracle of
 * `evaluate` (the fast kernel): kept clear, not fast.
 */
export function evaluateReference(
  model: OrigamiModel,
  params: SolverParams,
  foldFraction: number,
  positions: Float64Array,
  outForces: Float64Array | null,
  state?: EvalState,
): number {
  const f = outForces;
  if (f) f.fill(0);
  let energy = 0;

  const { beams, beamRestLength } = model;
  for (let b = 0; b < model.beamCount; b++) {
    const p = beams[2 * b], q = beams[2 * b + 1];
    const l0 = beamRestLength[b];
    const l = beamLength(positions, p, q, f ? g3 : undefined);
    const k = params.EA / l0;
    const d = l - l0;
    energy += 0.5 * k * d * d;
    if (f) {
      const s = -k * d;
      f[3 * p] += s * g3[0]; f[3 * p + 1] += s * g3[1]; f[3 * p + 2] += s * g3[2];
      f[3 * q] -= s * g3[0]; f[3 * q + 1] -= s * g3[1]; f[3 * q + 2] -= s * g3[2];
    }
  }

  const { creases } = model;
  for (let c = 0; c < model.creaseCount; c++) {
    const k = creaseStiffness(model, params, c);
    const i = creases[4 * c], j = creases[4 * c + 1], kk = creases[4 * c + 2], l = creases[4 * c + 3];
    const rho = foldAngle(positions, i, j, kk, l, f && k !== 0 ? g12 : undefined);
    const prev = state ? state.creaseAngle[c] : model.creaseRestAngle[c];
    const theta = unwrapAngle(rho, prev);
    if (state) state.creaseAngle[c] = theta;
    if (k === 0) continue;
    const plastic = state?.plastic;
    const elastic = creaseTarget(model, foldFraction, c);
    const target = plastic && model.creaseKind[c] === CREASE_FOLD
      ? plasticTarget(plastic, c, elastic, model.creaseRestAngle[c])
      : elastic;
    energy += angleSpring(f, k, theta - target, g12, i, j, kk, l);
  }

  const kFace = faceStiffness(model, params);
  if (kFace !== 0) {
    const { faces, faceRestAngles } = model;
    for (let t = 0; t < model.faceCount; t++) {
      for (let corner = 0; corner < 3; corner++) {
        const a = faces[3 * t + corner], b = faces[3 * t + ((corner + 1) % 3)], c = faces[3 * t + ((corner + 2) % 3)];
        const alpha = cornerAngle(positions, a, b, c, f ? g9 : undefined);
        energy += angleSpring(f, kFace, alpha - faceRestAngles[3 * t + corner], g9, a, b, c);
      }
    }
  }
  return energy;
}

/** The signature both forms share, for solvers and benches that take either. */
export type ForceEvaluator = typeof evaluateReference;

/**
 * A crease's or a face corner's spring, ½k·d² for the angle's excess d over its target: its energy; with `f`, its
 * forces −k·d·∇φ added at nodes a, b, c (and e for a crease), ∇φ read from `g` three entries per node in that order.
 */
function angleSpring(f: Float64Array | null, k: number, d: number, g: Float64Array, a: number, b: number, c: number, e = -1): number {
  if (f) {
    const s = -k * d;
    addScaled(f, a, s, g, 0);
    addScaled(f, b, s, g, 3);
    addScaled(f, c, s, g, 6);
    if (e >= 0) addScaled(f, e, s, g, 9);
  }
  return 0.5 * k * d * d;
}

function addScaled(f: Float64Array, node: number, s: number, g: Float64Array, off: number): void {
  const o = 3 * node;
  f[o] += s * g[off];
  f[o + 1] += s * g[off + 1];
  f[o + 2] += s * g[off + 2];
}
