// Polyak's heavy ball on the GPU, app/model/heavyBall.ts's iteration: v ← β v + dt M⁻¹F, x ← x + dt v, with the
// relaxation's Gershgorin masses, force and update passes (relaxation.ts). Where FIRE decides the mixing texel on
// the GPU each step, here it is a constant 1×1 upload: fireUpdate.frag.glsl computes keep·(v + dt F/m) + (s/m) F,
// which with keep = β and s = dt(1 − β) is β v + dt F/m. No reduction, no readback. Restarts (v = 0 on a changed
// param, pin or fold %) follow the relaxations' rule, as on the CPU.
import type { DataTexture, Texture } from 'three';
import type { Pin } from '../../model/types.ts';
import type { GpuSolver, Loaded } from '../GpuSolver.ts';
import { dataTexture } from '../dataTexture.ts';
import { CONTACT_PASS, CREASE_PASS } from './hostPasses.ts';
import type { GpuChange, GpuMethod, HostPass } from './method.ts';
import { Relaxation, RELAXATION_RESOURCES } from './relaxation.ts';

/** β for the default material (CPU bench: 1e-3 in 1,650 steps on the 10×10 Miura); stiff material wants 0.999. */
export const DEFAULT_HEAVY_BALL_BETA = 0.99;

export class HeavyBallMethod implements GpuMethod {
  readonly id = 'heavyBall';
  readonly preciseGeometry = true;
  readonly restChecks = true;
  readonly resources: readonly string[] = [...RELAXATION_RESOURCES];
  readonly passes: readonly HostPass[];
  readonly relaxation: Relaxation;
  private readonly dtUnit: number;
  private betaValue: number;
  /** (zero v, keep, s, dt): [0] for the step after a restart, [1] for every other. */
  private readonly mixData = [new Float32Array(4), new Float32Array(4)];
  private readonly mix: DataTexture[];
  private mixKey = '';
  /** This step's mixing texel (the "mix" entry picks it). */
  private mixNow: Texture | null = null;

  /**
   * beta ∈ [0, 1); dt in units of the Gershgorin-stable step, as HeavyBallSolver. The axial dashpot of the force
   * pass defaults to 0 here, which is the CPU iteration exactly (β < 1 already drains the ringing).
   */
  constructor(options: { beta?: number; dt?: number; axialDamping?: number } = {}) {
    const dt = options.dt ?? 1;
    if (!(dt > 0 && dt <= 2)) throw new Error(`GPU heavy ball: dt must be in (0, 2] (got ${dt})`);
    this.dtUnit = dt;
    this.betaValue = checkBeta(options.beta ?? DEFAULT_HEAVY_BALL_BETA);
    this.relaxation = new Relaxation('GPU heavy ball', options.axialDamping ?? 0);
    this.mix = this.mixData.map((d) => dataTexture(d, 1, 1));
    this.passes = [
      CREASE_PASS,
      CONTACT_PASS,
      this.relaxation.forcePass,
      // A CPU upload when dt or β changed, no draw: the constant that FIRE's sums and fireState compute on the GPU.
      { name: 'mix', inputs: [], alsoReads: ['dt'], writes: ['mix'], run: (_h, l) => this.pickMix(l) },
      this.relaxation.updatePass,
    ];
  }

  /** Momentum kept per step. Changing it restarts (v = 0), as any other change of the iteration does. */
  get beta(): number {
    return this.betaValue;
  }
  set beta(b: number) {
    checkBeta(b);
    if (b === this.betaValue) return;
    this.betaValue = b;
    this.relaxation.markRestart();
  }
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
    return name === 'mix' ? this.mixNow : this.relaxation.source(name);
  }
  load(h: GpuSolver, l: Loaded): void {
    this.relaxation.load(h, l);
  }
  unload(): void {
    this.relaxation.unload();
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
  timeStep(): number {
    return this.dtUnit;
  }
  restForceTexture(): Texture | null {
    return this.relaxation.forceTexture;
  }

  private pickMix(l: Loaded): void {
    const dt = this.dtUnit * l.health.state.dtScale, b = this.betaValue;
    const key = `${dt},${b}`;
    if (key !== this.mixKey) {
      this.mixKey = key;
      for (let k = 0; k < 2; k++) {
        this.mixData[k].set([k === 0 ? 1 : 0, b, dt * (1 - b), dt]);
        this.mix[k].needsUpdate = true;
      }
    }
    this.mixNow = this.mix[this.relaxation.restartPending !== 0 ? 0 : 1];
  }

  dispose(): void {
    for (const t of this.mix) t.dispose();
    this.relaxation.dispose();
  }
}

function checkBeta(b: number): number {
  if (!(b >= 0 && b < 1)) throw new Error(`GPU heavy ball: beta must be in [0, 1) (got ${b})`);
  return b;
}
