// The GPU settle's float64 finish as pure rules (settle.ts runs them; no three.js): when a polish asks for it, which
// result is still wanted, and the path from the shown state to the result under the per-frame move cap. Stages, in
// order: 'fire' (FIRE polishing) → 'reading' (one async read of positions) → 'solving' (the worker; from RUN_ON_NODES
// FIRE runs on meanwhile, then 'rereading': a second read, the blend's start) → 'blending'
// (uploads toward the result) → 'holding' (forces only, the state kept, until the rest rule agrees) → 'done'. Any
// input ends the finish ('off' until the next polish) and a result that lands after it is dropped.
import type { FinishInput, FinishOutcome } from '../../model/staticFinish.ts';
import type { OrigamiModel } from '../../model/types.ts';
import { FINISH_MIN_NODES } from '../../model/settleSolver.ts';

/** Where the float64 solve runs (app/worker/finishClient.ts: a worker). */
export interface Finisher {
  /** The model later solves are for (sent once per load). */
  load(model: OrigamiModel): void;
  solve(input: FinishInput): Promise<FinishOutcome>;
  dispose(): void;
}

export type FinishStage = 'off' | 'fire' | 'reading' | 'solving' | 'rereading' | 'blending' | 'holding' | 'done' | 'refused' | 'failed';

/**
 * A polish rest sample whose max |F| is within this factor of the rest threshold starts the finish: near enough that
 * Newton keeps to FIRE's branch (3–6 iterations, the result 1e-3–5e-2 of the diagonal away, blended under the cap),
 * early enough not to wait for FIRE's tail, whose samples land only every few frames (docs/decisions/gpu-settle-finish.md).
 */
export const FINISH_TRIGGER = 100;
/**
 * From this many nodes the solve is L-BFGS (FINISH_MIN_NODES) and takes seconds (box pleat, 2,704 nodes: 11–14 s in
 * the worker on the shared CPU): FIRE runs on while it is out, and the blend starts from a second read of positions
 * ('rereading') instead of the first. Below it the solve is a Newton of tens to hundreds of ms and the state stays
 * as shown from the read on (one read).
 */
export const RUN_ON_NODES = FINISH_MIN_NODES;
/** Steps a frame while holding: one rest check's worth (GpuSolver's restInterval default). */
export const HOLD_STEPS_PER_FRAME = 32;
/** Held steps without the rest rule agreeing before FIRE resumes (float32 forces above the threshold there). */
export const HOLD_MAX_STEPS = 512;

export interface FinishReport {
  stage: FinishStage;
  /** Finishes started (one read of positions each). */
  started: number;
  /** Results written back into the GPU state. */
  applied: number;
  /** Results (or reads) that landed after an input had cancelled them. */
  dropped: number;
  /** Results the branch / energy / residual check refused (FIRE went on). */
  refused: number;
  /** Holds that ended without the rest rule agreeing (FIRE went on). */
  unheld: number;
  /** The last result: its move from the read state over the diagonal, frames to reach it, largest frame move. */
  move: number;
  blendFrames: number;
  maxFrameMove: number;
  /** The last solve (accepted or refused): method, iterations, worker ms; ms from the read to the last write-back. */
  method: string;
  iterations: number;
  solveMs: number;
  handOverMs: number;
  residual: number;
  /** The last solve's relative residual at its start (the read state). */
  residualBefore: number;
  error: string | null;
  /**
   * The last polish's finish as it ran: each stage entered, with the page clock (performance.now(), ms) and the host's
   * steps run so far, and each polish rest sample after the polish's start; at most TIMELINE_MAX entries, their
   * objects reused from polish to polish (no allocation once the first polish has filled them).
   */
  timeline: FinishEvent[];
}

export interface FinishEvent {
  stage: FinishStage | 'polish' | 'rest';
  at: number;
  steps: number;
  /** The rest sample's max |F| over the float32 rest threshold (the trigger and 'rest' entries), else NaN. */
  residual: number;
}
/** Entries a timeline keeps: a polish's finish is ~8 stage changes, and its rest samples until the cap. */
export const TIMELINE_MAX = 96;

export function emptyFinishReport(): FinishReport {
  return {
    stage: 'off', started: 0, applied: 0, dropped: 0, refused: 0, unheld: 0, move: NaN, blendFrames: 0, maxFrameMove: NaN,
    method: '', iterations: 0, solveMs: NaN, handOverMs: NaN, residual: NaN, residualBefore: NaN, error: null, timeline: [],
  };
}

/**
 * Whether a polish rest sample (max |F|) asks for the finish now. `flatRest`: fold 0 with no pins, where the rest is
 * the flat sheet itself (zero energy), which FIRE reaches to float32's rounding: nothing for a finish to add.
 */
export function wantsFinish(stage: FinishStage, residual: number, threshold: number, flatRest = false): boolean {
  return stage === 'fire' && !flatRest && residual <= FINISH_TRIGGER * threshold;
}

/**
 * The straight path from `from` to `to` in ⌈move / cap⌉ frames (at least 1), so that no node moves more than `cap` (internal
 * units) in a frame; the last frame is `to` exactly. Its buffers are its own: `next` allocates nothing.
 */
export class BlendPath {
  readonly frames: number;
  /** The largest node move from `from` to `to` (internal units). */
  readonly distance: number;
  private at = 0;
  private readonly from: Float64Array;
  private readonly to: Float64Array;

  constructor(from: Float64Array, to: Float64Array, cap: number) {
    if (from.length !== to.length) throw new Error(`BlendPath: from has ${from.length} values, to has ${to.length}`);
    if (!(cap > 0)) throw new Error(`BlendPath: cap must be > 0, got ${String(cap)}`);
    this.from = from;
    this.to = to;
    let m2 = 0;
    for (let i = 0; i + 2 < from.length; i += 3) {
      const dx = to[i] - from[i], dy = to[i + 1] - from[i + 1], dz = to[i + 2] - from[i + 2];
      m2 = Math.max(m2, dx * dx + dy * dy + dz * dz);
    }
    this.distance = Math.sqrt(m2);
    this.frames = Math.max(1, Math.ceil(this.distance / cap));
  }

  get done(): boolean {
    return this.at >= this.frames;
  }

  /** The next frame's positions into `out`; returns whether that was the last. */
  next(out: Float64Array): boolean {
    if (this.done) throw new Error('BlendPath: already at the end');
    this.at++;
    if (this.at === this.frames) out.set(this.to);
    else {
      const t = this.at / this.frames, a = this.from, b = this.to;
      for (let i = 0; i < out.length; i++) out[i] = a[i] + t * (b[i] - a[i]);
    }
    return this.done;
  }
}
