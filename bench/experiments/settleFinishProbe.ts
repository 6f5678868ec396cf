// One-off: FIRE's residual along the box pleat's polish, and a Newton(-Krylov) finish tried from several residual
// levels: its time, iterations, move from FIRE's state and distance from the reference (docs/decisions/settle-policy.md).
// `npx tsx bench/experiments/settleFinishProbe.ts [boxpleat|crane|boxpleatTess]`
import { loadavg } from 'node:os';
import { FireSolver } from '../../app/model/fireSolver.ts';
import { CpuSolver } from '../../app/model/cpuSolver.ts';
import { solveStatic } from '../../app/model/staticSolver.ts';
import { alignedError, maxNodeMove, sheetDiagonal } from '../../app/model/metrics.ts';
import { DEFAULT_PARAMS } from '../../app/model/types.ts';
import { newtonReference, type CpuCase } from '../cpu.ts';
import { BOX_PLEAT } from '../run.ts';

const which = process.argv[2] ?? 'boxpleat';
const FILES: Record<string, string> = {
  boxpleat: BOX_PLEAT,
  crane: 'patterns/library/crane.fold',
  boxpleatTess: 'tests/fixtures/reference/origamisimulator/Pleating/BoxPleatTessellation.fold',
};
const c: CpuCase = { cells: 0, params: { ...DEFAULT_PARAMS }, percent: 50, maxSteps: 0, gpuSteps: { paper: 0, fire: 0, heavyBall: 0 }, solvers: [], name: which, description: '', file: FILES[which], referenceFromFireSteps: 12_000 };
const ref = newtonReference(c);
const model = ref.model;
const diag = sheetDiagonal(model.restPositions);
console.log(`${which}: ${model.nodeCount} nodes, reference ${ref.iterations} it ${ref.ms.toFixed(0)} ms, load ${loadavg()[0].toFixed(1)}`);
// The explicit ramp as the bench gives it: 30 frames of 50 steps to 50 %, 7 still frames.
const e = new CpuSolver();
e.load(model); e.setParams({ ...c.params, damping: 0.1 });
for (let f = 0; f < 37; f++) { e.setFoldPercent(Math.min(50, (50 * (f + 1)) / 30)); e.step(50); }
const fire = new FireSolver();
fire.load(model); fire.setParams(c.params); fire.setFoldPercent(50);
fire.setState(e.positions, e.creaseAngles);
let steps = 0;
const t0 = performance.now();
for (const tol of [1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5]) {
  const r = fire.relax(tol, 200_000);
  steps += r.steps;
  const fireMs = performance.now() - t0;
  const x = Float64Array.from(fire.positions);
  for (const linear of ['cg', 'cholesky'] as const) {
    if (linear === 'cholesky' && model.nodeCount > 3000) continue;
    const t1 = performance.now();
    const n = solveStatic(model, c.params, 50, { initial: x, initialAngles: Float64Array.from(fire.creaseAngles), linear, maxIter: 200 });
    const nMs = performance.now() - t1;
    console.log(`FIRE to ${tol}: ${steps} steps ${fireMs.toFixed(0)} ms, FIRE err ${(alignedError(x, ref.positions).max / diag).toExponential(1)}; ` +
      `${linear}: ${n.iterations} it ${nMs.toFixed(0)} ms conv ${n.converged} move ${(maxNodeMove(x, n.positions) / diag).toExponential(1)} err ${(alignedError(n.positions, ref.positions).max / diag).toExponential(1)} dE ${(n.energy - n.energies[0]).toExponential(1)}`);
  }
}
