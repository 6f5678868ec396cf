// The paper's explicit dynamics in float64: semi-implicit Euler (velocity, then position), dt from eqs. 7–8,
// beam damping c = 2ζ√(k m) on the relative velocity of the beam's two nodes. The reference the GPU solver
// is held to.
import { DEFAULT_PARAMS, type OrigamiModel, type Pin, type Solver, type SolverParams } from './types.ts';
import { createEvalState, evaluate, type EvalState } from './forces.ts';
import { timeStep } from './dt.ts';

export class CpuSolver implements Solver {
  readonly name = 'cpu-explicit-f64';
  private model: OrigamiModel | null = null;
  private params: SolverParams = { ...DEFAULT_PARAMS };
  private foldFraction = 0;
  private x = new Float64Array(0);
  private v = new Float64Array(0);
  private f = new Float64Array(0);
  private state: EvalState = { creaseAngle: new Float64Array(0) };
  private damping = new Float64Array(0);
  private dt = 0;
  private lastEnergy = 0;
  private pinNode = new Int32Array(0);
  private pinTarget = new Float64Array(0);
  private pinStiffness = new Float64Array(0); // Infinity = fixed
  /** Steps taken since load/reset. */
  steps = 0;

  load(model: OrigamiModel): void {
    this.model = model;
    this.x = Float64Array.from(model.restPositions);
    this.v = new Float64Array(3 * model.nodeCount);
    this.f = new Float64Array(3 * model.nodeCount);
    this.state = createEvalState(model);
    this.damping = new Float64Array(model.beamCount);
    this.setPins([]);
    this.setParams({});
    this.steps = 0;
  }

  setParams(params: Partial<SolverParams>): void {
    this.params = { ...this.params, ...params };
    const m = this.model;
    if (!m) return;
    this.dt = timeStep(m, this.params);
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
    this.pinNode = Int32Array.from(pins, (p) => p.node);
    this.pinTarget = Float64Array.from(pins.flatMap((p) => [p.x, p.y, p.z]));
    this.pinStiffness = Float64Array.from(pins, (p) => p.stiffness ?? Infinity);
    this.applyFixedPins();
  }

  step(n: number): void {
    const m = this.model;
    if (!m) return;
    const { x, v, f, dt } = this;
    const mass = m.nodeMass;
    for (let s = 0; s < n; s++) {
      this.lastEnergy = evaluate(m, this.params, this.foldFraction, x, f, this.state);
      for (let b = 0; b < m.beamCount; b++) {
        const c = this.damping[b];
        if (c === 0) continue;
        const p = 3 * m.beams[2 * b], q = 3 * m.beams[2 * b + 1];
        for (let d = 0; d < 3; d++) {
          const df = c * (v[q + d] - v[p + d]);
          f[p + d] += df;
          f[q + d] -= df;
        }
      }
      for (let t = 0; t < this.pinNode.length; t++) {
        const k = this.pinStiffness[t];
        if (!Number.isFinite(k)) continue;
        const o = 3 * this.pinNode[t];
        for (let d = 0; d < 3; d++) f[o + d] += k * (this.pinTarget[3 * t + d] - x[o + d]);
      }
      for (let node = 0; node < m.nodeCount; node++) {
        const w = dt / mass[node];
        const o = 3 * node;
        v[o] += w * f[o]; v[o + 1] += w * f[o + 1]; v[o + 2] += w * f[o + 2];
        x[o] += dt * v[o]; x[o + 1] += dt * v[o + 1]; x[o + 2] += dt * v[o + 2];
      }
      this.applyFixedPins();
      this.steps++;
    }
  }

  async readPositions(): Promise<Float64Array> {
    return Float64Array.from(this.x);
  }

  reset(): void {
    const m = this.model;
    if (!m) return;
    this.x.set(m.restPositions);
    this.v.fill(0);
    this.state.creaseAngle.set(m.creaseRestAngle);
    this.applyFixedPins();
    this.steps = 0;
  }

  dispose(): void {
    this.model = null;
  }

  // Synchronous access for node code (metrics, CLI, tests).
  get positions(): Float64Array {
    return this.x;
  }
  get velocities(): Float64Array {
    return this.v;
  }
  /** Forces of the last step: elastic + damping + pulls (pinned nodes included, as computed). */
  get forces(): Float64Array {
    return this.f;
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
  /** Starts from the given positions (xyz per node, internal frame) with the given velocities or zero. */
  setState(positions: Float64Array, velocities?: Float64Array): void {
    this.x.set(positions);
    if (velocities) this.v.set(velocities);
    else this.v.fill(0);
    this.applyFixedPins();
  }

  private applyFixedPins(): void {
    for (let t = 0; t < this.pinNode.length; t++) {
      if (Number.isFinite(this.pinStiffness[t])) continue;
      const o = 3 * this.pinNode[t];
      for (let d = 0; d < 3; d++) {
        this.x[o + d] = this.pinTarget[3 * t + d];
        this.v[o + d] = 0;
      }
    }
  }
}
