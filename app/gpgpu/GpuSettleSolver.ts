// The settle method on the GPU (app/model/settlePolicy.ts): GpuFireSolver's resources with a method switch. While
// the fold percent or the pins move it takes the paper's explicit step (crease pass + node pass, GpuSolver); once
// they have been still for the policy's quiet frames it takes FIRE steps from the current positions. Both schemes
// share one state texture, so the hand-over is one velocity-zeroing copy pass on the GPU, no readback. In the polish
// no node moves more than SETTLE_MOVE_CAP of the sheet diagonal a frame (fireUpdate's uMaxMove, per step).
import type { Pin } from '../model/types.ts';
import { samePins } from '../model/samePins.ts';
import { SETTLE_MOVE_CAP, SettlePolicy, type SettleMethod } from '../model/settlePolicy.ts';
import { sheetDiagonal } from '../model/metrics.ts';
import { GpuFireSolver } from './GpuFireSolver.ts';
import type { GpuSolverOptions, Loaded } from './GpuSolver.ts';

export class GpuSettleSolver extends GpuFireSolver {
  readonly policy: SettlePolicy;
  private inputPins: Pin[] = [];
  private inputFold = 0;
  private diag = 1;

  constructor(renderer: ConstructorParameters<typeof GpuFireSolver>[0], options: GpuSolverOptions & { quietFrames?: number } = {}) {
    super(renderer, options);
    this.policy = new SettlePolicy(options.quietFrames);
  }

  get method(): SettleMethod {
    return this.policy.method;
  }

  override load(model: Parameters<GpuFireSolver['load']>[0]): void {
    super.load(model);
    this.diag = sheetDiagonal(model.restPositions) || 1;
    this.inputPins = [];
    this.policy.restart();
  }

  override reset(): void {
    super.reset();
    this.policy.restart();
  }

  override setState(positions: Float64Array): void {
    super.setState(positions);
    this.policy.restart();
  }

  override setFoldPercent(percent: number): void {
    if (Number.isFinite(percent) && percent !== this.inputFold) {
      this.inputFold = percent;
      this.onInput();
    }
    super.setFoldPercent(percent);
  }

  override setPins(pins: readonly Pin[]): void {
    if (!samePins(pins, this.inputPins)) {
      super.setPins(pins); // validates first: a refused pin set is no input
      this.inputPins = pins.map((p) => ({ ...p }));
      this.onInput();
      return;
    }
    super.setPins(pins);
  }

  override step(n: number): void {
    if (n > 0 && this.loaded && this.policy.frame()) {
      // Hand-over to the polish: FIRE starts afresh (v = 0, dt_start, α_start) from the explicit positions.
      this.zeroVelocity();
      this.markRestart();
    }
    if (this.policy.method === 'polish') {
      const steps = this.policy.stepsThisFrame(n);
      this.maxMove = (SETTLE_MOVE_CAP * this.diag) / Math.max(1, steps);
      super.step(steps);
      return;
    }
    this.maxMove = 1e30;
    // Explicit: no rest checks (the metric's force texture is FIRE's, stale here); the polish is what comes to rest.
    const listener = this.restListener;
    this.restListener = null;
    try {
      super.step(n);
    } finally {
      this.restListener = listener;
    }
  }

  protected override runStep(l: Loaded): void {
    if (this.policy.method === 'polish') {
      super.runStep(l);
      return;
    }
    this.runCreasePass(l);
    this.runNodePass(l);
  }

  private onInput(): void {
    if (this.policy.input() && this.loaded) this.zeroVelocity();
  }
}
