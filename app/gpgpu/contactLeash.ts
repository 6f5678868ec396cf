// The GPU contact list's adaptive leash (GpuContact.ts), pure arithmetic, no GL. The pairs of a list are stored in
// order of their distance at the build (DISTANCE_BINS bins), and every node is kept within a radius L of the build:
// then a pair farther than t + 2 L + SPARE at the build stays beyond t, and only the prefix of pairs nearer than
// that is drawn. L starts at LEASH_MIN and grows each step at a rate set from the sheet's measured speed (never
// shrinks within a list), so a still sheet draws a thin shell and a fast one is slowed by the leash, not let
// through, until the next check raises the rate. docs/decisions/gpu-contact-list.md §Adaptive leash.

/** The smallest leash, in skins: a list starts with it. */
export const LEASH_MIN = 0.05;
/** Distance spare, in skins, for float32 rounding of the leash and the distances (as the cull's). */
export const SPARE = 0.05;
/** Bins of build distance over [t, t + reach]; pairs nearer than t go in the first. */
export const DISTANCE_BINS = 64;
/** The leash grows at this many times the fastest node's measured speed. */
export const GROWTH = 2;
/** A check that finds some node this close to its leash (share of L) counts the sheet as held by it. */
const HELD_AT = 0.8;

/** A list's pairs ordered by build distance into bins, and how many of them a leash radius needs drawn. */
export class DistanceOrder {
  /** binEnd[b]: pairs in bins 0..b (the order's prefix lengths). */
  readonly binEnd = new Int32Array(DISTANCE_BINS);
  private t = 0;
  private width = 1;
  private n = 0;

  /**
   * Orders n pairs by their distance `dist[k]` at the build, all below t + reach: `slot[k]` gets pair k's place.
   * A counting sort: O(n), no allocation.
   */
  order(dist: Float64Array, n: number, t: number, reach: number, slot: Int32Array): void {
    this.t = t;
    this.width = reach / DISTANCE_BINS;
    this.n = n;
    const end = this.binEnd;
    end.fill(0);
    for (let k = 0; k < n; k++) end[this.bin(dist[k])]++;
    for (let b = 1; b < DISTANCE_BINS; b++) end[b] += end[b - 1];
    // Places from the back of each bin: end[b] ends as the bin's start, then is restored.
    for (let k = n - 1; k >= 0; k--) slot[k] = --end[this.bin(dist[k])];
    for (let b = 0; b < DISTANCE_BINS - 1; b++) end[b] = end[b + 1];
    end[DISTANCE_BINS - 1] = n;
  }

  /** Pairs to draw (a prefix of the order) so that every pair nearer than `within` at the build is drawn. */
  drawnFor(within: number): number {
    if (this.n === 0) return 0;
    return this.binEnd[this.bin(within)];
  }

  private bin(d: number): number {
    const b = Math.floor((d - this.t) / this.width);
    return b <= 0 ? 0 : b >= DISTANCE_BINS ? DISTANCE_BINS - 1 : b;
  }
}

/** One list's leash radius: starts small, grows per step at `rate`, at most `max`. */
export class AdaptiveLeash {
  radius: number;
  constructor(
    private readonly min: number,
    readonly max: number,
  ) {
    this.radius = min;
  }
  /** A new list: the radius its snapshot was held to (or the minimum for a list built where the CPU knows). */
  start(radius = this.min): void {
    this.radius = Math.min(this.max, Math.max(this.min, radius));
  }
  /** One step's growth. */
  grow(rate: number): void {
    this.radius = Math.min(this.max, this.radius + rate);
  }
}

/**
 * The growth rate (length per step) from a list check: the fastest node had moved `moved` from the build in
 * `steps` steps, with the leash then at `radius`. GROWTH times its mean speed; a node held near the leash means the
 * sheet may be faster than measured, so the rate is at least the radius per `checkInterval` (it doubles, or more,
 * every check while the leash holds the sheet).
 */
export function growthRate(moved: number, steps: number, radius: number, checkInterval: number): number {
  const rate = (GROWTH * moved) / Math.max(1, steps);
  return moved >= HELD_AT * radius ? Math.max(rate, radius / checkInterval) : rate;
}
