// The frame-exact fold recording as numbers: how many frames, which fold percent each one shows, and when it is
// shown (timestamps for WebM, delays for GIF). Pure, so the schedule is unit-tested without a browser.

export type RecordFormat = 'gif' | 'webm';

export interface RecordSettings {
  format: RecordFormat;
  /** Frames per second of the output (1…60). */
  fps: number;
  /** Number of output frames (2…2000), one solver state each. */
  frames: number;
  /** Output size in pixels (16…4096 each; even for WebM, as VP8/VP9 want). */
  width: number;
  height: number;
  /** Fold percent of the first and last frame (−100…100), linear in between. */
  fromPercent: number;
  toPercent: number;
  /** Solver steps taken before each frame is captured (0…100 000). */
  stepsPerFrame: number;
}

export interface FramePlan {
  frames: number;
  /** Fold percent of frame i. */
  percentAt(i: number): number;
  /** Start of frame i and the length of one frame, seconds. */
  timestampAt(i: number): number;
  frameDuration: number;
  /** GIF frame delay, ms: 1000 / fps rounded to the 10 ms a GIF can store. */
  gifDelayMs: number;
}

/** Frames for a length in seconds at `fps`: at least 2 (a first and a last state). */
export function framesForSeconds(seconds: number, fps: number): number {
  if (!Number.isFinite(seconds) || seconds <= 0) throw new Error(`record: length must be a positive number of seconds, got ${String(seconds)}`);
  checkRange('fps', fps, 1, 60, false);
  return Math.max(2, Math.round(seconds * fps));
}

function checkRange(name: string, v: number, lo: number, hi: number, integer: boolean): void {
  if (typeof v !== 'number' || !Number.isFinite(v) || (integer && !Number.isInteger(v)) || v < lo || v > hi) {
    throw new Error(`record: ${name} must be ${integer ? 'an integer' : 'a number'} in ${lo}…${hi}, got ${String(v)}`);
  }
}

/** Throws an Error naming the first bad setting. */
export function checkRecordSettings(s: RecordSettings): void {
  if (s.format !== 'gif' && s.format !== 'webm') throw new Error(`record: format must be 'gif' or 'webm', got ${String(s.format)}`);
  checkRange('fps', s.fps, 1, 60, false);
  checkRange('frames', s.frames, 2, 2000, true);
  checkRange('width', s.width, 16, 4096, true);
  checkRange('height', s.height, 16, 4096, true);
  if (s.format === 'webm' && (s.width % 2 !== 0 || s.height % 2 !== 0)) {
    throw new Error(`record: a WebM needs an even width and height, got ${s.width}×${s.height}`);
  }
  checkRange('fold percent from', s.fromPercent, -100, 100, false);
  checkRange('fold percent to', s.toPercent, -100, 100, false);
  checkRange('steps per frame', s.stepsPerFrame, 0, 100_000, true);
}

export function framePlan(s: RecordSettings): FramePlan {
  checkRecordSettings(s);
  const { frames, fps, fromPercent: a, toPercent: b } = s;
  const frameDuration = 1 / fps;
  return {
    frames,
    // Exact at both ends: frame 0 is `from`, frame N−1 is `to`.
    percentAt: (i) => (i === frames - 1 ? b : a + ((b - a) * i) / (frames - 1)),
    timestampAt: (i) => i * frameDuration,
    frameDuration,
    gifDelayMs: Math.max(10, Math.round(100 / fps) * 10),
  };
}
