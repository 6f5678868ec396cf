// The GPU solver host: WebGL2 float textures through three's renderer, no CPU readback per step. It owns the model
// textures, the state ping-pong, the crease pass, pins, health, strain, contact, readback and the rest metric, and
// runs a method's table of passes (methods/: explicit, FIRE, heavy ball, settle). Same physics as the CPU host
// (app/model/cpuIntegrator.ts) in float32, the position update compensated (Kahan) so slow creep is not lost.
import type { DataTexture, Texture, WebGLRenderer, WebGLRenderTarget } from 'three';
import { DEFAULT_PARAMS, type OrigamiModel, type Pin, type Solver, type SolverParams } from '../model/types.ts';
import { dtRule, pullTimeStep, type DtRule } from '../model/dt.ts';
import { blowUpBound } from '../model/blowUp.ts';
import { checkPlasticity, type PlasticityOptions } from '../model/plasticity.ts';
import creaseShader from '../shaders/crease.frag.glsl?raw';
import copyShader from '../shaders/copy.frag.glsl?raw';
import strainShader from '../shaders/strain.frag.glsl?raw';
import pinSnapShader from '../shaders/pinSnap.frag.glsl?raw';
import restShader from '../shaders/restMetric.frag.glsl?raw';
import { FullScreenPass } from './FullScreenPass.ts';
import { HealthMonitor, type SolverHealth } from './HealthMonitor.ts';
import type { BadVerdict } from './dtAdaptation.ts';
import { makeFloatTarget, PingPong } from './PingPong.ts';
import { packModel, type PackedModel } from './packModel.ts';
import { PinTable } from './PinTable.ts';
import { Reduction } from './Reduction.ts';
import { dataTexture } from './dataTexture.ts';
import { needsTwoFloatHinge, twoFloatUniforms, withTwoFloat } from './twoFloat.ts';
import type { PositionSource } from './types.ts';
import { ReadbackCounter } from './readback.ts';
import { GpuContact } from './GpuContact.ts';
import type { ContactOptions, ContactStats } from '../model/contact.ts';
import { faceStiffness } from '../model/creaseConstants.ts';
import { paramsChanged } from '../model/restartRule.ts';
import type { Binding } from './passTable.ts';
import type { GpuMethod } from './methods/method.ts';
import { ExplicitMethod } from './methods/explicit.ts';
import { CREASE_INPUTS } from './methods/hostPasses.ts';

export interface GpuSolverOptions {
  /** Steps between health checks (NaN / blow-up reduction + snapshot). */
  healthInterval?: number;
  /** Steps between rest-metric checks while a restListener is set (app/engine/sleep.ts). */
  restInterval?: number;
}

/**
 * Receives the rest metric (max ½m|v|² and max |F| over the free nodes) read back asynchronously. `tag()` is asked
 * when a check is ISSUED and handed back with its result, so the listener can drop results issued before a change.
 */
export interface RestListener {
  tag(): number;
  sample(kinetic: number, residual: number, tag: number): void;
}

interface RestResources {
  loaded: Loaded;
  perNode: WebGLRenderTarget;
  max: Reduction;
  pending: boolean;
}

/** Per-model GPU resources, for the passes of every method run on them. */
export interface Loaded {
  model: OrigamiModel;
  packed: PackedModel;
  textures: Record<
    | 'rest'
    | 'zero'
    | 'adjacency'
    | 'info'
    | 'beamEntries'
    | 'creaseNodes'
    | 'creaseInfo'
    | 'creaseInitial'
    | 'creaseZero'
    | 'creaseEntries'
    | 'faceEntries',
    Texture
  >;
  /** pos (0), vel (1), and with compensated positions the low part x could not hold (2) */
  state: PingPong;
  /** angle (0), flap-i force (1), flap-l force (2) */
  crease: PingPong;
  strain: WebGLRenderTarget | null;
  health: HealthMonitor;
  pins: PinTable;
  /** Blow-up bound on |coordinate|, internal frame. */
  bound: number;
  /** setState's input (positions as the rest texture lays them out), made on first use. */
  stateUpload: DataTexture | null;
}

export class GpuSolver<M extends GpuMethod = GpuMethod> implements Solver, PositionSource {
  readonly renderer: WebGLRenderer;
  /** How a step moves the state: a pass table and its rules (methods/). */
  readonly method: M;
  private readonly healthInterval: number;
  params: SolverParams = { ...DEFAULT_PARAMS };
  foldFraction = 0;
  /** Plastic creases, or null: off (crease.frag.glsl uPlastic 0, the elastic pass). */
  private plasticity: PlasticityOptions | null = null;
  /** The next crease pass starts θ_p from the rest angles (plasticity just turned on). */
  private plasticFresh = false;
  loaded: Loaded | null = null;
  /** The paper's dt for the model, params and pulls (the method's timeStep starts from it). */
  dt = 0;
  /** The dt rule's model/params part (setParams); the pulls join it on setPins (app/model/dt.ts). */
  private dtRule: DtRule | null = null;
  private dtPins: readonly Pin[] = [];
  /** Pull (node, |k|) pairs of the last setPins, to tell a changed set of pulls from moved targets. */
  private pullKey = new Float64Array(0);
  private pullKeyLength = 0;
  /** A health check came back bad at the floor scale: the state is at rest and step() does nothing until reset(). */
  private halted = false;
  private strainEnabled = false;
  /** The strain target holds the current state's strain (a state-writing pass clears it). */
  strainFresh = false;
  private pinsToSnap = false;
  private readonly creasePass: FullScreenPass;
  private readonly creasePassPrecise: FullScreenPass;
  /** PRECISE without the two-float hinge block, for when no crease kind needs it (crease.frag.glsl). */
  private readonly creasePassPreciseF32Hinge: FullScreenPass;
  /** The three above, indexed by runCreasePass's variant (made once: the step picks one without allocating). */
  private readonly plainCreasePasses: readonly [FullScreenPass, FullScreenPass, FullScreenPass];
  private readonly copy1: FullScreenPass;
  private readonly copy2: FullScreenPass;
  private readonly copy3: FullScreenPass;
  private readonly strainPass: FullScreenPass;
  private readonly pinSnapPass: FullScreenPass;
  private readonly pinSnapPassPlain: FullScreenPass;
  /** The CONTACT variants of the crease passes, in the same order (self-contact on). */
  private readonly contactCreasePasses: [FullScreenPass, FullScreenPass, FullScreenPass];
  /** Self-contact (GpuContact.ts), or null: off, and no pass of it runs (the step is exactly the one without). */
  contact: GpuContact | null = null;
  /** This step's contact pair forces (CONTACT_PASS), or null. */
  contactForces: Texture | null = null;
  private contactOptions: ContactOptions | null = null;
  /** The pins as given (with contact on, fixed ones are applied as stiff pulls: effectivePins). */
  private givenPins: readonly Pin[] = [];
  /**
   * Kahan-compensated position update (default): float32 x += dt·v drops any update below half an ulp of x, and
   * the paper's over-damped creep toward rest gets that small long before it is converged (app/gpgpu/README.md).
   * false: the plain update with two state attachments, kept for comparisons. Takes effect at the next load().
   * Every integrating pass honours it; with the method's preciseGeometry, true also gives the precise geometry.
   */
  compensatedPositions = true;
  private readonly probe = new Float32Array(4);
  /** Set by the solver host to get rest samples; null: no rest metric passes at all. */
  restListener: RestListener | null = null;
  private readonly restInterval: number;
  private restPass: FullScreenPass | null = null;
  private rest: RestResources | null = null;
  private readonly restBuffer = new Float32Array(4);
  /** readMaxStrain's 1×1 result and the read in flight (its passes use the rest metric's targets). */
  private readonly figureBuffer = new Float32Array(4);
  private figureRead: Promise<number> | null = null;
  /** Every readback this solver issues, counted by purpose (stats().gpuReadback). */
  readonly readback: ReadbackCounter;
  /** Rest-metric reductions run (each is 1 + Reduction levels passes and one 1×1 async read). */
  restChecks = 0;
  /** Steps since load/reset. */
  steps = 0;

  /** `method` defaults to the paper's explicit scheme (methods/explicit.ts). */
  constructor(renderer: WebGLRenderer, options: GpuSolverOptions = {}, method?: M) {
    const gl = renderer.getContext();
    if (!(typeof WebGL2RenderingContext !== 'undefined' && gl instanceof WebGL2RenderingContext)) {
      throw new Error('GpuSolver needs a WebGL2 context');
    }
    if (!renderer.extensions.has('EXT_color_buffer_float')) {
      throw new Error('GpuSolver needs EXT_color_buffer_float (render to RGBA32F)');
    }
    this.renderer = renderer;
    this.readback = new ReadbackCounter(renderer);
    this.healthInterval = Math.max(1, Math.floor(options.healthInterval ?? 64));
    this.restInterval = Math.max(1, Math.floor(options.restInterval ?? 32));
    this.method = method ?? (new ExplicitMethod() as GpuMethod as M);
    const u = () => ({ value: null as unknown });
    const creaseUniforms = () => ({
      uPos: u(), uCreaseNodes: u(), uCreaseInfo: u(), uAnglePrev: u(),
      uCount: { value: 0 }, uKFold: { value: 0 }, uKFacet: { value: 0 }, uFoldFraction: { value: 0 },
      uPlastic: { value: 0 }, uYield: { value: 0 }, uPlasticFresh: { value: false },
    });
    this.creasePass = new FullScreenPass(creaseShader, creaseUniforms());
    const preciseUniforms = () => ({
      ...creaseUniforms(), uLo: u(), uTwoFloatFold: { value: true }, uTwoFloatFacet: { value: true }, ...twoFloatUniforms(),
    });
    this.creasePassPrecise = new FullScreenPass(withTwoFloat(creaseShader), preciseUniforms(), { PRECISE: 1 });
    this.creasePassPreciseF32Hinge = new FullScreenPass(
      withTwoFloat(creaseShader), preciseUniforms(), { PRECISE: 1, FLOAT32_HINGE: 1 },
    );
    this.plainCreasePasses = [this.creasePass, this.creasePassPrecise, this.creasePassPreciseF32Hinge];
    const copyUniforms = () => ({ uSrc0: u(), uSrc1: u() });
    this.copy1 = new FullScreenPass(copyShader, copyUniforms(), { OUTPUTS: 1 });
    this.copy2 = new FullScreenPass(copyShader, copyUniforms(), { OUTPUTS: 2 });
    this.copy3 = new FullScreenPass(copyShader, copyUniforms(), { OUTPUTS: 3 });
    this.strainPass = new FullScreenPass(strainShader, {
      uPos: u(), uAdjacency: u(), uBeamEntries: u(), uCount: { value: 0 },
    });
    const pinUniforms = () => ({ uPos: u(), uVel: u(), uLo: u(), uInfo: u(), uPins: u(), uCount: { value: 0 } });
    this.pinSnapPass = new FullScreenPass(pinSnapShader, pinUniforms(), { COMPENSATED: 1 });
    this.pinSnapPassPlain = new FullScreenPass(pinSnapShader, pinUniforms());
    const hinge = () => ({ uHinge: u(), uT: { value: 0 }, uKappa: { value: 0 } });
    this.contactCreasePasses = [
      new FullScreenPass(creaseShader, { ...creaseUniforms(), ...hinge() }, { CONTACT: 1 }),
      new FullScreenPass(withTwoFloat(creaseShader), { ...preciseUniforms(), ...hinge() }, { PRECISE: 1, CONTACT: 1 }),
      new FullScreenPass(
        withTwoFloat(creaseShader), { ...preciseUniforms(), ...hinge() }, { PRECISE: 1, FLOAT32_HINGE: 1, CONTACT: 1 },
      ),
    ];
  }

  // ---- PositionSource ----
  get positionTexture(): Texture {
    return this.need().state.read.textures[0];
  }
  get strainTexture(): Texture | null {
    const l = this.loaded;
    if (!l || !this.strainEnabled || !l.strain) return null;
    if (!this.strainFresh) this.compute(() => this.runStrain(l));
    return l.strain.texture;
  }
  get textureWidth(): number {
    return this.need().packed.restPositions.layout.width;
  }
  get textureHeight(): number {
    return this.need().packed.restPositions.layout.height;
  }

  /** Recoveries from NaN / blow-up so far, and the dt and damping the solver now runs with. */
  get health(): Readonly<SolverHealth> {
    return this.need().health.state;
  }
  /** The time step one step() advances by (the paper's rule, times the health monitor's dt scale). */
  get timeStep(): number {
    return this.method.timeStep(this.dt) * (this.loaded?.health.state.dtScale ?? 1);
  }
  get currentParams(): Readonly<SolverParams> {
    return this.params;
  }

  // ---- Solver ----
  load(model: OrigamiModel): void {
    const packed = packModel(model); // may throw: the model loaded before stays whole until this succeeds
    this.disposeModel();
    const tex = (p: PackedModel[keyof PackedModel]) => {
      if (typeof p === 'number') throw new Error('unreachable');
      return dataTexture(p.data, p.layout.width, p.layout.height);
    };
    const nodeLayout = packed.restPositions.layout;
    const creaseLayout = packed.creaseNodes.layout;
    const textures: Loaded['textures'] = {
      rest: tex(packed.restPositions),
      zero: dataTexture(new Float32Array(nodeLayout.width * nodeLayout.height * 4), nodeLayout.width, nodeLayout.height),
      adjacency: tex(packed.nodeAdjacency),
      info: tex(packed.nodeInfo),
      beamEntries: tex(packed.beamEntries),
      creaseNodes: tex(packed.creaseNodes),
      creaseInfo: tex(packed.creaseInfo),
      creaseInitial: tex(packed.creaseInitial),
      creaseZero: dataTexture(
        new Float32Array(creaseLayout.width * creaseLayout.height * 4), creaseLayout.width, creaseLayout.height,
      ),
      creaseEntries: tex(packed.creaseEntries),
      faceEntries: tex(packed.faceEntries),
    };
    // Every integrating pass (node.frag.glsl, the relaxations' fireUpdate.frag.glsl) has a COMPENSATED variant
    // that writes all three outputs: a draw that leaves an attachment unwritten is lost under ANGLE/SwiftShader.
    const compensated = this.compensatedPositions;
    const state = new PingPong(nodeLayout.width, nodeLayout.height, compensated ? 3 : 2);
    const crease = new PingPong(creaseLayout.width, creaseLayout.height, 3);
    // Blow-up bound: far outside anything a sheet of this size reaches by folding or pulling.
    const bound = blowUpBound(packed.extent);
    const health = new HealthMonitor(
      this.renderer, nodeLayout, creaseLayout, model.nodeCount, model.creaseCount, bound, this.copy2, this.copy1,
      textures.zero, textures.creaseZero, this.readback,
    );
    this.loaded = {
      model, packed, textures, state, crease, health, bound,
      strain: null,
      stateUpload: null,
      pins: new PinTable(packed.nodeInfo.data, textures.info as DataTexture),
    };
    this.dtPins = [];
    this.pullKeyLength = 0;
    if (this.strainEnabled) this.loaded.strain = makeFloatTarget(nodeLayout.width, nodeLayout.height);
    this.givenPins = [];
    this.rebuildContact();
    this.setParams({});
    this.reset();
    this.method.load(this, this.loaded);
  }

  /**
   * Self-contact on with these options (app/model/contact.ts's, float32 on the GPU: GpuContact.ts), or off (null).
   * Turned on mid-run the nodes are held until the first pair list, built from positions read back, arrives.
   */
  setContact(options: ContactOptions | null): void {
    this.contactOptions = options ? { ...options } : null;
    this.rebuildContact();
    this.contact?.invalidate();
    if (this.loaded) this.applyPins(this.givenPins); // fixed pins become pulls, or back
    this.method.changed(this, 'contact');
  }

  /** Contact counts (GPU: as of the last 1×1 check, a few steps old); null while contact is off. */
  get contactStats(): Readonly<ContactStats> | null {
    return this.contact?.stats ?? null;
  }

  /** Contact pair forces at the current positions (async; tests, diagnostics); null while contact is off. */
  async readContactForces(): Promise<Float64Array | null> {
    const l = this.need();
    const c = this.contact;
    if (!c) return null;
    return c.readForces(l.state.read.textures[0]);
  }

  /** Pair-list rebuilds read back and uploaded since contact was turned on or the model loaded (tests). */
  get contactRebuilds(): number {
    return this.contact?.asyncRebuilds ?? 0;
  }

  private rebuildContact(): void {
    this.contact?.dispose();
    this.contact = null;
    const l = this.loaded, o = this.contactOptions;
    if (!l || !o) return;
    this.contact = new GpuContact(
      this.renderer, this.readback, l.model, this.params.EA, o, l.packed.restPositions.layout, l.packed.creaseNodes.layout,
      (fn) => this.compute(fn), () => l.state.read.textures[0],
    );
    this.contact.buildFrom(l.model.restPositions);
  }

  /**
   * The pins as applied: as given, or with contact on, each fixed pin as a pull as stiff as the stiffest bar (as
   * the CPU solvers do): a fixed pin would move its node through whatever is in the way.
   */
  effectivePins(pins: readonly Pin[]): readonly Pin[] {
    const l = this.loaded;
    if (!this.contact || !l || pins.every((p) => Number.isFinite(p.stiffness ?? Infinity))) return pins;
    let k = 0;
    for (let b = 0; b < l.model.beamCount; b++) k = Math.max(k, this.params.EA / l.model.beamRestLength[b]);
    return pins.map((p) => (Number.isFinite(p.stiffness ?? Infinity) ? p : { ...p, stiffness: k }));
  }

  setParams(params: Partial<SolverParams>): void {
    const before = this.params;
    this.params = { ...this.params, ...params };
    if (this.loaded) {
      this.contact?.setEA(this.params.EA);
      this.dtRule = dtRule(this.loaded.model, this.params);
      this.dt = pullTimeStep(this.dtRule, this.loaded.model, this.dtPins);
      this.loaded.health.clearAdaptation();
    }
    if (paramsChanged(before, this.params)) this.method.changed(this, 'params');
  }

  setFoldPercent(percent: number): void {
    if (this.method.acceptFold && !this.method.acceptFold(this, percent)) return;
    this.foldFraction = percent / 100;
    this.method.changed(this, 'fold');
  }

  /** Plastic creases (app/model/plasticity.ts; θ_p in the crease state's .z); bad options throw. */
  setPlasticity(options: PlasticityOptions | null): void {
    const next = checkPlasticity(options);
    const old = this.plasticity;
    if (old === next || (old && next && old.mode === next.mode && old.yieldDeg === next.yieldDeg)) return;
    if (next && !old) this.plasticFresh = true;
    this.plasticity = next;
    this.method.changed(this, 'plasticity');
  }

  /** Whether plastic creases are on (settle's float64 finish has no plasticity: it keeps FIRE then). */
  get plasticityOn(): boolean {
    return this.plasticity !== null;
  }

  /** Plastic rest angle θ_p per crease (async, as readPositions); null while plasticity is off. */
  async readPlasticAngles(): Promise<Float64Array | null> {
    if (!this.plasticity) return null;
    return this.readCreaseChannel(2);
  }

  setPins(given: readonly Pin[]): void {
    if (this.method.acceptPins && !this.method.acceptPins(this, given)) return;
    this.applyPins(given); // validates (throws on bad pins) before the method hears of them
    this.method.changed(this, 'pins', given);
  }

  /** setPins' work without the method's filter (setContact re-applies the same pins, which it would drop). */
  private applyPins(given: readonly Pin[]): void {
    const l = this.need();
    this.givenPins = given;
    const pins = this.effectivePins(given);
    for (const p of pins) {
      if (!Number.isInteger(p.node) || p.node < 0 || p.node >= l.model.nodeCount) {
        throw new Error(`setPins: node ${p.node} is not a node of the model (0…${l.model.nodeCount - 1})`);
      }
      if (!Number.isFinite(p.x) || !Number.isFinite(p.y) || !Number.isFinite(p.z)) {
        throw new Error(`setPins: target of node ${p.node} is not finite`);
      }
    }
    l.pins.set(pins);
    // As the CPU solver does: a fixed pin moves its node at once, not one step later.
    this.pinsToSnap = l.pins.hasFixed;
    this.dtPins = pins.slice();
    if (this.dtRule) this.dt = pullTimeStep(this.dtRule, l.model, this.dtPins);
    if (this.pullsChanged(pins)) l.health.unlockAdaptation();
  }

  /** Whether the (node, |k|) pulls differ from the last call's (moving a target is no change); records them. */
  private pullsChanged(pins: readonly Pin[]): boolean {
    let n = 0;
    let changed = false;
    for (let i = 0; i < pins.length; i++) {
      const k = Math.abs(pins[i].stiffness ?? Infinity);
      if (!Number.isFinite(k)) continue;
      if (2 * n + 2 > this.pullKey.length) {
        const grown = new Float64Array(Math.max(8, 2 * this.pullKey.length));
        grown.set(this.pullKey);
        this.pullKey = grown;
      }
      if (n >= this.pullKeyLength || this.pullKey[2 * n] !== pins[i].node || this.pullKey[2 * n + 1] !== k) changed = true;
      this.pullKey[2 * n] = pins[i].node;
      this.pullKey[2 * n + 1] = k;
      n++;
    }
    if (n !== this.pullKeyLength) changed = true;
    this.pullKeyLength = n;
    return changed;
  }

  /** Whether strainTexture is computed (a pass per step() call, not per step). */
  setStrainEnabled(enabled: boolean): void {
    this.strainEnabled = enabled;
    const l = this.loaded;
    if (!l) return;
    if (enabled && !l.strain) {
      const lay = l.packed.restPositions.layout;
      l.strain = makeFloatTarget(lay.width, lay.height);
      this.strainFresh = false;
    } else if (!enabled && l.strain) {
      l.strain.dispose();
      l.strain = null;
    }
  }

  step(steps: number): void {
    const n = this.method.frame ? this.method.frame(this, steps) : steps;
    const l = this.loaded;
    if (!l || n <= 0 || this.halted) return;
    this.compute(() => {
      if (this.pinsToSnap) {
        this.runPinSnap(l);
        this.pinsToSnap = false;
      }
      for (let s = 0; s < n; s++) {
        this.runStep(l);
        this.steps++;
        this.contact?.afterStep(l.state.read.textures[0], this.steps);
        if (this.steps % this.healthInterval === 0) {
          l.health.check(l.state, l.crease, this.steps, this.onHealthBad);
        }
        if (this.restListener && this.method.restChecks && this.steps % this.restInterval === 0) this.runRestCheck(l);
      }
      if (this.strainEnabled && l.strain) this.runStrain(l);
    });
  }

  async readPositions(): Promise<Float64Array> {
    const l = this.need();
    const lay = l.packed.restPositions.layout;
    const buf = new Float32Array(lay.width * lay.height * 4);
    // PBO + fence + polling: three r187 does exactly what we want (see README.md).
    await this.readback.read(l.state.read, lay.width, lay.height, buf, 'positions');
    const n = l.model.nodeCount;
    const out = new Float64Array(3 * n);
    for (let v = 0; v < n; v++) {
      out[3 * v] = buf[4 * v];
      out[3 * v + 1] = buf[4 * v + 1];
      out[3 * v + 2] = buf[4 * v + 2];
    }
    return out;
  }

  /** Unwrapped fold angle per crease (async, as readPositions). */
  async readCreaseAngles(): Promise<Float64Array> {
    return this.readCreaseChannel(0);
  }

  /** One channel of the crease state per crease: 0 the unwrapped angle, 2 θ_p. */
  private async readCreaseChannel(channel: number): Promise<Float64Array> {
    const l = this.need();
    const lay = l.packed.creaseNodes.layout;
    const buf = new Float32Array(lay.width * lay.height * 4);
    await this.readback.read(l.crease.read, lay.width, lay.height, buf, 'creases');
    const out = new Float64Array(l.model.creaseCount);
    for (let c = 0; c < out.length; c++) out[c] = buf[4 * c + channel];
    return out;
  }

  /** Per-node strain (async); null while strain is off. */
  async readStrain(): Promise<Float64Array | null> {
    const l = this.need();
    if (!this.strainEnabled || !l.strain) return null;
    if (!this.strainFresh) this.compute(() => this.runStrain(l));
    const lay = l.packed.restPositions.layout;
    const buf = new Float32Array(lay.width * lay.height * 4);
    await this.readback.read(l.strain, lay.width, lay.height, buf, 'strain');
    const out = new Float64Array(l.model.nodeCount);
    for (let v = 0; v < out.length; v++) out[v] = buf[4 * v];
    return out;
  }

  /** Resolves when the GPU has finished all work queued so far (a 1×1 async readback): for timing. */
  async fence(): Promise<void> {
    await this.readback.read(this.need().state.read, 1, 1, this.probe, 'fence');
  }

  /**
   * Max beam strain |l − l0| / l0 over the model at the newest state, from a GPU reduction and one 1×1 async read
   * (the live figures' only read: no positions leave the GPU). A call while one is in flight shares its answer.
   */
  readMaxStrain(): Promise<number> {
    const l = this.need();
    if (this.figureRead) return this.figureRead;
    // The rest metric's per-node target and max pyramid: the same shapes, and no targets made for the figures alone.
    // Its 1×1 read in flight is unaffected (a read is taken in command order, when issued).
    const r = this.restTargets(l);
    this.compute(() => {
      this.strainInto(l, r.perNode);
      r.max.run(this.renderer, r.perNode.texture);
    });
    const read = this.readback.read(r.max.resultTarget, 1, 1, this.figureBuffer, 'figures').then(
      () => this.figureBuffer[1],
    );
    const done = (): void => {
      if (this.figureRead === shared) this.figureRead = null;
    };
    const shared = read.finally(done);
    this.figureRead = shared;
    return shared;
  }

  /** Resolves once every health check issued so far has been read back (and acted on). */
  settleHealth(): Promise<void> {
    return this.need().health.settle();
  }

  reset(): void {
    this.halted = false;
    const l = this.loaded;
    if (!l) return;
    this.compute(() => {
      // Three attachments: copy3 also zeroes the compensation.
      this.copyInto(this.stateCopy(l), l.textures.rest, l.textures.zero, l.state.write);
      l.state.swap();
      this.copyInto(this.copy3, l.textures.creaseInitial, l.textures.creaseZero, l.crease.write);
      l.crease.swap();
      l.health.reset(l.state, l.crease);
      if (l.pins.hasFixed) this.runPinSnap(l);
      this.strainFresh = false;
    });
    this.pinsToSnap = false;
    this.steps = 0;
    this.contact?.buildFrom(l.model.restPositions);
    this.method.changed(this, 'reset');
  }

  /**
   * Starts from the given positions (xyz per node, internal frame) with zero velocity, crease angles kept (they
   * unwrap against the current ones): undo's restore. Positions read back from this solver come back bit-identical.
   */
  setState(positions: Float64Array): void {
    this.writePositions(positions, 'setState');
    this.method.changed(this, 'state');
  }

  /**
   * setState's upload without telling the method (settle's finish writing its result back): positions in, v and the
   * compensation zero, crease angles kept. One texture upload and one copy pass; the upload texture is made once.
   */
  writePositions(positions: Float64Array, caller = 'writePositions'): void {
    const l = this.need();
    const n = l.model.nodeCount;
    if (positions.length !== 3 * n) {
      throw new Error(`${caller}: expected ${3 * n} coordinates (xyz for each of ${n} nodes), got ${positions.length}`);
    }
    if (!l.stateUpload) {
      const lay = l.packed.restPositions.layout;
      l.stateUpload = dataTexture(Float32Array.from(l.packed.restPositions.data), lay.width, lay.height);
    }
    const t = l.stateUpload;
    const data = t.image.data as Float32Array;
    for (let v = 0; v < n; v++) {
      data[4 * v] = positions[3 * v];
      data[4 * v + 1] = positions[3 * v + 1];
      data[4 * v + 2] = positions[3 * v + 2];
    }
    t.needsUpdate = true;
    this.halted = false;
    this.compute(() => {
      this.copyInto(this.stateCopy(l), t, l.textures.zero, l.state.write);
      l.state.swap();
      l.health.reset(l.state, l.crease);
      if (l.pins.hasFixed) this.runPinSnap(l);
      this.strainFresh = false;
    });
    this.pinsToSnap = false;
    this.contact?.buildFrom(positions);
  }

  dispose(): void {
    this.disposeModel();
    for (const p of [
      ...this.plainCreasePasses,
      this.copy1, this.copy2, this.copy3, this.strainPass, this.pinSnapPass, this.pinSnapPassPlain,
      ...this.contactCreasePasses,
    ]) {
      p.dispose();
    }
    this.method.dispose();
    this.restPass?.dispose();
    this.restListener = null;
  }

  /** The rest metric's per-node target and max pyramid for `l`, made on first use (also readMaxStrain's). */
  private restTargets(l: Loaded): RestResources {
    let r = this.rest;
    if (!r || r.loaded !== l) {
      r?.perNode.dispose();
      r?.max.dispose();
      const lay = l.packed.restPositions.layout;
      r = this.rest = { loaded: l, perNode: makeFloatTarget(lay.width, lay.height), max: new Reduction(lay.width, lay.height, 'max'), pending: false };
    }
    return r;
  }

  /**
   * Rest metric of the step just taken: per node (restMetric.frag.glsl) → max pyramid to 1×1 → async 1×1 read.
   * Skipped, passes included, while the previous read is in flight: its result would have nowhere to go.
   */
  private runRestCheck(l: Loaded): void {
    const listener = this.restListener;
    if (!listener) return;
    const r = this.restTargets(l);
    if (r.pending) return;
    const force = this.method.restForceTexture();
    if (!this.restPass) {
      const u = () => ({ value: null as unknown });
      this.restPass = new FullScreenPass(
        restShader,
        { uVel: u(), uInfo: u(), uPins: u(), uCount: { value: 0 }, uForce: u(), uVelPrev: u(), uDt: { value: 1 } },
        force ? { FORCE_TEXTURE: 1 } : {},
      );
    }
    const ru = this.restPass.uniforms;
    ru.uVel.value = l.state.read.textures[1];
    ru.uInfo.value = l.textures.info;
    ru.uPins.value = l.pins.texture;
    ru.uCount.value = l.model.nodeCount;
    ru.uForce.value = force;
    ru.uVelPrev.value = l.state.write.textures[1]; // after the node pass's swap: the state before this step
    ru.uDt.value = this.dt * l.health.state.dtScale;
    this.restPass.run(this.renderer, r.perNode);
    r.max.run(this.renderer, r.perNode.texture);
    this.restChecks++;
    r.pending = true;
    const tag = listener.tag();
    const res = r;
    this.readback
      .read(r.max.resultTarget, 1, 1, this.restBuffer, 'rest')
      .then(() => {
        res.pending = false;
        if (this.rest !== res || this.restListener !== listener) return; // reloaded or disposed meanwhile
        const k = this.restBuffer[0], f = this.restBuffer[1];
        const verdict = this.method.observeRest?.(this, k, f) ?? 'sample';
        listener.sample(verdict === 'held' ? Infinity : k, f, tag);
        if (verdict === 'steady') listener.sample(k, f, tag); // a fixed state: the rule's next sample would be this one
      })
      .catch(() => {
        res.pending = false;
      });
  }

  // ---- passes ----
  /** One step: the method's table in order, each pass skipped when there is nothing for it to do. */
  private runStep(l: Loaded): void {
    const passes = this.method.passes;
    for (let i = 0; i < passes.length; i++) {
      const p = passes[i];
      if (p.when === 'creases' && l.model.creaseCount === 0) continue;
      if (p.when === 'contact' && !this.contact) continue;
      p.run(this, l);
    }
  }

  /**
   * A source of a pass table (passTable.ts) by name: the state's read side, the model's textures and values, this
   * step's contact forces, or the method's resources.
   */
  source(name: string, l: Loaded): Texture | number | null {
    const t = l.state.read.textures;
    switch (name) {
      case 'pos': return t[0];
      case 'vel': return t[1];
      case 'lo': return t.length > 2 ? t[2] : null;
      case 'creaseAngle': return l.crease.read.textures[0];
      case 'creaseFlapI': return l.crease.read.textures[1];
      case 'creaseFlapL': return l.crease.read.textures[2];
      case 'pins': return l.pins.texture;
      case 'contactForces': return this.contactForces;
      case 'nodeCount': return l.model.nodeCount;
      case 'creaseCount': return l.model.creaseCount;
      case 'EA': return this.params.EA;
      case 'kFace': return faceStiffness(l.model, this.params);
      case 'kFold': return this.params.kFold;
      case 'kFacet': return this.params.kFacet;
      case 'foldFraction': return this.foldFraction;
      case 'bound': return l.bound;
      case 'dt': return this.dt * l.health.state.dtScale;
      case 'damping': return this.params.damping;
    }
    const model = (l.textures as Record<string, Texture | undefined>)[name];
    return model ?? this.method.source(name);
  }

  /** Binds a pass's table inputs (uniform ← source) before its draw. */
  bind(uniforms: Record<string, { value: unknown }>, inputs: readonly Binding[], l: Loaded): void {
    for (let i = 0; i < inputs.length; i++) {
      const u = uniforms[inputs[i][0]];
      if (!u) throw new Error(`GpuSolver: the pass has no uniform ${inputs[i][0]} (bound from "${inputs[i][1]}")`);
      u.value = this.source(inputs[i][1], l);
    }
  }

  /** Draws `pass` into the node state and swaps it: the current state is the one just written. */
  drawState(pass: FullScreenPass, l: Loaded): void {
    pass.run(this.renderer, l.state.write);
    l.state.swap();
    this.strainFresh = false;
  }

  /** CREASE_PASS: the variant for the method's geometry, the material and self-contact. */
  runCreasePass(l: Loaded): void {
    const precise = this.method.preciseGeometry && l.state.read.textures.length > 2;
    const fold = needsTwoFloatHinge(this.params.kFold, this.params.kFacet);
    const facet = needsTwoFloatHinge(this.params.kFacet, this.params.kFold);
    // A shader variant, not the uniforms alone: a per-lane branch does not skip the block (crease.frag.glsl).
    const variant = !precise ? 0 : fold || facet ? 1 : 2;
    const c = this.contact;
    const pass = (c ? this.contactCreasePasses : this.plainCreasePasses)[variant];
    const cu = pass.uniforms;
    if (c) {
      cu.uHinge.value = c.hingeHeight;
      cu.uT.value = c.thickness;
      cu.uKappa.value = c.barrierStiffness;
    }
    this.bind(cu, CREASE_INPUTS, l);
    if (precise) {
      cu.uLo.value = l.state.read.textures[2];
      cu.uTwoFloatFold.value = fold;
      cu.uTwoFloatFacet.value = facet;
    }
    const plastic = this.plasticity;
    cu.uPlastic.value = plastic === null ? 0 : plastic.mode === 'hand' ? 2 : 1;
    cu.uYield.value = plastic === null ? 0 : (plastic.yieldDeg * Math.PI) / 180;
    cu.uPlasticFresh.value = this.plasticFresh;
    this.plasticFresh = false;
    pass.run(this.renderer, l.crease.write);
    l.crease.swap();
  }

  /** CONTACT_PASS. */
  runContactForces(l: Loaded): void {
    this.contactForces = this.contact ? this.contact.runForces(l.state.read.textures[0]) : null;
  }

  private runStrain(l: Loaded): void {
    if (!l.strain) return;
    this.strainInto(l, l.strain);
    this.strainFresh = true;
  }

  /** Per node: mean (.x, what the paper draws) and max (.y) strain of its beams at the current state. */
  private strainInto(l: Loaded, target: WebGLRenderTarget): void {
    const su = this.strainPass.uniforms;
    su.uPos.value = l.state.read.textures[0];
    su.uAdjacency.value = l.textures.adjacency;
    su.uBeamEntries.value = l.textures.beamEntries;
    su.uCount.value = l.model.nodeCount;
    this.strainPass.run(this.renderer, target);
  }


  private runPinSnap(l: Loaded): void {
    const compensated = l.state.read.textures.length > 2;
    const pass = compensated ? this.pinSnapPass : this.pinSnapPassPlain;
    const pu = pass.uniforms;
    pu.uPos.value = l.state.read.textures[0];
    pu.uVel.value = l.state.read.textures[1];
    pu.uLo.value = compensated ? l.state.read.textures[2] : null;
    pu.uInfo.value = l.textures.info;
    pu.uPins.value = l.pins.texture;
    pu.uCount.value = l.model.nodeCount;
    pass.run(this.renderer, l.state.write);
    l.state.swap();
  }

  /**
   * A health check came back bad: made once, not per check (no allocation in step()). A replaced model's monitor
   * never calls back (its epoch ended on dispose), so the loaded model is the one checked.
   */
  private readonly onHealthBad = (verdict: BadVerdict): void => {
    const l = this.loaded;
    if (!l) return;
    if (verdict === 'halt') this.halt(l);
    else this.restore(l);
  };

  /** Last good snapshot back into the state; called by the health monitor when a check comes back bad. */
  private restore(l: Loaded): void {
    if (this.loaded !== l) return;
    this.compute(() => {
      l.health.restoreInto(l.state, l.crease, this.stateCopy(l), this.copy3);
      if (l.pins.hasFixed) this.runPinSnap(l);
    });
    this.contact?.invalidate();
    this.method.changed(this, 'restore'); // the snapshot has no method state: a relaxation starts afresh
  }

  /** Unstable even at the floor scale: back to rest, and no steps until reset() (the host pauses and says so). */
  private halt(l: Loaded): void {
    if (this.loaded !== l) return;
    this.reset();
    this.halted = true;
  }

  /** Velocities to zero, positions kept (a settle method switch: the other scheme's velocity means something else). */
  zeroVelocity(): void {
    const l = this.loaded;
    if (!l) return;
    this.compute(() => {
      this.copyInto(this.stateCopy(l), l.state.read.textures[0], l.textures.zero, l.state.write);
      l.state.swap();
    });
  }

  /** The copy pass that fills every state attachment (the compensation, when there is one, with zero). */
  private stateCopy(l: Loaded): FullScreenPass {
    return l.state.read.textures.length > 2 ? this.copy3 : this.copy2;
  }

  private copyInto(pass: FullScreenPass, a: Texture, b: Texture, target: WebGLRenderTarget): void {
    pass.uniforms.uSrc0.value = a;
    pass.uniforms.uSrc1.value = b;
    pass.run(this.renderer, target);
  }

  /** Runs passes with the renderer's own state saved and restored (as three's GPUComputationRenderer does). */
  compute(fn: () => void): void {
    const r = this.renderer;
    const target = r.getRenderTarget();
    const xr = r.xr.enabled;
    const shadows = r.shadowMap.autoUpdate;
    const autoClear = r.autoClear;
    r.xr.enabled = false; // no XR camera substitution inside a compute pass
    r.shadowMap.autoUpdate = false;
    r.autoClear = false; // every pass overwrites every texel
    try {
      fn();
    } finally {
      r.xr.enabled = xr;
      r.shadowMap.autoUpdate = shadows;
      r.autoClear = autoClear;
      r.setRenderTarget(target);
    }
  }

  need(): Loaded {
    if (!this.loaded) throw new Error('GpuSolver: load(model) first');
    return this.loaded;
  }

  private disposeModel(): void {
    const l = this.loaded;
    if (!l) return;
    for (const t of Object.values(l.textures)) t.dispose();
    l.stateUpload?.dispose();
    l.state.dispose();
    l.crease.dispose();
    l.strain?.dispose();
    l.health.dispose();
    l.pins.dispose();
    this.contact?.dispose();
    this.contact = null;
    this.contactForces = null;
    this.method.unload();
    if (this.rest) {
      this.rest.perNode.dispose();
      this.rest.max.dispose();
      this.rest = null;
    }
    this.figureRead = null;
    this.loaded = null;
  }
}
