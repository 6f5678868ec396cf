// Rest detection for the solver ("skip what a scene doesn't need"): pure logic, no three.js, React or DOM, so node
// tests drive it. The solver host feeds it rest samples (max kinetic energy and max force of any free node, taken
// every few steps: directly on the CPU, through an async 1×1 readback on the GPU); after two consecutive samples
// under the model's thresholds the model is asleep and the host stops stepping. Any change wakes it.
import type { OrigamiModel, SolverParams } from '../model/types.ts';

/** Maxima over the free nodes (hard-pinned nodes excluded; pulled nodes included, with their pull). */
export interface RestSample {
  /** max ½ m |v|² */
  kinetic: number;
  /** max |F|: elastic + damping + pulls, i.e. the residual the integrator sees. */
  residual: number;
}

export type RestThresholds = RestSample;

/**
 * Model-relative thresholds. Scales: a typical bar, L̄ = mean beam rest length, k̄ = EA / L̄, so energy k̄L̄² = EA·L̄
 * and force k̄L̄ = EA (a bar at 100 % strain); plus the crease scale max(kFold, kFacet)·L̄ (a hinge torque per
 * radian over a lever of L̄, i.e. a force of that order). Rest means
 *   max ½m|v|² < KINETIC_EPS · EA·L̄   and   max |F| < max(RESIDUAL_EPS · crease force, float32 floor).
 * The float32 floor (GPU only) is the force that rounding alone leaves at an exact equilibrium: a bar of the
 * stiffest k = EA / L0_min whose length is known to ~2⁻²³ of the sheet's extent, times a margin of 64 for the
 * few dozen rounded terms a node gathers (docs/NUMERICS.md §Float32 residuals).
 */
export const KINETIC_EPS = 1e-10;
export const RESIDUAL_EPS = 1e-4;
const FLOAT32_FLOOR_MARGIN = 64;

export function restThresholds(
  model: OrigamiModel,
  params: Pick<SolverParams, 'EA' | 'kFold' | 'kFacet' | 'kFace'>,
  opts: { float32?: boolean } = {},
): RestThresholds {
  let sum = 0;
  let min = Infinity;
  for (let b = 0; b < model.beamCount; b++) {
    const l = model.beamRestLength[b];
    sum += l;
    if (l > 0) min = Math.min(min, l);
  }
  const mean = model.beamCount > 0 ? sum / model.beamCount : 1;
  const EA = Math.max(params.EA, 0);
  // A sheet with no stiffness at all has no forces to balance: fall back to unit scales rather than thresholds of 0.
  const creaseK = Math.max(params.kFold, params.kFacet, params.kFace, 0);
  const kinetic = KINETIC_EPS * (EA > 0 ? EA : 1) * mean;
  let residual = RESIDUAL_EPS * (creaseK > 0 ? creaseK : EA > 0 ? EA : 1) * mean;
  if (opts.float32 && Number.isFinite(min)) {
    let extent = 0;
    const p = model.restPositions;
    for (let i = 0; i < p.length; i++) extent = Math.max(extent, Math.abs(p[i]));
    residual = Math.max(residual, FLOAT32_FLOOR_MARGIN * (EA / min) * Math.max(extent, mean) * 2 ** -23);
  }
  return { kinetic, residual };
}

/** Whether one sample is under the thresholds (NaN never is). */
export function isAtRest(s: RestSample, t: RestThresholds): boolean {
  return s.kinetic < t.kinetic && s.residual < t.residual;
}

/**
 * The CPU solver's sample, straight from its arrays: v and f are xyz per node, `fixed[n]` = 1 for a hard-pinned
 * node (its f is a reaction, not a residual). Writes into and returns `out`; no allocation.
 */
export function cpuRestSample(
  mass: Float64Array,
  v: Float64Array,
  f: Float64Array,
  fixed: Uint8Array | null,
  out: RestSample = { kinetic: 0, residual: 0 },
): RestSample {
  let ke = 0;
  let f2 = 0;
  let bad = false;
  const n = mass.length;
  for (let i = 0; i < n; i++) {
    if (fixed && fixed[i]) continue;
    const o = 3 * i;
    const e = 0.5 * mass[i] * (v[o] * v[o] + v[o + 1] * v[o + 1] + v[o + 2] * v[o + 2]);
    const g = f[o] * f[o] + f[o + 1] * f[o + 1] + f[o + 2] * f[o + 2];
    if (e > ke) ke = e;
    if (g > f2) f2 = g;
    if (e !== e || g !== g) bad = true; // a NaN state must never count as rest
  }
  out.kinetic = bad ? NaN : ke;
  out.residual = bad ? NaN : Math.sqrt(f2);
  return out;
}

/** What woke the solver (stats and tests read it). */
export type WakeReason =
  | 'load'
  | 'reset'
  | 'solver'
  | 'fold'
  | 'params'
  | 'contact'
  | 'pins'
  | 'step'
  | 'resume'
  | 'recovery';

/** The slice of app settings whose change wakes the solver or only asks for a new frame. */
export interface SceneSettings {
  foldPercent: number;
  params: unknown;
  contact?: unknown;
  /** Plastic creases (store.plasticity); optional so that older callers need not name it. */
  plasticity?: unknown;
  paused: boolean;
  solver: string;
  strain: boolean;
  stepsPerFrame: number;
}

/**
 * Classifies a settings change. A reason: the solver must run again. 'render': only the picture changed (strain
 * colouring, steps per frame). null: nothing the scene shows changed.
 */
export function settingsChange(prev: SceneSettings, next: SceneSettings): WakeReason | 'render' | null {
  if (next.solver !== prev.solver) return 'solver';
  if (next.foldPercent !== prev.foldPercent) return 'fold';
  if (next.params !== prev.params || next.plasticity !== prev.plasticity) return 'params';
  if (next.contact !== prev.contact) return 'contact';
  if (prev.paused && !next.paused) return 'resume';
  if (next.strain !== prev.strain || next.paused !== prev.paused || next.stepsPerFrame !== prev.stepsPerFrame) return 'render';
  return null;
}

/**
 * Two-check rule with epochs. A sample is tagged with the epoch current when it was TAKEN (an async GPU readback
 * lands frames later); a wake starts a new epoch, so a sample taken before a change never counts after it.
 */
export class SleepController {
  private epochValue = 0;
  private streak = 0;
  private sleeping = false;
  thresholds: RestThresholds = { kinetic: 0, residual: 0 };
  /** Samples accepted (current epoch at arrival) since construction. */
  checks = 0;
  lastSample: RestSample = { kinetic: NaN, residual: NaN };
  lastWake: WakeReason | null = null;
  wakes = 0;

  constructor(readonly checksToSleep = 2) {
    if (!(Number.isInteger(checksToSleep) && checksToSleep >= 1)) {
      throw new Error(`SleepController: checksToSleep must be an integer ≥ 1, got ${String(checksToSleep)}`);
    }
  }

  get asleep(): boolean {
    return this.sleeping;
  }
  get epoch(): number {
    return this.epochValue;
  }
  /** Consecutive at-rest samples in this epoch. */
  get restStreak(): number {
    return this.streak;
  }

  /** Any change: awake now, and samples in flight are stale. */
  wake(reason: WakeReason): void {
    this.epochValue++;
    this.streak = 0;
    this.sleeping = false;
    this.lastWake = reason;
    this.wakes++;
  }

  /** Feeds one sample taken in `epoch`; returns whether the model is now asleep. */
  observe(sample: RestSample, epoch: number): boolean {
    if (epoch !== this.epochValue || this.sleeping) return this.sleeping;
    this.checks++;
    this.lastSample.kinetic = sample.kinetic;
    this.lastSample.residual = sample.residual;
    if (isAtRest(sample, this.thresholds)) {
      this.streak++;
      if (this.streak >= this.checksToSleep) this.sleeping = true;
    } else {
      this.streak = 0;
    }
    return this.sleeping;
  }
}

/**
 * Events per second over the last second, without timers or allocation: ten 100 ms buckets stamped with their
 * time slot, so a bucket left from an earlier second (nothing happened since: a sleeping scene) reads as empty.
 */
export class PerSecondCounter {
  private readonly counts = new Float64Array(10);
  private readonly slots = new Float64Array(10).fill(-Infinity);

  add(nowMs: number, n = 1): void {
    const slot = Math.floor(nowMs / 100);
    const i = ((slot % 10) + 10) % 10;
    if (this.slots[i] !== slot) {
      this.slots[i] = slot;
      this.counts[i] = 0;
    }
    this.counts[i] += n;
  }

  /** Sum over the current 100 ms slot and the nine before it. */
  total(nowMs: number): number {
    const slot = Math.floor(nowMs / 100);
    let sum = 0;
    for (let i = 0; i < 10; i++) if (this.slots[i] > slot - 10 && this.slots[i] <= slot) sum += this.counts[i];
    return sum;
  }
}
