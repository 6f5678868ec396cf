// Figures the panel shows that are not in the store: frame time (measured in the render loop), and the max
// strain and convergence state (from positions read back asynchronously a few times a second, never per frame).
import { beamStrain } from '../model/metrics';
import type { OrigamiModel } from '../model/types';

export const liveFigures = {
  /** Exponential moving average of the frame interval, ms. */
  frameMs: 0,
};

export type Convergence = 'moving' | 'settled' | 'paused' | 'unknown';

/**
 * A node moving less than this fraction of the sheet size between two reads (~0.5 s apart) counts as still;
 * float32 positions of a sheet of size 1 resolve ~1e-7, so 1e-5 is well above noise and well below a visible move.
 */
export const SETTLED_FRACTION = 1e-5;

/** Max beam strain and how far any node moved since the previous read; reuses its scratch arrays. */
export class StrainProbe {
  private model: OrigamiModel | null = null;
  private internal = new Float64Array(0);
  private prev = new Float64Array(0);
  private strain = new Float64Array(0);
  private hasPrev = false;

  measure(model: OrigamiModel, positions: readonly (readonly number[])[]): { maxStrain: number; moved: number } {
    if (model !== this.model) {
      this.model = model;
      this.internal = new Float64Array(3 * model.nodeCount);
      this.prev = new Float64Array(3 * model.nodeCount);
      this.strain = new Float64Array(model.beamCount);
      this.hasPrev = false;
    }
    const { scale, center } = model;
    let moved = 0;
    for (let i = 0; i < model.nodeCount; i++) {
      for (let k = 0; k < 3; k++) {
        const v = (positions[i][k] - center[k]) / scale;
        const d = Math.abs(v - this.prev[3 * i + k]);
        if (d > moved) moved = d;
        this.internal[3 * i + k] = v;
      }
    }
    this.prev.set(this.internal);
    const first = !this.hasPrev;
    this.hasPrev = true;
    const s = beamStrain(model, this.internal, this.strain);
    let maxStrain = 0;
    for (let b = 0; b < s.length; b++) if (s[b] > maxStrain) maxStrain = s[b];
    // Internal units: the sheet is ~1 across, so `moved` is already a fraction of its size.
    return { maxStrain, moved: first ? Infinity : moved };
  }
}
