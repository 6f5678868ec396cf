// Progress of a long bench run on stderr: done/total, elapsed and an ETA, one line per finished unit (rewritten in
// place on a terminal). The arithmetic is pure (etaMs, weightedEtaMs, progressLine) and unit-tested; Progress prints.
import { loadavg } from 'node:os';

/**
 * Time left, ms, assuming the units still to do take as long on average as those done: elapsed · (total − done) / done.
 * Null before the first unit (nothing to go by). Throws on counts that cannot be a progress.
 */
export function etaMs(done: number, total: number, elapsedMs: number): number | null {
  if (!Number.isInteger(done) || !Number.isInteger(total) || done < 0 || total < 0 || done > total) {
    throw new Error(`progress: done ${done} of total ${total} is not a count within the total`);
  }
  if (!(elapsedMs >= 0)) throw new Error(`progress: elapsed time must be ≥ 0 ms, got ${elapsedMs}`);
  if (done === 0) return null;
  return (elapsedMs * (total - done)) / done;
}

/**
 * Time left, ms, when the units have estimated costs (`weights`, in run order, the first `done` finished): the
 * elapsed time scaled by the estimated work left over the estimated work done. The estimates' unit cancels, so only
 * their ratios matter (a CPU row against a GPU row). Null before the first unit.
 */
export function weightedEtaMs(weights: readonly number[], done: number, elapsedMs: number): number | null {
  if (weights.some((w) => !(w > 0) || !Number.isFinite(w))) throw new Error('progress: every unit weight must be a finite number > 0');
  etaMs(done, weights.length, elapsedMs); // the same checks on the count and the time
  if (done === 0) return null;
  let doneW = 0, totalW = 0;
  for (let i = 0; i < weights.length; i++) {
    totalW += weights[i];
    if (i < done) doneW += weights[i];
  }
  return (elapsedMs * (totalW - doneW)) / doneW;
}

/** "1h02m", "3m05s", "42s" (rounded to the second). */
export function formatDuration(ms: number): string {
  const s = Math.round(ms / 1000);
  if (s < 60) return `${s}s`;
  const m = Math.floor(s / 60);
  if (m < 60) return `${m}m${String(s % 60).padStart(2, '0')}s`;
  return `${Math.floor(m / 60)}h${String(m % 60).padStart(2, '0')}m`;
}

/** "[3/20] 15 %, 1m02s elapsed, ETA 5m51s: what" (the ETA from etaMs unless given; null: "?"). */
export function progressLine(done: number, total: number, elapsedMs: number, what: string, eta = etaMs(done, total, elapsedMs)): string {
  const pct = total > 0 ? Math.round((100 * done) / total) : 100;
  return `[${done}/${total}] ${pct} %, ${formatDuration(elapsedMs)} elapsed, ETA ${eta === null ? '?' : formatDuration(eta)}: ${what}`;
}

/** The 1-minute load average now, to 2 decimals: recorded beside every result row (a loaded machine skews wall times). */
export function load1(): number {
  return Math.round(loadavg()[0] * 100) / 100;
}

export class Progress {
  private done = 0;
  private readonly t0 = performance.now();
  private readonly weights: readonly number[];
  /** `plan`: how many units, or each unit's estimated cost in run order (the ETA is then weighted by them). */
  constructor(
    plan: number | readonly number[],
    private readonly out: { write(s: string): unknown; isTTY?: boolean } = process.stderr,
  ) {
    this.weights = typeof plan === 'number' ? new Array<number>(plan).fill(1) : plan;
  }

  /** `units` units (one by default) finished. */
  tick(what: string, units = 1): void {
    const total = this.weights.length;
    this.done = Math.min(this.done + units, total);
    const elapsed = performance.now() - this.t0;
    const eta = total === 0 ? null : weightedEtaMs(this.weights, this.done, elapsed);
    const line = `${progressLine(this.done, total, elapsed, what, eta)} (load ${load1()})`;
    // On a terminal one line rewritten in place; in a log, one line per unit.
    this.out.write(this.out.isTTY ? `\r\x1b[K${line}${this.done === total ? '\n' : ''}` : `${line}\n`);
  }
}
