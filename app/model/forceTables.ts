// Per-element constants of the force kernel (forceKernel.ts), computed once per model and refreshed only when the
// parameters they depend on change, so that the kernel reads one typed array instead of branching on crease kinds.
// Keyed on the model object: an OrigamiModel's arrays are never written after compile (its fields are readonly).
import type { OrigamiModel, SolverParams } from './types.ts';
import { creaseStiffness, creaseTarget } from './creaseConstants.ts';

export interface ForceTables {
  /** EA / L0 per beam, for `EA`. */
  readonly beamK: Float64Array;
  /** Crease stiffness k·L0 per crease (forces.ts creaseStiffness), for `kFold` and `kFacet`; 0 for U creases. */
  readonly creaseK: Float64Array;
  /** Target = targetDriven · foldFraction + targetFixed: the file's angle on M/V creases, the rest angle on F/J. */
  readonly targetDriven: Float64Array;
  readonly targetFixed: Float64Array;
  /**
   * The kernel's own |N| per face and u·v per corner at the rest positions, and per corner its rest angle from
   * them minus faceRestAngles where that is more than rounding (else 0). Filled by forceKernel.ts on first use
   * (`framed`), from its own arithmetic, so that the rest state gives exactly zero face forces.
   */
  readonly restNormal: Float64Array;
  readonly restDot: Float64Array;
  readonly restOffset: Float64Array;
  framed: boolean;
  EA: number;
  kFold: number;
  kFacet: number;
}

const cache = new WeakMap<OrigamiModel, ForceTables>();

/** The tables of `model` up to date for `params` (no allocation unless the model is new). */
export function forceTables(model: OrigamiModel, params: SolverParams): ForceTables {
  let t = cache.get(model);
  if (!t) {
    t = createTables(model);
    cache.set(model, t);
  }
  // Compared by value, so a params object edited in place is seen too; NaN never matches and recomputes (harmless).
  if (t.EA !== params.EA) {
    for (let b = 0; b < model.beamCount; b++) t.beamK[b] = params.EA / model.beamRestLength[b];
    t.EA = params.EA;
  }
  if (t.kFold !== params.kFold || t.kFacet !== params.kFacet) {
    for (let c = 0; c < model.creaseCount; c++) t.creaseK[c] = creaseStiffness(model, params, c);
    t.kFold = params.kFold;
    t.kFacet = params.kFacet;
  }
  return t;
}

function createTables(model: OrigamiModel): ForceTables {
  const n = model.creaseCount;
  const targetDriven = new Float64Array(n), targetFixed = new Float64Array(n);
  // target(f) = f·driven + fixed, exactly creaseTarget's value for every kind (M/V: driven only; F/J: fixed only).
  for (let c = 0; c < n; c++) {
    targetFixed[c] = creaseTarget(model, 0, c);
    targetDriven[c] = creaseTarget(model, 1, c) - targetFixed[c];
  }
  return {
    beamK: new Float64Array(model.beamCount),
    creaseK: new Float64Array(n),
    targetDriven,
    targetFixed,
    restNormal: new Float64Array(model.faceCount),
    restDot: new Float64Array(3 * model.faceCount),
    restOffset: new Float64Array(3 * model.faceCount),
    framed: false,
    EA: NaN,
    kFold: NaN,
    kFacet: NaN,
  };
}
