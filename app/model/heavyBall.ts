// Polyak's heavy-ball iteration with the same Gershgorin masses as FIRE: v ← β v + dt M⁻¹F, x ← x + dt v, i.e.
// x_{k+1} = x_k + β (x_k − x_{k−1}) + dt² M⁻¹F. A fixed momentum with no restarts: the simplest method whose
// iteration count grows like √κ, and what FIRE is measured against. β near 1 suits stiff (ill-conditioned)
// material, where the optimal β is 1 − O(1/√κ); too large a β rings on soft material.
//
// Pins, pulls, the restart rule (v = 0 on any change) and the NaN fallback are FireSolver's.
import { FireSolver } from './fireSolver.ts';
import type { OrigamiModel } from './types.ts';

export class HeavyBallSolver extends FireSolver {
  override readonly name: string = 'cpu-heavy-ball-f64';
  readonly beta: number;

  /** β ∈ [0, 1): momentum kept per step; dt in units of the Gershgorin-stable step (≤ 1 is stable with β < 1). */
  constructor(beta = 0.99, dt = 1) {
    super({ dtStart: dt, dtMax: dt, dtMin: dt });
    if (!(beta >= 0 && beta < 1)) throw new Error(`HeavyBallSolver: beta must be in [0, 1) (got ${beta})`);
    if (!(dt > 0 && dt <= 2)) throw new Error(`HeavyBallSolver: dt must be in (0, 2] (got ${dt})`);
    this.beta = beta;
  }

  protected override integrate(m: OrigamiModel): void {
    const { x, v, f, mass, dt, beta } = this;
    for (let node = 0; node < m.nodeCount; node++) {
      const o = 3 * node, w = dt / mass[node];
      for (let d = o; d < o + 3; d++) {
        v[d] = beta * v[d] + w * f[d];
        x[d] += dt * v[d];
      }
    }
  }
}
