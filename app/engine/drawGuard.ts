// What the engine checks and computes before CPU positions are drawn: a blow-up bound (never draw a non-finite
// or far-flung state) and the per-node strain colouring. Scratch sized on load; no allocation per frame.
import { blowUpBound, extentOf, firstOutOfBound } from '../model/blowUp';
import { beamStrain } from '../model/metrics';
import type { OrigamiModel } from '../model/types';

export class DrawGuard {
  private bound = Infinity;
  private boundModel: OrigamiModel | null = null;
  private beamScratch = new Float64Array(0);
  private nodeScratch = new Float64Array(0);

  /** A new model: strain scratch sized for it. */
  resize(model: OrigamiModel): void {
    this.beamScratch = new Float64Array(model.beamCount);
    this.nodeScratch = new Float64Array(model.nodeCount);
  }

  /** The first coordinate of `p` out of the model's blow-up bound (app/model/blowUp.ts), or −1. */
  firstBad(model: OrigamiModel | null, p: Float64Array): number {
    if (this.boundModel !== model) {
      this.boundModel = model;
      this.bound = model ? blowUpBound(extentOf(model.restPositions)) : Infinity;
    }
    return firstOutOfBound(p, this.bound);
  }

  /** The paper's per-node strain (mean |Δl|/l0 of the node's beams), into scratch. */
  nodeStrain(m: OrigamiModel, p: Float64Array): Float64Array {
    const beam = beamStrain(m, p, this.beamScratch);
    const node = this.nodeScratch;
    for (let v = 0; v < m.nodeCount; v++) {
      const s = m.nodeBeamStart[v];
      const e = m.nodeBeamStart[v + 1];
      let sum = 0;
      for (let t = s; t < e; t++) sum += beam[m.nodeBeams[t] >> 1];
      node[v] = e > s ? sum / (e - s) : 0;
    }
    return node;
  }
}
