// The settle method on the CPU (settlePolicy.ts): the paper's explicit CpuSolver while the fold percent or the
// pins move, FireSolver once they have been still for the policy's quiet frames (one step() call is one frame: the
// app's frame loop and the worker's chunks both call it once a frame period). Both solvers get every setting; the
// hand-over copies positions, unwrapped crease angles and plastic rest angles θ_p into the other one, velocity zero.
import type { OrigamiModel, Pin, Solver, SolverParams } from './types.ts';
import type { ContactOptions, ContactStats } from './contact.ts';
import type { PlasticityOptions } from './plasticity.ts';
import { CpuSolver } from './cpuSolver.ts';
import { FireSolver } from './fireSolver.ts';
import { samePins } from './samePins.ts';
import { SettlePolicy, type SettleMethod } from './settlePolicy.ts';

export class SettleSolver implements Solver {
  readonly policy: SettlePolicy;
  readonly explicit = new CpuSolver();
  readonly fire = new FireSolver();
  private pins: Pin[] = [];
  private fold = 0;

  constructor(quietFrames?: number) {
    this.policy = new SettlePolicy(quietFrames);
  }

  get method(): SettleMethod {
    return this.policy.method;
  }
  private get active(): CpuSolver | FireSolver {
    return this.policy.method === 'polish' ? this.fire : this.explicit;
  }
  get positions(): Float64Array {
    return this.active.positions;
  }
  get velocities(): Float64Array {
    return this.active.velocities;
  }
  get forces(): Float64Array {
    return this.active.forces;
  }
  get steps(): number {
    return this.explicit.steps + this.fire.steps;
  }
  get contactStats(): Readonly<ContactStats> | null {
    return this.active.contactStats;
  }

  load(model: OrigamiModel): void {
    this.explicit.load(model);
    this.fire.load(model);
    this.pins = [];
    this.policy.restart();
  }
  setParams(params: Partial<SolverParams>): void {
    this.explicit.setParams(params);
    this.fire.setParams(params);
  }
  setFoldPercent(percent: number): void {
    if (Number.isFinite(percent) && percent !== this.fold) {
      this.fold = percent;
      this.onInput();
    }
    this.explicit.setFoldPercent(percent);
    this.fire.setFoldPercent(percent);
  }
  setPins(pins: readonly Pin[]): void {
    const changed = !samePins(pins, this.pins);
    this.fire.setPins(pins); // validates first: a refused pin set changes nothing
    this.explicit.setPins(pins);
    if (!changed) return;
    this.pins = pins.map((p) => ({ ...p }));
    this.onInput();
  }
  setPlasticity(options: PlasticityOptions | null): void {
    this.explicit.setPlasticity(options);
    this.fire.setPlasticity(options);
  }
  setContact(options: ContactOptions | null): void {
    this.explicit.setContact(options);
    this.fire.setContact(options);
  }

  step(n: number): void {
    if (n <= 0) return;
    if (this.policy.frame()) {
      this.fire.setState(this.explicit.positions, this.explicit.creaseAngles);
      copyPlastic(this.explicit, this.fire);
    }
    this.active.step(this.policy.stepsThisFrame(n));
  }

  async readPositions(): Promise<Float64Array> {
    return Float64Array.from(this.active.positions);
  }
  reset(): void {
    this.explicit.reset();
    this.fire.reset();
    this.policy.restart();
  }
  setState(positions: Float64Array): void {
    this.policy.restart();
    this.explicit.setState(positions);
  }
  dispose(): void {
    this.explicit.dispose();
    this.fire.dispose();
  }

  /** Polish → explicit: the explicit solver starts where FIRE is, at rest. */
  private onInput(): void {
    if (!this.policy.input()) return;
    this.explicit.setState(this.fire.positions);
    this.explicit.creaseAngles.set(this.fire.creaseAngles);
    copyPlastic(this.fire, this.explicit);
  }
}

/** θ_p goes with the hand-over: each solver's return map moved only its own copy while it ran. */
function copyPlastic(from: CpuSolver | FireSolver, to: CpuSolver | FireSolver): void {
  const src = from.plasticAngles;
  if (src) to.plasticAngles?.set(src);
}
