// Why the float32 explicit solver stalls: app/model/cpuSolver.ts's step with every STORED value (x, v) rounded to
// float32 as the GPU's RGBA32F textures round them, forces still evaluated in float64 from the rounded positions
// (so force rounding is ruled out as the cause). Modes: f64 (the CPU solver), f32 (plain x += dt·v), f32-kahan
// (compensated: the part of dt·v that x could not take is kept in a float32 `lo` and added to the next update).
// Prints error vs steps against the Newton reference and, per sample, how many position updates were lost
// entirely (fl(x + dx) = x with dx ≠ 0) and the median |dx| / ulp(x).
//   npx tsx bench/experiments/f32Creep.ts [cells=10] [steps=120000] [modes=f64,f32,f32-kahan]
import { compileModel } from '../../app/model/compile.ts';
import { createEvalState, evaluate } from '../../app/model/forces.ts';
import { timeStep } from '../../app/model/dt.ts';
import { solveStatic } from '../../app/model/staticSolver.ts';
import { alignedError } from '../../app/model/kabsch.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type SolverParams } from '../../app/model/types.ts';
import { miuraOri } from '../../patterns/generators/miura.ts';

export type CreepMode = 'f64' | 'f32' | 'f32-kahan';

export interface CreepSample {
  steps: number;
  /** Panel lengths (model units × scale). */
  error: number;
  /** Of the non-zero position updates in the last step: fraction lost entirely. */
  lost: number;
  /** Median over coordinates of |dt·v| / ulp(|x|) in the last step. */
  medianRatio: number;
}

/** ulp of a float32 value: the spacing of float32 numbers from |x| up. */
export function ulp32(x: number): number {
  const a = Math.abs(Math.fround(x));
  if (a < 2 ** -126) return 2 ** -149;
  return 2 ** (Math.floor(Math.log2(a)) - 23);
}

/** Explicit steps from flat in the given storage mode; a sample every `every` steps. */
export function creep(
  model: OrigamiModel, params: SolverParams, percent: number, ref: Float64Array,
  mode: CreepMode, steps: number, every: number,
): CreepSample[] {
  const r = mode === 'f64' ? (a: number) => a : Math.fround;
  const n = model.nodeCount;
  const x = Float64Array.from(model.restPositions, r);
  const lo = new Float64Array(3 * n);
  const v = new Float64Array(3 * n);
  const f = new Float64Array(3 * n);
  const state = createEvalState(model);
  const dt = timeStep(model, params);
  const damping = new Float64Array(model.beamCount);
  for (let b = 0; b < model.beamCount; b++) {
    const k = params.EA / model.beamRestLength[b];
    damping[b] = 2 * params.damping * Math.sqrt(k * Math.min(model.nodeMass[model.beams[2 * b]], model.nodeMass[model.beams[2 * b + 1]]));
  }
  const ratios = new Float64Array(3 * n);
  const out: CreepSample[] = [];
  for (let s = 1; s <= steps; s++) {
    evaluate(model, params, percent / 100, x, f, state);
    for (let b = 0; b < model.beamCount; b++) {
      const p = 3 * model.beams[2 * b], q = 3 * model.beams[2 * b + 1];
      for (let d = 0; d < 3; d++) {
        const df = damping[b] * (v[q + d] - v[p + d]);
        f[p + d] += df;
        f[q + d] -= df;
      }
    }
    const sample = s % every === 0;
    let moved = 0, lost = 0;
    for (let node = 0; node < n; node++) {
      const w = r(dt / model.nodeMass[node]);
      for (let d = 0; d < 3; d++) {
        const o = 3 * node + d;
        v[o] = r(v[o] + r(w * r(f[o])));
        const dx = r(r(dt) * v[o]);
        if (mode === 'f32-kahan') {
          // Compensated sum (Kahan): y = dx + lo; t = fl(x + y); lo = fl(y − (t − x)); the GPU does the same.
          const y = r(dx + lo[o]);
          const t = r(x[o] + y);
          lo[o] = r(y - r(t - x[o]));
          if (sample) { if (dx !== 0) moved++; if (dx !== 0 && t === x[o]) lost++; }
          if (sample) ratios[o] = Math.abs(dx) / ulp32(x[o]);
          x[o] = t;
        } else {
          const t = r(x[o] + dx);
          if (sample) { if (dx !== 0) moved++; if (dx !== 0 && t === x[o]) lost++; ratios[o] = Math.abs(dx) / ulp32(x[o]); }
          x[o] = t;
        }
      }
    }
    if (sample) {
      const sorted = Float64Array.from(ratios).sort();
      out.push({
        steps: s,
        error: alignedError(x, ref).max * model.scale,
        lost: moved ? lost / moved : 0,
        medianRatio: sorted[sorted.length >> 1],
      });
    }
  }
  return out;
}

function main(): void {
  const cells = Number(process.argv[2] ?? 10);
  const steps = Number(process.argv[3] ?? 120_000);
  const modes = (process.argv[4] ?? 'f64,f32,f32-kahan').split(',') as CreepMode[];
  const model = compileModel(miuraOri({ cellsX: cells, cellsY: cells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
  const params = { ...DEFAULT_PARAMS, damping: 0.45 };
  const ref = solveStatic(model, params, 50);
  if (!ref.converged) throw new Error('Newton reference did not converge');
  console.log(`Miura ${cells}×${cells}: ${model.nodeCount} nodes, scale ${model.scale}, dt ${timeStep(model, params)}`);
  for (const mode of modes) {
    const t0 = performance.now();
    const samples = creep(model, params, 50, ref.positions, mode, steps, Math.max(1, Math.round(steps / 60)));
    const first = (tol: number) => {
      let k = samples.length;
      while (k > 0 && samples[k - 1].error <= tol) k--;
      return k === samples.length ? 'never' : String(samples[k].steps);
    };
    console.log(`\n${mode}: 1e-2 at ${first(1e-2)}, 1e-3 at ${first(1e-3)} (${((performance.now() - t0) / 1000).toFixed(1)} s)`);
    for (const p of samples) {
      console.log(`  ${String(p.steps).padStart(7)}  err ${p.error.toExponential(3)}  lost ${(100 * p.lost).toFixed(1).padStart(5)} %  median |dx|/ulp ${p.medianRatio.toExponential(2)}`);
    }
  }
}

if (process.argv[1] && import.meta.url.endsWith(process.argv[1].split('/').pop()!)) main();
