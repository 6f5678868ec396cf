// What the float64 CPU solvers (CpuSolver, FireSolver and its subclasses) share: the state arrays, the pulls
// (pins with a finite stiffness: a spring toward the target), and synchronous access for node code (metrics, CLI,
// bench, tests). Fixed pins stay with each solver: the explicit one takes pins as given, FIRE validates them first.
import { DEFAULT_PARAMS, type OrigamiModel, type Pin, type SolverParams } from './types.ts';
import { createEvalState, type EvalState } from './forces.ts';
import { ContactTerm, type ContactOptions, type ContactStats } from './contact.ts';
import { checkPlasticity, createPlasticState, plasticReturn, type PlasticityOptions } from './plasticity.ts';

export abstract class CpuSolverBase {
  protected model: OrigamiModel | null = null;
  protected params: SolverParams = { ...DEFAULT_PARAMS };
  protected foldFraction = 0;
  protected x = new Float64Array(0);
  protected v = new Float64Array(0);
  protected f = new Float64Array(0);
  protected state: EvalState = { creaseAngle: new Float64Array(0) };
  protected dt = 0;
  protected pullNode = new Int32Array(0);
  protected pullTarget = new Float64Array(0);
  protected pullK = new Float64Array(0);
  /** Self-contact (contact.ts), or null: off, and the step is exactly the one without it. */
  protected contact: ContactTerm | null = null;
  private contactOptions: ContactOptions | null = null;
  /** Scratch: the step's displacement per node, for the contact step bound. */
  protected delta = new Float64Array(0);
  /** Plastic creases (plasticity.ts), or null: off, and the step is exactly the elastic one. */
  private plasticity: PlasticityOptions | null = null;
  /** Steps taken since load/reset. */
  steps = 0;

  /** Rest positions, zero velocities and forces, crease angles at rest. */
  protected loadState(model: OrigamiModel): void {
    this.model = model;
    this.x = Float64Array.from(model.restPositions);
    this.v = new Float64Array(3 * model.nodeCount);
    this.f = new Float64Array(3 * model.nodeCount);
    this.state = createEvalState(model);
    this.delta = new Float64Array(3 * model.nodeCount);
    this.rebuildContact();
    this.resetPlastic();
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
    this.onPlasticityChange();
  }

  /** Plastic rest angle θ_p per crease, or null while plasticity is off. */
  get plasticAngles(): Float64Array | null {
    return this.state.plastic?.rest ?? null;
  }

  /** Hook for a solver that restarts on a changed landscape (FIRE). */
  protected onPlasticityChange(): void {}

  /** θ_p back to the rest angles (load, reset). */
  protected resetPlastic(): void {
    const m = this.model;
    this.state.plastic = m && this.plasticity ? createPlasticState(m, this.plasticity) : null;
  }

  /** The return map after a step, from the step's angles (state.creaseAngle); nothing while off. */
  protected plasticStep(): void {
    const p = this.state.plastic;
    if (p && this.model) plasticReturn(this.model, this.foldFraction, this.state.creaseAngle, p);
  }

  /** Turns self-contact on with these options, or off (null). Takes effect at the next step. */
  setContact(options: ContactOptions | null): void {
    this.contactOptions = options ? { ...options } : null;
    this.rebuildContact();
  }

  /**
   * The pins as the solver applies them: as given, or with contact on, each fixed pin as a pull as stiff as the
   * stiffest bar. A fixed pin would move its node to the target whatever is in the way; a pull lets the contact
   * barrier hold the node at the surface (a hand pressing it into the paper), and the dt rule already covers it.
   */
  protected effectivePins(pins: readonly Pin[]): readonly Pin[] {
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

  /** A new contact term for the model and EA (its stiffness scales with EA); none when off or unloaded. */
  protected rebuildContact(): void {
    this.contact = this.contactOptions && this.model ? new ContactTerm(this.model, this.params.EA, this.contactOptions) : null;
  }

  /**
   * Applies the step `delta` (set by the caller for every node) through the contact bound: x += α·delta, and the
   * velocity of a node held back is scaled by its α, so that it does not carry the blocked motion into the next step.
   */
  protected advanceWithContact(contact: ContactTerm): void {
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

  /** The pins with a finite stiffness become the pulls, in their given order. */
  protected setPulls(pins: readonly Pin[]): void {
    const pulls = pins.filter((p) => Number.isFinite(p.stiffness ?? Infinity));
    this.pullNode = Int32Array.from(pulls, (p) => p.node);
    this.pullTarget = Float64Array.from(pulls.flatMap((p) => [p.x, p.y, p.z]));
    this.pullK = Float64Array.from(pulls, (p) => p.stiffness as number);
  }

  /** Adds each pull's spring force k (target − x) to f. */
  protected addPullForces(): void {
    const { x, f, pullNode, pullTarget, pullK } = this;
    for (let t = 0; t < pullNode.length; t++) {
      const o = 3 * pullNode[t], k = pullK[t];
      f[o] += k * (pullTarget[3 * t] - x[o]);
      f[o + 1] += k * (pullTarget[3 * t + 1] - x[o + 1]);
      f[o + 2] += k * (pullTarget[3 * t + 2] - x[o + 2]);
    }
  }

  async readPositions(): Promise<Float64Array> {
    return Float64Array.from(this.x);
  }

  dispose(): void {
    this.model = null;
  }

  // Synchronous access for node code (metrics, CLI, bench, tests).
  get positions(): Float64Array {
    return this.x;
  }
  get velocities(): Float64Array {
    return this.v;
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
  /** Unwrapped fold angle per crease as of the last step. */
  get creaseAngles(): Float64Array {
    return this.state.creaseAngle;
  }
}
