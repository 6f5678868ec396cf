// FIRE (Bitzek et al., PRL 97, 170201, 2006) on the GPU with per-node Gershgorin masses: the same energy and force
// code as GpuSolver (crease pass, node gather), with the paper's damped integration replaced by FIRE's update, so
// the sheet settles in tens of times fewer steps, stiff material included (docs/NUMERICS.md §Settling speed). The
// rule and constants are app/model/fireSolver.ts's, so the two can be compared step for step.
//
// Passes per step: crease → forces (node.frag.glsl, FIRE_FORCES: F and per-node F·v, m|v|², |F|²/m, |F|²) →
// sum pyramid to 1×1 (Reduction) → fireState (1×1: P > 0 or not, dt, α, restart; ping-pong) → fireUpdate (per node,
// reads the 1×1 mixing texel). No CPU readback per step; the CPU only uploads masses when params or pulls change.
//
// Precision (compensatedPositions, default true): positions hi + lo, edges from both, bar stretch and stiff hinges
// in two-float (why: docs/decisions/gpu-fire-precision.md). Adaptive step and restarts: app/gpgpu/README.md.
import type { DataTexture, Texture, WebGLRenderTarget } from 'three';
import type { OrigamiModel, Pin, SolverParams } from '../model/types.ts';
import { FIRE_DEFAULTS, type FireOptions } from '../model/fireSolver.ts';
import { gershgorinMasses } from '../model/nodeMasses.ts';
import { foldChanged, paramsChanged, samePins } from '../model/restartRule.ts';
import nodeShader from '../shaders/node.frag.glsl?raw';
import fireStateShader from '../shaders/fireState.frag.glsl?raw';
import fireUpdateShader from '../shaders/fireUpdate.frag.glsl?raw';
import { FullScreenPass } from './FullScreenPass.ts';
import { GpuSolver, type GpuSolverOptions, type Loaded } from './GpuSolver.ts';
import { makeFloatTarget, PingPong } from './PingPong.ts';
import { Reduction } from './Reduction.ts';
import { dataTexture } from './dataTexture.ts';
import { bindNodeInputs, nodeInputUniforms } from './nodeInputs.ts';
import { twoFloatUniforms, withTwoFloat } from './twoFloat.ts';
import { contactStepUniforms, withContactLimit } from './GpuContact.ts';
import type { ContactOptions } from '../model/contact.ts';

/** FIRE's scalar state as the GPU holds it (read back asynchronously, for tests and diagnostics). */
export interface GpuFireState {
  dt: number;
  alpha: number;
  /** Steps with P > 0 in a row. */
  positiveSteps: number;
  /** Restarts caused by P ≤ 0 since the last load/reset. */
  restarts: number;
  /** Sums of the last step: F·v, Σ m|v|², Σ |F|²/m, and ‖F‖₂ (free nodes, pulls included). */
  power: number;
  velocityNorm2: number;
  forceNorm2Weighted: number;
  forceNorm: number;
}

/**
 * Default ζ of the axial dashpot. Measured on SwiftShader (steps to 1e-3 of the Newton reference): with the float32
 * state, 10×10 default material / 4×4 stiff: ζ 0 → 1,200 / never (820 restarts, stalls at 1.6e-2); ζ 0.3 → 900 /
 * 5,550. With the precise state, 10×10 stiff: ζ 0 → 19,750 (the float64 CPU FIRE's count), ζ 0.3 → 14,250.
 */
export const DEFAULT_AXIAL_DAMPING = 0.3;

/** Per-model resources of FIRE (exported for GpuHeavyBallSolver, which reuses them). */
export interface FireResources {
  loaded: Loaded;
  mass: DataTexture;
  massData: Float32Array;
  /** F (0), per-node terms of the sums (1), v after the axial filter (2). */
  forces: WebGLRenderTarget;
  sums: Reduction;
  /** dt, α, positive, restarts (0) · zero-v, keep, s, dt (1). */
  scalar: PingPong;
}

export class GpuFireSolver extends GpuSolver {
  private readonly fireOpts: FireOptions;
  /** [plain, precise]: float32 geometry on a two-attachment state, two-float geometry on a compensated one. */
  private readonly forcePasses: [FullScreenPass, FullScreenPass];
  private readonly statePass: FullScreenPass;
  /** [plain, compensated]: x += dt·v writing two outputs, or Kahan-compensated writing three. */
  private readonly updatePasses: [FullScreenPass, FullScreenPass];
  /** The CONTACT variants of forcePasses and updatePasses (self-contact on: GpuContact.ts). */
  private readonly contactForcePasses: [FullScreenPass, FullScreenPass];
  private readonly contactUpdatePasses: [FullScreenPass, FullScreenPass];
  protected fire: FireResources | null = null;
  /** 0: none; 1: restart FIRE on the next step; 2: that, and zero the restart count (load/reset). */
  protected restartPending: 0 | 1 | 2 = 2;
  /** Largest node move per step, internal units (fireUpdate's uMaxMove; 1e30: none): GpuSettleSolver's frame cap. */
  protected maxMove = 1e30;
  /** Pulls (node, |k|) the uploaded masses were computed with: moving a pull's target does not change them. */
  private massKey = '';
  private pinList: Pin[] = [];

  /**
   * ζ of FIRE's axial dashpot (node.frag.glsl, FIRE_FORCES). 0 is exactly app/model/fireSolver.ts. It damps only
   * bar stretching, which the folding mechanism does not do: with the float32 state it was what kept rounding-fed
   * axial ringing from turning P's sign to noise; with the precise state it still shortens the stiff run.
   * Changing it restarts FIRE.
   */
  get axialDamping(): number {
    return this.axialZeta;
  }
  set axialDamping(zeta: number) {
    if (!(zeta >= 0 && zeta <= 0.5)) throw new Error(`GpuFireSolver: axialDamping must be in [0, 0.5] (got ${zeta})`);
    if (zeta === this.axialZeta) return;
    this.axialZeta = zeta;
    this.markRestart();
  }
  private axialZeta: number;

  /** The restart rule: a new plastic landscape restarts FIRE. */
  protected override onPlasticityChange(): void {
    this.markRestart();
  }

  /** Restart FIRE at the next step (keeping a pending count reset). */
  protected markRestart(): void {
    this.restartPending = Math.max(this.restartPending, 1) as 1 | 2;
  }

  constructor(
    renderer: ConstructorParameters<typeof GpuSolver>[0],
    options: GpuSolverOptions & { fire?: Partial<FireOptions>; axialDamping?: number } = {},
  ) {
    super(renderer, { ...options, preciseGeometry: true });
    this.fireOpts = { ...FIRE_DEFAULTS, ...options.fire };
    this.axialZeta = options.axialDamping ?? DEFAULT_AXIAL_DAMPING;
    const u = () => ({ value: null as unknown });
    const forceUniforms = () => ({ ...nodeInputUniforms(), uMass: u(), uAxialDamping: { value: 0 } });
    // Materials compile on first use: the variant a solver never runs costs nothing.
    this.forcePasses = [
      new FullScreenPass(nodeShader, forceUniforms(), { FIRE_FORCES: 1 }),
      new FullScreenPass(
        withTwoFloat(nodeShader), { ...forceUniforms(), ...twoFloatUniforms() }, { FIRE_FORCES: 1, PRECISE: 1 },
      ),
    ];
    const o = this.fireOpts;
    this.statePass = new FullScreenPass(fireStateShader, {
      uSums: u(), uState: u(), uRestart: { value: 1 },
      uDtStart: { value: o.dtStart }, uDtMax: { value: o.dtMax }, uDtMin: { value: o.dtMin },
      uFInc: { value: o.fInc }, uFDec: { value: o.fDec }, uAlphaStart: { value: o.alphaStart },
      uFAlpha: { value: o.fAlpha }, uNMin: { value: o.nMin },
    });
    const updateUniforms = () => ({
      uPos: u(), uVel: u(), uForce: u(), uMass: u(), uMix: u(), uInfo: u(), uPins: u(),
      uCount: { value: 0 }, uBound: { value: 0 }, uMaxMove: { value: 1e30 },
    });
    this.updatePasses = [
      new FullScreenPass(fireUpdateShader, updateUniforms()),
      new FullScreenPass(fireUpdateShader, { ...updateUniforms(), uLo: u(), uOne: { value: 1 } }, { COMPENSATED: 1 }),
    ];
    const c = contactStepUniforms;
    const contactNode = withContactLimit(nodeShader);
    this.contactForcePasses = [
      new FullScreenPass(contactNode, { ...forceUniforms(), ...c() }, { FIRE_FORCES: 1, CONTACT: 1 }),
      new FullScreenPass(
        withTwoFloat(contactNode), { ...forceUniforms(), uLo: u(), ...twoFloatUniforms(), ...c() },
        { FIRE_FORCES: 1, PRECISE: 1, CONTACT: 1 },
      ),
    ];
    const contactUpdate = withContactLimit(fireUpdateShader);
    this.contactUpdatePasses = [
      new FullScreenPass(contactUpdate, { ...updateUniforms(), ...c() }, { CONTACT: 1 }),
      new FullScreenPass(contactUpdate, { ...updateUniforms(), uLo: u(), uOne: { value: 1 }, ...c() }, { COMPENSATED: 1, CONTACT: 1 }),
    ];
  }

  /** FIRE's largest step (times the health monitor's scale); the current dt lives on the GPU (readFireState). */
  override get timeStep(): number {
    return this.fireOpts.dtMax * (this.loaded?.health.state.dtScale ?? 1);
  }

  /** The per-node masses in use (float32, as uploaded). */
  get masses(): Float32Array {
    const f = this.needFire();
    const n = f.loaded.model.nodeCount;
    const out = new Float32Array(n);
    for (let v = 0; v < n; v++) out[v] = f.massData[4 * v];
    return out;
  }

  override load(model: OrigamiModel): void {
    this.disposeFire();
    this.massKey = '';
    this.pinList = [];
    super.load(model); // calls setParams and reset: both only mark a restart while `fire` is null
    const l = this.need();
    // fireUpdate.frag.glsl writes two state outputs (pos, vel) or, COMPENSATED, three (and lo). Under
    // ANGLE/SwiftShader a draw that leaves an attachment unwritten is dropped whole: the sheet then never moves (a
    // bench row once froze at the flat state, error 3.4358 to 16 digits, when the state had a third attachment
    // that the update did not write). Fail loudly on any other layout.
    const attachments = l.state.read.textures.length;
    if (attachments !== (this.compensatedPositions ? 3 : 2)) {
      throw new Error(`GpuFireSolver: the state has ${attachments} attachments; fireUpdate writes 2 or, compensated, 3`);
    }
    const lay = l.packed.restPositions.layout;
    const massData = new Float32Array(lay.width * lay.height * 4);
    this.fire = {
      loaded: l,
      massData,
      mass: dataTexture(massData, lay.width, lay.height),
      forces: makeFloatTarget(lay.width, lay.height, 3),
      sums: new Reduction(lay.width, lay.height, 'sum'),
      scalar: new PingPong(1, 1, 2),
    };
    this.updateMasses(true);
    this.restartPending = 2;
  }

  // The restart rule (app/model/restartRule.ts, as the CPU host's): a changed value (not a repeated one) restarts;
  // params and pulls also recompute the masses.
  override setParams(params: Partial<SolverParams>): void {
    const before = this.params;
    super.setParams(params);
    if (!paramsChanged(before, this.params)) return;
    this.updateMasses(true);
    this.markRestart();
  }

  override setFoldPercent(percent: number): void {
    if (!foldChanged(this.foldFraction, percent)) return;
    super.setFoldPercent(percent);
    this.markRestart();
  }

  override setPins(pins: readonly Pin[]): void {
    if (samePins(pins, this.pinList)) return;
    super.setPins(pins); // validates (throws on bad pins) before anything changes here
    this.pinList = pins.map((p) => ({ ...p }));
    this.updateMasses(false);
    this.markRestart();
  }

  override reset(): void {
    super.reset();
    this.restartPending = 2;
  }

  /** As FireSolver: contact changes the pins as applied (fixed ones become pulls), hence the masses; restarts. */
  override setContact(options: ContactOptions | null): void {
    super.setContact(options);
    this.updateMasses(true);
    this.restartPending = Math.max(this.restartPending, 1) as 1 | 2;
  }

  override setState(positions: Float64Array): void {
    super.setState(positions);
    this.restartPending = 2;
  }

  override dispose(): void {
    this.disposeFire();
    super.dispose();
    for (const p of [...this.forcePasses, this.statePass, ...this.updatePasses, ...this.contactForcePasses, ...this.contactUpdatePasses]) {
      p.dispose();
    }
  }

  /** FIRE's scalar state and last sums, read back asynchronously (never needed per step). */
  async readFireState(): Promise<GpuFireState> {
    const f = this.needFire();
    const st = new Float32Array(4);
    const sums = new Float32Array(4);
    await this.readback.read(f.scalar.read, 1, 1, st, 'fire');
    await this.readback.read(f.sums.resultTarget, 1, 1, sums, 'fire');
    return {
      dt: st[0], alpha: st[1], positiveSteps: st[2], restarts: st[3],
      power: sums[0], velocityNorm2: sums[1], forceNorm2Weighted: sums[2], forceNorm: Math.sqrt(sums[3]),
    };
  }

  /** The rest metric reads FIRE's force directly (its velocity mixing breaks F = m Δv / dt). */
  protected override restForceTexture(): Texture | null {
    return this.fire?.forces.textures[0] ?? null;
  }

  protected override restore(l: Loaded): void {
    super.restore(l);
    this.markRestart(); // the snapshot has no FIRE state: start it afresh (with the health's smaller dt)
  }

  protected override runStep(l: Loaded): void {
    const f = this.fire;
    if (!f || f.loaded !== l) return;
    this.runCreasePass(l);
    const m = l.model;
    const compensated = l.state.read.textures.length > 2;
    const c = this.contact;
    const forcePass = (c ? this.contactForcePasses : this.forcePasses)[compensated ? 1 : 0];
    const updatePass = (c ? this.contactUpdatePasses : this.updatePasses)[compensated ? 1 : 0];
    const contactTexture = c ? c.runForces(l.state.read.textures[0]) : null;

    const fu = forcePass.uniforms;
    bindNodeInputs(fu, l, this.params, l.state.read.textures[1]);
    fu.uMass.value = f.mass;
    fu.uAxialDamping.value = this.axialDamping;
    if (c && contactTexture) c.bindStep(fu, contactTexture, l.crease.read.textures[0]);
    forcePass.run(this.renderer, f.forces);

    const mix = this.mixTexture(l, f);
    this.restartPending = 0;

    const uu = updatePass.uniforms;
    uu.uPos.value = l.state.read.textures[0];
    if (compensated) uu.uLo.value = l.state.read.textures[2];
    uu.uVel.value = f.forces.textures[2]; // v after the axial filter
    uu.uForce.value = f.forces.textures[0];
    uu.uMass.value = f.mass;
    uu.uMix.value = mix;
    uu.uInfo.value = l.textures.info;
    uu.uPins.value = l.pins.texture;
    uu.uCount.value = m.nodeCount;
    uu.uBound.value = l.bound;
    uu.uMaxMove.value = this.maxMove;
    if (c && contactTexture) c.bindStep(uu, contactTexture, null);
    updatePass.run(this.renderer, l.state.write);
    l.state.swap();
    this.strainFresh = false;
  }

  /**
   * The 1×1 mixing texel (zero v, keep, s, dt) fireUpdate.frag.glsl applies after this step's force pass: FIRE's
   * global decision (sum pyramid, then fireState). GpuHeavyBallSolver replaces it with a constant one.
   */
  protected mixTexture(l: Loaded, f: FireResources): Texture {
    const sums = f.sums.run(this.renderer, f.forces.textures[1]);
    const scale = l.health.state.dtScale;
    const su = this.statePass.uniforms;
    su.uSums.value = sums;
    su.uState.value = f.scalar.read.textures[0];
    su.uRestart.value = this.restartPending;
    su.uDtStart.value = this.fireOpts.dtStart * scale;
    su.uDtMax.value = this.fireOpts.dtMax * scale;
    su.uDtMin.value = this.fireOpts.dtMin * scale;
    this.statePass.run(this.renderer, f.scalar.write);
    f.scalar.swap();
    return f.scalar.read.textures[1];
  }

  /** Gershgorin masses (nodeMasses.ts, as the CPU FIRE) into the mass texture, when params or pulls changed. */
  private updateMasses(force: boolean): void {
    const f = this.fire;
    if (!f) return;
    const key = this.pinList
      .filter((p) => Number.isFinite(p.stiffness ?? Infinity))
      .map((p) => `${p.node}:${Math.abs(p.stiffness as number)}`)
      .join(',');
    if (!force && key === this.massKey) return;
    this.massKey = key;
    const m = f.loaded.model;
    const mass = gershgorinMasses(m, this.params, m.restPositions, this.effectivePins(this.pinList));
    for (let v = 0; v < m.nodeCount; v++) f.massData[4 * v] = mass[v];
    f.mass.needsUpdate = true;
  }

  private needFire(): FireResources {
    const f = this.fire;
    if (!f || f.loaded !== this.loaded) throw new Error('GpuFireSolver: load(model) first');
    return f;
  }

  private disposeFire(): void {
    const f = this.fire;
    if (!f) return;
    f.mass.dispose();
    f.forces.dispose();
    f.sums.dispose();
    f.scalar.dispose();
    this.fire = null;
  }
}
