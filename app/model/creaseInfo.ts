// One FOLD edge's crease as the solver sees it: kind, target and measured fold angle, torsional stiffness. For
// the desktop's crease-pattern view (click a crease); the numbers come from the same definitions the solvers use.
import { CREASE_FACET, CREASE_FOLD, type OrigamiModel, type SolverParams } from './types.ts';
import { creaseStiffness, creaseTarget } from './creaseConstants.ts';
import { foldAngle, unwrapAngle } from './creaseForces.ts';

/** FOLD edge → crease index, −1 for an edge that is no crease (a border, a cut side). */
export function edgeCreaseIndex(model: OrigamiModel, edgeCount: number): Int32Array {
  const out = new Int32Array(edgeCount).fill(-1);
  for (let c = 0; c < model.creaseCount; c++) {
    const e = model.creaseEdge[c];
    if (e >= edgeCount) throw new Error(`edgeCreaseIndex: crease ${c} names FOLD edge ${e}, but the pattern has ${edgeCount}`);
    out[e] = c;
  }
  return out;
}

export interface CreaseInfo {
  crease: number;
  kind: 'fold' | 'facet' | 'free';
  /** FOLD convention (valley +, mountain −), degrees, at the given fold fraction; null for a free hinge. */
  targetDeg: number | null;
  /** Measured from the positions, unwrapped from the rest angle and clamped to ±180 as edgeFoldAnglesDeg. */
  measuredDeg: number;
  /** Torsional spring constant L0·k (model units: force × length per radian, sheet ≈ 1 across). */
  stiffness: number;
  /** k per unit hinge length (the panel's kFold / kFacet) and the hinge's rest length, model units. */
  perLength: number;
  restLength: number;
}

/**
 * `positions`: xyz per node in any frame that differs from the internal one by a uniform scale and a shift (the
 * pattern frame of simulation.positions() is one): fold angles do not change under either.
 */
export function creaseInfo(
  model: OrigamiModel,
  params: SolverParams,
  foldFraction: number,
  positions: ArrayLike<number>,
  crease: number,
): CreaseInfo {
  if (!Number.isInteger(crease) || crease < 0 || crease >= model.creaseCount) {
    throw new Error(`creaseInfo: crease must be an integer in [0, ${model.creaseCount}), got ${String(crease)}`);
  }
  if (positions.length !== 3 * model.nodeCount) {
    throw new Error(`creaseInfo: positions must hold 3 × ${model.nodeCount} numbers, got ${positions.length}`);
  }
  const k = model.creaseKind[crease];
  const kind = k === CREASE_FOLD ? 'fold' : k === CREASE_FACET ? 'facet' : 'free';
  const c4 = model.creases;
  const rho = foldAngle(positions, c4[4 * crease], c4[4 * crease + 1], c4[4 * crease + 2], c4[4 * crease + 3]);
  const measured = Math.max(-180, Math.min(180, (unwrapAngle(rho, model.creaseRestAngle[crease]) * 180) / Math.PI));
  const stiffness = creaseStiffness(model, params, crease);
  const restLength = model.creaseRestLength[crease];
  return {
    crease,
    kind,
    targetDeg: kind === 'free' ? null : (creaseTarget(model, foldFraction, crease) * 180) / Math.PI,
    measuredDeg: measured,
    stiffness,
    perLength: restLength > 0 ? stiffness / restLength : 0,
    restLength,
  };
}
