// Static solvers on large models (issue 19): envelope-Cholesky Newton, Newton–Krylov (truncated CG) and CPU FIRE
// (Gershgorin masses), each from flat to a relative residual of 1e-9, default material. Per row: wall time,
// iterations, final residual, and the aligned distance to the Cholesky result (or to CG's where Cholesky did not
// finish) as a fraction of the sheet diagonal. One process, one run, cases in order; every row is printed as it
// finishes (the 1-minute load average beside it: the machine may be shared) and the whole set written to
// bench/results/static-scaling.json (`npm run bench -- --report` puts it in docs/BENCHMARKS.md).
// Run: `npx tsx bench/staticScaling.ts [--cases a,b] [--fire-ms N] [--skip-cholesky-above N]`.
import { writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { solveStatic, type StaticResult } from '../app/model/staticSolver.ts';
import { FireSolver } from '../app/model/fireSolver.ts';
import { alignedError } from '../app/model/metrics.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../app/model/types.ts';
import { caseModel } from './cpu.ts';
import { load1 } from './progress.ts';
import { machineInfo } from './run.ts';
import type { StaticScalingRow } from './staticScalingReport.ts';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const TOL = 1e-9;
const REF = 'tests/fixtures/reference/origamisimulator';

/** `ramp`: fold in these steps, each solve started from the last (the CLI's --frames): keeps to one branch. */
interface Case { id: string; file?: string; cells: number; percent: number; ramp?: readonly number[] }
const CASES: readonly Case[] = [
  { id: 'crane-100', file: 'patterns/library/crane.fold', cells: 0, percent: 100 },
  { id: 'BoxPleatPyramid-50', file: `${REF}/Pleating/BoxPleatPyramid.fold`, cells: 0, percent: 50 },
  { id: 'langCardinal-50', file: `${REF}/Origami/langCardinal.svg`, cells: 0, percent: 50 },
  { id: 'langKnlDragon-50', file: `${REF}/Origami/langKnlDragon.svg`, cells: 0, percent: 50 },
  { id: 'miura50x50-50', cells: 50, percent: 50 },
  { id: 'BoxPleatTessellation-50', file: `${REF}/Pleating/BoxPleatTessellation.fold`, cells: 0, percent: 50 },
];

type Row = StaticScalingRow;

function diagonal(model: OrigamiModel): number {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let v = 0; v < model.nodeCount; v++) {
    for (let d = 0; d < 3; d++) { lo[d] = Math.min(lo[d], model.restPositions[3 * v + d]); hi[d] = Math.max(hi[d], model.restPositions[3 * v + d]); }
  }
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

/** Newton along the case's ramp; iterations summed. */
function runStatic(model: OrigamiModel, c: Case, linear: 'cholesky' | 'cg'): StaticResult {
  let r: StaticResult | null = null;
  let iterations = 0, linearIterations = 0;
  for (const percent of c.ramp ?? [c.percent]) {
    r = solveStatic(model, DEFAULT_PARAMS, percent, { tol: TOL, linear, initial: r?.positions, initialAngles: r?.creaseAngles });
    iterations += r.iterations;
    linearIterations += r.linearIterations;
    if (!r.converged) break;
  }
  return { ...(r as StaticResult), iterations, linearIterations };
}

function runFire(model: OrigamiModel, c: Case, budgetMs: number) {
  const s = new FireSolver();
  s.load(model);
  s.setParams(DEFAULT_PARAMS);
  const t0 = performance.now();
  let steps = 0, r = { residual: NaN, converged: false };
  for (const percent of c.ramp ?? [c.percent]) {
    s.setFoldPercent(percent);
    r = { ...r, converged: false };
    while (!r.converged && performance.now() - t0 < budgetMs) {
      const chunk = s.relax(TOL, 2000);
      steps += chunk.steps;
      r = chunk;
    }
  }
  return { ms: performance.now() - t0, steps, residual: r.residual, converged: r.converged, positions: s.positions };
}

function main(): void {
  const { values } = parseArgs({ options: { cases: { type: 'string' }, 'fire-ms': { type: 'string' }, 'skip-cholesky-above': { type: 'string' } } });
  const only = values.cases?.split(',');
  const fireMs = Number(values['fire-ms'] ?? 120_000);
  const skipAbove = Number(values['skip-cholesky-above'] ?? Infinity);
  if (!(fireMs > 0) || !(skipAbove > 0)) throw new Error(`--fire-ms and --skip-cholesky-above must be > 0, got ${values['fire-ms']} and ${values['skip-cholesky-above']}`);
  const machine = machineInfo();
  const rows: Row[] = [];
  const out = join(ROOT, 'bench/results/static-scaling.json');
  console.log(`machine: ${machine.cpu}, ${machine.cores} cores, load ${machine.loadAverage}`);
  for (const c of CASES) {
    if (only && !only.includes(c.id)) continue;
    const model = caseModel(c);
    const diag = diagonal(model);
    const results: Partial<Record<'cholesky' | 'cg', StaticResult>> = {};
    const times: Partial<Record<'cholesky' | 'cg', number>> = {};
    for (const linear of ['cg', 'cholesky'] as const) {
      if (linear === 'cholesky' && model.nodeCount > skipAbove) continue;
      const t0 = performance.now();
      results[linear] = runStatic(model, c, linear);
      times[linear] = performance.now() - t0;
    }
    const refName = results.cholesky ? 'cholesky' : 'cg';
    const ref = (results.cholesky ?? results.cg) as StaticResult;
    const dist = (p: Float64Array) => alignedError(p, ref.positions).max / diag;
    const emit = (row: Row) => { rows.push(row); console.log(JSON.stringify(row)); };
    const f = runFire(model, c, fireMs);
    const toFire = (p: Float64Array) => alignedError(p, f.positions).max / diag;
    for (const linear of ['cholesky', 'cg'] as const) {
      const r = results[linear];
      if (!r) continue;
      emit({
        case: c.id, nodes: model.nodeCount, solver: linear, ms: Math.round(times[linear] as number), iterations: r.iterations,
        linearIterations: linear === 'cg' ? r.linearIterations : undefined, residual: r.residual, converged: r.converged,
        distance: linear === refName ? null : dist(r.positions), distanceToFire: toFire(r.positions), reference: refName, loadAverage: load1(),
      });
    }
    emit({
      case: c.id, nodes: model.nodeCount, solver: 'fire', ms: Math.round(f.ms), iterations: f.steps, residual: f.residual,
      converged: f.converged, distance: dist(f.positions), distanceToFire: null, reference: refName, loadAverage: load1(),
    });
    // Written after every case, so a run cut short keeps what it measured.
    writeFileSync(out, `${JSON.stringify({ kind: 'origami-xr-static-scaling', date: new Date().toISOString(), tol: TOL, fireBudgetMs: fireMs, machine: { ...machine, loadAverageEnd: load1() }, rows }, null, 2)}\n`);
  }
  console.log(`wrote ${out}`);
}

main();
