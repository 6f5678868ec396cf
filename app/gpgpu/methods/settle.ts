// The settle method on the GPU (app/model/settlePolicy.ts): the policy switching the host between the explicit
// method and FIRE, one object composing the two. While the fold percent or the pins move it runs the explicit
// table; once they have been still for the policy's quiet frames, FIRE's from the current positions. Both share the
// host's state, so the hand-over is one velocity-zeroing copy pass on the GPU, no readback. In the polish no node
// moves more than SETTLE_MOVE_CAP of the sheet diagonal a frame (fireUpdate's uMaxMove, per step). With a finisher,
// once FIRE is near rest: one async read of positions and crease angles, a float64 solve off the main thread, the result uploaded back
// under the same cap, then forces only until the rest rule agrees (finishHandOver.ts, docs/decisions/gpu-settle-finish.md).
import type { Texture } from 'three';
import type { Pin } from '../../model/types.ts';
import { SETTLE_MOVE_CAP, SettlePolicy, type SettleMethod as SettlePhase } from '../../model/settlePolicy.ts';
import { sheetDiagonal } from '../../model/metrics.ts';
import type { GpuSolver, Loaded } from '../GpuSolver.ts';
import { ExplicitMethod } from './explicit.ts';
import { FireMethod } from './fire.ts';
import type { GpuChange, GpuMethod, HostPass, RestVerdict } from './method.ts';
import { CONTACT_PASS, CREASE_PASS } from './hostPasses.ts';
import { restThresholds } from '../../engine/sleep.ts';
import {
  BlendPath, emptyFinishReport, HOLD_MAX_STEPS, HOLD_STEPS_PER_FRAME, RUN_ON_NODES, TIMELINE_MAX, wantsFinish,
  type FinishEvent, type Finisher, type FinishReport, type FinishStage,
} from './finishHandOver.ts';
import type { FinishOutcome } from '../../model/staticFinish.ts';

export class SettleMethod implements GpuMethod {
  readonly id = 'settle';
  /** The crease pass is FIRE's precise one in both phases (one geometry for the whole run). */
  readonly preciseGeometry = true;
  readonly policy: SettlePolicy;
  readonly explicit = new ExplicitMethod();
  readonly fire = new FireMethod();
  readonly resources: readonly string[];
  private inputFold = 0;
  private diag = 1;
  /** The float64 finish's solver (a worker), or null: the polish is FIRE alone. */
  readonly finisher: Finisher | null;
  /** What the finish has done (stats().gpuFinish). */
  readonly report: FinishReport = emptyFinishReport();
  /** FIRE's passes without the update: forces at the held state for the rest metric, the state untouched. */
  private readonly holdPasses: readonly HostPass[];
  /** Numbers a finish; an input or a new polish moves it on, so an older read or result is dropped. */
  private gen = 0;
  private pins: readonly Pin[] = [];
  private residualThreshold = Infinity;
  private readBuffer = new Float32Array(0);
  private readPositions = new Float64Array(0);
  private creaseBuffer = new Float32Array(0);
  private readAngles = new Float64Array(0);
  private blend: BlendPath | null = null;
  private blendX = new Float64Array(0);
  private heldSteps = 0;
  /** FIRE steps on while the solve is out (from RUN_ON_NODES nodes). */
  private runOn = false;
  private readAt = 0;
  /** The timeline's entry objects, reused (mark). */
  private readonly events: FinishEvent[] = [];
  /** The host of the last load (the timeline's step counts). */
  private host: GpuSolver | null = null;

  constructor(options: { quietFrames?: number; finisher?: Finisher | null } = {}) {
    this.policy = new SettlePolicy(options.quietFrames);
    this.resources = this.fire.resources;
    this.finisher = options.finisher ?? null;
    this.holdPasses = [CREASE_PASS, CONTACT_PASS, this.fire.relaxation.forcePass];
  }

  /** The finish's stage now ('off' in the explicit phase or without a finisher). */
  get finishStage(): FinishStage {
    return this.report.stage;
  }

  /** Which phase runs: 'explicit' while the input moves, 'polish' (FIRE) once it is still. */
  get phase(): SettlePhase {
    return this.policy.method;
  }
  get passes(): readonly HostPass[] {
    if (this.policy.method !== 'polish') return this.explicit.passes;
    return this.report.stage === 'holding' ? this.holdPasses : this.fire.passes;
  }
  /** Explicit: no rest checks (the metric's force texture is FIRE's, stale then); the polish is what comes to rest. */
  get restChecks(): boolean {
    return this.policy.method === 'polish';
  }

  source(name: string): Texture | number | null {
    return this.fire.source(name);
  }
  load(h: GpuSolver, l: Loaded): void {
    this.fire.load(h, l);
    this.host = h;
    this.runOn = l.model.nodeCount >= RUN_ON_NODES;
    this.diag = sheetDiagonal(l.model.restPositions) || 1;
    this.policy.restart();
    this.endFinish('off');
    this.pins = [];
    this.finisher?.load(l.model);
    const lay = l.packed.restPositions.layout;
    this.readBuffer = new Float32Array(4 * lay.width * lay.height);
    this.readPositions = new Float64Array(3 * l.model.nodeCount);
    const cl = l.packed.creaseNodes.layout;
    this.creaseBuffer = new Float32Array(4 * cl.width * cl.height);
    this.readAngles = new Float64Array(l.model.creaseCount);
    this.blendX = new Float64Array(3 * l.model.nodeCount);
    this.residualThreshold = restThresholds(l.model, h.params, { float32: true }).residual;
  }
  unload(): void {
    this.fire.unload();
  }

  acceptFold(h: GpuSolver, percent: number): boolean {
    if (Number.isFinite(percent) && percent !== this.inputFold) {
      this.inputFold = percent;
      this.onInput(h);
    }
    return this.fire.acceptFold(h, percent);
  }
  acceptPins(h: GpuSolver, pins: readonly Pin[]): boolean {
    return this.fire.acceptPins(h, pins);
  }
  changed(h: GpuSolver, what: GpuChange, pins?: readonly Pin[]): void {
    this.fire.changed(h, what, pins);
    if (what === 'pins') {
      this.pins = pins ?? [];
      this.onInput(h); // after the host validated them: a refused pin set is no input
    }
    if (what === 'reset' || what === 'state') this.policy.restart();
    if (what === 'params' && h.loaded) this.residualThreshold = restThresholds(h.loaded.model, h.params, { float32: true }).residual;
    // Any change ends a finish: its result was for the input before (a fold change ends it in acceptFold's onInput).
    // A change that is no input (params, a health restore) leaves the polish on: FIRE from the state, finish re-armed.
    if (what !== 'fold') this.endFinish(this.policy.method === 'polish' && this.finisher ? 'fire' : 'off');
  }
  timeStep(): number {
    return this.fire.timeStep();
  }
  restForceTexture(): Texture | null {
    return this.fire.restForceTexture();
  }

  frame(h: GpuSolver, n: number): number {
    const relax = this.fire.relaxation;
    if (n > 0 && h.loaded && this.policy.frame()) {
      // Hand-over to the polish: FIRE starts afresh (v = 0, dt_start, α_start) from the explicit positions.
      h.zeroVelocity();
      relax.markRestart();
      this.report.timeline.length = 0;
      this.mark('polish');
      this.endFinish(this.finisher ? 'fire' : 'off');
    }
    if (this.policy.method === 'polish' && n > 0 && h.loaded) {
      const stage = this.report.stage;
      // While the read and the solve are out the state is kept as shown (FIRE was near rest): nothing steps. From
      // RUN_ON_NODES the solve takes seconds: FIRE runs on, and only the reads keep the state.
      if (stage === 'reading' || stage === 'rereading' || (stage === 'solving' && !this.runOn)) return 0;
      if (stage === 'blending') return this.blendFrame(h);
      if (stage === 'holding' && this.holdFrame()) return Math.min(n, HOLD_STEPS_PER_FRAME);
    }
    if (this.policy.method === 'polish') {
      const steps = this.policy.stepsThisFrame(n);
      relax.maxMove = (SETTLE_MOVE_CAP * this.diag) / Math.max(1, steps);
      return steps;
    }
    relax.maxMove = 1e30;
    return n;
  }

  private onInput(h: GpuSolver): void {
    this.endFinish('off');
    if (this.policy.input() && h.loaded) h.zeroVelocity();
  }

  /**
   * A polish sample near rest starts the finish (when it can run: no contact, no plasticity); the samples while it
   * is under way are held back from the rest rule, so the app sleeps only once the result is shown and at rest.
   */
  observeRest(h: GpuSolver, _kinetic: number, residual: number): RestVerdict {
    const stage = this.report.stage;
    if (this.policy.method !== 'polish') return 'sample';
    if (stage === 'reading' || stage === 'solving' || stage === 'rereading' || stage === 'blending') return 'held';
    if (stage === 'fire' || stage === 'holding' || stage === 'done' || stage === 'refused') this.mark('rest', residual / this.residualThreshold);
    if (stage === 'holding') return 'steady';
    if (!wantsFinish(stage, residual, this.residualThreshold, h.foldFraction === 0 && this.pins.length === 0)) return 'sample';
    if (!this.finisher || h.contact || h.plasticityOn || !h.loaded) return 'sample';
    this.startFinish(h, h.loaded, residual / this.residualThreshold);
    return 'held';
  }

  /** The one read of positions and crease angles (counted as 'finish'), then the solve; each answer checked against `gen`. */
  private startFinish(h: GpuSolver, l: Loaded, trigger: number): void {
    const gen = ++this.gen;
    const finisher = this.finisher as Finisher;
    this.setStage('reading', trigger);
    this.report.started++;
    this.readAt = performance.now();
    const lay = l.packed.restPositions.layout, cl = l.packed.creaseNodes.layout, creases = l.model.creaseCount;
    const fold = h.foldFraction * 100, params = { ...h.params }, pins = this.pins;
    // Positions and the unwrapped crease angles (channel 0), read in the same gap between frames: one state. The
    // angles put the float64 start on the GPU's branch where a crease is folded past ±180°.
    const reads = [h.readback.read(l.state.read, lay.width, lay.height, this.readBuffer, 'finish')];
    if (creases > 0) reads.push(h.readback.read(l.crease.read, cl.width, cl.height, this.creaseBuffer, 'finish'));
    Promise.all(reads)
      .then(() => {
        if (gen !== this.gen || h.loaded !== l) { this.report.dropped++; return null; }
        this.copyRead(l);
        const x = this.readPositions, a = this.readAngles, cb = this.creaseBuffer;
        for (let c = 0; c < creases; c++) a[c] = cb[4 * c];
        this.setStage('solving');
        return finisher.solve({ params, foldPercent: fold, pins, positions: x, angles: a });
      })
      .then((o) => {
        if (o) this.landed(gen, l, h, o);
      })
      .catch((e: unknown) => {
        if (gen !== this.gen) return;
        this.report.error = e instanceof Error ? e.message : String(e);
        this.setStage('failed'); // FIRE goes on; the next polish tries again
      });
  }

  /** The worker's answer: dropped when stale, refused or blended toward. */
  private landed(gen: number, l: Loaded, h: GpuSolver, o: FinishOutcome): void {
    if (gen !== this.gen || h.loaded !== l) { this.report.dropped++; return; }
    const r = this.report;
    r.move = o.move;
    r.residualBefore = o.residualBefore;
    r.method = o.method;
    r.iterations = o.iterations;
    r.solveMs = o.ms;
    r.residual = o.residualAfter;
    if (!o.accepted) {
      r.refused++;
      r.error = `finish refused: ${o.reason}`;
      this.setStage('refused');
      return;
    }
    if (!this.runOn) { this.startBlend(o.positions); return; }
    // FIRE moved on while the worker solved: the blend starts from where it is now (a second read, same purpose).
    this.setStage('rereading');
    const lay = l.packed.restPositions.layout;
    h.readback
      .read(l.state.read, lay.width, lay.height, this.readBuffer, 'finish')
      .then(() => {
        if (gen !== this.gen || h.loaded !== l) { this.report.dropped++; return; }
        this.copyRead(l);
        this.startBlend(o.positions);
      })
      .catch((e: unknown) => {
        if (gen !== this.gen) return;
        this.report.error = e instanceof Error ? e.message : String(e);
        this.setStage('failed');
      });
  }

  /** readBuffer's positions (RGBA per node) into readPositions (xyz). */
  private copyRead(l: Loaded): void {
    const x = this.readPositions, b = this.readBuffer;
    for (let v = 0; v < l.model.nodeCount; v++) {
      x[3 * v] = b[4 * v]; x[3 * v + 1] = b[4 * v + 1]; x[3 * v + 2] = b[4 * v + 2];
    }
  }

  /** The blend from the state last read (what is shown) to `to`. */
  private startBlend(to: Float64Array): void {
    const r = this.report;
    this.blend = new BlendPath(this.readPositions, to, SETTLE_MOVE_CAP * this.diag);
    r.blendFrames = this.blend.frames;
    r.maxFrameMove = this.blend.distance / this.diag / this.blend.frames;
    this.setStage('blending');
  }

  /** One frame toward the result: an upload of positions (v = 0); the last one is the result itself. */
  private blendFrame(h: GpuSolver): number {
    const b = this.blend as BlendPath;
    const last = b.next(this.blendX);
    h.writePositions(this.blendX);
    if (last) {
      this.blend = null;
      this.report.applied++;
      this.report.handOverMs = performance.now() - this.readAt;
      this.setStage('holding');
      this.heldSteps = 0;
    }
    return 0;
  }

  /**
   * Whether this frame still holds (forces only at the shown result); after HOLD_MAX_STEPS without the rest rule
   * agreeing, FIRE resumes from there ('done').
   */
  private holdFrame(): boolean {
    if (this.heldSteps >= HOLD_MAX_STEPS) {
      this.report.unheld++;
      this.setStage('done');
      this.fire.relaxation.markRestart();
      return false;
    }
    this.heldSteps += HOLD_STEPS_PER_FRAME;
    return true;
  }

  /** Ends a finish under way (its read or result is dropped when it lands) and sets the stage. */
  private endFinish(stage: FinishStage): void {
    const s = this.report.stage;
    if (s === 'reading' || s === 'solving' || s === 'rereading' || s === 'blending') this.gen++;
    if (s === 'blending') this.report.dropped++;
    this.blend = null;
    if (stage !== s) this.setStage(stage);
  }

  private setStage(stage: FinishStage, residual = NaN): void {
    this.report.stage = stage;
    this.mark(stage, residual);
  }

  /** A timeline entry (report.timeline): on stage changes and polish rest samples, at most TIMELINE_MAX. */
  private mark(stage: FinishEvent['stage'], residual = NaN): void {
    const t = this.report.timeline, i = t.length;
    if (i >= TIMELINE_MAX) return;
    const e = (this.events[i] ??= { stage, at: 0, steps: 0, residual: NaN });
    e.stage = stage; e.at = performance.now(); e.steps = this.host?.steps ?? 0; e.residual = residual;
    t.push(e);
  }

  dispose(): void {
    this.endFinish('off');
    this.finisher?.dispose();
    this.explicit.dispose();
    this.fire.dispose();
  }
}
