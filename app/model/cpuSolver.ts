// The paper's explicit dynamics in float64: semi-implicit Euler (velocity, then position), dt from eqs. 7–8,
// beam damping c = 2ζ√(k m) on the relative velocity of the beam's two nodes. The reference the GPU solver
// is held to.
import type { OrigamiModel, Pin, Solver, SolverParams } from './types.ts';
import { evaluate, type ForceEvaluator } from './forces.ts';
import { dtRule, pullTimeStep, type DtRule } from './dt.ts';
import { CpuSolverBase } from './cpuSolverBase.ts';
import type { ContactOptions, ContactTerm } from './contact.ts';

export class CpuSolver extends CpuSolverBase implements Solver {
  readonly name = 'cpu-explicit-f64';
  private damping = new Float64Array(0);
  private lastEnergy = 0;
  // Fixed pins as given: no validation here (FireSolver has it).
  private fixedNode = new Int32Array(0);
  private fixedTarget = new Float64Array(0);
  /** The dt rule's model/params part (setParams); the pulls join it on setPins. */
  private rule: DtRule | null = null;
  private pins: readonly Pin[] = [];
  /** The pins as given (setPins); `pins` is what applies (effectivePins). */
  private given: readonly Pin[] = [];

  /** `evaluator`: the energy/force evaluation (the fast kernel; bench/experiments/cpuKernel.ts passes the reference for an A/B). */
  constructor(private readonly evaluator: ForceEvaluator = evaluate) {
    super();
  }

  load(model: OrigamiModel): void {
    this.loadState(model);
    this.rule = null;
    this.damping = new Float64Array(model.beamCount);
    this.setPins([]);
    this.setParams({});
    this.steps = 0;
  }

  setParams(params: Partial<SolverParams>): void {
    const EA = this.params.EA;
    this.params = { ...this.params, ...params };
    if (this.params.EA !== EA) this.rebuildContact();
    const m = this.model;
    if (!m) return;
    this.rule = dtRule(m, this.params);
    this.dt = pullTimeStep(this.rule, m, this.pins);
    for (let b = 0; b < m.beamCount; b++) {
      const k = this.params.EA / m.beamRestLength[b];
      const mass = Math.min(m.nodeMass[m.beams[2 * b]], m.nodeMass[m.beams[2 * b + 1]]);
      this.damping[b] = 2 * this.params.damping * Math.sqrt(k * mass);
    }
  }

  setFoldPercent(percent: number): void {
    this.foldFraction = percent / 100;
  }

  setPins(pins: readonly Pin[]): void {
    this.given = pins.slice();
    pins = this.effectivePins(pins);
    this.setPulls(pins);
    this.pins = pins.slice();
    if (this.rule && this.model) this.dt = pullTimeStep(this.rule, this.model, this.pins);
    const fixed = pins.filter((p) => !Number.isFinite(p.stiffness ?? Infinity));
    this.fixedNode = Int32Array.from(fixed, (p) => p.node);
    this.fixedTarget = Float64Array.from(fixed.flatMap((p) => [p.x, p.y, p.z]));
    this.applyFixedPins();
  }

  override setContact(options: ContactOptions | null): void {
    super.setContact(options);
    this.setPins(this.given); // fixed pins become pulls, or back
  }

  step(n: number): void {
    const m = this.model;
    if (!m) return;
    const { x, v, f, dt, damping } = this;
    const { nodeMass: mass, beams, beamCount, nodeCount } = m;
    const contact = this.contact;
    for (let s = 0; s < n; s++) {
      this.lastEnergy = this.evaluator(m, this.params, this.foldFraction, x, f, this.state);
      if (contact) this.lastEnergy += contact.addForces(x, f);
      // Beam damping c (v_q − v_p), written out per axis (same arithmetic as a loop over the axes).
      for (let b = 0; b < beamCount; b++) {
        const c = damping[b];
        if (c === 0) continue;
        const p = 3 * beams[2 * b], q = 3 * beams[2 * b + 1];
        const dx = c * (v[q] - v[p]), dy = c * (v[q + 1] - v[p + 1]), dz = c * (v[q + 2] - v[p + 2]);
        f[p] += dx; f[p + 1] += dy; f[p + 2] += dz;
        f[q] -= dx; f[q + 1] -= dy; f[q + 2] -= dz;
      }
      this.addPullForces();
      if (contact) {
        this.contactStep(contact);
        this.steps++;
        continue;
      }
      for (let node = 0; node < nodeCount; node++) {
        const w = dt / mass[node];
        const o = 3 * node;
        v[o] += w * f[o]; v[o + 1] += w * f[o + 1]; v[o + 2] += w * f[o + 2];
        x[o] += dt * v[o]; x[o + 1] += dt * v[o + 1]; x[o + 2] += dt * v[o + 2];
      }
      this.applyFixedPins();
      this.steps++;
    }
  }

  /** The same kick, then the drift through the contact bound (with contact on there are no fixed pins: pulls). */
  private contactStep(contact: ContactTerm): void {
    const m = this.model as OrigamiModel;
    const { v, f, dt, delta } = this;
    for (let node = 0; node < m.nodeCount; node++) {
      const w = dt / m.nodeMass[node];
      const o = 3 * node;
      v[o] += w * f[o]; v[o + 1] += w * f[o + 1]; v[o + 2] += w * f[o + 2];
      delta[o] = dt * v[o]; delta[o + 1] = dt * v[o + 1]; delta[o + 2] = dt * v[o + 2];
    }
    this.advanceWithContact(contact);
  }

  reset(): void {
    const m = this.model;
    if (!m) return;
    this.contact?.invalidate();
    this.x.set(m.restPositions);
    this.v.fill(0);
    this.state.creaseAngle.set(m.creaseRestAngle);
    this.applyFixedPins();
    this.steps = 0;
  }

  /** Forces of the last step: elastic + damping + pulls (pinned nodes included, as computed). */
  get forces(): Float64Array {
    return this.f;
  }
  /** Elastic energy at the start of the last step. */
  get potentialEnergy(): number {
    return this.lastEnergy;
  }
  /** Starts from the given positions (xyz per node, internal frame) with the given velocities or zero. */
  setState(positions: Float64Array, velocities?: Float64Array): void {
    this.contact?.invalidate();
    this.x.set(positions);
    if (velocities) this.v.set(velocities);
    else this.v.fill(0);
    this.applyFixedPins();
  }

  private applyFixedPins(): void {
    for (let t = 0; t < this.fixedNode.length; t++) {
      const o = 3 * this.fixedNode[t];
      for (let d = 0; d < 3; d++) {
        this.x[o + d] = this.fixedTarget[3 * t + d];
        this.v[o + d] = 0;
      }
    }
  }
}
