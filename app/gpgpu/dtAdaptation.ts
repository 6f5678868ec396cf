// The health monitor's time-step scale as a small pure state machine (no GPU), so the rule can be unit-tested:
// halve on a bad check, double back toward 1 after a run of clean ones, give up (halt) on a bad check at the floor.
// Hysteresis: a scale that failed is a ceiling; climbing back to it needs a clean run that doubles with each
// failure there, and after MAX_STRIKES such failures the scale stays below it. Every recovery either lowers the
// ceiling (10 levels above the floor) or adds a strike, so without unlock()/clear() there are at most
// 10 + MAX_STRIKES recoveries before the floor halts: no recovery loop oscillates forever (docs/decisions/).

export const DT_SCALE_FLOOR = 1 / 1024;
/** Clean checks in a row before the scale doubles (at the default 64 steps a check: 256 steps). */
export const RESTORE_AFTER = 4;
/** Failures at a known-bad scale after which the scale no longer climbs back to it (until unlock/clear). */
export const MAX_STRIKES = 4;

export type BadVerdict = 'recover' | 'halt';

export class DtAdaptation {
  /** Multiplies the paper's dt; in [DT_SCALE_FLOOR, 1], always a power of two. */
  scale = 1;
  /** Clean checks in a row since the last change of scale (or the last bad check). */
  cleanRun = 0;
  /** The smallest scale that failed since the last unlock (Infinity: none). */
  ceiling = Infinity;
  /** Failures at or above the ceiling, i.e. after climbing back to a scale that had failed. */
  strikes = 0;

  constructor(
    private readonly restoreAfter = RESTORE_AFTER,
    private readonly maxStrikes = MAX_STRIKES,
  ) {}

  /** Clean checks needed before the next doubling; Infinity when the scale is at 1 or may not climb. */
  get needed(): number {
    if (this.scale >= 1) return Infinity;
    if (2 * this.scale < this.ceiling) return this.restoreAfter;
    return this.strikes >= this.maxStrikes ? Infinity : this.restoreAfter * 2 ** this.strikes;
  }

  /** A clean check; true when the scale just doubled. */
  clean(): boolean {
    this.cleanRun++;
    if (this.cleanRun < this.needed) return false;
    this.scale = Math.min(1, 2 * this.scale);
    this.cleanRun = 0;
    return true;
  }

  /** A bad check: 'recover' (scale halved; restore the last good state) or 'halt' (already at the floor). */
  bad(): BadVerdict {
    this.cleanRun = 0;
    if (this.scale <= DT_SCALE_FLOOR) {
      // The caller resets to rest and pauses: what failed before says nothing about what the user does next.
      this.unlock();
      return 'halt';
    }
    if (this.scale >= this.ceiling) this.strikes++;
    this.ceiling = Math.min(this.ceiling, this.scale);
    // Below the known-bad scale, even when this failure was above it: then scale < ceiling after every failure.
    this.scale = Math.max(DT_SCALE_FLOOR, this.ceiling / 2);
    return 'recover';
  }

  /** Forgets the failure history (a pull added/removed/re-stiffened: the cause may be gone); keeps the scale. */
  unlock(): void {
    this.ceiling = Infinity;
    this.strikes = 0;
    this.cleanRun = 0;
  }

  /** A fresh start (new parameters). */
  clear(): void {
    this.unlock();
    this.scale = 1;
  }
}
