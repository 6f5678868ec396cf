// Polyak's heavy ball on the GPU, app/model/heavyBall.ts's iteration: v ← β v + dt M⁻¹F, x ← x + dt v, with the
// same Gershgorin masses. It is GpuFireSolver with FIRE's global decision (sum pyramid + fireState, which needs
// a reduction every step) replaced by a constant mixing texel: fireUpdate.frag.glsl computes
// keep·(v + dt F/m) + (s/m) F, which with keep = β and s = dt(1 − β) is β v + dt F/m. Passes per step: crease →
// forces → update; no reduction, no readback. Restarts (v = 0 on a changed param, pin or fold %) are FIRE's, as
// on the CPU. readFireState() means nothing here (its scalar state is never written).
import type { DataTexture, Texture } from 'three';
import { GpuFireSolver, type FireResources } from './GpuFireSolver.ts';
import type { GpuSolverOptions, Loaded } from './GpuSolver.ts';
import { dataTexture } from './dataTexture.ts';

/** β for the default material (CPU bench: 1e-3 in 1,650 steps on the 10×10 Miura); stiff material wants 0.999. */
export const DEFAULT_HEAVY_BALL_BETA = 0.99;

export class GpuHeavyBallSolver extends GpuFireSolver {
  private readonly dtUnit: number;
  private betaValue: number;
  /** (zero v, keep, s, dt): [0] for the step after a restart, [1] for every other. */
  private readonly mixData = [new Float32Array(4), new Float32Array(4)];
  private readonly mix: DataTexture[];
  private mixKey = '';

  /**
   * beta ∈ [0, 1); dt in units of the Gershgorin-stable step, as HeavyBallSolver. The axial dashpot of FIRE's
   * force pass defaults to 0 here, which is the CPU iteration exactly (β < 1 already drains the ringing).
   */
  constructor(
    renderer: ConstructorParameters<typeof GpuFireSolver>[0],
    options: GpuSolverOptions & { beta?: number; dt?: number; axialDamping?: number } = {},
  ) {
    const dt = options.dt ?? 1;
    if (!(dt > 0 && dt <= 2)) throw new Error(`GpuHeavyBallSolver: dt must be in (0, 2] (got ${dt})`);
    super(renderer, { ...options, fire: { dtStart: dt, dtMax: dt, dtMin: dt }, axialDamping: options.axialDamping ?? 0 });
    this.dtUnit = dt;
    this.betaValue = checkBeta(options.beta ?? DEFAULT_HEAVY_BALL_BETA);
    this.mix = this.mixData.map((d) => dataTexture(d, 1, 1));
  }

  /** Momentum kept per step. Changing it restarts (v = 0), as any other change of the iteration does. */
  get beta(): number {
    return this.betaValue;
  }
  set beta(b: number) {
    checkBeta(b);
    if (b === this.betaValue) return;
    this.betaValue = b;
    this.markRestart();
  }

  override dispose(): void {
    for (const t of this.mix) t.dispose();
    super.dispose();
  }

  protected override mixTexture(l: Loaded, _f: FireResources): Texture {
    const dt = this.dtUnit * l.health.state.dtScale, b = this.betaValue;
    const key = `${dt},${b}`;
    if (key !== this.mixKey) {
      this.mixKey = key;
      for (let k = 0; k < 2; k++) {
        this.mixData[k].set([k === 0 ? 1 : 0, b, dt * (1 - b), dt]);
        this.mix[k].needsUpdate = true;
      }
    }
    return this.mix[this.restartPending !== 0 ? 0 : 1];
  }
}

function checkBeta(b: number): number {
  if (!(b >= 0 && b < 1)) throw new Error(`GpuHeavyBallSolver: beta must be in [0, 1) (got ${b})`);
  return b;
}
