// Frame-time measurement and the automatic steps-per-frame controller, as pure functions (ViewSettings calls them
// per frame; unit tests drive them with made-up frame times). No three.js, React or DOM.
import { BACKENDS, solverEntry, type SolverId } from './solvers.ts';

/** Back off above this frame interval (ms), grow below the lower one; 60 Hz frames are ~16.7 ms. */
export const AUTO_SLOW_MS = 21;
export const AUTO_FAST_MS = 18;
export const AUTO_MIN = 5;
export const AUTO_MAX = 5000;
/** The controller acts once every this many measured frames (the average needs a few frames to follow a change). */
export const AUTO_EVERY = 10;
/** Weight of the newest frame in the frame-time average: ~20 frames, steady enough to read, quick to follow. */
export const FRAME_EMA_WEIGHT = 0.05;

/**
 * Whether a frame-time controller (auto steps here, the XR frame budget in app/xr/stepBudget.ts) may size this
 * solver's steps per frame (its backend's rule, app/engine/solvers.ts BACKENDS). Not a worker solver's: the worker steps on its own core
 * and its steps-per-frame is a cap per 60 Hz period (app/worker/README.md), so the frame time does not depend on it;
 * on a slow-drawing machine the controllers would only lower the cap, slowing the fold for nothing.
 */
export function stepsFollowFrameTime(solver: SolverId): boolean {
  return BACKENDS[solverEntry(solver).backend].stepsFollowFrameTime;
}

/**
 * One controller decision from the averaged frame time: ×0.85 (at least AUTO_MIN) when frames are slower than
 * AUTO_SLOW_MS, ×1.05 rounded up (at most AUTO_MAX) when faster than AUTO_FAST_MS, else unchanged (the dead band
 * between the two keeps it from oscillating). A non-positive average (nothing measured yet) changes nothing.
 */
export function nextAutoSteps(steps: number, frameMs: number): number {
  if (!(frameMs > 0)) return steps;
  if (frameMs > AUTO_SLOW_MS && steps > AUTO_MIN) return Math.max(AUTO_MIN, steps * 0.85);
  if (frameMs < AUTO_FAST_MS && steps < AUTO_MAX) return Math.min(AUTO_MAX, Math.ceil(steps * 1.05));
  return steps;
}

/**
 * The frame-time average and the controller's frame counter. With frameloop 'demand' the loop stops while the
 * solver sleeps (or is paused) and R3F's clock delta of the next frame spans the whole idle time, which is no
 * frame time at all. Rule: a frame's delta is measured only when the frame before it asked for it (the loop ran
 * continuously: the solver was stepping and awake at the end of that frame); the first frame after an idle loop,
 * and frames drawn on demand while asleep or paused (orbit, resize), are skipped: they move neither the average
 * nor the controller's count.
 */
export class FrameClock {
  /** Exponential moving average of measured frame intervals, ms (0 until the first measured frame). */
  frameMs = 0;
  private continuous = false;
  private counted = 0;

  /**
   * One rendered frame: `deltaS` is R3F's clock delta (seconds), `looping` whether this frame asks for the next
   * one (the solver steps on). Returns true when the controller should act now (every AUTO_EVERY measured frames).
   */
  frame(deltaS: number, looping: boolean): boolean {
    const measured = this.continuous && deltaS > 0 && Number.isFinite(deltaS);
    this.continuous = looping;
    if (!measured) return false;
    const ms = deltaS * 1000;
    this.frameMs = this.frameMs === 0 ? ms : this.frameMs + FRAME_EMA_WEIGHT * (ms - this.frameMs);
    return ++this.counted % AUTO_EVERY === 0;
  }
}
