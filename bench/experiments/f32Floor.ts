// The force that float32 storage alone leaves at an exact equilibrium: the Newton solution (float64) of a Miura-ori
// rounded to float32 and evaluated in float64, against the sleep thresholds of app/engine/sleep.ts with and without
// their float32 floor. The GPU's float32 arithmetic adds more noise on top, so this is a lower bound of its floor.
//   npx tsx bench/experiments/f32Floor.ts [cells=10]
import { compileModel } from '../../app/model/compile.ts';
import { evaluate } from '../../app/model/forces.ts';
import { residual } from '../../app/model/metrics.ts';
import { solveStatic } from '../../app/model/staticSolver.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type SolverParams } from '../../app/model/types.ts';
import { restThresholds } from '../../app/engine/sleep.ts';
import { miuraOri } from '../../patterns/generators/miura.ts';
import { STIFF_PARAMS } from '../cpu.ts';

const PERCENT = 50;

/** Largest |F| over the nodes of `positions`, fold angles unwrapped against `angles`. */
function maxNodeForce(model: OrigamiModel, params: SolverParams, positions: Float64Array, angles: Float64Array) {
  const f = new Float64Array(3 * model.nodeCount);
  evaluate(model, params, PERCENT / 100, positions, f, { creaseAngle: Float64Array.from(angles) });
  let max = 0;
  for (let v = 0; v < model.nodeCount; v++) max = Math.max(max, Math.hypot(f[3 * v], f[3 * v + 1], f[3 * v + 2]));
  return max;
}

function main(): void {
  const cells = Number(process.argv[2] ?? 10);
  const model = compileModel(miuraOri({ cellsX: cells, cellsY: cells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
  console.log(`Miura ${cells}×${cells}, γ 60°, fold ${PERCENT} %: ${model.nodeCount} nodes`);
  for (const [name, params] of [['default', DEFAULT_PARAMS], ['stiff', STIFF_PARAMS]] as const) {
    const ref = solveStatic(model, params, PERCENT);
    if (!ref.converged) throw new Error(`${name}: Newton reference did not converge`);
    const rounded = Float64Array.from(ref.positions, Math.fround);
    const state = { creaseAngle: ref.creaseAngles };
    const exact = residual(model, params, PERCENT / 100, ref.positions, { state });
    const stored = residual(model, params, PERCENT / 100, rounded, { state });
    const f64 = restThresholds(model, params), f32 = restThresholds(model, params, { float32: true });
    console.log(
      `${name}: max |F| ${maxNodeForce(model, params, ref.positions, ref.creaseAngles).toExponential(2)} exact, ` +
      `${maxNodeForce(model, params, rounded, ref.creaseAngles).toExponential(2)} rounded to float32; ` +
      `relative residual ${exact.relative.toExponential(2)} → ${stored.relative.toExponential(2)}; ` +
      `sleep max |F| threshold ${f64.residual.toExponential(2)} (float64), ` +
      `${f32.residual.toExponential(2)} (float32 floor)`,
    );
  }
}

if (process.argv[1] && import.meta.url.endsWith(process.argv[1].split('/').pop()!)) main();
