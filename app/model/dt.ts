// The paper's time-step rule (eqs. 7–8): dt = dtFactor / (2π ω_max), ω_max = √(k_max / m_min), capped by the
// stability limit of its explicitly applied damping (which the paper's rule ignores: ζ ≳ 0.7 diverged at dtFactor 1
// in the stress sweep, docs/STRESS.md). Pulls (finite-stiffness pins) are springs too: a pull k on a node of mass m
// adds ω = √(k/m); a fixed pin adds nothing (its node is held, not integrated).
import type { OrigamiModel, Pin, SolverParams } from './types.ts';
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

export function timeStep(model: OrigamiModel, params: SolverParams, pins: readonly Pin[] = []): number {
  return pullTimeStep(dtRule(model, params), model, pins);
}

/** The parts of the rule that depend on the model and params only: computed on setParams, reused per setPins. */
export interface DtRule {
  dtFactor: number;
  /** ω_max of the elements (the paper's √(k_max / m_min)). */
  omega: number;
  /** dampedStepLimit without pulls. */
  damped: number;
  /** Per node, the Gershgorin stiffness and damping rows of dampedStepLimit (empty without damping). */
  K: Float64Array;
  C: Float64Array;
}

export function dtRule(model: OrigamiModel, params: SolverParams): DtRule {
  let mmin = Infinity;
  for (let v = 0; v < model.nodeCount; v++) mmin = Math.min(mmin, model.nodeMass[v]);
  const omega = Math.sqrt(maxStiffness(model, params) / mmin);
  const rows = dampingRows(model, params);
  return { dtFactor: params.dtFactor, omega, damped: limitOf(model, rows.K, rows.C), ...rows };
}

/**
 * dt with the pulls in: each pull's ω = √(k/m) joins ω_max, and its k joins its node's row of the damped limit.
 * Pulls softer than both bounds leave dt bit-identical (max/min return the old value). O(pins), no allocation.
 */
export function pullTimeStep(rule: DtRule, model: OrigamiModel, pins: readonly Pin[]): number {
  let omega = rule.omega;
  let damped = rule.damped;
  const m = model.nodeMass;
  for (let i = 0; i < pins.length; i++) {
    const p = pins[i];
    const k = Math.abs(p.stiffness ?? Infinity);
    if (!Number.isFinite(k) || !(p.node >= 0 && p.node < model.nodeCount)) continue; // fixed: held, not integrated
    omega = Math.max(omega, Math.sqrt(k / m[p.node]));
    if (rule.K.length) damped = Math.min(damped, nodeLimit(rule.K[p.node] + k, rule.C[p.node], m[p.node]));
  }
  return rule.dtFactor * Math.min(1 / (2 * Math.PI * omega), damped);
}

/**
 * Largest stable step of semi-implicit Euler with the beams' damping c = 2ζ√(k·m) applied explicitly: per node,
 * ω²dt² + 2γ·dt < 4 with ω² = K/m and γ = C/m, where K and C bound the node's stiffness and damping rows
 * (Gershgorin: 2k and 2c per beam end, plus the crease and face terms in K). Infinite without damping.
 */
export function dampedStepLimit(model: OrigamiModel, params: SolverParams): number {
  const { K, C } = dampingRows(model, params);
  return limitOf(model, K, C);
}

const NONE = new Float64Array(0);

function dampingRows(model: OrigamiModel, params: SolverParams): { K: Float64Array; C: Float64Array } {
  if (!(params.damping > 0)) return { K: NONE, C: NONE };
  const K = gershgorinMasses(model, params);
  const C = new Float64Array(model.nodeCount);
  const { beams, nodeMass } = model;
  for (let b = 0; b < model.beamCount; b++) {
    const i = beams[2 * b], j = beams[2 * b + 1];
    const c = 2 * params.damping * Math.sqrt((params.EA / model.beamRestLength[b]) * Math.min(nodeMass[i], nodeMass[j]));
    C[i] += 2 * c;
    C[j] += 2 * c;
  }
  return { K, C };
}

function limitOf(model: OrigamiModel, K: Float64Array, C: Float64Array): number {
  let limit = Infinity;
  if (!K.length) return limit;
  for (let v = 0; v < model.nodeCount; v++) limit = Math.min(limit, nodeLimit(K[v], C[v], model.nodeMass[v]));
  return limit;
}

/** One node's ω²dt² + 2γ·dt < 4 bound (Infinity without stiffness). */
function nodeLimit(K: number, C: number, mass: number): number {
  const w2 = K / mass, g = C / mass;
  if (!(w2 > 0)) return Infinity;
  return (Math.sqrt(g * g + 4 * w2) - g) / w2;
}
