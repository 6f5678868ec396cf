// Strain as vertex colours for the glTF export, the colours the app shows with strain on: the paper's per-node strain
// (mean |Δl|/l0 of the node's beams, app/model/metrics.ts) through the ramp of the paper shader
// (app/display/paperMaterial.ts: sRGB (0.85, 0.88, 0.95) at 0 to (0.85, 0.1, 0.1) at the clip value). glTF's COLOR_0
// is linear, so the ramp's sRGB values are converted.
import { Color, SRGBColorSpace } from 'three';
import { nodeStrain } from '../model/metrics.ts';
import type { OrigamiModel } from '../model/types.ts';

const LOW: readonly [number, number, number] = [0.85, 0.88, 0.95];
const HIGH: readonly [number, number, number] = [0.85, 0.1, 0.1];

/** The ramp at strain `s` (clamped to [0, clip]), linear RGB into `out`. */
export function strainColor(s: number, clip: number, out = new Color()): Color {
  const t = clip > 0 ? Math.min(1, Math.max(0, s / clip)) : 1;
  return out.setRGB(LOW[0] + (HIGH[0] - LOW[0]) * t, LOW[1] + (HIGH[1] - LOW[1]) * t, LOW[2] + (HIGH[2] - LOW[2]) * t, SRGBColorSpace);
}

/**
 * RGB per vertex (linear, FOLD vertex order) for `positions` given in the PATTERN frame (positions() / the export's
 * input): strain is a ratio, but the model's rest lengths are internal, so positions go back to the internal frame.
 */
export function strainVertexColors(model: OrigamiModel, positions: ArrayLike<number>, clip: number): Float32Array {
  const n = model.nodeCount;
  if (positions.length !== 3 * n) throw new Error(`strain colours: got ${positions.length / 3} positions for ${n} nodes`);
  const internal = new Float64Array(3 * n);
  for (let i = 0; i < 3 * n; i++) internal[i] = (positions[i] - model.center[i % 3]) / model.scale;
  const strain = nodeStrain(model, internal);
  const out = new Float32Array(3 * n);
  const c = new Color();
  for (let v = 0; v < n; v++) {
    strainColor(strain[v], clip, c);
    out[3 * v] = c.r;
    out[3 * v + 1] = c.g;
    out[3 * v + 2] = c.b;
  }
  return out;
}
