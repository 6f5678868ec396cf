// Polyak's heavy-ball iteration with the same Gershgorin masses as FIRE: v ← β v + dt M⁻¹F, x ← x + dt v, i.e.
// x_{k+1} = x_k + β (x_k − x_{k−1}) + dt² M⁻¹F. A fixed momentum with no restarts of its own: the simplest method
// whose iteration count grows like √κ, and what FIRE is measured against. β near 1 suits stiff (ill-conditioned)
// material, where the optimal β is 1 − O(1/√κ); too large a β rings on soft material.
//
// Pins, pulls, the restart rule (v = 0 on any change) and the NaN fallback are the relaxations' (relaxation.ts).
// Its step takes no contact bound (x moves by dt·v even with contact on).
import type { Solver } from './types.ts';
import { CpuIntegrator, type CpuMethod } from './cpuIntegrator.ts';
import { configureGershgorin, relaxationStep } from './relaxation.ts';

export interface HeavyBallMethod extends CpuMethod {
  readonly id: 'heavyBall';
  /** Momentum kept per step. */
  readonly beta: number;
}

/** β ∈ [0, 1): momentum kept per step; dt in units of the Gershgorin-stable step (≤ 1 is stable with β < 1). */
export function heavyBallMethod(beta = 0.99, dt = 1): HeavyBallMethod {
  if (!(beta >= 0 && beta < 1)) throw new Error(`HeavyBallSolver: beta must be in [0, 1) (got ${beta})`);
  if (!(dt > 0 && dt <= 2)) throw new Error(`HeavyBallSolver: dt must be in (0, 2] (got ${dt})`);
  const start = (h: CpuIntegrator): void => {
    h.dt = dt;
  };
  return {
    id: 'heavyBall',
    checksInput: true,
    beta,
    configure: configureGershgorin,
    restart(h) {
      h.v.fill(0);
      h.dt = dt;
    },
    step: (h) => relaxationStep(h, advance, start),
  };

  function advance(h: CpuIntegrator, m: { nodeCount: number }): void {
    const { x, v, f, mass } = h;
    const step = h.dt;
    for (let node = 0; node < m.nodeCount; node++) {
      const o = 3 * node, w = step / mass[node];
      for (let d = o; d < o + 3; d++) {
        v[d] = beta * v[d] + w * f[d];
        x[d] += step * v[d];
      }
    }
  }
}

/** The CPU host running heavy ball: `new HeavyBallSolver(beta, dt)` with a setState. */
export class HeavyBallSolver extends CpuIntegrator<HeavyBallMethod> implements Solver {
  constructor(beta = 0.99, dt = 1) {
    super(heavyBallMethod(beta, dt));
  }

  get beta(): number {
    return this.method.beta;
  }

  /** Starts from the given positions and unwrapped angles (default: unwrapped against the current ones), v = 0. */
  setState(positions: Float64Array, creaseAngles?: Float64Array): void {
    this.startFrom(positions, null, creaseAngles ?? 'unwrap');
  }
}
