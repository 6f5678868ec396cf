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
// Restart rule: any change of fold percent, pins or params (a changed value, not a repeated one) sets v = 0,
// α = α_start, dt = dt_start and the P > 0 count to 0; params and pulls also recompute the masses. The old
// momentum belongs to the old energy landscape; keeping it overshoots the new minimum.
import type { OrigamiModel, Pin, Solver, SolverParams } from './types.ts';
import { evaluate } from './forces.ts';
import type { ContactOptions } from './contact.ts';
import { CpuSolverBase } from './cpuSolverBase.ts';
import { gershgorinMasses } from './nodeMasses.ts';
import { residual } from './metrics.ts';
import { samePins } from './samePins.ts';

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

export interface RelaxResult {
  /** Steps taken by this call. */
  steps: number;
  /** Relative residual (metrics.ts `residual`) at the end. */
  residual: number;
  converged: boolean;
}

export class FireSolver extends CpuSolverBase implements Solver {
  readonly name: string = 'cpu-fire-f64';
  protected mass = new Float64Array(0);
  /** Last positions whose forces were finite: a non-finite evaluation falls back to them. */
  protected xSafe = new Float64Array(0);
  protected angleSafe = new Float64Array(0);
  protected fixed = new Uint8Array(0);
  protected pins: Pin[] = [];
  protected fixedPins: Pin[] = [];
  protected readonly opts: FireOptions;
  protected alpha = 0.1;
  protected positiveSteps = 0;
  /** ‖F‖₂ over free nodes at the start of the last step (pulls included). */
  lastForceNorm = Infinity;
  /** Elastic energy at the start of the last step. */
  lastEnergy = 0;
  /** Restarts caused by P ≤ 0 since load/reset (a diagnostic). */
  restarts = 0;

  constructor(opts: Partial<FireOptions> = {}) {
    super();
    this.opts = { ...FIRE_DEFAULTS, ...opts };
    this.restart();
  }

  load(model: OrigamiModel): void {
    this.loadState(model);
    this.xSafe = Float64Array.from(model.restPositions);
    this.mass = new Float64Array(model.nodeCount);
    this.fixed = new Uint8Array(model.nodeCount);
    this.angleSafe = Float64Array.from(model.creaseRestAngle);
    this.steps = 0;
    this.restarts = 0;
    this.setPinsNow([]);
    this.updateMasses();
    this.restart();
  }

  setParams(params: Partial<SolverParams>): void {
    const next = { ...this.params, ...params };
    const changed = (Object.keys(next) as (keyof SolverParams)[]).some((k) => next[k] !== this.params[k]);
    const EA = this.params.EA;
    this.params = next;
    if (next.EA !== EA) this.rebuildContact();
    if (!changed) return;
    this.updateMasses();
    this.restart();
  }

  setFoldPercent(percent: number): void {
    const ff = percent / 100;
    if (!Number.isFinite(ff) || ff === this.foldFraction) return;
    this.foldFraction = ff;
    this.restart();
  }

  setPins(pins: readonly Pin[]): void {
    if (samePins(pins, this.pins)) return;
    this.setPinsNow(pins);
    this.updateMasses();
    this.restart();
  }

  step(n: number): void {
    const m = this.model;
    if (!m) return;
    for (let s = 0; s < n; s++) this.stepOnce(m);
  }

  /**
   * Steps until the relative residual (metrics.ts `residual`, pins and pulls included) is at most `tol`, or
   * `maxSteps` have been taken. It watches ‖F‖ each step against the last computed force scale and only runs the
   * full residual (three evaluations) every `checkEvery` steps or when ‖F‖ says it may be done.
   */
  relax(tol: number, maxSteps: number, checkEvery = 100): RelaxResult {
    const m = this.model;
    if (!m) return { steps: 0, residual: NaN, converged: false };
    let rel = this.residualNow();
    let scale = rel.scale;
    let taken = 0, fresh = true;
    while (rel.relative > tol && taken < maxSteps) {
      this.stepOnce(m);
      taken++;
      fresh = false;
      if (taken % checkEvery === 0 || this.lastForceNorm <= tol * scale) {
        rel = this.residualNow();
        scale = rel.scale;
        fresh = true;
      }
    }
    if (!fresh) rel = this.residualNow();
    return { steps: taken, residual: rel.relative, converged: rel.relative <= tol };
  }

  reset(): void {
    const m = this.model;
    if (!m) return;
    this.contact?.invalidate();
    this.x.set(m.restPositions);
    this.xSafe.set(m.restPositions);
    this.state.creaseAngle.set(m.creaseRestAngle);
    this.angleSafe.set(m.creaseRestAngle);
    this.steps = 0;
    this.restarts = 0;
    this.applyFixedPins();
    this.restart();
  }

  get masses(): Float64Array {
    return this.mass;
  }
  get mixing(): number {
    return this.alpha;
  }

  /** Starts from the given positions and unwrapped angles (default: unwrapped against the current ones), v = 0. */
  setState(positions: Float64Array, creaseAngles?: Float64Array): void {
    const m = this.model;
    if (!m) return;
    this.contact?.invalidate();
    this.x.set(positions);
    if (creaseAngles) this.state.creaseAngle.set(creaseAngles);
    else evaluate(m, this.params, this.foldFraction, this.x, null, this.state);
    this.applyFixedPins();
    this.xSafe.set(this.x);
    this.angleSafe.set(this.state.creaseAngle);
    this.restart();
  }

  /** Relative residual at the current positions (metrics.ts `residual`). */
  residualNow() {
    const m = this.model as OrigamiModel;
    return residual(m, this.params, this.foldFraction, this.x, { state: this.state, pins: this.effectivePins(this.pins) });
  }

  protected restart(): void {
    this.v.fill(0);
    this.dt = this.opts.dtStart;
    this.alpha = this.opts.alphaStart;
    this.positiveSteps = 0;
  }

  /** Forces at x into f (elastic + pulls, fixed nodes zeroed); false when they are not finite. */
  protected computeForces(m: OrigamiModel): boolean {
    const { x, f } = this;
    this.lastEnergy = evaluate(m, this.params, this.foldFraction, x, f, this.state);
    if (this.contact) this.lastEnergy += this.contact.addForces(x, f);
    this.addPullForces();
    let f2 = 0;
    for (let v = 0; v < m.nodeCount; v++) {
      const o = 3 * v;
      if (this.fixed[v]) { f[o] = f[o + 1] = f[o + 2] = 0; continue; }
      f2 += f[o] * f[o] + f[o + 1] * f[o + 1] + f[o + 2] * f[o + 2];
    }
    this.lastForceNorm = Math.sqrt(f2);
    return Number.isFinite(f2) && Number.isFinite(this.lastEnergy);
  }

  /** Back to the last finite state, at rest, with a smaller step. */
  protected recover(): void {
    this.contact?.invalidate();
    this.x.set(this.xSafe);
    this.state.creaseAngle.set(this.angleSafe);
    this.v.fill(0);
    this.dt = Math.max(this.dt * this.opts.fDec, this.opts.dtMin);
    this.alpha = this.opts.alphaStart;
    this.positiveSteps = 0;
  }

  protected stepOnce(m: OrigamiModel): void {
    if (!this.computeForces(m)) {
      this.recover();
      this.steps++;
      return;
    }
    this.xSafe.set(this.x);
    this.angleSafe.set(this.state.creaseAngle);
    this.integrate(m);
    this.steps++;
  }

  /**
   * FIRE's velocity control and one semi-implicit Euler step (header comment). The three global sums it needs,
   * F·v, |v|²_M and |F|²_M⁻¹, are all taken before the kick (|v + dt M⁻¹F|²_M = |v|²_M + 2dt F·v + dt²|F|²_M⁻¹), so
   * one reduction of three numbers per step suffices; a GPU does the same with one RGBA reduction pyramid.
   */
  /**
   * FIRE's step control from this step's power P = F·v and |v|²_M: grow dt and shrink α after N_min downhill steps;
   * uphill while moving, shrink dt and restart (returns true: the caller zeroes v). At rest, P = 0 is no sign of
   * overshoot: nothing to undo.
   */
  protected steer(P: number, vm2: number): boolean {
    const opts = this.opts;
    if (P > 0) {
      if (++this.positiveSteps > opts.nMin) {
        this.dt = Math.min(this.dt * opts.fInc, opts.dtMax);
        this.alpha *= opts.fAlpha;
      }
      return false;
    }
    if (!(vm2 > 0)) return false;
    this.positiveSteps = 0;
    this.dt = Math.max(this.dt * opts.fDec, opts.dtMin);
    this.alpha = opts.alphaStart;
    this.restarts++;
    return true;
  }

  protected integrate(m: OrigamiModel): void {
    const { x, v, f, mass } = this;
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
    const reset = this.steer(P, vm2);
    if (reset) P = vm2 = 0;
    const dt = this.dt, a = this.alpha;
    const kicked = Math.max(vm2 + 2 * dt * P + dt * dt * fm2, 0); // |v + dt M⁻¹F|²_M
    const keep = fm2 > 0 ? 1 - a : 1;
    const s = fm2 > 0 ? (a * Math.sqrt(kicked)) / Math.sqrt(fm2) : 0;
    if (reset) v.fill(0);
    const contact = this.contact;
    if (contact) {
      const delta = this.delta;
      for (let node = 0; node < n; node++) {
        const o = 3 * node, w = (keep * dt + s) / mass[node];
        for (let d = o; d < o + 3; d++) {
          v[d] = keep * v[d] + w * f[d];
          delta[d] = dt * v[d];
        }
      }
      this.advanceWithContact(contact);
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

  protected updateMasses(): void {
    const m = this.model;
    if (!m) return;
    gershgorinMasses(m, this.params, m.restPositions, this.effectivePins(this.pins), this.mass);
  }

  override setContact(options: ContactOptions | null): void {
    super.setContact(options);
    this.setPinsNow(this.pins); // fixed pins become pulls, or back
    this.updateMasses();
    this.restart();
  }

  protected setPinsNow(pins: readonly Pin[]): void {
    const m = this.model;
    // Pins on nodes that do not exist, or with non-finite targets, are ignored (the caller's bug, not a crash).
    const ok = pins.filter(
      (p) => m !== null && Number.isInteger(p.node) && p.node >= 0 && p.node < m.nodeCount &&
        Number.isFinite(p.x) && Number.isFinite(p.y) && Number.isFinite(p.z) && !((p.stiffness ?? Infinity) < 0),
    );
    this.pins = pins.map((p) => ({ ...p }));
    const applied = this.effectivePins(ok);
    this.setPulls(applied);
    this.fixed.fill(0);
    this.fixedPins = applied.filter((p) => !Number.isFinite(p.stiffness ?? Infinity));
    for (const p of this.fixedPins) this.fixed[p.node] = 1;
    this.applyFixedPins();
  }

  /** Pinned nodes sit at their targets with zero velocity (a moving boundary condition). */
  protected applyFixedPins(): void {
    for (const p of this.fixedPins) {
      const o = 3 * p.node;
      this.x[o] = p.x; this.x[o + 1] = p.y; this.x[o + 2] = p.z;
      this.v[o] = this.v[o + 1] = this.v[o + 2] = 0;
    }
  }
}
