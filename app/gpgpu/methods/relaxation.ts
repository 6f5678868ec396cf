// What the GPU relaxations (FIRE, heavy ball) share, as app/model/relaxation.ts on the CPU: Gershgorin masses
// (nodeMasses.ts) in a texture, the force pass (node.frag.glsl FIRE_FORCES: F, the per-node terms of FIRE's sums,
// v after the axial filter), the update pass (fireUpdate.frag.glsl: v and x from the force and a 1×1 mixing texel)
// and the restart rule (app/model/restartRule.ts). Each method owns one Relaxation; neither method extends the other.
import type { DataTexture, Texture, WebGLRenderTarget } from 'three';
import type { Pin } from '../../model/types.ts';
import { gershgorinMasses } from '../../model/nodeMasses.ts';
import { foldChanged, samePins } from '../../model/restartRule.ts';
import nodeShader from '../../shaders/node.frag.glsl?raw';
import fireUpdateShader from '../../shaders/fireUpdate.frag.glsl?raw';
import { FullScreenPass } from '../FullScreenPass.ts';
import type { GpuSolver, Loaded } from '../GpuSolver.ts';
import { makeFloatTarget } from '../PingPong.ts';
import { dataTexture } from '../dataTexture.ts';
import { NODE_INPUTS, nodeInputUniforms } from '../nodeInputs.ts';
import { twoFloatUniforms, withTwoFloat } from '../twoFloat.ts';
import { contactStepUniforms, withContactLimit } from '../GpuContact.ts';
import type { Binding } from '../passTable.ts';
import type { GpuChange, HostPass } from './method.ts';

/**
 * Default ζ of FIRE's axial dashpot. Measured on SwiftShader (steps to 1e-3 of the Newton reference): with the float32
 * state, 10×10 default material / 4×4 stiff: ζ 0 → 1,200 / never (820 restarts, stalls at 1.6e-2); ζ 0.3 → 900 /
 * 5,550. With the precise state, 10×10 stiff: ζ 0 → 19,750 (the float64 CPU FIRE's count), ζ 0.3 → 14,250.
 */
export const DEFAULT_AXIAL_DAMPING = 0.3;

/** What the relaxations' passes read that the relaxation holds (Relaxation.source). */
export const RELAXATION_RESOURCES = ['mass', 'axialDamping', 'maxMove'] as const;

const FORCE_INPUTS: readonly Binding[] = [...NODE_INPUTS, ['uMass', 'mass'], ['uAxialDamping', 'axialDamping']];
const UPDATE_INPUTS: readonly Binding[] = [
  ['uPos', 'pos'], ['uLo', 'lo'], ['uVel', 'filteredVel'], ['uForce', 'force'], ['uMass', 'mass'], ['uMix', 'mix'],
  ['uInfo', 'info'], ['uPins', 'pins'], ['uCount', 'nodeCount'], ['uBound', 'bound'], ['uMaxMove', 'maxMove'],
];

/** Per-model resources of a relaxation. */
interface Resources {
  loaded: Loaded;
  mass: DataTexture;
  massData: Float32Array;
  /** F (0), per-node terms of FIRE's sums (1), v after the axial filter (2). */
  forces: WebGLRenderTarget;
}

export class Relaxation {
  /** [plain, precise]: float32 geometry on a two-attachment state, two-float geometry on a compensated one. */
  private readonly forcePasses: [FullScreenPass, FullScreenPass];
  /** [plain, compensated]: x += dt·v writing two outputs, or Kahan-compensated writing three. */
  private readonly updatePasses: [FullScreenPass, FullScreenPass];
  /** The CONTACT variants of both (self-contact on: GpuContact.ts). */
  private readonly contactForcePasses: [FullScreenPass, FullScreenPass];
  private readonly contactUpdatePasses: [FullScreenPass, FullScreenPass];
  private res: Resources | null = null;
  /** The host of the model loaded (for reads). */
  host: GpuSolver | null = null;
  /** 0: none; 1: restart on the next step; 2: that, and zero the restart count (load/reset). */
  restartPending: 0 | 1 | 2 = 2;
  /** Largest node move per step, internal units (fireUpdate's uMaxMove; 1e30: none): settle's frame cap. */
  maxMove = 1e30;
  /** Pulls (node, |k|) the uploaded masses were computed with: moving a pull's target does not change them. */
  private massKey = '';
  private pinList: Pin[] = [];
  private axialZeta: number;

  /** The force pass ("forces") and the update pass ("update"), as table entries; `mix` is the update's mixing texel. */
  readonly forcePass: HostPass;
  readonly updatePass: HostPass;

  constructor(private readonly owner: string, axialDamping: number) {
    this.axialZeta = axialDamping;
    const u = () => ({ value: null as unknown });
    const forceUniforms = () => ({ ...nodeInputUniforms(), uMass: u(), uAxialDamping: { value: 0 } });
    // Materials compile on first use: the variant a solver never runs costs nothing.
    this.forcePasses = [
      new FullScreenPass(nodeShader, forceUniforms(), { FIRE_FORCES: 1 }),
      new FullScreenPass(
        withTwoFloat(nodeShader), { ...forceUniforms(), ...twoFloatUniforms() }, { FIRE_FORCES: 1, PRECISE: 1 },
      ),
    ];
    // uLo in every variant: the plain one's program has none, and three binds only what a program declares.
    const updateUniforms = () => ({
      uPos: u(), uLo: u(), uVel: u(), uForce: u(), uMass: u(), uMix: u(), uInfo: u(), uPins: u(),
      uCount: { value: 0 }, uBound: { value: 0 }, uMaxMove: { value: 1e30 },
    });
    this.updatePasses = [
      new FullScreenPass(fireUpdateShader, updateUniforms()),
      new FullScreenPass(fireUpdateShader, { ...updateUniforms(), uOne: { value: 1 } }, { COMPENSATED: 1 }),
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
      new FullScreenPass(contactUpdate, { ...updateUniforms(), uOne: { value: 1 }, ...c() }, { COMPENSATED: 1, CONTACT: 1 }),
    ];
    this.forcePass = {
      name: 'forces', inputs: FORCE_INPUTS, alsoReads: ['contactForces'], writes: ['force', 'forceTerms', 'filteredVel'],
      variants: [...this.forcePasses, ...this.contactForcePasses],
      run: (h, l) => this.runForces(h, l),
    };
    this.updatePass = {
      name: 'update', inputs: UPDATE_INPUTS, alsoReads: ['contactForces'], writes: ['state'],
      variants: [...this.updatePasses, ...this.contactUpdatePasses],
      run: (h, l) => this.runUpdate(h, l),
    };
  }

  /**
   * ζ of the axial dashpot (node.frag.glsl, FIRE_FORCES). 0 is exactly the CPU iteration. It damps only bar
   * stretching, which the folding mechanism does not do. Changing it restarts.
   */
  get axialDamping(): number {
    return this.axialZeta;
  }
  set axialDamping(zeta: number) {
    if (!(zeta >= 0 && zeta <= 0.5)) throw new Error(`${this.owner}: axialDamping must be in [0, 0.5] (got ${zeta})`);
    if (zeta === this.axialZeta) return;
    this.axialZeta = zeta;
    this.markRestart();
  }

  /** Restart at the next step (keeping a pending count reset). */
  markRestart(): void {
    this.restartPending = Math.max(this.restartPending, 1) as 1 | 2;
  }

  /** The per-node masses in use (float32, as uploaded). */
  get masses(): Float32Array {
    const r = this.need();
    const n = r.loaded.model.nodeCount;
    const out = new Float32Array(n);
    for (let v = 0; v < n; v++) out[v] = r.massData[4 * v];
    return out;
  }

  /** F, the sums' per-node terms, the filtered v (this step's force pass); the masses and the relaxation's values. */
  source(name: string): Texture | number | null {
    const r = this.res;
    switch (name) {
      case 'force': return r ? r.forces.textures[0] : null;
      case 'forceTerms': return r ? r.forces.textures[1] : null;
      case 'filteredVel': return r ? r.forces.textures[2] : null;
      case 'mass': return r ? r.mass : null;
      case 'axialDamping': return this.axialZeta;
      case 'maxMove': return this.maxMove;
    }
    throw new Error(`${this.owner}: no source "${name}"`);
  }

  load(h: GpuSolver, l: Loaded): void {
    // fireUpdate.frag.glsl writes two state outputs (pos, vel) or, COMPENSATED, three (and lo). Under
    // ANGLE/SwiftShader a draw that leaves an attachment unwritten is dropped whole: the sheet then never moves (a
    // bench row once froze at the flat state, error 3.4358 to 16 digits, when the state had a third attachment
    // that the update did not write). Fail loudly on any other layout.
    const attachments = l.state.read.textures.length;
    if (attachments !== (h.compensatedPositions ? 3 : 2)) {
      throw new Error(`${this.owner}: the state has ${attachments} attachments; fireUpdate writes 2 or, compensated, 3`);
    }
    this.host = h;
    this.massKey = '';
    this.pinList = [];
    const lay = l.packed.restPositions.layout;
    const massData = new Float32Array(lay.width * lay.height * 4);
    this.res = {
      loaded: l, massData, mass: dataTexture(massData, lay.width, lay.height), forces: makeFloatTarget(lay.width, lay.height, 3),
    };
    this.updateMasses(h, true);
    this.restartPending = 2;
  }

  unload(): void {
    const r = this.res;
    if (!r) return;
    r.mass.dispose();
    r.forces.dispose();
    this.res = null;
  }

  /** The restart rule: a repeated fold percent or pin set is no change (app/model/restartRule.ts). */
  acceptFold(h: GpuSolver, percent: number): boolean {
    return foldChanged(h.foldFraction, percent);
  }
  acceptPins(_h: GpuSolver, pins: readonly Pin[]): boolean {
    return !samePins(pins, this.pinList);
  }

  /** Every change restarts; params, pulls and contact (fixed pins as pulls) also recompute the masses. */
  changed(h: GpuSolver, what: GpuChange, pins?: readonly Pin[]): void {
    switch (what) {
      case 'params': this.updateMasses(h, true); this.markRestart(); return;
      case 'pins':
        this.pinList = (pins ?? []).map((p) => ({ ...p }));
        this.updateMasses(h, false);
        this.markRestart();
        return;
      case 'contact': this.updateMasses(h, true); this.markRestart(); return;
      case 'reset': case 'state': this.restartPending = 2; return;
      case 'fold': case 'plasticity': case 'restore': this.markRestart(); return;
    }
  }

  /** Gershgorin masses (nodeMasses.ts, as the CPU relaxations) into the mass texture, when params or pulls changed. */
  private updateMasses(h: GpuSolver, force: boolean): void {
    const r = this.res;
    if (!r) return;
    const key = this.pinList
      .filter((p) => Number.isFinite(p.stiffness ?? Infinity))
      .map((p) => `${p.node}:${Math.abs(p.stiffness as number)}`)
      .join(',');
    if (!force && key === this.massKey) return;
    this.massKey = key;
    const m = r.loaded.model;
    const mass = gershgorinMasses(m, h.params, m.restPositions, h.effectivePins(this.pinList));
    for (let v = 0; v < m.nodeCount; v++) r.massData[4 * v] = mass[v];
    r.mass.needsUpdate = true;
  }

  /** The force target (rest metric: F directly, since the velocity mixing breaks F = m Δv / dt). */
  get forceTexture(): Texture | null {
    return this.res?.forces.textures[0] ?? null;
  }

  private runForces(h: GpuSolver, l: Loaded): void {
    const r = this.need();
    const pass = (h.contact ? this.contactForcePasses : this.forcePasses)[l.state.read.textures.length > 2 ? 1 : 0];
    const fu = pass.uniforms;
    h.bind(fu, FORCE_INPUTS, l);
    if (h.contact && h.contactForces) h.contact.bindStep(fu, h.contactForces, l.crease.read.textures[0]);
    pass.run(h.renderer, r.forces);
  }

  private runUpdate(h: GpuSolver, l: Loaded): void {
    const pass = (h.contact ? this.contactUpdatePasses : this.updatePasses)[l.state.read.textures.length > 2 ? 1 : 0];
    const uu = pass.uniforms;
    h.bind(uu, UPDATE_INPUTS, l);
    this.restartPending = 0; // the mixing texel bound above is this step's decision
    if (h.contact && h.contactForces) h.contact.bindStep(uu, h.contactForces, null);
    h.drawState(pass, l);
  }

  private need(): Resources {
    const r = this.res;
    if (!r || r.loaded !== this.host?.loaded) throw new Error(`${this.owner}: load(model) first`);
    return r;
  }

  dispose(): void {
    this.unload();
    for (const p of [...this.forcePasses, ...this.updatePasses, ...this.contactForcePasses, ...this.contactUpdatePasses]) {
      p.dispose();
    }
  }
}
