// One-off (issue 19): from the settle hand-over state (the bench's explicit ramp to 50 %), time and iterations until
// the shape stays within 1e-3 of the sheet diagonal of the Newton reference, for FIRE, FIRE → Newton finish (the
// worker's settle today), L-BFGS (app/model/lbfgs.ts) alone, and FIRE → L-BFGS. Reference: the Newton finish's own
// solve (Cholesky below FINISH_CG_NODES, CG above) from FIRE's state at a residual of 1e-4, to 1e-9: the branch the
// dynamics follows. The machine is shared: the three runs from the hand-over go round-robin in slices of 25
// steps, each charged its own process CPU time (process.cpuUsage), so a load change hits all alike; the load
// average is printed beside every row.
// `npx tsx bench/experiments/lbfgsProbe.ts [--cases a,b] [--budget-ms N]`
import { loadavg } from 'node:os';
import { parseArgs } from 'node:util';
import { CpuSolver } from '../../app/model/cpuSolver.ts';
import { FireSolver } from '../../app/model/fireSolver.ts';
import { LbfgsSolver } from '../../app/model/lbfgs.ts';
import { solveStatic } from '../../app/model/staticSolver.ts';
import { FINISH_CG_NODES, FINISH_RESIDUAL } from '../../app/model/settleSolver.ts';
import { alignedError, sheetDiagonal } from '../../app/model/metrics.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../../app/model/types.ts';
import { caseModel } from '../cpu.ts';

const REF = 'tests/fixtures/reference/origamisimulator';
const CASES: Record<string, { file?: string; cells: number }> = {
  BoxPleatPyramid: { file: `${REF}/Pleating/BoxPleatPyramid.fold`, cells: 0 },
  langCardinal: { file: `${REF}/Origami/langCardinal.svg`, cells: 0 },
  langKnlDragon: { file: `${REF}/Origami/langKnlDragon.svg`, cells: 0 },
  BoxPleatTessellation: { file: `${REF}/Pleating/BoxPleatTessellation.fold`, cells: 0 },
  miura50x50: { cells: 50 },
};
const PERCENT = 50;
const GOAL = 1e-3;
/** A run stops once two orders under the goal (then it stays under it) or at the budget. */
const STOP = 1e-5;
const SAMPLE = 25;

const { values } = parseArgs({ options: { cases: { type: 'string' }, 'budget-ms': { type: 'string' } } });
const names = values.cases?.split(',') ?? Object.keys(CASES);
const budgetMs = Number(values['budget-ms'] ?? 60_000);
const load = () => loadavg()[0].toFixed(2);
const params = DEFAULT_PARAMS;

/** The settle bench's ramp: 30 frames of 50 explicit steps to 50 %, then 7 still frames (the quiet frames). */
function handOver(model: OrigamiModel) {
  const e = new CpuSolver();
  e.load(model); e.setParams({ ...params, damping: 0.1 });
  for (let f = 0; f < 37; f++) { e.setFoldPercent(Math.min(PERCENT, (PERCENT * (f + 1)) / 30)); e.step(50); }
  return { x: Float64Array.from(e.positions), angles: Float64Array.from(e.creaseAngles) };
}

/** Process CPU ms (user + system): a single-threaded run's own time, whatever else the machine runs. */
const cpuMs = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; };

interface Runner {
  label: string;
  /** One slice; returns the iterations (steps) so far. */
  slice(): number;
  positions(): Float64Array;
  done(): boolean;
  /** CPU ms and steps charged before this run (FIRE's part of FIRE → L-BFGS). */
  offsetMs: number;
  offsetIts: number;
  ms: number[]; its: number[]; err: number[]; stopped: boolean;
}
/** CPU ms and iterations from which the error stays under GOAL (null: not by the end). */
function reached(t: Runner): { ms: number; its: number } | null {
  let at = -1;
  for (let i = t.err.length - 1; i >= 0 && t.err[i] < GOAL; i--) at = i;
  return at < 0 ? null : { ms: t.ms[at], its: t.its[at] };
}

function fireTo(model: OrigamiModel, x: Float64Array, angles: Float64Array, until: (f: FireSolver, steps: number, ms: number) => boolean) {
  const f = new FireSolver();
  f.load(model); f.setParams(params); f.setFoldPercent(PERCENT); f.setState(x, angles);
  const t0 = performance.now();
  let steps = 0;
  while (!until(f, steps, performance.now() - t0)) { f.step(SAMPLE); steps += SAMPLE; }
  return { f, steps, ms: performance.now() - t0 };
}

for (const name of names) {
  const c = CASES[name];
  if (!c) throw new Error(`lbfgsProbe: unknown case "${name}" (cases: ${Object.keys(CASES).join(', ')})`);
  const model = caseModel(c);
  const diag = sheetDiagonal(model.restPositions);
  const start = handOver(model);
  // Warm-up (JIT) on throwaway copies.
  new LbfgsSolver(model, params, PERCENT, { initial: start.x, initialAngles: start.angles }).iterate({ iterations: 50 });
  fireTo(model, start.x, start.angles, (_f, s) => s >= 100);

  // FIRE to the finish's residual, then the finish's Newton solve: the reference.
  let c0 = cpuMs();
  const pre = fireTo(model, start.x, start.angles, (f, s) => (s % 100 === 0 && f.residualNow().relative <= FINISH_RESIDUAL) || s > 200_000);
  const preCpu = cpuMs() - c0;
  const linear = model.nodeCount >= FINISH_CG_NODES ? 'cg' : 'cholesky';
  c0 = cpuMs();
  const t1 = performance.now();
  const ref = solveStatic(model, params, PERCENT, { initial: Float64Array.from(pre.f.positions), initialAngles: Float64Array.from(pre.f.creaseAngles), linear, maxIter: 200 });
  const newtonMs = performance.now() - t1, newtonCpu = cpuMs() - c0;
  const err = (p: Float64Array) => alignedError(p, ref.positions).max / diag;
  console.log(`${name}: ${model.nodeCount} nodes, load ${load()}`);
  console.log(`  FIRE → Newton (${linear}): FIRE ${pre.steps} steps ${preCpu.toFixed(0)} CPU ms to ${FINISH_RESIDUAL} (error there ${err(pre.f.positions).toExponential(1)}), Newton ${ref.iterations} it (${ref.linearIterations} CG) ${newtonCpu.toFixed(0)} CPU ms (${newtonMs.toFixed(0)} wall, one block), residual ${ref.residual.toExponential(1)}; total ${(preCpu + newtonCpu).toFixed(0)} CPU ms; load ${load()}`);

  const fire = new FireSolver();
  fire.load(model); fire.setParams(params); fire.setFoldPercent(PERCENT); fire.setState(start.x, start.angles);
  let fireSteps = 0;
  const lb = new LbfgsSolver(model, params, PERCENT, { initial: Float64Array.from(start.x), initialAngles: Float64Array.from(start.angles), tol: 1e-10 });
  const lb2 = new LbfgsSolver(model, params, PERCENT, { initial: Float64Array.from(pre.f.positions), initialAngles: Float64Array.from(pre.f.creaseAngles), tol: 1e-10 });
  const blank = { ms: [], its: [], err: [], stopped: false };
  const runners: Runner[] = [
    { label: 'FIRE', slice: () => { fire.step(SAMPLE); return (fireSteps += SAMPLE); }, positions: () => fire.positions, done: () => false, offsetMs: 0, offsetIts: 0, ...structuredClone(blank) },
    { label: 'L-BFGS', slice: () => lb.iterate({ iterations: SAMPLE }).iterations, positions: () => lb.positions, done: () => lb.done, offsetMs: 0, offsetIts: 0, ...structuredClone(blank) },
    { label: 'FIRE → L-BFGS', slice: () => lb2.iterate({ iterations: SAMPLE }).iterations, positions: () => lb2.positions, done: () => lb2.done, offsetMs: preCpu, offsetIts: pre.steps, ...structuredClone(blank) },
  ];
  const spent = new Map<Runner, number>(runners.map((r) => [r, 0]));
  while (runners.some((r) => !r.stopped)) {
    for (const r of runners) {
      if (r.stopped) continue;
      const a = cpuMs();
      const its = r.slice();
      spent.set(r, (spent.get(r) as number) + cpuMs() - a);
      const e = err(r.positions());
      r.ms.push((spent.get(r) as number) + r.offsetMs); r.its.push(its); r.err.push(e);
      if (e < STOP || r.done() || (spent.get(r) as number) > budgetMs) r.stopped = true;
    }
  }
  for (const r of runners) {
    const a = reached(r);
    const end = `end ${r.its[r.its.length - 1]} it, error ${r.err[r.err.length - 1].toExponential(1)}`;
    console.log(`  ${r.label}: ${a ? `${a.its} it ${a.ms.toFixed(0)} CPU ms${r.offsetIts ? ` (incl. FIRE's ${r.offsetIts} steps)` : ''}` : `not within ${GOAL} in ${budgetMs} CPU ms`}; ${end}; load ${load()}`);
  }
}
