// The imperative core of the app, outside React: the current model, the solver, the texture the mesh
// samples, pins, and the per-frame step. The scene's useFrame hook calls frame(); the window.origami API
// calls the rest. Settings come from the zustand store (read with getState(), never subscribed per frame);
// positions never leave the solver except on request (API positions(), the CPU path's texture upload).
import type { WebGLRenderer } from 'three';
import { detectFormat } from '../fold/format';
import type { ImportSettings } from '../fold/import';
import { triangulationProblem } from '../fold/triangulate';
import type { PatternFormat } from '../fold/types';
import type { PositionSource } from '../gpgpu/types';
import type { ReadbackCounts } from '../gpgpu/readback';
import type { OrigamiModel, Pin, Solver, SolverParams } from '../model/types';
import { useOrigami, type ContactSetting, type SolverChoice } from '../store';
import { beamStrain } from '../model/metrics';
import type { SettleMethod } from '../model/settlePolicy';
import { blowUpBound, extentOf, firstOutOfBound } from '../model/blowUp';
import { CpuPositionSource } from './cpuPositionSource';
import type { WorkerFrame } from '../worker/protocol';
import type { WorkerKind } from '../worker/protocol';
import { WorkerSolver } from '../worker/workerSolver';
import type { CreasePattern } from '../fold/types';
import { createImportClient, ImportCancelled, type ImportJob } from '../worker/importClient';
import { importAndCompile } from '../worker/importProtocol';
import { createCpuSolver, createGpuSolver, hasWorker } from './deps';
import { contactSolverFor, SOLVERS } from '../engine/solvers';
import type { GpuSolver } from '../gpgpu/GpuSolver';
import {
  cpuRestSample,
  PerSecondCounter,
  restThresholds,
  settingsChange,
  SleepController,
  type RestSample,
  type RestThresholds,
  type WakeReason,
} from '../engine/sleep';

/** Uniforms shared (same objects) by every material that draws from the solver's position texture. */
export interface PositionUniforms {
  uPositions: { value: PositionSource['positionTexture'] | null };
  uTexWidth: { value: number };
  uStrain: { value: PositionSource['strainTexture'] };
  uStrainOn: { value: boolean };
}

export interface SimStats {
  stepsPerSecond: number;
  stepsTotal: number;
  frames: number;
  nodes: number;
  beams: number;
  creases: number;
  faces: number;
  solver: string;
  solverChoice: SolverChoice;
  foldPercent: number;
  paused: boolean;
  pins: number;
  pattern: string | null;
  lastError: string | null;
  warnings: string[];
  /** GPU solver only: NaN/blow-up checks and recoveries (see app/gpgpu/HealthMonitor.ts). */
  health?: unknown;
  /** GPU solver only: texels it has read back so far, by purpose (app/gpgpu/readback.ts). */
  gpuReadback?: ReadbackCounts;
  /**
   * Self-contact: the setting (thickness as a fraction of the sheet's largest side) and, while on, the pairs within
   * the thickness and the smallest gap among the listed pairs (pattern units) at the solver's newest state.
   */
  contact: { enabled: boolean; thickness: number; contacts: number | null; minGap: number | null };
  /** Settle solvers: the method now running ('explicit' while the input moves, then 'polish'); null for the others. */
  settle: SettleMethod | null;
  /** The model is at rest (two rest checks in a row, app/engine/sleep.ts): no solver steps, frames only on change. */
  asleep: boolean;
  /** Solver steps (frame loop and step() alike) in the last second; 0 while asleep or paused. */
  stepsLastSecond: number;
  /** Frames drawn in the last second (0 while a desktop scene sleeps and nothing changes). */
  framesLastSecond: number;
  /**
   * Worker solvers only ('cpu-worker', 'cpu-fire-worker'): the worker's own ms spent stepping in the last second (its chunks' timings) — near 1000 when it
   * had a core to itself; stepsLastSecond / this is its ms per step.
   */
  workerStepMsLastSecond?: number;
  /** WebGL render() calls in the last second less the frames' scene draws: the solver's GPU passes. */
  solverPassesLastSecond: number;
  /**
   * three's renderer.info.memory: textures (render-target attachments included) and geometries alive on the GPU. A
   * pattern or solver that is no longer shown holds none of them (tests/browser/gpuMemory.test.ts).
   */
  gpuMemory: { textures: number; geometries: number };
  rest: {
    checks: number;
    last: RestSample;
    thresholds: RestThresholds;
    lastWake: WakeReason | null;
    wakes: number;
  };
}

type SyncPositions = { positions?: unknown };

export class Simulation {
  readonly uniforms: PositionUniforms = {
    uPositions: { value: null },
    uTexWidth: { value: 1 },
    uStrain: { value: null },
    uStrainOn: { value: false },
  };

  private renderer: WebGLRenderer | null = null;
  private solver: Solver | null = null;
  private solverKind: SolverChoice | null = null;
  private gpu: GpuSolver | null = null;
  /** The CPU solver in a Web Worker (app/worker): it steps on its own; frame() uploads its newest positions. */
  private worker: WorkerSolver | null = null;
  /** Worker path: the positions last drawn (a copy, so strain and re-uploads need no worker round trip). */
  private workerPositions = new Float64Array(0);
  /** frame() asked for the next frame (the loop runs): a worker frame arriving then needs no extra request. */
  private looping = false;
  private readonly cpuSource = new CpuPositionSource();
  private readonly importer = createImportClient();
  /** Imports asked for by loadAsync and not yet ended (the running one and those queued behind it). */
  private readonly importJobs = new Set<ImportJob>();
  private model: OrigamiModel | null = null;
  /** The user's import settings (the panel's "import" folder); every load uses them. */
  private importSettings: ImportSettings = {};
  /** The text and options of the pattern shown, so that new import settings can import it again. */
  private source: { text: string; opts: LoadOptions } | null = null;
  /** Pins keyed by node, internal frame. */
  private readonly pins = new Map<number, Pin>();
  private pinList: Pin[] = [];
  private pinsDirty = false;

  // What the solver was last told, to forward only changes.
  private appliedFold = NaN;
  private appliedParams: SolverParams | null = null;
  private appliedContact: ContactSetting | null = null;
  private appliedPlasticity: unknown = null;
  private appliedStrain = false;

  private uploadPending = false;
  private recoveriesSeen = 0;
  private haltsSeen = 0;
  /** CPU paths' blow-up bound (app/model/blowUp.ts), for boundModel. */
  private bound = Infinity;
  private boundModel: OrigamiModel | null = null;
  private projector: ((vertex: number) => [number, number]) | null = null;
  /** CPU strain scratch (per beam, per node), sized on load. */
  private beamStrainScratch = new Float64Array(0);
  private nodeStrainScratch = new Float64Array(0);
  private stepsTotal = 0;
  private frames = 0;
  /** Rest detection; samples come from cpuRestSample (CPU) or the GPU solver's async rest metric. */
  private readonly sleep = new SleepController(2);
  private requestFrame: (() => void) | null = null;
  private fixed = new Uint8Array(0);
  private readonly restScratch: RestSample = { kinetic: 0, residual: 0 };
  private readonly restListener = {
    tag: () => this.sleep.epoch,
    sample: (kinetic: number, residual: number, tag: number) => {
      this.restScratch.kinetic = kinetic;
      this.restScratch.residual = residual;
      this.sleep.observe(this.restScratch, tag);
    },
  };
  private readonly stepCounter = new PerSecondCounter();
  private readonly frameCounter = new PerSecondCounter();
  private readonly passCounter = new PerSecondCounter();
  private readonly workerMsCounter = new PerSecondCounter();
  private renderCallsSeen = 0;
  private windowStart = 0;
  private windowSteps = 0;
  private rate = 0;
  private readyResolve: (() => void) | null = null;
  /** Resolves once a renderer is attached, a model is loaded and one frame has been drawn. */
  readonly ready: Promise<void> = new Promise((res) => {
    this.readyResolve = res;
  });

  constructor() {
    // Every settings change wakes the solver or at least asks for a frame, even while the loop is stopped.
    useOrigami.subscribe((next, prev) => {
      // With contact on, a choice without it would become its registry counterpart (today every choice has it).
      const via = next.contact.enabled ? contactSolverFor(next.solver) : next.solver;
      if (via !== next.solver) {
        next.setSolver(via);
        return;
      }
      const change = settingsChange(prev, next);
      if (change === 'render') this.requestRender();
      else if (change) this.wake(change);
      if (change && change !== 'solver') this.flush();
    });
  }

  /** Called once the WebGL renderer exists (Canvas onCreated). */
  attach(renderer: WebGLRenderer): void {
    this.renderer = renderer;
    this.renderCallsSeen = renderer.info.render.frame;
    this.ensureSolver();
  }

  /**
   * How to ask for one more frame (R3F's invalidate, with frameloop 'demand'): the loop runs while the solver
   * steps and stops when it sleeps or pauses. In an XR session R3F draws every frame regardless.
   */
  setFrameRequester(f: (() => void) | null): void {
    this.requestFrame = f;
    this.requestRender();
  }

  /** One more frame, solver untouched (camera, view settings, resize). */
  requestRender(): void {
    this.requestFrame?.();
  }

  /** Something changed: step again until the model is at rest, and draw. */
  wake(reason: WakeReason): void {
    this.sleep.wake(reason);
    this.requestRender();
  }

  get asleep(): boolean {
    return this.sleep.asleep;
  }

  get currentModel(): OrigamiModel | null {
    return this.model;
  }

  /**
   * Imports and compiles a pattern; on success it replaces the current one, on failure the error (plain words,
   * naming the file/field/index) goes to the store and is thrown, and the previous model stays.
   */
  load(text: string, opts: LoadOptions = {}): OrigamiModel {
    const filename = loadName(opts);
    try {
      checkText(text, filename, true);
      const { fold, model, warnings } = importAndCompile(text, { filename, format: opts.format, settings: this.importSettings });
      return this.install(fold, model, warnings, filename, { text, opts });
    } catch (e) {
      throw this.loadFailed(e, filename);
    }
  }

  /**
   * As load(), with the import and compile in a Web Worker, so the page keeps drawing through a huge or hostile file;
   * the store's `importing` shows its progress and cancelImport() ends it. Loads take effect in the order asked.
   * Text over MAX_IMPORT_CHARS is refused unless `allowLarge`.
   */
  async loadAsync(text: string, opts: LoadOptions & { allowLarge?: boolean } = {}): Promise<OrigamiModel> {
    const filename = loadName(opts);
    const name = filename ?? 'pattern';
    const store = useOrigami.getState();
    try {
      checkText(text, filename, opts.allowLarge ?? false);
      const job = this.importer.run(text, { filename, format: opts.format, settings: this.importSettings }, (p) => {
        if (this.importJobs.has(job)) useOrigami.getState().setImporting({ name, ...p });
      });
      this.importJobs.add(job);
      store.setImporting({ name, stage: 'parse', percent: 0 });
      try {
        const { fold, model, warnings } = await job.promise;
        return this.install(fold, model, warnings, filename, { text, opts: { filename: opts.filename, format: opts.format, id: opts.id } });
      } finally {
        this.importJobs.delete(job);
        if (this.importJobs.size === 0) useOrigami.getState().setImporting(null);
      }
    } catch (e) {
      if (e instanceof ImportCancelled) throw e; // the user asked for it: nothing for the banner
      throw this.loadFailed(e, filename);
    }
  }

  get currentImportSettings(): ImportSettings {
    return { ...this.importSettings };
  }

  /**
   * New import settings (merge distance, SVG curve tolerance, triangulation rule; absent: the importer's defaults). Imports the pattern
   * shown again with them (resolves to its new model; null when none is loaded); a failure leaves the old one shown.
   */
  async setImportSettings(settings: ImportSettings): Promise<OrigamiModel | null> {
    const { epsilon, curveTolerance, triangulation } = settings;
    if (epsilon !== undefined && !(Number.isFinite(epsilon) && epsilon >= 0)) {
      throw new Error(`merge tolerance must be a finite number ≥ 0 (file units), got ${String(epsilon)}`);
    }
    if (curveTolerance !== undefined && !(Number.isFinite(curveTolerance) && curveTolerance > 0)) {
      throw new Error(`curve tolerance must be a positive number (fraction of the drawing's size), got ${String(curveTolerance)}`);
    }
    const ruleProblem = triangulation === undefined ? null : triangulationProblem(triangulation);
    if (ruleProblem) throw new Error(ruleProblem);
    this.importSettings = { epsilon, curveTolerance, triangulation };
    const src = this.source;
    return src ? this.loadAsync(src.text, { ...src.opts, allowLarge: true }) : null;
  }

  /** Ends every import in progress or queued (their loadAsync promises reject); the model shown stays. */
  cancelImport(): void {
    for (const job of this.importJobs) job.cancel();
  }

  /**
   * Shows a compiled pattern. The solver takes the new model first: if it refuses (a texture too large, a driver
   * error), it is given the previous one back and the previous model stays.
   */
  private install(
    fold: CreasePattern,
    model: OrigamiModel,
    warnings: string[],
    filename: string | undefined,
    source: { text: string; opts: LoadOptions },
  ): OrigamiModel {
    if (model.nodeCount === 0) throw new Error(`${filename ?? 'pattern'}: it has no vertices`);
    const previous = this.model;
    if (this.solver) {
      this.releaseGpuReads();
      try {
        this.solver.load(model);
      } catch (e) {
        if (previous) this.loadIntoSolver();
        throw e;
      }
    }
    this.model = model;
    this.source = source;
    this.pins.clear();
    this.pinsDirty = true;
    const format = source.opts.format ?? detectFormat(source.text, filename);
    useOrigami.getState().setCurrent({ id: source.opts.id ?? null, name: filename ?? 'pattern', format, pattern: fold, model, warnings });
    this.cpuSource.resize(model.nodeCount);
    this.beamStrainScratch = new Float64Array(model.beamCount);
    this.nodeStrainScratch = new Float64Array(model.nodeCount);
    this.cpuSource.upload(model.restPositions);
    this.workerPositions = Float64Array.from(model.restPositions);
    this.fixed = new Uint8Array(model.nodeCount);
    if (this.solver) this.afterSolverLoad();
    this.wake('load');
    return model;
  }

  /** A load failed: the message (plain words, naming the file) goes to the banner and is returned as the error. */
  private loadFailed(e: unknown, filename: string | undefined): Error {
    const message = describeError(e, filename);
    useOrigami.getState().setError(message);
    return new Error(message);
  }

  /** The desktop view registers how to put a vertex on screen (for screenPoint and UI automation). */
  setProjector(f: ((vertex: number) => [number, number]) | null): void {
    this.projector = f;
  }

  /** Page coordinates (CSS px) of a vertex as last read back for picking. */
  screenPoint(vertex: number): [number, number] {
    const model = this.requireModel('screenPoint');
    checkVertex(model, vertex, 'screenPoint');
    if (!this.projector) throw new Error('screenPoint: no view to project into');
    return this.projector(vertex);
  }

  /** Puts a plain-words message on the error banner (store.lastError). */
  reportError(message: string): void {
    useOrigami.getState().setError(message);
  }

  /** Back to the rest state (pins kept). */
  reset(): void {
    this.flush();
    this.solver?.reset();
    // The worker posts its reset state; until it lands, draw the rest shape rather than the state before the reset.
    if (this.worker && this.model) this.workerPositions.set(this.model.restPositions);
    this.requestUpload();
    this.wake('reset');
  }

  /**
   * Resolves once the solver has handled every call made before this one: at once on the main thread; with a worker,
   * on its answer to a read (it handles messages in order), so every frame it posted before has arrived and counted.
   */
  async settled(): Promise<void> {
    if (this.worker) await this.worker.readPositions().catch(() => undefined);
  }

  /** Per rendered frame: forward changed settings, step unless paused, refresh the texture. No allocation. */
  frame(): void {
    if (!this.ensureSolver() || !this.model) return;
    const s = useOrigami.getState();
    this.sync();
    const now = performance.now();
    const stepping = this.loopSteps(s);
    if (this.worker) {
      // The worker steps on its own core; here only its run state (sent on change) and its newest positions.
      this.worker.setRunning(stepping, s.stepsPerFrame, this.sleep.epoch);
      this.uploadWorkerFrame();
    } else if (stepping) {
      this.advance(s.stepsPerFrame);
      this.windowSteps += s.stepsPerFrame; // only the frame loop's steps make stepsPerSecond
      this.checkRestCpu();
    }
    this.frames++;
    this.frameCounter.add(now);
    if (this.windowStart === 0) this.windowStart = now;
    if (now - this.windowStart >= 500) {
      this.rate = (this.windowSteps * 1000) / (now - this.windowStart);
      this.windowStart = now;
      this.windowSteps = 0;
    }
    this.bindTextures();
    this.reportRecoveries();
    this.countPasses(now, 1);
    this.looping = stepping && !this.sleep.asleep;
    if (this.looping) this.requestRender();
    else {
      // The loop stops after this frame: no rate to report until it runs again.
      this.rate = 0;
      this.windowStart = 0;
      this.windowSteps = 0;
      this.watchHealth();
    }
    if (this.frames === 2 && this.readyResolve) {
      this.readyResolve();
      this.readyResolve = null;
    }
  }

  /**
   * Runs n steps now (paused or not) and refreshes what the mesh draws. Resolves once they are taken: at once on the
   * main thread, on the worker's reply for a worker solver (the main thread never waits on it). Bad arguments throw.
   */
  step(n: number): Promise<void> {
    if (!Number.isInteger(n) || n < 0) throw new Error(`step: n must be a non-negative integer, got ${String(n)}`);
    if (!this.ensureSolver() || !this.model) throw new Error('step: no model loaded yet');
    this.flush();
    if (this.worker) {
      const done = this.worker.stepAndWait(n);
      this.wake('step');
      return done.then(() => this.requestRender());
    }
    // Chunks keep each solver call bounded; the caller awaits the whole.
    for (let done = 0; done < n; ) {
      const k = Math.min(1000, n - done);
      this.advance(k);
      done += k;
    }
    this.bindTextures();
    this.countPasses(performance.now(), 0);
    this.wake('step');
    this.watchHealth();
    return Promise.resolve();
  }

  /** Node positions in the pattern frame and units (internal · scale + center), FOLD vertex order. */
  async positions(): Promise<number[][]> {
    const { model, positions: p } = await this.readState('positions');
    const { scale, center } = model;
    const out: number[][] = new Array(model.nodeCount);
    for (let i = 0; i < model.nodeCount; i++) {
      out[i] = [p[3 * i] * scale + center[0], p[3 * i + 1] * scale + center[1], p[3 * i + 2] * scale + center[2]];
    }
    return out;
  }

  /** GPU solvers: the max beam strain now, from a 1×1 reduction (no positions read back); null on the CPU paths. */
  gpuMaxStrain(): Promise<number> | null {
    return this.gpu && this.model ? this.gpu.readMaxStrain() : null;
  }

  /** The solver's positions (xyz per node, internal frame, a fresh array) and the model they belong to. */
  async readState(what = 'readState'): Promise<{ model: OrigamiModel; positions: Float64Array }> {
    if (!this.ensureSolver() || !this.model) throw new Error(`${what}: no model loaded yet`);
    let model = this.model;
    let p: Float64Array;
    for (;;) {
      const solver = this.solver!;
      try {
        p = await solver.readPositions();
      } catch (e) {
        // A worker replaced (solver switch) or failed mid-read: read whichever solver runs now.
        if (solver !== this.solver && this.solver) continue;
        throw e;
      }
      // A load or solver switch while the read was in flight: read the pattern now shown, not a mix of two.
      if (model === this.model && solver === this.solver) break;
      model = this.model;
    }
    return { model, positions: p };
  }

  /**
   * Puts the model in the given state (xyz per node, internal frame, as readState gives it) with zero velocity and
   * redraws: undo's restore. Refused for another model's state or a solver without setState.
   */
  setState(model: OrigamiModel, positions: Float64Array): void {
    if (!this.ensureSolver() || !this.model) throw new Error('setState: no model loaded yet');
    if (model !== this.model) throw new Error('setState: the state is of another pattern than the one shown');
    if (positions.length !== 3 * model.nodeCount) {
      throw new Error(`setState: expected ${3 * model.nodeCount} coordinates (3 per node), got ${positions.length}`);
    }
    const solver = this.solver!;
    if (!solver.setState) throw new Error(`setState: the ${this.solverKind} solver cannot be set to a state`);
    this.flush();
    solver.setState(positions);
    if (this.worker) this.workerPositions.set(positions);
    this.requestUpload();
    this.wake('reset');
  }

  /** Pins (stiffness undefined) or pulls a FOLD vertex toward a target given in pattern coordinates. */
  pin(vertex: number, target: readonly number[], stiffness?: number): void {
    const model = this.requireModel('pin');
    checkVertex(model, vertex, 'pin');
    if (!Array.isArray(target) || target.length !== 3 || !target.every((v) => Number.isFinite(v))) {
      throw new Error(`pin: target must be [x, y, z] finite numbers, got ${JSON.stringify(target)}`);
    }
    if (stiffness !== undefined && !(stiffness > 0)) {
      throw new Error(`pull: stiffness must be a positive number, got ${String(stiffness)}`);
    }
    const { scale, center } = model;
    const pin: Pin = {
      node: vertex,
      x: (target[0] - center[0]) / scale,
      y: (target[1] - center[1]) / scale,
      z: (target[2] - center[2]) / scale,
    };
    if (stiffness !== undefined) pin.stiffness = stiffness;
    this.pins.set(vertex, pin);
    this.pinsDirty = true;
    this.wake('pins');
  }

  unpin(vertex: number): boolean {
    const model = this.requireModel('unpin');
    checkVertex(model, vertex, 'unpin');
    const had = this.pins.delete(vertex);
    this.pinsDirty = true;
    this.wake('pins');
    return had;
  }

  stats(): SimStats {
    const s = useOrigami.getState();
    const now = performance.now();
    const m = this.model;
    return {
      stepsPerSecond: Math.round(this.rate),
      stepsTotal: this.stepsTotal,
      frames: this.frames,
      nodes: m?.nodeCount ?? 0,
      beams: m?.beamCount ?? 0,
      creases: m?.creaseCount ?? 0,
      faces: m?.faceCount ?? 0,
      solver: (this.solver && this.solverKind) ?? 'none',
      solverChoice: s.solver,
      foldPercent: s.foldPercent,
      paused: s.paused,
      pins: this.pins.size,
      pattern: s.current?.name ?? null,
      lastError: s.lastError,
      warnings: s.current?.warnings ?? [],
      ...(this.gpu && m ? { health: { ...this.gpu.health }, gpuReadback: this.gpu.readback.snapshot() } : {}),
      contact: this.contactFigures(s.contact),
      settle: this.worker ? this.worker.settleMethod : ((this.solver as { method?: SettleMethod } | null)?.method ?? null),
      asleep: this.sleep.asleep,
      stepsLastSecond: this.stepCounter.total(now),
      framesLastSecond: this.frameCounter.total(now),
      ...(this.worker ? { workerStepMsLastSecond: Math.round(this.workerMsCounter.total(now)) } : {}),
      solverPassesLastSecond: this.passCounter.total(now),
      gpuMemory: {
        textures: this.renderer?.info.memory.textures ?? 0,
        geometries: this.renderer?.info.memory.geometries ?? 0,
      },
      rest: {
        checks: this.sleep.checks,
        last: { ...this.sleep.lastSample },
        thresholds: { ...this.sleep.thresholds },
        lastWake: this.sleep.lastWake,
        wakes: this.sleep.wakes,
      },
    };
  }

  /** stats().contact: the setting, and with it on the solver's counts (minGap in pattern units; null before a step). */
  private contactFigures(c: ContactSetting): SimStats['contact'] {
    const counts = c.enabled ? this.solver?.contactStats : null;
    const scale = this.model?.scale ?? 1;
    return {
      enabled: c.enabled,
      thickness: c.thickness,
      contacts: counts ? counts.contacts : null,
      minGap: counts && Number.isFinite(counts.minGap) ? counts.minGap * scale : null,
    };
  }

  /** Applies the store's solver choice now (instead of at the next frame); returns the running solver's registry id. */
  syncSolver(): string {
    this.ensureSolver();
    return (this.solver && this.solverKind) ?? 'none';
  }

  private requireModel(what: string): OrigamiModel {
    if (!this.model) throw new Error(`${what}: no model loaded yet`);
    return this.model;
  }

  /** Makes the solver match the store's choice; false while there is no renderer yet. */
  private ensureSolver(): boolean {
    if (!this.renderer) return false;
    let want = useOrigami.getState().solver;
    let entry = SOLVERS.find((e) => e.id === want);
    if (!entry || (entry.backend === 'worker' && !hasWorker)) want = 'cpu';
    if (this.solver && this.solverKind === want) return true;
    entry = SOLVERS.find((e) => e.id === want);
    this.releaseGpuReads();
    this.solver?.dispose();
    this.gpu = null;
    this.worker = null;
    if (this.solver) this.wake('solver');
    if (entry?.backend === 'gpu') {
      try {
        this.gpu = createGpuSolver(entry.method, this.renderer);
      } catch (e) {
        // No float render targets (old GPU/driver): say so and run on the CPU instead.
        const st = useOrigami.getState();
        st.setError(`The GPU solver could not start (${(e as Error).message}); using the CPU solver.`);
        st.setSolver('cpu');
        want = 'cpu';
      }
    }
    if (entry?.backend === 'worker' && want === entry.id) {
      try {
        this.worker = this.startWorker(entry.method);
      } catch (e) {
        const st = useOrigami.getState();
        st.setError(`The worker solver could not start (${(e as Error).message}); using the main-thread CPU solver.`);
        st.setSolver('cpu');
        want = 'cpu';
      }
    }
    // A GPU solver draws from its own textures: the CPU path's upload textures would sit unused on the GPU.
    if (this.gpu) this.cpuSource.dispose();
    this.solver = this.gpu ?? this.worker ?? createCpuSolver(entry?.backend === 'cpu' ? entry.method : 'explicit');
    if (this.gpu) this.gpu.restListener = this.restListener;
    this.solverKind = want;
    if (this.model) this.loadIntoSolver();
    return true;
  }

  private startWorker(kind: WorkerKind): WorkerSolver {
    const w: WorkerSolver = new WorkerSolver({
      onFrame: (f, current) => {
        if (w === this.worker) this.onWorkerFrame(f, current);
      },
      onFailure: (message) => {
        if (w !== this.worker) return;
        // Plain words on the banner, and the app goes on with the same solver on the main thread.
        const st = useOrigami.getState();
        st.setError(`The worker solver failed (${message}); using the main-thread CPU solver.`);
        st.setSolver('cpu');
        this.ensureSolver();
      },
    }, undefined, kind);
    return w;
  }

  /** A worker frame arrived: count its steps, judge its rest sample, and have the loop draw it. No allocation. */
  private onWorkerFrame(f: WorkerFrame, current: boolean): void {
    const now = performance.now();
    if (f.steps > 0) {
      this.stepsTotal += f.steps;
      this.stepCounter.add(now, f.steps);
      this.workerMsCounter.add(now, f.ms);
      if (!f.explicit) this.windowSteps += f.steps; // stepsPerSecond: free-running only, as on the frame loop
    }
    if (!current) return;
    if (f.steps > 0) {
      this.restScratch.kinetic = f.kinetic;
      this.restScratch.residual = f.residual;
      if (this.sleep.observe(this.restScratch, f.epoch)) {
        // At rest: stop the worker now rather than at the next frame.
        const s = useOrigami.getState();
        this.worker!.setRunning(false, s.stepsPerFrame, this.sleep.epoch);
      }
    }
    // The loop stopped (asleep, paused): one frame to draw what just landed. Not for each chunk of a step(n) while
    // paused: under a software rasterizer every frame drawn is CPU taken from the worker (that step draws on 'done').
    if (f.buf && !this.looping && !f.explicit) this.requestRender();
  }

  /** Worker path, per frame: the newest positions (if any arrived) into the texture; the buffer goes back at once. */
  private uploadWorkerFrame(): void {
    const w = this.worker!;
    const f = w.take();
    if (!f) return;
    const p = f.buf;
    if (p && p.length === this.workerPositions.length) this.workerPositions.set(p);
    w.recycle(f);
    this.uploadChecked(this.workerPositions);
  }

  private loadIntoSolver(): void {
    this.releaseGpuReads();
    this.solver!.load(this.model!);
    this.afterSolverLoad();
  }

  /** The solver has just taken this.model: forward every setting and pin again, and draw its state. */
  private afterSolverLoad(): void {
    this.recoveriesSeen = this.gpu ? this.gpu.health.recoveries : 0;
    this.haltsSeen = this.gpu ? this.gpu.health.halts : 0;
    this.appliedFold = NaN;
    this.appliedParams = null;
    this.appliedContact = null;
    this.appliedPlasticity = null;
    this.appliedStrain = false;
    this.pinsDirty = true;
    this.sync();
    this.requestUpload();
    this.bindTextures();
  }

  private sync(): void {
    const solver = this.solver!;
    const s = useOrigami.getState();
    if (s.params !== this.appliedParams) {
      solver.setParams(s.params);
      this.appliedParams = s.params;
      if (this.model) this.sleep.thresholds = restThresholds(this.model, s.params, { float32: this.gpu !== null });
    }
    if (s.contact !== this.appliedContact) {
      solver.setContact?.(s.contact.enabled ? { thickness: s.contact.thickness } : null);
      this.appliedContact = s.contact;
    }
    if (s.foldPercent !== this.appliedFold) {
      solver.setFoldPercent(s.foldPercent);
      this.appliedFold = s.foldPercent;
    }
    if (s.plasticity !== this.appliedPlasticity) {
      solver.setPlasticity?.(s.plasticity);
      this.appliedPlasticity = s.plasticity;
    }
    if (s.strain !== this.appliedStrain) {
      this.gpu?.setStrainEnabled?.(s.strain);
      this.appliedStrain = s.strain;
      if (!this.gpu) this.requestUpload();
    }
    if (this.pinsDirty) {
      this.pinList = Array.from(this.pins.values());
      solver.setPins(this.pinList);
      this.pinsDirty = false;
      this.fixed.fill(0);
      for (const p of this.pinList) if (!Number.isFinite(p.stiffness ?? Infinity)) this.fixed[p.node] = 1;
    }
  }

  /**
   * Forwards the store's settings, and to a worker the loop's run state, now rather than at the next frame: a worker
   * steps on its own, so a pause, fold or reset must reach it in the order the calls were made.
   */
  private flush(): void {
    if (!this.solver || !this.model || this.solverKind !== useOrigami.getState().solver) return;
    this.sync();
    if (this.worker) {
      const s = useOrigami.getState();
      this.worker.setRunning(this.loopSteps(s), s.stepsPerFrame, this.sleep.epoch);
    }
  }

  /** Whether the frame loop steps the solver: not paused, some steps a frame, not at rest. */
  private loopSteps(s: { paused: boolean; stepsPerFrame: number }): boolean {
    return !s.paused && s.stepsPerFrame > 0 && !this.sleep.asleep;
  }

  private advance(n: number): void {
    this.solver!.step(n);
    this.stepsTotal += n;
    this.stepCounter.add(performance.now(), n);
    this.requestUpload();
  }

  /** CPU path: the rest sample straight from the solver's arrays, once per frame (O(nodes), no readback needed). */
  private checkRestCpu(): void {
    if (this.gpu || !this.model) return;
    const cpu = this.solver as { velocities?: unknown; forces?: unknown };
    if (!(cpu.velocities instanceof Float64Array) || !(cpu.forces instanceof Float64Array)) return;
    cpuRestSample(this.model.nodeMass, cpu.velocities, cpu.forces, this.fixed, this.restScratch);
    this.sleep.observe(this.restScratch, this.sleep.epoch);
  }

  /** WebGL render() calls since the last count, less the `sceneDraws` this frame adds (R3F draws after frame()). */
  private countPasses(now: number, sceneDraws: number): void {
    const r = this.renderer;
    if (!r) return;
    const calls = r.info.render.frame;
    // Calls since the last count include the previous frame's scene draw, counted there as `sceneDraws`.
    this.passCounter.add(now, Math.max(0, calls - this.renderCallsSeen - (this.lastSceneDraws)));
    this.lastSceneDraws = sceneDraws;
    this.renderCallsSeen = calls;
  }
  private lastSceneDraws = 0;

  /**
   * With the frame loop stopped (paused, asleep) a health flag still in flight must reach reportRecoveries, which
   * runs per frame: ask for one frame when the reads settle with a recovery among them.
   */
  private watchHealth(): void {
    const gpu = this.gpu;
    if (!gpu || !this.model || this.healthWatch) return;
    this.healthWatch = true;
    gpu.settleHealth().then(
      () => {
        this.healthWatch = false;
        if (gpu !== this.gpu) return; // replaced (and disposed): its health is gone
        const h = gpu.health;
        if (h.recoveries > this.recoveriesSeen || h.halts > this.haltsSeen) this.requestRender();
      },
      () => {
        this.healthWatch = false;
      },
    );
  }
  private healthWatch = false;

  /**
   * Before the GPU solver drops its model (load, dispose): reset() makes its health monitor forget the flag read in
   * flight ("forgets checks in flight"). Disposing alone left that read marked pending forever, and the
   * settleHealth() of watchHealth then awaited the same settled promise in a loop: microtasks only, so the page
   * never ran a task again (the browser-suite wedge; tests/browser/loadWhileBusy.test.ts).
   */
  private releaseGpuReads(): void {
    this.gpu?.reset();
  }

  /**
   * GPU path: its health monitor caught a NaN/blow-up and restored a good state, or (at the smallest time step) gave
   * up and went back to rest; tell the user once per event, and pause on the latter instead of looping.
   */
  private reportRecoveries(): void {
    if (!this.gpu) return;
    const h = this.gpu.health;
    const n = h.recoveries;
    if (h.halts > this.haltsSeen) {
      this.haltsSeen = h.halts;
      this.recoveriesSeen = n;
      const st = useOrigami.getState();
      st.setPaused(true);
      this.gpu.reset(); // the solver halted at rest until reset: resuming starts from rest
      this.wake('recovery');
      st.setError(
        'The simulation stayed unstable even with a 1024× smaller time step, so it was paused and reset to rest. ' +
          'A softer or nearer pull, softer stiffness or a lower dtFactor avoids it; press play to run again.',
      );
    } else if (n > this.recoveriesSeen) {
      this.recoveriesSeen = n;
      this.wake('recovery');
      useOrigami.getState().setError(
        `The simulation became unstable and was rolled back (${n} time${n === 1 ? '' : 's'}); ` +
          'the solver runs with a smaller time step until it is stable again. Softer stiffness or a lower dtFactor avoids it.',
      );
    }
  }

  /** CPU path: copy the solver's positions into the texture (synchronously when it exposes them). */
  private requestUpload(): void {
    if (this.gpu || !this.solver) return;
    if (this.worker) {
      // Its newest positions come with its next frame; meanwhile redraw the last ones (strain toggled, reset).
      if (this.model && this.workerPositions.length === 3 * this.model.nodeCount) this.uploadChecked(this.workerPositions);
      return;
    }
    const direct = (this.solver as SyncPositions).positions;
    if (direct instanceof Float64Array) {
      this.uploadChecked(direct);
      return;
    }
    if (this.uploadPending) return;
    this.uploadPending = true;
    const solver = this.solver;
    solver.readPositions().then(
      (p) => {
        this.uploadPending = false;
        if (solver === this.solver) this.uploadChecked(p);
      },
      (e: unknown) => {
        this.uploadPending = false;
        useOrigami.getState().setError(`The solver failed: ${(e as Error).message}`);
      },
    );
  }

  private uploadChecked(p: Float64Array): void {
    if (this.boundModel !== this.model) {
      this.boundModel = this.model;
      this.bound = this.model ? blowUpBound(extentOf(this.model.restPositions)) : Infinity;
    }
    const bad = firstOutOfBound(p, this.bound);
    if (bad >= 0) {
      // Never draw a blown-up state (non-finite, or far outside the sheet as the GPU's bound): stop, go back to
      // rest, say so.
      const st = useOrigami.getState();
      st.setPaused(true);
      st.setError(
        `The simulation became unstable (${Number.isFinite(p[bad]) ? 'positions far outside the sheet' : 'non-finite positions'}) ` +
          'and was reset to rest. Try a lower time step factor (dtFactor), softer stiffness or a nearer pull.',
      );
      if (this.worker) {
        // Stop it before the reset, not at the next frame: free-running on, it would diverge again at once.
        this.worker.setRunning(false, st.stepsPerFrame, this.sleep.epoch);
        this.workerPositions.set(this.model!.restPositions);
      }
      this.solver!.reset();
      this.cpuSource.upload(this.model!.restPositions);
      return;
    }
    this.cpuSource.upload(p);
    if (useOrigami.getState().strain) this.uploadCpuStrain(p);
    else if (this.cpuSource.strainTexture) this.cpuSource.uploadStrain(null);
  }

  /** The paper's per-node strain (mean |Δl|/l0 of the node's beams) for the CPU path, into scratch arrays. */
  private uploadCpuStrain(p: Float64Array): void {
    const m = this.model!;
    const beam = beamStrain(m, p, this.beamStrainScratch);
    const node = this.nodeStrainScratch;
    for (let v = 0; v < m.nodeCount; v++) {
      const s = m.nodeBeamStart[v];
      const e = m.nodeBeamStart[v + 1];
      let sum = 0;
      for (let t = s; t < e; t++) sum += beam[m.nodeBeams[t] >> 1];
      node[v] = e > s ? sum / (e - s) : 0;
    }
    this.cpuSource.uploadStrain(node);
  }

  private bindTextures(): void {
    const src: PositionSource = this.gpu ?? this.cpuSource;
    const u = this.uniforms;
    u.uPositions.value = src.positionTexture;
    u.uTexWidth.value = src.textureWidth;
    u.uStrain.value = src.strainTexture;
    u.uStrainOn.value = useOrigami.getState().strain && src.strainTexture !== null;
  }
}

/** Options of Simulation.load: the name in messages, the format (detected when absent), the example id. */
export interface LoadOptions {
  filename?: string;
  format?: PatternFormat;
  id?: string | null;
}

/** Text above this many characters is refused by loadAsync unless asked for (about 32 MB of ASCII). */
export const MAX_IMPORT_CHARS = 32 * 1024 * 1024;

function loadName(opts: LoadOptions): string | undefined {
  return opts.filename ?? (opts.format ? `pattern.${opts.format}` : undefined);
}

function checkText(text: unknown, filename: string | undefined, allowLarge: boolean): asserts text is string {
  if (typeof text !== 'string' || text.length === 0) throw new Error('load: expected the file contents as a non-empty string');
  if (!allowLarge && text.length > MAX_IMPORT_CHARS) {
    const mb = (n: number) => `${(n / (1024 * 1024)).toFixed(1)} MB`;
    throw new Error(
      `${filename ?? 'pattern'}: ${mb(text.length)} is over the ${mb(MAX_IMPORT_CHARS)} import limit (so large a pattern ` +
        'may take minutes); choose "Import anyway" to load it (API: load(text, format, { allowLarge: true }))',
    );
  }
}

function checkVertex(model: OrigamiModel, v: number, what: string): void {
  if (!Number.isInteger(v) || v < 0 || v >= model.nodeCount) {
    throw new Error(`${what}: vertex must be an integer index 0…${model.nodeCount - 1}, got ${String(v)}`);
  }
}

function describeError(e: unknown, filename: string | undefined): string {
  const msg = e instanceof Error ? e.message : String(e);
  // FoldError messages already name the file/field; add the file name when a plain Error lacks it.
  if (filename && !msg.includes(filename) && !(e instanceof Error && e.name === 'FoldError')) {
    return `${filename}: ${msg}`;
  }
  return msg;
}

/** The app's one simulation. */
export const simulation = new Simulation();
