// Figures the panel shows that are not in the store: frame time (measured in the render loop), and the max strain
// (on the GPU paths a 1×1 reduction read a few times a second; on the CPU paths from positions already on the CPU).
import { beamStrain } from '../model/metrics.ts';
import type { OrigamiModel } from '../model/types.ts';

export const liveFigures = {
  /** Exponential moving average of the frame interval, ms. */
  frameMs: 0,
};

export type Convergence = 'moving' | 'settled' | 'paused' | 'unknown';

/** Max beam strain of CPU-side positions (pattern frame); reuses its scratch arrays while the model stays. */
export class StrainProbe {
  private model: OrigamiModel | null = null;
  private internal = new Float64Array(0);
  private strain = new Float64Array(0);

  measure(model: OrigamiModel, positions: readonly (readonly number[])[]): number {
    if (model !== this.model) {
      this.model = model;
      this.internal = new Float64Array(3 * model.nodeCount);
      this.strain = new Float64Array(model.beamCount);
    }
    const { scale, center } = model;
    for (let i = 0; i < model.nodeCount; i++) {
      for (let k = 0; k < 3; k++) this.internal[3 * i + k] = (positions[i][k] - center[k]) / scale;
    }
    const s = beamStrain(model, this.internal, this.strain);
    let maxStrain = 0;
    for (let b = 0; b < s.length; b++) if (s[b] > maxStrain) maxStrain = s[b];
    return maxStrain;
  }
}
