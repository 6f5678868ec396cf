// FIRE (Bitzek, Bitzek, Gumbsch, Moseler & Koskinen, PRL 97, 170201, 2006) in float64 with per-node Gershgorin
// masses (nodeMasses.ts), so that dt = 1 is stable for every node whatever the stiffness: the settle time grows
// like √κ instead of the paper scheme's ζ·κ (docs/NUMERICS.md §Settling speed). A minimiser, not dynamics: the
// path it takes is not physical, only its end state is.
//
// One step (semi-implicit Euler, the ordering of FIRE 2.0, Guénolé et al. 2020, without its extras):
//   F = −∇E (+ pulls; pinned nodes 0);  P = F·v
//   P > 0: after N_min such steps in a row, dt ← min(dt·f_inc, dt_max), α ← α·f_α
//   P ≤ 0 (and moving): v ← 0, dt ← max(dt·f_dec, dt_min), α ← α_start
//   v ← v + dt M⁻¹F;  v ← (1 − α) v + α (|v|_M / |F|_M⁻¹) M⁻¹F;  x ← x + dt v
// The mixing is FIRE's v ← (1−α)v + α|v|F̂ written in mass-scaled coordinates y = M^½x (unit masses there), so
// that it steers along M⁻¹F, the direction the masses precondition, not along the raw F.
//
// Restart rule (restartRule.ts): any change of fold percent, pins or params sets v = 0, α = α_start, dt = dt_start
// and the P > 0 count to 0; params and pulls also recompute the masses.
import type { Solver } from './types.ts';
import { CpuIntegrator, type CpuMethod } from './cpuIntegrator.ts';
import { configureGershgorin, relaxationStep } from './relaxation.ts';

export type { RelaxResult } from './cpuIntegrator.ts';

export interface FireOptions {
  /** First step, in units of the Gershgorin-stable step (ω_max ≤ 1, so Euler is stable below 2). */
  dtStart: number;
  /** Largest step. 1 keeps well inside the bound's stability limit of 2 (the bound is not tight: ~2× margin). */
  dtMax: number;
  /** Smallest step after repeated restarts: keeps a run of P ≤ 0 from freezing the solver. */
  dtMin: number;
  /** Steps with P > 0 before dt may grow (Bitzek: 5). */
  nMin: number;
  /** dt growth (Bitzek: 1.1). */
  fInc: number;
  /** dt cut on P ≤ 0 (Bitzek: 0.5). */
  fDec: number;
  /** Mixing at a restart (Bitzek: 0.1). */
  alphaStart: number;
  /** Mixing decay while going downhill (Bitzek: 0.99). */
  fAlpha: number;
}

/** Bitzek et al.'s published constants; dt in units of the Gershgorin step (see FireOptions). */
export const FIRE_DEFAULTS: Readonly<FireOptions> = Object.freeze({
  dtStart: 1,
  dtMax: 1,
  dtMin: 0.02,
  nMin: 5,
  fInc: 1.1,
  fDec: 0.5,
  alphaStart: 0.1,
  fAlpha: 0.99,
});

/** FIRE as a CPU method: its options and step control (dt lives on the host). */
export interface FireMethod extends CpuMethod {
  readonly id: 'fire';
  readonly opts: Readonly<FireOptions>;
  /** Mixing α. */
  alpha: number;
  /** Steps with P > 0 in a row. */
  positiveSteps: number;
  /**
   * FIRE's step control from this step's power P = F·v and |v|²_M: grow dt and shrink α after N_min downhill steps;
   * uphill while moving, shrink dt and restart (returns true: the caller zeroes v). At rest, P = 0 is no sign of
   * overshoot: nothing to undo.
   */
  steer(h: CpuIntegrator, P: number, vm2: number): boolean;
  /** After a non-finite evaluation: a smaller step, α and the count afresh. */
  recover(h: CpuIntegrator): void;
}

export function fireMethod(options: Partial<FireOptions> = {}): FireMethod {
  const opts: FireOptions = { ...FIRE_DEFAULTS, ...options };
  const method: FireMethod = {
    id: 'fire',
    checksInput: true,
    opts,
    alpha: opts.alphaStart,
    positiveSteps: 0,
    configure: configureGershgorin,
    restart(h) {
      h.v.fill(0);
      h.dt = opts.dtStart;
      method.alpha = opts.alphaStart;
      method.positiveSteps = 0;
    },
    step: (h) => relaxationStep(h, advance, method.recover),
    steer,
    recover(h) {
      h.dt = Math.max(h.dt * opts.fDec, opts.dtMin);
      method.alpha = opts.alphaStart;
      method.positiveSteps = 0;
    },
  };
  function steer(h: CpuIntegrator, P: number, vm2: number): boolean {
    if (P > 0) {
      if (++method.positiveSteps > opts.nMin) {
        h.dt = Math.min(h.dt * opts.fInc, opts.dtMax);
        method.alpha *= opts.fAlpha;
      }
      return false;
    }
    if (!(vm2 > 0)) return false;
    method.positiveSteps = 0;
    h.dt = Math.max(h.dt * opts.fDec, opts.dtMin);
    method.alpha = opts.alphaStart;
    h.restarts++;
    return true;
  }
  /**
   * FIRE's velocity control and one semi-implicit Euler step (header comment). The three global sums it needs,
   * F·v, |v|²_M and |F|²_M⁻¹, are all taken before the kick (|v + dt M⁻¹F|²_M = |v|²_M + 2dt F·v + dt²|F|²_M⁻¹), so
   * one reduction of three numbers per step suffices; a GPU does the same with one RGBA reduction pyramid.
   */
  function advance(h: CpuIntegrator, m: { nodeCount: number }): void {
    const { x, v, f, mass } = h;
    const n = m.nodeCount;
    // Written out per axis: the same operations in the same order as a loop over the three (trajectories unchanged).
    let P = 0, vm2 = 0, fm2 = 0;
    for (let node = 0; node < n; node++) {
      const o = 3 * node, mi = mass[node];
      const fx = f[o], fy = f[o + 1], fz = f[o + 2], vx = v[o], vy = v[o + 1], vz = v[o + 2];
      P += fx * vx; vm2 += mi * vx * vx; fm2 += (fx * fx) / mi;
      P += fy * vy; vm2 += mi * vy * vy; fm2 += (fy * fy) / mi;
      P += fz * vz; vm2 += mi * vz * vz; fm2 += (fz * fz) / mi;
    }
    const reset = steer(h, P, vm2);
    if (reset) P = vm2 = 0;
    const dt = h.dt, a = method.alpha;
    const kicked = Math.max(vm2 + 2 * dt * P + dt * dt * fm2, 0); // |v + dt M⁻¹F|²_M
    const keep = fm2 > 0 ? 1 - a : 1;
    const s = fm2 > 0 ? (a * Math.sqrt(kicked)) / Math.sqrt(fm2) : 0;
    if (reset) v.fill(0);
    const contact = h.contact;
    if (contact) {
      const delta = h.delta;
      for (let node = 0; node < n; node++) {
        const o = 3 * node, w = (keep * dt + s) / mass[node];
        for (let d = o; d < o + 3; d++) {
          v[d] = keep * v[d] + w * f[d];
          delta[d] = dt * v[d];
        }
      }
      h.advanceWithContact(contact);
      return;
    }
    for (let node = 0; node < n; node++) {
      const o = 3 * node, inv = 1 / mass[node];
      const w = (keep * dt + s) * inv;
      v[o] = keep * v[o] + w * f[o]; x[o] += dt * v[o];
      v[o + 1] = keep * v[o + 1] + w * f[o + 1]; x[o + 1] += dt * v[o + 1];
      v[o + 2] = keep * v[o + 2] + w * f[o + 2]; x[o + 2] += dt * v[o + 2];
    }
  }
  return method;
}

/** The CPU host running FIRE: `new FireSolver(options)` is `new CpuIntegrator(fireMethod(options))` with a setState. */
export class FireSolver extends CpuIntegrator<FireMethod> implements Solver {
  constructor(options: Partial<FireOptions> = {}) {
    super(fireMethod(options));
  }

  get mixing(): number {
    return this.method.alpha;
  }

  /** Steps with P > 0 in a row (a diagnostic: GPU–CPU lockstep tests compare it with the GPU FIRE's). */
  get positiveSteps(): number {
    return this.method.positiveSteps;
  }

  /** Starts from the given positions and unwrapped angles (default: unwrapped against the current ones), v = 0. */
  setState(positions: Float64Array, creaseAngles?: Float64Array): void {
    this.startFrom(positions, null, creaseAngles ?? 'unwrap');
  }
}
