// Progress of a long bench run on stderr: done/total, elapsed and an ETA, one line per finished unit (rewritten in
// place on a terminal). The arithmetic is pure (etaMs, progressLine) and unit-tested; Progress only prints.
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

/** "1h02m", "3m05s", "42s" (rounded to the second). */
export function formatDuration(ms: number): string {
  const s = Math.round(ms / 1000);
  if (s < 60) return `${s}s`;
  const m = Math.floor(s / 60);
  if (m < 60) return `${m}m${String(s % 60).padStart(2, '0')}s`;
  return `${Math.floor(m / 60)}h${String(m % 60).padStart(2, '0')}m`;
}

/** "[3/20] 15 %, 1m02s elapsed, ETA 5m51s: what" */
export function progressLine(done: number, total: number, elapsedMs: number, what: string): string {
  const eta = etaMs(done, total, elapsedMs);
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
  constructor(
    private total: number,
    private readonly out: { write(s: string): unknown; isTTY?: boolean } = process.stderr,
  ) {}

  /** `units` units (one by default) finished. */
  tick(what: string, units = 1): void {
    this.done = Math.min(this.done + units, this.total);
    const line = `${progressLine(this.done, this.total, performance.now() - this.t0, what)} (load ${load1()})`;
    // On a terminal one line rewritten in place; in a log, one line per unit.
    this.out.write(this.out.isTTY ? `\r\x1b[K${line}${this.done === this.total ? '\n' : ''}` : `${line}\n`);
  }
}
