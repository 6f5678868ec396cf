// A crease's spring constant and target angle by its kind: the one definition that the reference evaluation
// (forces.ts), the kernel's per-model tables (forceTables.ts), the dt rule and the node masses all read.
import { CREASE_FACET, CREASE_FOLD, type OrigamiModel, type SolverParams } from './types.ts';

/** Crease spring constant: L0·kFold for M/V, L0·kFacet for F/J, 0 for U. */
export function creaseStiffness(model: OrigamiModel, params: SolverParams, c: number): number {
  const kind = model.creaseKind[c];
  const k = kind === CREASE_FOLD ? params.kFold : kind === CREASE_FACET ? params.kFacet : 0;
  return k * model.creaseRestLength[c];
}

/**
 * Face-angle spring constant in the model frame: the panel's kFace is in Origami Simulator's units (lengths per
 * bounding-sphere radius), and a face-angle force goes as kFace / length, so it is kFace · R / scale here.
 */
export function faceStiffness(model: OrigamiModel, params: Pick<SolverParams, 'kFace'>): number {
  return params.kFace * model.faceStiffnessScale;
}

/** Target angle at fold fraction f = percent/100 (negative swaps M and V); facets keep their rest angle. */
export function creaseTarget(model: OrigamiModel, foldFraction: number, c: number): number {
  const kind = model.creaseKind[c];
  if (kind === CREASE_FOLD) return foldFraction * model.creaseTargetAngle[c];
  if (kind === CREASE_FACET) return model.creaseTargetAngle[c];
  return 0;
}
