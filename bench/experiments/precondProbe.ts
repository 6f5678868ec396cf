// One-off (issue 19): the L-BFGS polish with a Hessian factor as H₀ (app/model/hessianFactor.ts) from the settle
// hand-over state (the settle bench's explicit ramp to 50 %): the factor's size, assembly and factor CPU ms, one
// solve's ms, and the iterations and CPU ms to the settle's hand-over residual (LBFGS_SETTLE_TOL), for each σ and
// refresh interval asked; with `--gershgorin`, the diagonal H₀ too. Load average beside every row. `--branch`: both
// polishes from the hand-over to a residual of 1e-9 (or the budget), and how far apart they end (over the diagonal):
// the factor's equilibrium against the one the diagonal polish reaches.
// `npx tsx bench/experiments/precondProbe.ts [--cases a,b] [--sigma 1e-6,1e-4] [--refresh 0,200] [--gershgorin] [--branch]`
import { loadavg } from 'node:os';
import { parseArgs } from 'node:util';
import { CpuSolver } from '../../app/model/cpuSolver.ts';
import { LbfgsSolver } from '../../app/model/lbfgs.ts';
import { LBFGS_SETTLE_TOL } from '../../app/model/settleSolver.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../../app/model/types.ts';
import { alignedError, sheetDiagonal } from '../../app/model/metrics.ts';
import { caseModel } from '../cpu.ts';

const REF = 'tests/fixtures/reference/origamisimulator';
const CASES: Record<string, { file?: string; cells: number }> = {
  BoxPleatPyramid: { file: `${REF}/Pleating/BoxPleatPyramid.fold`, cells: 0 },
  BoxPleatTessellation: { file: `${REF}/Pleating/BoxPleatTessellation.fold`, cells: 0 },
  miura30: { cells: 30 },
};
const PERCENT = 50;
const params = DEFAULT_PARAMS;

const { values } = parseArgs({ options: { cases: { type: 'string' }, sigma: { type: 'string' }, refresh: { type: 'string' }, gershgorin: { type: 'boolean' }, branch: { type: 'boolean' }, 'budget-ms': { type: 'string' } } });
const names = values.cases?.split(',') ?? ['BoxPleatPyramid', 'BoxPleatTessellation'];
const sigmas = (values.sigma ?? '1e-4').split(',').map(Number);
const refreshes = (values.refresh ?? '0').split(',').map(Number);
const budgetMs = Number(values['budget-ms'] ?? 30_000);
const load = () => loadavg()[0].toFixed(2);
const cpuMs = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; };

/** The settle bench's ramp: 30 frames of 50 explicit steps to 50 %, then 7 still frames (the quiet frames). */
function handOver(model: OrigamiModel) {
  const e = new CpuSolver();
  e.load(model); e.setParams({ ...params, damping: 0.1 });
  for (let f = 0; f < 37; f++) { e.setFoldPercent(Math.min(PERCENT, (PERCENT * (f + 1)) / 30)); e.step(50); }
  return { x: Float64Array.from(e.positions), angles: Float64Array.from(e.creaseAngles) };
}

function run(model: OrigamiModel, start: { x: Float64Array; angles: Float64Array }, label: string, opts: { preconditioner: 'gershgorin' | 'hessian'; sigma?: number; refreshEvery?: number; tol?: number }) {
  const c0 = cpuMs();
  const l = new LbfgsSolver(model, params, PERCENT, { initial: Float64Array.from(start.x), initialAngles: Float64Array.from(start.angles), tol: LBFGS_SETTLE_TOL, ...opts });
  l.factorSlice();
  const factorCpu = cpuMs() - c0;
  let solveMs = NaN;
  if (l.factorizations > 0) {
    const r = Float64Array.from(l.forces), z = new Float64Array(r.length);
    const t = performance.now();
    for (let k = 0; k < 5; k++) (l as unknown as { solveFactor: (r: Float64Array, z: Float64Array) => void }).solveFactor(r, z);
    solveMs = (performance.now() - t) / 5;
  }
  const c1 = cpuMs();
  let p = l.progress;
  while (!l.done && cpuMs() - c1 < budgetMs) p = l.iterate({ iterations: 25 });
  const iterCpu = cpuMs() - c1;
  console.log(`  ${label}: ${p.converged ? 'converged' : p.stalled ? 'stalled' : 'not converged'} at ${p.residual.toExponential(1)}, ${p.iterations} it, ${p.factorizations} factors (σ ${l.factorSigma}, size ${l.factorSize}, factor ${l.factorMs.toFixed(0)} ms, first ${factorCpu.toFixed(0)} CPU ms incl. setup, solve ${solveMs.toFixed(1)} ms, evaluation ${l.msPerEvaluation.toFixed(1)} ms), iterations ${iterCpu.toFixed(0)} CPU ms, total ${(factorCpu + iterCpu).toFixed(0)} CPU ms; load ${load()}`);
  return l.positions;
}

for (const name of names) {
  const c = CASES[name];
  if (!c) throw new Error(`precondProbe: unknown case "${name}" (cases: ${Object.keys(CASES).join(', ')})`);
  const model = caseModel(c);
  const start = handOver(model);
  console.log(`${name}: ${model.nodeCount} nodes, load ${load()}`);
  new LbfgsSolver(model, params, PERCENT, { initial: start.x, initialAngles: start.angles }).iterate({ iterations: 30 }); // JIT warm-up
  if (values.branch) {
    const a = run(model, start, 'Hessian to 1e-9', { preconditioner: 'hessian', refreshEvery: 50, tol: 1e-9 });
    const b = run(model, start, 'Gershgorin to 1e-9', { preconditioner: 'gershgorin', tol: 1e-9 });
    console.log(`  ends apart: ${(alignedError(a, b).max / sheetDiagonal(model.restPositions)).toExponential(2)} of the diagonal; load ${load()}`);
    continue;
  }
  if (values.gershgorin) run(model, start, 'Gershgorin', { preconditioner: 'gershgorin' });
  for (const sigma of sigmas) for (const refreshEvery of refreshes) run(model, start, `Hessian σ ${sigma}, refresh ${refreshEvery || 'never'}`, { preconditioner: 'hessian', sigma, refreshEvery });
}
