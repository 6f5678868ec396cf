// FIRE (Bitzek et al., PRL 97, 170201, 2006) on the GPU with per-node Gershgorin masses, app/model/fireSolver.ts's
// rule and constants (so the two can be compared step for step): the relaxation's force and update passes
// (relaxation.ts) with FIRE's global decision between them, a sum pyramid to 1×1 and fireState.frag.glsl (P > 0 or
// not, dt, α, restart; a 1×1 ping-pong) whose mixing texel the update reads. No CPU readback per step.
// Precision (compensatedPositions, default true): positions hi + lo, edges from both, bar stretch and stiff hinges
// in two-float (docs/decisions/gpu-fire-precision.md). Adaptive step and restarts: app/gpgpu/README.md.
import type { Texture } from 'three';
import type { Pin } from '../../model/types.ts';
import { FIRE_DEFAULTS, type FireOptions } from '../../model/fireSolver.ts';
import fireStateShader from '../../shaders/fireState.frag.glsl?raw';
import { FullScreenPass } from '../FullScreenPass.ts';
import type { GpuSolver, Loaded } from '../GpuSolver.ts';
import { PingPong } from '../PingPong.ts';
import { Reduction } from '../Reduction.ts';
import type { Binding } from '../passTable.ts';
import { CONTACT_PASS, CREASE_PASS } from './hostPasses.ts';
import type { GpuChange, GpuMethod, HostPass } from './method.ts';
import { DEFAULT_AXIAL_DAMPING, Relaxation, RELAXATION_RESOURCES } from './relaxation.ts';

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

const STATE_INPUTS: readonly Binding[] = [
  ['uSums', 'sums'], ['uState', 'fireScalar'], ['uRestart', 'restart'],
  ['uDtStart', 'dtStart'], ['uDtMax', 'dtMax'], ['uDtMin', 'dtMin'],
];

/** Per-model resources of FIRE beyond the relaxation's. */
interface FireResources {
  loaded: Loaded;
  sums: Reduction;
  /** dt, α, positive, restarts (0) · zero-v, keep, s, dt (1). */
  scalar: PingPong;
}

export class FireMethod implements GpuMethod {
  readonly id = 'fire';
  readonly preciseGeometry = true;
  readonly restChecks = true;
  readonly resources: readonly string[] = [...RELAXATION_RESOURCES, 'fireScalar', 'restart', 'dtStart', 'dtMax', 'dtMin'];
  readonly passes: readonly HostPass[];
  readonly relaxation: Relaxation;
  private readonly opts: FireOptions;
  private readonly statePass: FullScreenPass;
  private fire: FireResources | null = null;

  constructor(options: { fire?: Partial<FireOptions>; axialDamping?: number } = {}) {
    this.opts = { ...FIRE_DEFAULTS, ...options.fire };
    this.relaxation = new Relaxation('GPU FIRE', options.axialDamping ?? DEFAULT_AXIAL_DAMPING);
    const o = this.opts;
    const u = () => ({ value: null as unknown });
    this.statePass = new FullScreenPass(fireStateShader, {
      uSums: u(), uState: u(), uRestart: { value: 1 },
      uDtStart: { value: o.dtStart }, uDtMax: { value: o.dtMax }, uDtMin: { value: o.dtMin },
      uFInc: { value: o.fInc }, uFDec: { value: o.fDec }, uAlphaStart: { value: o.alphaStart },
      uFAlpha: { value: o.fAlpha }, uNMin: { value: o.nMin },
    });
    this.passes = [
      CREASE_PASS,
      CONTACT_PASS,
      this.relaxation.forcePass,
      { name: 'sums', inputs: [], alsoReads: ['forceTerms'], writes: ['sums'], run: (h) => this.runSums(h) },
      { name: 'fireState', inputs: STATE_INPUTS, writes: ['fireScalar', 'mix'], variants: [this.statePass], run: (h, l) => this.runState(h, l) },
      this.relaxation.updatePass,
    ];
  }

  /** ζ of the axial dashpot (relaxation.ts); changing it restarts FIRE. */
  get axialDamping(): number {
    return this.relaxation.axialDamping;
  }
  set axialDamping(zeta: number) {
    this.relaxation.axialDamping = zeta;
  }
  get masses(): Float32Array {
    return this.relaxation.masses;
  }

  source(name: string): Texture | number | null {
    const f = this.fire;
    const scale = f?.loaded.health.state.dtScale ?? 1;
    switch (name) {
      case 'sums': return f ? f.sums.result : null;
      case 'fireScalar': return f ? f.scalar.read.textures[0] : null;
      case 'mix': return f ? f.scalar.read.textures[1] : null;
      case 'restart': return this.relaxation.restartPending;
      case 'dtStart': return this.opts.dtStart * scale;
      case 'dtMax': return this.opts.dtMax * scale;
      case 'dtMin': return this.opts.dtMin * scale;
    }
    return this.relaxation.source(name);
  }

  load(h: GpuSolver, l: Loaded): void {
    this.relaxation.load(h, l);
    const lay = l.packed.restPositions.layout;
    this.fire = { loaded: l, sums: new Reduction(lay.width, lay.height, 'sum'), scalar: new PingPong(1, 1, 2) };
  }
  unload(): void {
    this.relaxation.unload();
    const f = this.fire;
    if (!f) return;
    f.sums.dispose();
    f.scalar.dispose();
    this.fire = null;
  }

  acceptFold(h: GpuSolver, percent: number): boolean {
    return this.relaxation.acceptFold(h, percent);
  }
  acceptPins(h: GpuSolver, pins: readonly Pin[]): boolean {
    return this.relaxation.acceptPins(h, pins);
  }
  changed(h: GpuSolver, what: GpuChange, pins?: readonly Pin[]): void {
    this.relaxation.changed(h, what, pins);
  }
  /** FIRE's largest step; the current dt lives on the GPU (readFireState). */
  timeStep(): number {
    return this.opts.dtMax;
  }
  restForceTexture(): Texture | null {
    return this.relaxation.forceTexture;
  }

  /** FIRE's scalar state and last sums, read back asynchronously (never needed per step). */
  async readFireState(): Promise<GpuFireState> {
    const f = this.fire, h = this.relaxation.host;
    if (!f || !h || f.loaded !== h.loaded) throw new Error('GPU FIRE: load(model) first');
    const st = new Float32Array(4);
    const sums = new Float32Array(4);
    await h.readback.read(f.scalar.read, 1, 1, st, 'fire');
    await h.readback.read(f.sums.resultTarget, 1, 1, sums, 'fire');
    return {
      dt: st[0], alpha: st[1], positiveSteps: st[2], restarts: st[3],
      power: sums[0], velocityNorm2: sums[1], forceNorm2Weighted: sums[2], forceNorm: Math.sqrt(sums[3]),
    };
  }

  /** Σ over nodes of F·v, m|v|², |F|²/m, |F|² (the force pass's second output) to 1×1. */
  private runSums(h: GpuSolver): void {
    const f = this.fire!;
    f.sums.run(h.renderer, this.relaxation.source('forceTerms') as Texture);
  }

  /** FIRE's global decision: dt, α, restart, and the mixing texel the update reads. */
  private runState(h: GpuSolver, l: Loaded): void {
    const f = this.fire!;
    h.bind(this.statePass.uniforms, STATE_INPUTS, l);
    this.statePass.run(h.renderer, f.scalar.write);
    f.scalar.swap();
  }

  dispose(): void {
    this.unload();
    this.relaxation.dispose();
    this.statePass.dispose();
  }
}
