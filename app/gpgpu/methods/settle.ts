// The settle method on the GPU (app/model/settlePolicy.ts): the policy switching the host between the explicit
// method and FIRE, one object composing the two. While the fold percent or the pins move it runs the explicit
// table; once they have been still for the policy's quiet frames, FIRE's from the current positions. Both share the
// host's state, so the hand-over is one velocity-zeroing copy pass on the GPU, no readback. In the polish no node
// moves more than SETTLE_MOVE_CAP of the sheet diagonal a frame (fireUpdate's uMaxMove, per step).
import type { Texture } from 'three';
import type { Pin } from '../../model/types.ts';
import { SETTLE_MOVE_CAP, SettlePolicy, type SettleMethod as SettlePhase } from '../../model/settlePolicy.ts';
import { sheetDiagonal } from '../../model/metrics.ts';
import type { GpuSolver, Loaded } from '../GpuSolver.ts';
import { ExplicitMethod } from './explicit.ts';
import { FireMethod } from './fire.ts';
import type { GpuChange, GpuMethod, HostPass } from './method.ts';

export class SettleMethod implements GpuMethod {
  readonly id = 'settle';
  /** The crease pass is FIRE's precise one in both phases (one geometry for the whole run). */
  readonly preciseGeometry = true;
  readonly policy: SettlePolicy;
  readonly explicit = new ExplicitMethod();
  readonly fire = new FireMethod();
  readonly resources: readonly string[];
  private inputFold = 0;
  private diag = 1;

  constructor(options: { quietFrames?: number } = {}) {
    this.policy = new SettlePolicy(options.quietFrames);
    this.resources = this.fire.resources;
  }

  /** Which phase runs: 'explicit' while the input moves, 'polish' (FIRE) once it is still. */
  get phase(): SettlePhase {
    return this.policy.method;
  }
  get passes(): readonly HostPass[] {
    return this.policy.method === 'polish' ? this.fire.passes : this.explicit.passes;
  }
  /** Explicit: no rest checks (the metric's force texture is FIRE's, stale then); the polish is what comes to rest. */
  get restChecks(): boolean {
    return this.policy.method === 'polish';
  }

  source(name: string): Texture | number | null {
    return this.fire.source(name);
  }
  load(h: GpuSolver, l: Loaded): void {
    this.fire.load(h, l);
    this.diag = sheetDiagonal(l.model.restPositions) || 1;
    this.policy.restart();
  }
  unload(): void {
    this.fire.unload();
  }

  acceptFold(h: GpuSolver, percent: number): boolean {
    if (Number.isFinite(percent) && percent !== this.inputFold) {
      this.inputFold = percent;
      this.onInput(h);
    }
    return this.fire.acceptFold(h, percent);
  }
  acceptPins(h: GpuSolver, pins: readonly Pin[]): boolean {
    return this.fire.acceptPins(h, pins);
  }
  changed(h: GpuSolver, what: GpuChange, pins?: readonly Pin[]): void {
    this.fire.changed(h, what, pins);
    if (what === 'pins') this.onInput(h); // after the host validated them: a refused pin set is no input
    if (what === 'reset' || what === 'state') this.policy.restart();
  }
  timeStep(): number {
    return this.fire.timeStep();
  }
  restForceTexture(): Texture | null {
    return this.fire.restForceTexture();
  }

  frame(h: GpuSolver, n: number): number {
    const relax = this.fire.relaxation;
    if (n > 0 && h.loaded && this.policy.frame()) {
      // Hand-over to the polish: FIRE starts afresh (v = 0, dt_start, α_start) from the explicit positions.
      h.zeroVelocity();
      relax.markRestart();
    }
    if (this.policy.method === 'polish') {
      const steps = this.policy.stepsThisFrame(n);
      relax.maxMove = (SETTLE_MOVE_CAP * this.diag) / Math.max(1, steps);
      return steps;
    }
    relax.maxMove = 1e30;
    return n;
  }

  private onInput(h: GpuSolver): void {
    if (this.policy.input() && h.loaded) h.zeroVelocity();
  }

  dispose(): void {
    this.explicit.dispose();
    this.fire.dispose();
  }
}
