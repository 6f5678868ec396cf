// How many steps the worker takes before it posts positions and reads its messages again: as many as fit a time slice
// (~one display frame, measured in the worker), never more than the app's steps-per-frame cap. Pure: node tests drive
// it with made-up timings.

/** Worker ms per chunk: under a 60 Hz frame, so a pin posted by the main thread waits at most about one frame. */
export const SLICE_MS = 12;
/** A free-running chunk that hit the steps-per-frame cap waits for the rest of this period (one 60 Hz frame). */
export const PERIOD_MS = 1000 / 60;

export class ChunkSizer {
  /** Smoothed worker ms per step; NaN until the first chunk is timed. */
  msPerStep = NaN;

  constructor(readonly sliceMs = SLICE_MS) {}

  /** Steps for the next chunk: what fits the slice at the measured rate, 1 … cap (1 while unmeasured). */
  next(cap: number): number {
    if (!(cap >= 1)) return 0;
    const fit = Number.isFinite(this.msPerStep) && this.msPerStep > 0 ? Math.floor(this.sliceMs / this.msPerStep) : 1;
    return Math.max(1, Math.min(Math.floor(cap), fit));
  }

  /** Feeds one chunk's timing. The first sets the rate; later ones move it halfway, so one slow chunk (GC, another
   * process on the core) does not halve the next chunk. */
  record(steps: number, ms: number): void {
    if (!(steps > 0) || !(ms >= 0)) return;
    const r = Math.max(ms, 1e-3) / steps;
    this.msPerStep = Number.isFinite(this.msPerStep) ? 0.5 * (this.msPerStep + r) : r;
  }

  /** A new model: its step costs something else. */
  forget(): void {
    this.msPerStep = NaN;
  }
}

/**
 * Free-running pacing: ms to wait before the next chunk, so that the worker runs at most `cap` steps a period on
 * average, as steps-per-frame is the most the main-thread solvers run per 60 Hz frame: a chunk of `steps` owns
 * steps/cap of a period from its start. A chunk cut short by a slow step (the slice ran out first) usually owns more
 * time than it took, so the worker goes on at once and keeps its core busy; one that took its full cap in less than
 * a period waits out the rest.
 */
export function pauseBeforeNext(steps: number, cap: number, chunkStart: number, now: number, periodMs = PERIOD_MS): number {
  if (!(cap > 0) || !(steps > 0)) return 0;
  return Math.max(0, chunkStart + (periodMs * steps) / cap - now);
}
