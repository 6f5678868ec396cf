// What a solution is judged by: strain (the paper's per-node mean |Δl|/l0), fold-angle error, residual force,
// kinetic energy, and distance to a reference after best rigid alignment.
import { CREASE_FREE, type OrigamiModel, type Pin, type SolverParams } from './types.ts';
import { beamLength } from './beamForces.ts';
import { foldAngle, unwrapAngle } from './creaseForces.ts';
import { faceStiffness } from './creaseConstants.ts';
import { cornerAngle } from './faceForces.ts';
import { creaseStiffness, creaseTarget, evaluate, type EvalState } from './forces.ts';
export { alignedError, type AlignmentError } from './kabsch.ts';

/** |l − l0| / l0 per beam. */
export function beamStrain(model: OrigamiModel, positions: Float64Array, out = new Float64Array(model.beamCount)) {
  for (let b = 0; b < model.beamCount; b++) {
    const l0 = model.beamRestLength[b];
    out[b] = Math.abs(beamLength(positions, model.beams[2 * b], model.beams[2 * b + 1]) - l0) / l0;
  }
  return out;
}

/** The paper's strain per node: mean of |Δl|/l0 over the node's beams. */
export function nodeStrain(model: OrigamiModel, positions: Float64Array, out = new Float64Array(model.nodeCount)) {
  const beam = beamStrain(model, positions);
  for (let v = 0; v < model.nodeCount; v++) {
    const s = model.nodeBeamStart[v], e = model.nodeBeamStart[v + 1];
    let sum = 0;
    for (let t = s; t < e; t++) sum += beam[model.nodeBeams[t] >> 1];
    out[v] = e > s ? sum / (e - s) : 0;
  }
  return out;
}

export function maxMean(values: ArrayLike<number>): { max: number; mean: number } {
  let max = 0, sum = 0;
  for (let t = 0; t < values.length; t++) { max = Math.max(max, values[t]); sum += values[t]; }
  return { max, mean: values.length ? sum / values.length : 0 };
}

/**
 * Unwrapped fold angle per crease for `positions`, unwrapped against `previous` (default: the rest angles).
 * Use the solver's own per-crease state where there is one: past ±π only the state knows the branch.
 */
export function creaseAngles(model: OrigamiModel, positions: Float64Array, previous = model.creaseRestAngle) {
  const out = new Float64Array(model.creaseCount);
  const c4 = model.creases;
  for (let c = 0; c < model.creaseCount; c++) {
    const rho = foldAngle(positions, c4[4 * c], c4[4 * c + 1], c4[4 * c + 2], c4[4 * c + 3]);
    out[c] = unwrapAngle(rho, previous[c]);
  }
  return out;
}

/**
 * Fold angle of every FOLD edge of the pattern, degrees, as FOLD's edges_foldAngle (valley +, mountain −): a crease's
 * from `angles` (radians, unwrapped), clamped to ±180 (past it the flaps have passed through each other: folded flat
 * and more); 0 for an edge that is no crease (a border).
 */
export function edgeFoldAnglesDeg(model: OrigamiModel, edgeCount: number, angles: Float64Array): Float64Array {
  const out = new Float64Array(edgeCount);
  for (let c = 0; c < model.creaseCount; c++) {
    out[model.creaseEdge[c]] = Math.max(-180, Math.min(180, (angles[c] * 180) / Math.PI));
  }
  return out;
}

/** |θ − target| per crease, radians; 0 for free (U) hinges, which have no target. */
export function foldAngleErrors(model: OrigamiModel, foldFraction: number, angles: Float64Array) {
  const out = new Float64Array(model.creaseCount);
  for (let c = 0; c < model.creaseCount; c++) {
    out[c] = model.creaseKind[c] === CREASE_FREE ? 0 : Math.abs(angles[c] - creaseTarget(model, foldFraction, c));
  }
  return out;
}

export function kineticEnergy(model: OrigamiModel, velocities: Float64Array): number {
  let e = 0;
  for (let v = 0; v < model.nodeCount; v++) {
    const o = 3 * v;
    e += 0.5 * model.nodeMass[v] * (velocities[o] ** 2 + velocities[o + 1] ** 2 + velocities[o + 2] ** 2);
  }
  return e;
}

export interface Residual {
  /** ‖F‖₂ over the free degrees of freedom (pinned nodes excluded; pulls included). */
  norm: number;
  /** The force scale it is measured against (see `residual`). */
  scale: number;
  /** norm / scale. */
  relative: number;
}

const g12 = new Float64Array(12);
const g9 = new Float64Array(9);
const g3 = new Float64Array(3);

/**
 * Residual force. Scale: ‖a‖₂ where a_n = Σ over elements of |force of that element on node n| — the size of the
 * forces that have to cancel — taken at `positions` and floored by the same at the rest geometry (there only the
 * fold drive and the pulls act) and by ‖loads‖, so that a stress-free equilibrium (all element forces → 0) still has a
 * meaningful scale.
 */
export function residual(
  model: OrigamiModel,
  params: SolverParams,
  foldFraction: number,
  positions: Float64Array,
  opts: { state?: EvalState; pins?: readonly Pin[]; loads?: Float64Array } = {},
): Residual {
  const n = model.nodeCount;
  const f = new Float64Array(3 * n);
  const stateCopy = opts.state
    ? { creaseAngle: Float64Array.from(opts.state.creaseAngle), plastic: opts.state.plastic }
    : undefined;
  evaluate(model, params, foldFraction, positions, f, stateCopy);
  const fixed = new Uint8Array(n);
  for (const p of opts.pins ?? []) {
    const k = p.stiffness ?? Infinity;
    if (!Number.isFinite(k)) { fixed[p.node] = 1; continue; }
    const o = 3 * p.node;
    f[o] += k * (p.x - positions[o]); f[o + 1] += k * (p.y - positions[o + 1]); f[o + 2] += k * (p.z - positions[o + 2]);
  }
  const loads = opts.loads;
  if (loads) for (let d = 0; d < 3 * n; d++) f[d] += loads[d];
  let norm2 = 0;
  for (let v = 0; v < n; v++) if (!fixed[v]) norm2 += f[3 * v] ** 2 + f[3 * v + 1] ** 2 + f[3 * v + 2] ** 2;
  const here = absoluteForceScale(model, params, foldFraction, positions, stateCopy?.creaseAngle, opts.pins, fixed);
  const atRest = absoluteForceScale(model, params, foldFraction, model.restPositions, undefined, opts.pins, fixed);
  let loadScale = 0;
  if (loads) for (let v = 0; v < n; v++) if (!fixed[v]) loadScale += loads[3 * v] ** 2 + loads[3 * v + 1] ** 2 + loads[3 * v + 2] ** 2;
  const scale = Math.max(here, atRest, Math.sqrt(loadScale));
  const norm = Math.sqrt(norm2);
  return { norm, scale, relative: scale > 0 ? norm / scale : norm };
}

function absoluteForceScale(
  model: OrigamiModel,
  params: SolverParams,
  foldFraction: number,
  x: Float64Array,
  angles: Float64Array | undefined,
  pins: readonly Pin[] | undefined,
  fixed: Uint8Array,
): number {
  const a = new Float64Array(model.nodeCount);
  for (let b = 0; b < model.beamCount; b++) {
    const p = model.beams[2 * b], q = model.beams[2 * b + 1], l0 = model.beamRestLength[b];
    const s = Math.abs((params.EA / l0) * (beamLength(x, p, q, g3) - l0));
    a[p] += s; a[q] += s;
  }
  for (let c = 0; c < model.creaseCount; c++) {
    const k = creaseStiffness(model, params, c);
    if (k === 0) continue;
    const o = 4 * c;
    const rho = foldAngle(x, model.creases[o], model.creases[o + 1], model.creases[o + 2], model.creases[o + 3], g12);
    const theta = angles ? angles[c] : unwrapAngle(rho, model.creaseRestAngle[c]);
    const s = Math.abs(k * (theta - creaseTarget(model, foldFraction, c)));
    for (let t = 0; t < 4; t++) a[model.creases[o + t]] += s * Math.hypot(g12[3 * t], g12[3 * t + 1], g12[3 * t + 2]);
  }
  const kFace = faceStiffness(model, params);
  if (kFace !== 0) {
    for (let t = 0; t < model.faceCount; t++) {
      for (let corner = 0; corner < 3; corner++) {
        const p = model.faces[3 * t + corner], q = model.faces[3 * t + ((corner + 1) % 3)], r = model.faces[3 * t + ((corner + 2) % 3)];
        const s = Math.abs(kFace * (cornerAngle(x, p, q, r, g9) - model.faceRestAngles[3 * t + corner]));
        a[p] += s * Math.hypot(g9[0], g9[1], g9[2]);
        a[q] += s * Math.hypot(g9[3], g9[4], g9[5]);
        a[r] += s * Math.hypot(g9[6], g9[7], g9[8]);
      }
    }
  }
  for (const p of pins ?? []) {
    const k = p.stiffness ?? Infinity;
    if (!Number.isFinite(k)) continue;
    const o = 3 * p.node;
    a[p.node] += k * Math.hypot(p.x - x[o], p.y - x[o + 1], p.z - x[o + 2]);
  }
  let s2 = 0;
  for (let v = 0; v < model.nodeCount; v++) if (!fixed[v]) s2 += a[v] * a[v];
  return Math.sqrt(s2);
}

/** The diagonal of the bounding box of xyz-per-node positions (settle's hand-over and accuracy scale). */
export function sheetDiagonal(p: ArrayLike<number>): number {
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  for (let i = 0; i + 2 < p.length; i += 3) {
    x0 = Math.min(x0, p[i]); x1 = Math.max(x1, p[i]);
    y0 = Math.min(y0, p[i + 1]); y1 = Math.max(y1, p[i + 1]);
    z0 = Math.min(z0, p[i + 2]); z1 = Math.max(z1, p[i + 2]);
  }
  return Math.hypot(x1 - x0, y1 - y0, z1 - z0);
}

/** Largest node displacement between two xyz-per-node states of the same model. */
export function maxNodeMove(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i + 2 < a.length; i += 3) m = Math.max(m, Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1], a[i + 2] - b[i + 2]));
  return m;
}
