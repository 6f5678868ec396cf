// How many solver steps fit in an XR frame, found by measuring: the frame interval is averaged over a short
// window and compared with the session's frame budget (1 / display rate). Under budget → grow by a factor;
// clearly over → shrink; in between → hold. The hysteresis band keeps it from flapping at the vsync edge,
// where a frame that fits and one that just fits look the same. Pure: node tests feed it frame times.
export interface StepBudgetOptions {
  initial: number;
  min: number;
  max: number;
  /** Frames averaged per decision. */
  window: number;
  /** Grow while the mean interval ≤ budget·growBelow; shrink once it is > budget·shrinkAbove. */
  growBelow: number;
  shrinkAbove: number;
  growFactor: number;
  shrinkFactor: number;
}

export const DEFAULT_STEP_BUDGET: Readonly<StepBudgetOptions> = Object.freeze({
  initial: 50,
  min: 5,
  max: 5000,
  window: 8,
  growBelow: 1.08,
  shrinkAbove: 1.3,
  growFactor: 1.25,
  shrinkFactor: 0.7,
});

export class StepBudget {
  readonly options: StepBudgetOptions;
  steps: number;
  private sum = 0;
  private count = 0;
  /** The last follow() was for a solver the budget leaves alone. */
  private held = false;
  /** Mean frame interval (ms) of the last full window; NaN before one. */
  lastMeanMs = NaN;

  constructor(options: Partial<StepBudgetOptions> = {}) {
    this.options = { ...DEFAULT_STEP_BUDGET, ...options };
    this.steps = this.clamp(this.options.initial);
  }

  /** Feeds one frame interval; returns the steps to run from now on. Non-finite or ≤ 0 intervals are ignored. */
  update(frameMs: number, budgetMs: number): number {
    if (!(frameMs > 0) || !Number.isFinite(frameMs) || !(budgetMs > 0)) return this.steps;
    // One frame far beyond the budget (a GC pause, a load) would swamp the mean: cap its weight.
    this.sum += Math.min(frameMs, budgetMs * 4);
    this.count++;
    if (this.count < this.options.window) return this.steps;
    const mean = this.sum / this.count;
    this.lastMeanMs = mean;
    this.sum = 0;
    this.count = 0;
    const o = this.options;
    if (mean <= budgetMs * o.growBelow) this.steps = this.clamp(Math.max(this.steps + 1, this.steps * o.growFactor));
    else if (mean > budgetMs * o.shrinkAbove) this.steps = this.clamp(Math.min(this.steps - 1, this.steps * o.shrinkFactor));
    return this.steps;
  }

  /**
   * One XR frame, with the running solver's say: `active` false (a solver whose steps cost no frame time, the
   * worker's: app/engine/autoSteps.ts stepsFollowFrameTime) leaves its `current` steps alone and measures nothing;
   * once active again the controller restarts from `current` (what the newly chosen solver has), not from its old
   * value. Returns the steps to run from now on.
   */
  follow(frameMs: number, budgetMs: number, current: number, active: boolean): number {
    if (!active) {
      this.held = true;
      return current;
    }
    if (this.held) this.reset(current);
    return this.update(frameMs, budgetMs);
  }

  reset(initial = this.options.initial): void {
    this.held = false;
    this.steps = this.clamp(initial);
    this.sum = 0;
    this.count = 0;
    this.lastMeanMs = NaN;
  }

  private clamp(n: number): number {
    return Math.max(this.options.min, Math.min(this.options.max, Math.round(n)));
  }
}
