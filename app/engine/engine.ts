// The engine: the current model, the backend that steps it, pins, sleep and the frame loop's policy, with the
// backend injected (app/engine/backend.ts) and settings read from a store port (settings.ts). Framework-free:
// the app builds one with createEngine at start-up (app/main.tsx); node tests build one on a fake backend.
import { detectFormat } from '../fold/format.ts';
import type { ImportSettings } from '../fold/import.ts';
import type { CreasePattern } from '../fold/types.ts';
import type { OrigamiModel, SolverParams } from '../model/types.ts';
import type { PlasticityOptions } from '../model/plasticity.ts';
import { createImportClient, ImportCancelled, type ImportClient } from '../worker/importClient.ts';
import { importAndCompile } from '../worker/importProtocol.ts';
import type { BackendFactories, BackendHooks, SolverBackend } from './backend.ts';
import { CpuDrawing } from './cpuDrawing.ts';
import { HealthReports } from './health.ts';
import { checkImportSettings, checkText, describeError, ImportQueue, loadName, type LoadOptions } from './loading.ts';
import { checkVertex, PinSet } from './pins.ts';
import type { ContactSetting, EngineSettings, SettingsStore } from './settings.ts';
import { restThresholds, settingsChange, SleepController, type RestSample, type WakeReason } from './sleep.ts';
import { SOLVERS, type Backend, type SolverId } from './solvers.ts';
import { StatsCollector, type SimStats } from './stats.ts';

/** Where the engine's CPU positions are drawn, and the renderer's counters (app/display/engineDisplay.ts). */
export interface EngineDisplay {
  /** A model of `nodeCount` nodes: the upload textures sized for it. */
  resize(nodeCount: number): void;
  /** Positions (xyz per node, internal frame) into the upload texture. */
  upload(positions: ArrayLike<number>): void;
  /** Per-node strain into the strain texture; null turns it off. */
  uploadStrain(strain: ArrayLike<number> | null): void;
  /** Whether the upload path has a strain texture now. */
  readonly hasUploadStrain: boolean;
  /** Points the materials at a backend's own textures, or (null) at the upload textures. */
  bind(textures: object | null, strainOn: boolean): void;
  /** Frees the upload textures (a backend with its own textures is running). */
  releaseUploads(): void;
  /** Render calls so far (WebGL render()s), for the solver-pass count. */
  renderCalls(): number;
  /** Textures and geometries alive on the GPU. */
  memory(): { textures: number; geometries: number };
}

export interface EngineOptions {
  /** The backends by where they run; `cpu` is required (the fallback). */
  backends: BackendFactories;
  settings: SettingsStore;
  /** Where CPU positions are drawn (default: nowhere, as in node tests). */
  display?: EngineDisplay;
  /** Imports off the main thread (default: a worker where there is one, else inline). */
  importer?: ImportClient;
  /** Milliseconds, for the per-second counters (default performance.now). */
  now?: () => number;
}

/** The messages of a backend that could not start, by backend. */
const START_FAILED: Record<Exclude<Backend, 'cpu'>, (message: string) => string> = {
  gpu: (m) => `The GPU solver could not start (${m}); using the CPU solver.`,
  worker: (m) => `The worker solver could not start (${m}); using the main-thread CPU solver.`,
};

/** A display that draws nothing: node, tests. */
export const NO_DISPLAY: EngineDisplay = {
  resize: () => undefined,
  upload: () => undefined,
  uploadStrain: () => undefined,
  hasUploadStrain: false,
  bind: () => undefined,
  releaseUploads: () => undefined,
  renderCalls: () => 0,
  memory: () => ({ textures: 0, geometries: 0 }),
};

export function createEngine(options: EngineOptions): Engine {
  return new Engine(options);
}

export class Engine {
  private readonly backends: BackendFactories;
  private readonly store: SettingsStore;
  private readonly now: () => number;
  private readonly display: EngineDisplay;
  /** attach() was called: backends can be built. */
  private attached = false;
  private backend: SolverBackend | null = null;
  private backendChoice: SolverId | null = null;
  private readonly imports: ImportQueue;
  private model: OrigamiModel | null = null;
  /** The user's import settings (the panel's "import" folder); every load uses them. */
  private importSettings: ImportSettings = {};
  /** The text and options of the pattern shown, so that new import settings can import it again. */
  private source: { text: string; opts: LoadOptions } | null = null;
  private readonly pins = new PinSet();
  private readonly counters = new StatsCollector();
  private readonly drawing: CpuDrawing;
  private readonly health: HealthReports;
  private readonly sleep = new SleepController(2);
  private readonly restScratch: RestSample = { kinetic: 0, residual: 0 };

  // What the backend was last told, to forward only changes.
  private appliedFold = NaN;
  private appliedParams: SolverParams | null = null;
  private appliedContact: ContactSetting | null = null;
  private appliedPlasticity: PlasticityOptions | null = null;
  private appliedStrain = false;

  /** frame() asked for the next frame (the loop runs): positions arriving then need no extra request. */
  private looping = false;
  private requestFrame: (() => void) | null = null;
  private projector: ((vertex: number) => [number, number]) | null = null;
  private readonly unsubscribe: () => void;
  private readyResolve: (() => void) | null = null;
  /** Resolves once a display is attached, a model is loaded and one frame has been drawn. */
  readonly ready: Promise<void> = new Promise((res) => {
    this.readyResolve = res;
  });

  constructor(options: EngineOptions) {
    this.backends = options.backends;
    this.store = options.settings;
    this.now = options.now ?? (() => performance.now());
    this.display = options.display ?? NO_DISPLAY;
    this.drawing = new CpuDrawing(this.display, {
      backend: () => this.backend,
      model: () => this.model,
      settings: () => this.settings,
      epoch: () => this.sleep.epoch,
    });
    this.health = new HealthReports({
      backend: () => this.backend,
      hasModel: () => this.model !== null,
      settings: () => this.settings,
      wake: (reason) => this.wake(reason),
      requestRender: () => this.requestRender(),
    });
    this.imports = new ImportQueue(options.importer ?? createImportClient(), this.store);
    // Every settings change wakes the solver or at least asks for a frame, even while the loop is stopped.
    this.unsubscribe = this.store.subscribe((next, prev) => {
      const change = settingsChange(prev, next);
      if (change === 'render') this.requestRender();
      else if (change) this.wake(change);
      if (change && change !== 'solver') this.flush();
    });
  }

  private get settings(): EngineSettings {
    return this.store.getState();
  }

  /** Called once the display can draw (the WebGL renderer exists): the first backend is built. */
  attach(): void {
    this.attached = true;
    this.counters.startPasses(this.display.renderCalls());
    this.ensureBackend();
  }

  /** Stops listening to the settings and disposes the backend. */
  dispose(): void {
    this.unsubscribe();
    this.backend?.dispose();
    this.backend = null;
    this.backendChoice = null;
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
   * naming the file/field/index) goes to the settings and is thrown, and the previous model stays.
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
   * As load(), with the import and compile off the main thread, so the page keeps drawing through a huge or hostile
   * file; the settings' `importing` shows its progress and cancelImport() ends it. Loads take effect in the order
   * asked. Text over MAX_IMPORT_CHARS is refused unless `allowLarge`.
   */
  async loadAsync(text: string, opts: LoadOptions & { allowLarge?: boolean } = {}): Promise<OrigamiModel> {
    const filename = loadName(opts);
    try {
      checkText(text, filename, opts.allowLarge ?? false);
      const { fold, model, warnings } = await this.imports.run(text, filename, opts.format, this.importSettings);
      return this.install(fold, model, warnings, filename, { text, opts: { filename: opts.filename, format: opts.format, id: opts.id } });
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
    this.importSettings = checkImportSettings(settings);
    const src = this.source;
    return src ? this.loadAsync(src.text, { ...src.opts, allowLarge: true }) : null;
  }

  /** Ends every import in progress or queued (their loadAsync promises reject); the model shown stays. */
  cancelImport(): void {
    this.imports.cancel();
  }

  /**
   * Shows a compiled pattern. The backend takes the new model first: if it refuses (a texture too large, a driver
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
    if (this.backend) {
      try {
        this.backend.load(model);
      } catch (e) {
        if (previous) this.loadIntoBackend();
        throw e;
      }
    }
    this.model = model;
    this.source = source;
    this.pins.reset(model.nodeCount);
    const format = source.opts.format ?? detectFormat(source.text, filename);
    this.settings.setCurrent({ id: source.opts.id ?? null, name: filename ?? 'pattern', format, pattern: fold, model, warnings });
    this.display.resize(model.nodeCount);
    this.drawing.resize(model);
    this.display.upload(model.restPositions);
    if (this.backend) this.afterBackendLoad();
    this.wake('load');
    return model;
  }

  /** A load failed: the message (plain words, naming the file) goes to the banner and is returned as the error. */
  private loadFailed(e: unknown, filename: string | undefined): Error {
    const message = describeError(e, filename);
    this.settings.setError(message);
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

  /** Puts a plain-words message on the error banner (settings.lastError). */
  reportError(message: string): void {
    this.settings.setError(message);
  }

  /** Back to the rest state (pins kept). */
  reset(): void {
    this.flush();
    this.backend?.reset();
    this.drawing.request();
    this.wake('reset');
  }

  /**
   * Resolves once the backend has handled every call made before this one: at once on the main thread; off-thread,
   * on its answer to a read (it handles messages in order), so every frame it posted before has arrived and counted.
   */
  async settled(): Promise<void> {
    await this.backend?.settled?.();
  }

  /** Per rendered frame: forward changed settings, step unless paused, refresh the texture. No allocation. */
  frame(): void {
    if (!this.ensureBackend() || !this.model) return;
    const b = this.backend!;
    const s = this.settings;
    this.sync();
    const now = this.now();
    const stepping = this.loopSteps(s);
    if (b.run) {
      // An off-thread backend steps on its own core; here only its run state (sent on change) and its newest positions.
      b.run(stepping, s.stepsPerFrame, this.sleep.epoch);
      const p = b.takeArrived?.();
      if (p) this.drawing.draw(p);
    } else if (stepping) {
      this.advance(s.stepsPerFrame, true);
      this.checkRestSync();
    }
    this.counters.frame(now);
    this.bindTextures();
    this.health.report();
    this.countPasses(now, 1);
    this.looping = stepping && !this.sleep.asleep;
    if (this.looping) this.requestRender();
    else {
      // The loop stops after this frame: no rate to report until it runs again.
      this.counters.loopStopped();
      this.health.watch();
    }
    if (this.counters.frames === 2 && this.readyResolve) {
      this.readyResolve();
      this.readyResolve = null;
    }
  }

  /**
   * Runs n steps now (paused or not) and refreshes what the mesh draws. Resolves once they are taken: at once on the
   * main thread, on the backend's reply off-thread (the main thread never waits on it). Bad arguments throw.
   */
  step(n: number): Promise<void> {
    if (!Number.isInteger(n) || n < 0) throw new Error(`step: n must be a non-negative integer, got ${String(n)}`);
    if (!this.ensureBackend() || !this.model) throw new Error('step: no model loaded yet');
    this.flush();
    const b = this.backend!;
    if (b.stepAsync) {
      const done = b.stepAsync(n);
      this.wake('step');
      return done.then(() => this.requestRender());
    }
    // Chunks keep each backend call bounded; the caller awaits the whole.
    for (let done = 0; done < n; ) {
      const k = Math.min(1000, n - done);
      this.advance(k, false);
      done += k;
    }
    this.bindTextures();
    this.countPasses(this.now(), 0);
    this.wake('step');
    this.health.watch();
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

  /** The max beam strain now from the backend's own reduction (GPU: no positions read back); null elsewhere. */
  gpuMaxStrain(): Promise<number> | null {
    return this.backend?.maxStrain && this.model ? this.backend.maxStrain() : null;
  }

  /** The backend's positions (xyz per node, internal frame, a fresh array) and the model they belong to. */
  async readState(what = 'readState'): Promise<{ model: OrigamiModel; positions: Float64Array }> {
    if (!this.ensureBackend() || !this.model) throw new Error(`${what}: no model loaded yet`);
    let model = this.model;
    let p: Float64Array;
    for (;;) {
      const backend = this.backend!;
      try {
        p = await backend.readPositions();
      } catch (e) {
        // A backend replaced (solver switch) or failed mid-read: read whichever backend runs now.
        if (backend !== this.backend && this.backend) continue;
        throw e;
      }
      // A load or solver switch while the read was in flight: read the pattern now shown, not a mix of two.
      if (model === this.model && backend === this.backend) break;
      model = this.model;
    }
    return { model, positions: p };
  }

  /**
   * Puts the model in the given state (xyz per node, internal frame, as readState gives it) with zero velocity and
   * redraws: undo's restore. Refused for another model's state or a backend without setState.
   */
  setState(model: OrigamiModel, positions: Float64Array): void {
    if (!this.ensureBackend() || !this.model) throw new Error('setState: no model loaded yet');
    if (model !== this.model) throw new Error('setState: the state is of another pattern than the one shown');
    if (positions.length !== 3 * model.nodeCount) {
      throw new Error(`setState: expected ${3 * model.nodeCount} coordinates (3 per node), got ${positions.length}`);
    }
    const b = this.backend!;
    if (!b.setState) throw new Error(`setState: the ${this.backendChoice} solver cannot be set to a state`);
    this.flush();
    b.setState(positions);
    this.drawing.request();
    this.wake('reset');
  }

  /** Pins (stiffness undefined) or pulls a FOLD vertex toward a target given in pattern coordinates. */
  pin(vertex: number, target: readonly number[], stiffness?: number): void {
    this.pins.set(this.requireModel('pin'), vertex, target, stiffness);
    this.wake('pins');
  }

  unpin(vertex: number): boolean {
    const had = this.pins.delete(this.requireModel('unpin'), vertex);
    this.wake('pins');
    return had;
  }

  stats(): SimStats {
    return this.counters.build(this.now(), {
      settings: this.settings,
      model: this.model,
      backend: this.backend,
      solverId: this.backend ? this.backendChoice : null,
      pins: this.pins.size,
      sleep: this.sleep,
      gpuMemory: this.display.memory(),
    });
  }

  /** Applies the settings' solver choice now (instead of at the next frame); returns the running solver's registry id. */
  syncSolver(): string {
    this.ensureBackend();
    return (this.backend && this.backendChoice) ?? 'none';
  }

  private requireModel(what: string): OrigamiModel {
    if (!this.model) throw new Error(`${what}: no model loaded yet`);
    return this.model;
  }

  /** Makes the backend match the settings' choice; false until attach(). */
  private ensureBackend(): boolean {
    if (!this.attached) return false;
    let want = this.settings.solver;
    let entry = SOLVERS.find((e) => e.id === want);
    if (!entry || (entry.backend !== 'cpu' && !this.backends[entry.backend])) want = 'cpu';
    if (this.backend && this.backendChoice === want) return true;
    entry = SOLVERS.find((e) => e.id === want);
    this.backend?.dispose();
    const hadBackend = this.backend !== null;
    this.backend = null;
    if (hadBackend) this.wake('solver');
    let b: SolverBackend | null = null;
    if (entry && entry.backend !== 'cpu') {
      try {
        b = this.backends[entry.backend]!(entry.method, this.hooksFor(() => b));
      } catch (e) {
        // No float render targets (old GPU/driver), no worker: say so and run on the main-thread CPU instead.
        const st = this.settings;
        st.setError(START_FAILED[entry.backend]((e as Error).message));
        st.setSolver('cpu');
        want = 'cpu';
      }
    }
    if (!b) b = this.backends.cpu(entry?.backend === 'cpu' ? entry.method : 'explicit', this.hooksFor(() => b));
    // A backend with its own textures draws from them: the upload textures would sit unused on the GPU.
    if (b.textures) this.display.releaseUploads();
    this.backend = b;
    this.backendChoice = want;
    if (this.model) this.loadIntoBackend();
    return true;
  }

  /** The hooks of one backend: calls from it are dropped once another has replaced it. */
  private hooksFor(self: () => SolverBackend | null): BackendHooks {
    const live = () => self() !== null && self() === this.backend;
    return {
      epoch: () => this.sleep.epoch,
      rest: (kinetic, residual, epoch) => {
        if (!live()) return false;
        this.restScratch.kinetic = kinetic;
        this.restScratch.residual = residual;
        const atRest = this.sleep.observe(this.restScratch, epoch);
        // At rest: stop a free-running backend now rather than at the next frame.
        if (atRest) this.backend!.run?.(false, this.settings.stepsPerFrame, this.sleep.epoch);
        return atRest;
      },
      stepped: (n, ms, loop) => {
        if (!live()) return;
        const now = this.now();
        this.counters.steps(now, n, loop);
        this.counters.workerMs(now, ms);
      },
      arrived: (loop) => {
        // The loop stopped (asleep, paused): one frame to draw what just landed. Not for each chunk of a step(n) while
        // paused: under a software rasterizer every frame drawn is CPU taken from the worker (that step draws on 'done').
        if (live() && loop && !this.looping) this.requestRender();
      },
      failed: (message) => {
        if (!live()) return;
        // Plain words on the banner, and the app goes on with the same method's fallback on the main thread.
        const st = this.settings;
        st.setError(`The ${this.backend!.backend} solver failed (${message}); using the main-thread CPU solver.`);
        st.setSolver('cpu');
        this.ensureBackend();
      },
    };
  }

  private loadIntoBackend(): void {
    this.backend!.load(this.model!);
    this.afterBackendLoad();
  }

  /** The backend has just taken this.model: forward every setting and pin again, and draw its state. */
  private afterBackendLoad(): void {
    this.health.seen(this.backend!);
    this.appliedFold = NaN;
    this.appliedParams = null;
    this.appliedContact = null;
    this.appliedPlasticity = null;
    this.appliedStrain = false;
    this.pins.dirty = true;
    this.sync();
    this.drawing.request();
    this.bindTextures();
  }

  private sync(): void {
    const b = this.backend!;
    const s = this.settings;
    if (s.params !== this.appliedParams) {
      b.setParams(s.params);
      this.appliedParams = s.params;
      if (this.model) this.sleep.thresholds = restThresholds(this.model, s.params, { float32: b.float32 });
    }
    if (s.contact !== this.appliedContact) {
      b.setContact(s.contact.enabled ? { thickness: s.contact.thickness } : null);
      this.appliedContact = s.contact;
    }
    if (s.foldPercent !== this.appliedFold) {
      b.setFoldPercent(s.foldPercent);
      this.appliedFold = s.foldPercent;
    }
    if (s.plasticity !== this.appliedPlasticity) {
      b.setPlasticity(s.plasticity);
      this.appliedPlasticity = s.plasticity;
    }
    if (s.strain !== this.appliedStrain) {
      b.setStrain(s.strain);
      this.appliedStrain = s.strain;
      if (!b.textures) this.drawing.request();
    }
    if (this.pins.dirty) b.setPins(this.pins.take());
  }

  /**
   * Forwards the settings, and to an off-thread backend the loop's run state, now rather than at the next frame: it
   * steps on its own, so a pause, fold or reset must reach it in the order the calls were made.
   */
  private flush(): void {
    if (!this.backend || !this.model || this.backendChoice !== this.settings.solver) return;
    this.sync();
    const s = this.settings;
    this.backend.run?.(this.loopSteps(s), s.stepsPerFrame, this.sleep.epoch);
  }

  /** Whether the frame loop steps the solver: not paused, some steps a frame, not at rest. */
  private loopSteps(s: { paused: boolean; stepsPerFrame: number }): boolean {
    return !s.paused && s.stepsPerFrame > 0 && !this.sleep.asleep;
  }

  private advance(n: number, loop: boolean): void {
    this.backend!.step(n);
    this.counters.steps(this.now(), n, loop);
    this.drawing.request();
  }

  /** Main-thread CPU: the rest sample straight from the solver's arrays, once per frame (no readback needed). */
  private checkRestSync(): void {
    const b = this.backend!;
    if (!this.model || !b.restSample?.(this.pins.fixed, this.restScratch)) return;
    this.sleep.observe(this.restScratch, this.sleep.epoch);
  }

  private countPasses(now: number, sceneDraws: number): void {
    if (this.attached) this.counters.passes(now, this.display.renderCalls(), sceneDraws);
  }

  private bindTextures(): void {
    this.display.bind(this.backend?.textures ?? null, this.settings.strain);
  }
}
