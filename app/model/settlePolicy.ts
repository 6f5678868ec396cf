// The "settle" policy (docs/decisions/settle-policy.md): explicit dynamics while the input moves (fold percent,
// pins and pulls: a mouse drag, an XR grab), then, once the input has been still for `quietFrames` frames, FIRE from
// the current positions with zero velocity (the polish, which reaches rest tens of times sooner); the next input
// switches back to explicit. Pure state machine: the settle solvers (settleSolver.ts, app/gpgpu/methods/settle.ts) drive it.

export type SettleMethod = 'explicit' | 'polish';

/** Still frames before the polish: 0.1 s at 60 Hz, longer than the gap between a slider's or a drag's events. */
export const DEFAULT_QUIET_FRAMES = 6;

/**
 * The polish's first frames take 1/2^RAMP_IN_DOUBLINGS of the frame's steps, doubling each frame up to all of them.
 * A FIRE step moves the sheet ~16× as far as an explicit one near the folded state (bench/settle.ts), so a full
 * first frame jumped 5× as far as the explicit frame before it (crane, 50 steps a frame); ramped it moves no farther.
 */
export const RAMP_IN_DOUBLINGS = 4;

/**
 * The polish moves no node more than this fraction of the sheet diagonal in one frame (settleSolver.ts,
 * the GPU settle method's uMaxMove). 1e-2: ~6 px a frame on a sheet whose diagonal spans 640 px, ~10 arcmin at 60 cm,
 * inside the short-range apparent-motion limit (~15 arcmin), so the eye sees motion, not a jump; and about the
 * explicit animation's own speed just before the switch (crane: 7.6e-3, docs/BENCHMARKS.md §Settle).
 */
export const SETTLE_MOVE_CAP = 1e-2;

export class SettlePolicy {
  private current: SettleMethod = 'explicit';
  private quiet = 0;
  private polishFrames = 0;
  /** Method changes since construction (both directions), for stats and tests. */
  switches = 0;

  constructor(readonly quietFrames = DEFAULT_QUIET_FRAMES, readonly rampDoublings = RAMP_IN_DOUBLINGS) {
    if (!(Number.isInteger(quietFrames) && quietFrames >= 0)) {
      throw new Error(`SettlePolicy: quietFrames must be an integer ≥ 0, got ${String(quietFrames)}`);
    }
    if (!(Number.isInteger(rampDoublings) && rampDoublings >= 0)) {
      throw new Error(`SettlePolicy: rampDoublings must be an integer ≥ 0, got ${String(rampDoublings)}`);
    }
  }

  get method(): SettleMethod {
    return this.current;
  }

  /** The input changed: explicit from the next step on. Returns whether the method switched (polish → explicit). */
  input(): boolean {
    this.quiet = -1; // the frame that takes this input is not a still one
    if (this.current === 'explicit') return false;
    this.current = 'explicit';
    this.switches++;
    return true;
  }

  /**
   * A frame's steps are about to run with no input since the last one. Returns whether the method switched
   * (explicit → polish): the host hands its state over before stepping.
   */
  frame(): boolean {
    if (this.current === 'polish') return false;
    if (this.quiet < this.quietFrames) {
      this.quiet++;
      return false;
    }
    this.current = 'polish';
    this.polishFrames = 0;
    this.switches++;
    return true;
  }

  /** Steps to take this frame of the `n` asked for: all while explicit, the ramp-in's share in the polish. */
  stepsThisFrame(n: number): number {
    if (this.current === 'explicit' || this.polishFrames >= this.rampDoublings) return n;
    const share = Math.max(1, Math.ceil(n / 2 ** (this.rampDoublings - this.polishFrames)));
    this.polishFrames++;
    return Math.min(n, share);
  }

  /** A load or reset: the sheet starts over in explicit (its first fold animates as a slider move does). */
  restart(): void {
    this.current = 'explicit';
    this.quiet = 0;
  }
}
