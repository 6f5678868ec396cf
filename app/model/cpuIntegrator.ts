// The float64 CPU solver host: flat arrays (positions, velocities, forces, masses), pins and pulls, self-contact,
// plastic creases, the input rule and synchronous access for node code (metrics, CLI, bench, tests). How a step
// moves the state is its method (CpuMethod: explicit, FIRE, heavy ball), a plain object of functions over the host's
// arrays. Nothing subclasses the host to change how it steps (docs/decisions/solver-methods.md).
import { DEFAULT_PARAMS, type OrigamiModel, type Pin, type SolverParams } from './types.ts';
import { createEvalState, evaluate, type EvalState, type ForceEvaluator } from './forces.ts';
import { ContactTerm, type ContactOptions, type ContactStats } from './contact.ts';
import { checkPlasticity, createPlasticState, plasticReturn, type PlasticityOptions } from './plasticity.ts';
import { residual } from './metrics.ts';
import { foldChanged, paramsChanged, samePins } from './restartRule.ts';

export type CpuMethodId = 'explicit' | 'fire' | 'heavyBall';

/** One CPU method: what differs between explicit dynamics, FIRE and heavy ball. One object per host (it may keep state). */
export interface CpuMethod {
  readonly id: CpuMethodId;
  /**
   * Whether bad input is dropped: pins on missing nodes, with non-finite targets or negative stiffness, and a
   * non-finite fold percent (the relaxations); the explicit reference takes its input as given.
   */
  readonly checksInput: boolean;
  /** Masses (h.mass) and dt for the current model, params and pins; `what` says what changed. No model: nothing. */
  configure(h: CpuIntegrator, what: 'params' | 'pins'): void;
  /**
   * On reset, a new state and every change of input (fold percent, pins, params, contact, plasticity): the
   * relaxations zero v and their step control (the old momentum belongs to the old landscape); explicit dynamics
   * keeps v, which is physical there.
   */
  restart(h: CpuIntegrator): void;
  /** One step: forces at h.x into h.f, then the update of h.v and h.x (and the plastic return map). */
  step(h: CpuIntegrator): void;
}

export interface RelaxResult {
  /** Steps taken by this call. */
  steps: number;
  /** Relative residual (metrics.ts `residual`) at the end. */
  residual: number;
  converged: boolean;
}

export class CpuIntegrator<M extends CpuMethod = CpuMethod> {
  // The state the methods read and write (flat, xyz per node).
  model: OrigamiModel | null = null;
  params: SolverParams = { ...DEFAULT_PARAMS };
  foldFraction = 0;
  x = new Float64Array(0);
  v = new Float64Array(0);
  f = new Float64Array(0);
  /** Per-node masses the method divides by (configure). */
  mass = new Float64Array(0);
  state: EvalState = { creaseAngle: new Float64Array(0) };
  dt = 0;
  /** 1 on nodes held by a fixed pin (their forces are dropped by the relaxations). */
  fixed = new Uint8Array(0);
  /** Self-contact (contact.ts), or null: off, and the step is exactly the one without it. */
  contact: ContactTerm | null = null;
  /** Scratch: the step's displacement per node, for the contact step bound. */
  delta = new Float64Array(0);
  /** Last positions and angles whose forces were finite: a relaxation's fallback. */
  xSafe = new Float64Array(0);
  angleSafe = new Float64Array(0);
  /** Elastic energy at the start of the last step (contact included). */
  lastEnergy = 0;
  /** ‖F‖₂ over free nodes at the start of the last step (pulls included), where the method measures it. */
  lastForceNorm = Infinity;
  /** Restarts the method's own step control made (FIRE's P ≤ 0) since load/reset: a diagnostic. */
  restarts = 0;
  /** Steps taken since load/reset. */
  steps = 0;

  private pullNode = new Int32Array(0);
  private pullTarget = new Float64Array(0);
  private pullK = new Float64Array(0);
  /** Pulls in force: the first pullCount entries of pullNode / pullTarget / pullK. */
  private pullCount = 0;
  private fixedPins: Pin[] = [];
  /** The pins as they applied at the last setPins/setContact (the pulls and fixed pins now in force). */
  private inForce: readonly Pin[] = [];
  /** The pins as given (setPins); what applies is effectivePins of them. */
  private pins: Pin[] = [];
  private contactOptions: ContactOptions | null = null;
  /** Plastic creases (plasticity.ts), or null: off, and the step is exactly the elastic one. */
  private plasticity: PlasticityOptions | null = null;

  constructor(readonly method: M) {
    method.restart(this);
  }

  load(model: OrigamiModel): void {
    this.model = model;
    this.x = Float64Array.from(model.restPositions);
    this.v = new Float64Array(3 * model.nodeCount);
    this.f = new Float64Array(3 * model.nodeCount);
    this.delta = new Float64Array(3 * model.nodeCount);
    this.mass = new Float64Array(model.nodeCount);
    this.fixed = new Uint8Array(model.nodeCount);
    this.state = createEvalState(model);
    this.xSafe = Float64Array.from(model.restPositions);
    this.angleSafe = Float64Array.from(model.creaseRestAngle);
    this.rebuildContact();
    this.resetPlastic();
    this.steps = 0;
    this.restarts = 0;
    this.pins = [];
    this.applyPins([]);
    this.method.configure(this, 'params');
    this.method.restart(this);
  }

  setParams(params: Partial<SolverParams>): void {
    const next = { ...this.params, ...params };
    const changed = paramsChanged(this.params, next);
    const EA = this.params.EA;
    this.params = next;
    if (next.EA !== EA) this.rebuildContact();
    if (!changed) return;
    this.method.configure(this, 'params');
    this.method.restart(this);
  }

  setFoldPercent(percent: number): void {
    if (this.method.checksInput ? !foldChanged(this.foldFraction, percent) : percent / 100 === this.foldFraction) return;
    this.foldFraction = percent / 100;
    this.method.restart(this);
  }

  setPins(pins: readonly Pin[]): void {
    if (samePins(pins, this.pins)) return;
    this.pins = pins.map((p) => ({ ...p }));
    this.applyPins(this.pins);
    this.method.configure(this, 'pins');
    this.method.restart(this);
  }

  /** Turns self-contact on with these options, or off (null): fixed pins become pulls, or back. */
  setContact(options: ContactOptions | null): void {
    this.contactOptions = options ? { ...options } : null;
    this.rebuildContact();
    this.applyPins(this.pins);
    this.method.configure(this, 'pins');
    this.method.restart(this);
  }

  /**
   * Plastic creases on ('pattern' or 'hand', with a yield angle) or off (null or mode 'off'); throws on bad
   * options. Turning it on starts from θ_p = the rest angles; a change of mode or yield keeps θ_p.
   */
  setPlasticity(options: PlasticityOptions | null): void {
    const next = checkPlasticity(options);
    const old = this.plasticity;
    if (old === next || (old && next && old.mode === next.mode && old.yieldDeg === next.yieldDeg)) return;
    this.plasticity = next;
    const m = this.model;
    if (!m) return;
    const p = next ? createPlasticState(m, next) : null;
    if (p && old) p.rest.set(this.state.plastic?.rest ?? m.creaseRestAngle);
    this.state.plastic = p;
    this.method.restart(this);
  }

  step(n: number): void {
    if (!this.model) return;
    for (let s = 0; s < n; s++) {
      this.method.step(this);
      this.steps++;
    }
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
      this.method.step(this);
      this.steps++;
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

  /** Relative residual at the current positions (metrics.ts `residual`). */
  residualNow() {
    const m = this.model as OrigamiModel;
    return residual(m, this.params, this.foldFraction, this.x, { state: this.state, pins: this.effectivePins(this.pins) });
  }

  /** Back to the rest state with zero velocity. */
  reset(): void {
    const m = this.model;
    if (!m) return;
    this.contact?.invalidate();
    this.x.set(m.restPositions);
    this.xSafe.set(m.restPositions);
    this.v.fill(0);
    this.state.creaseAngle.set(m.creaseRestAngle);
    this.angleSafe.set(m.creaseRestAngle);
    this.resetPlastic();
    this.steps = 0;
    this.restarts = 0;
    this.applyFixedPins();
    this.method.restart(this);
  }

  /**
   * Starts from `positions` with `velocities` (null: zero) and crease angles: these, 'unwrap' (unwrapped against
   * the current ones at the new positions) or 'keep' (left as they are, unwrapped at the next step).
   */
  startFrom(positions: Float64Array, velocities: Float64Array | null, angles: Float64Array | 'unwrap' | 'keep'): void {
    const m = this.model;
    if (!m) return;
    this.contact?.invalidate();
    this.x.set(positions);
    if (velocities) this.v.set(velocities);
    else this.v.fill(0);
    if (angles === 'unwrap') evaluate(m, this.params, this.foldFraction, this.x, null, this.state);
    else if (angles !== 'keep') this.state.creaseAngle.set(angles);
    this.applyFixedPins();
    this.xSafe.set(this.x);
    this.angleSafe.set(this.state.creaseAngle);
    this.method.restart(this);
  }

  async readPositions(): Promise<Float64Array> {
    return Float64Array.from(this.x);
  }

  dispose(): void {
    this.model = null;
  }

  // Building blocks of the methods' steps.

  /** Energy and forces at x into f (`evaluator`, then contact); returns the energy, also kept as lastEnergy. */
  evaluateForces(m: OrigamiModel, evaluator: ForceEvaluator = evaluate): number {
    let e = evaluator(m, this.params, this.foldFraction, this.x, this.f, this.state);
    if (this.contact) e += this.contact.addForces(this.x, this.f);
    this.lastEnergy = e;
    return e;
  }

  /** Adds each pull's spring force k (target − x) to f. */
  addPullForces(): void {
    const { x, f, pullNode, pullTarget, pullK } = this;
    for (let t = 0; t < this.pullCount; t++) {
      const o = 3 * pullNode[t], k = pullK[t];
      f[o] += k * (pullTarget[3 * t] - x[o]);
      f[o + 1] += k * (pullTarget[3 * t + 1] - x[o + 1]);
      f[o + 2] += k * (pullTarget[3 * t + 2] - x[o + 2]);
    }
  }

  /**
   * Applies the step `delta` (set by the caller for every node) through the contact bound: x += α·delta, and the
   * velocity of a node held back is scaled by its α, so that it does not carry the blocked motion into the next step.
   */
  advanceWithContact(contact: ContactTerm): void {
    const { x, v, delta } = this;
    const alpha = contact.limit(x, delta);
    for (let node = 0; node < alpha.length; node++) {
      const a = alpha[node], o = 3 * node;
      x[o] += a * delta[o]; x[o + 1] += a * delta[o + 1]; x[o + 2] += a * delta[o + 2];
      if (a < 1) {
        v[o] *= a; v[o + 1] *= a; v[o + 2] *= a;
      }
    }
  }

  /** Pinned nodes sit at their targets with zero velocity (a moving boundary condition). */
  applyFixedPins(): void {
    for (const p of this.fixedPins) {
      const o = 3 * p.node;
      this.x[o] = p.x; this.x[o + 1] = p.y; this.x[o + 2] = p.z;
      this.v[o] = this.v[o + 1] = this.v[o + 2] = 0;
    }
  }

  /** The return map after a step, from the step's angles (state.creaseAngle); nothing while off. */
  plasticStep(): void {
    const p = this.state.plastic;
    if (p && this.model) plasticReturn(this.model, this.foldFraction, this.state.creaseAngle, p);
  }

  /** The pins as given to setPins, as they would apply now (effectivePins at the current EA): the mass rule's. */
  appliedPins(): readonly Pin[] {
    return this.effectivePins(this.pins);
  }

  /** The pins the pulls and fixed pins were made from (at the last setPins or setContact): the dt rule's. */
  get pinsInForce(): readonly Pin[] {
    return this.inForce;
  }

  // Synchronous access for node code (metrics, CLI, bench, tests).
  get positions(): Float64Array {
    return this.x;
  }
  get velocities(): Float64Array {
    return this.v;
  }
  /** Forces of the last step, as the method computed them (the rest sample's residual). */
  get forces(): Float64Array {
    return this.f;
  }
  get masses(): Float64Array {
    return this.mass;
  }
  get timeStep(): number {
    return this.dt;
  }
  get foldPercent(): number {
    return this.foldFraction * 100;
  }
  get currentParams(): Readonly<SolverParams> {
    return this.params;
  }
  /** Elastic energy at the start of the last step. */
  get potentialEnergy(): number {
    return this.lastEnergy;
  }
  /** Unwrapped fold angle per crease as of the last step. */
  get creaseAngles(): Float64Array {
    return this.state.creaseAngle;
  }
  /** Plastic rest angle θ_p per crease, or null while plasticity is off. */
  get plasticAngles(): Float64Array | null {
    return this.state.plastic?.rest ?? null;
  }
  /** Contact counts of the last step; null while contact is off. */
  get contactStats(): Readonly<ContactStats> | null {
    return this.contact?.stats ?? null;
  }

  /** Contact forces at the current positions into `out` (zeroed first); false (and `out` untouched) when off. */
  contactForcesAt(out: Float64Array): boolean {
    if (!this.contact) return false;
    out.fill(0);
    this.contact.addForces(this.x, out);
    return true;
  }

  /**
   * The pins as the solver applies them: as given, or with contact on, each fixed pin as a pull as stiff as the
   * stiffest bar. A fixed pin would move its node to the target whatever is in the way; a pull lets the contact
   * barrier hold the node at the surface (a hand pressing it into the paper), and the dt rule already covers it.
   */
  private effectivePins(pins: readonly Pin[]): readonly Pin[] {
    const m = this.model;
    if (!this.contact || !m) return pins;
    if (pins.every((p) => Number.isFinite(p.stiffness ?? Infinity))) return pins;
    const k = this.stiffestBar(m);
    return pins.map((p) => (Number.isFinite(p.stiffness ?? Infinity) ? p : { ...p, stiffness: k }));
  }

  private stiffest: { model: OrigamiModel; EA: number; k: number } | null = null;
  /** max EA / L over the bars, cached per model and EA (a drag sets pins every frame). */
  private stiffestBar(m: OrigamiModel): number {
    const c = this.stiffest;
    if (c && c.model === m && c.EA === this.params.EA) return c.k;
    let k = 0;
    for (let b = 0; b < m.beamCount; b++) k = Math.max(k, this.params.EA / m.beamRestLength[b]);
    this.stiffest = { model: m, EA: this.params.EA, k };
    return k;
  }

  /**
   * The pins as they apply: bad ones dropped where the method checks input (the caller's bug, not a crash), fixed
   * pins turned into pulls with contact on; the pulls (finite stiffness, in their order) and the fixed pins.
   */
  private applyPins(pins: readonly Pin[]): void {
    const m = this.model;
    const ok = this.method.checksInput
      ? pins.filter(
          (p) => m !== null && Number.isInteger(p.node) && p.node >= 0 && p.node < m.nodeCount &&
            Number.isFinite(p.x) && Number.isFinite(p.y) && Number.isFinite(p.z) && !((p.stiffness ?? Infinity) < 0),
        )
      : pins;
    const applied = this.effectivePins(ok);
    this.inForce = applied;
    // The pull arrays are reused across calls (a drag sets pins every frame); they grow, never shrink.
    let n = 0;
    for (const p of applied) if (Number.isFinite(p.stiffness ?? Infinity)) n++;
    if (n > this.pullNode.length) {
      const size = Math.max(n, 2 * this.pullNode.length);
      this.pullNode = new Int32Array(size);
      this.pullTarget = new Float64Array(3 * size);
      this.pullK = new Float64Array(size);
    }
    this.pullCount = 0;
    for (const p of applied) {
      if (!Number.isFinite(p.stiffness ?? Infinity)) continue;
      const t = this.pullCount++;
      this.pullNode[t] = p.node;
      this.pullTarget[3 * t] = p.x;
      this.pullTarget[3 * t + 1] = p.y;
      this.pullTarget[3 * t + 2] = p.z;
      this.pullK[t] = p.stiffness as number;
    }
    this.fixed.fill(0);
    this.fixedPins = applied.filter((p) => !Number.isFinite(p.stiffness ?? Infinity));
    for (const p of this.fixedPins) this.fixed[p.node] = 1;
    this.applyFixedPins();
  }

  /** A new contact term for the model and EA (its stiffness scales with EA); none when off or unloaded. */
  private rebuildContact(): void {
    this.contact = this.contactOptions && this.model ? new ContactTerm(this.model, this.params.EA, this.contactOptions) : null;
  }

  /** θ_p back to the rest angles (load, reset). */
  private resetPlastic(): void {
    const m = this.model;
    this.state.plastic = m && this.plasticity ? createPlasticState(m, this.plasticity) : null;
  }
}
