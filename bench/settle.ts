// Time to rest of the settle solver against the single methods (docs/BENCHMARKS.md §Settle), CPU float64 in node:
// the fold slider ramps 0 → the case's percent over RAMP_FRAMES frames, then each solver steps frames until the app's
// rest rule holds; measured from the ramp's end, error against the reference (Newton; L-BFGS for the crane folded
// flat). Contact off, as in the original's comparison. Writes bench/results/settle.json and rebuilds
// docs/BENCHMARKS.md. `npx tsx bench/settle.ts [--case <short name>] [--rows <id,id,…>] [--budget-ms N]`.
// The default path is `settle` (the worker's: ramp-in, move cap, L-BFGS polish from FINISH_MIN_NODES nodes);
// `settle-gershgorin` is the L-BFGS polish with the diagonal H₀ it had before the Hessian factor; `settle-newton` is the same with the blocking Newton finish it replaced (docs/decisions/lbfgs-polish.md);
// `settle-ramp` and `settle-cap` are the hand-over options measured (docs/decisions/settle-policy.md).
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadavg } from 'node:os';
import { CpuSolver } from '../app/model/cpuSolver.ts';
import { FireSolver } from '../app/model/fireSolver.ts';
import { FINISH_MIN_NODES, SMALL_QUIET_FRAMES, SettleSolver } from '../app/model/settleSolver.ts';
import { DEFAULT_QUIET_FRAMES, SETTLE_MOVE_CAP } from '../app/model/settlePolicy.ts';
import { alignedError, maxNodeMove, sheetDiagonal } from '../app/model/metrics.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type Solver, type SolverParams } from '../app/model/types.ts';
import { cpuRestSample, isAtRest, restThresholds } from '../app/engine/sleep.ts';
import { newtonReference, type CpuCase } from './cpu.ts';
import { BOX_PLEAT, machineInfo, writeReport } from './run.ts';
import type { SettleCase, SettleResult, SettleRow } from './settleReport.ts';

const STEPS_PER_FRAME = 50; // the app's main-thread CPU default (store.ts DEFAULT_STEPS_PER_FRAME)
const RAMP_FRAMES = 30;
const PERCENT = 50;
const MAX_STEPS = 600_000;
/** The tessellation's reference: the app's explicit dynamics run this many steps after the input stops, then Newton. */
const DYNAMICS_REFERENCE_STEPS = 20_000;
const DEFAULT_MAX_CPU_MS = 90_000;
const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');

type Steppable = Solver & { readonly positions: Float64Array; readonly velocities: Float64Array; readonly forces: Float64Array };

const base = { cells: 0, params: { ...DEFAULT_PARAMS }, percent: PERCENT, maxSteps: 0, gpuSteps: { paper: 0, fire: 0, heavyBall: 0 }, solvers: [] };
const CASES: (CpuCase & { short: string })[] = [
  { ...base, short: 'miura10', name: 'Miura-ori 10×10', description: '', cells: 10 },
  { ...base, short: 'crane', name: 'crane', description: '', file: 'patterns/library/crane.fold' },
  // Folded flat: Newton from flat stalls near 1e-4 on another shape; L-BFGS from flat reaches 1e-9 at zero energy.
  { ...base, short: 'crane100', name: 'crane, folded flat', description: '', file: 'patterns/library/crane.fold', percent: 100, referenceMethod: 'lbfgs' },
  { ...base, short: 'huffmanWaterbomb', name: 'huffmanWaterbomb', description: '', file: 'patterns/library/origamisimulator/Tessellations/huffmanWaterbomb.svg' },
  // Multistable at 50 %: Newton from FIRE's state, as bench/run.ts's boxpleat-default does.
  { ...base, short: 'boxpleat', name: 'BoxPleatPyramid', description: '', file: BOX_PLEAT, referenceFromFireSteps: 12_000 },
  // Many equilibria: Newton from the app's explicit dynamics after this input, where its polished checkpoints agree
  // (20,000 and 40,000 steps: 7e-7 of the diagonal apart; FIRE from flat lands elsewhere, docs/decisions/settle-branch.md).
  { ...base, short: 'boxpleatTess', name: 'BoxPleatTessellation', description: '', file: 'tests/fixtures/reference/origamisimulator/Pleating/BoxPleatTessellation.fold', referenceFromExplicit: { rampFrames: RAMP_FRAMES, stepsPerFrame: STEPS_PER_FRAME, steps: DYNAMICS_REFERENCE_STEPS } },
];

const SOLVERS: { id: string; label: string; damping: number; make: () => Steppable }[] = [
  { id: 'settle', label: `settle (default: below ${FINISH_MIN_NODES} nodes ${SMALL_QUIET_FRAMES} quiet frames, matched cap, Newton finish; from ${FINISH_MIN_NODES} ramp-in, cap ${SETTLE_MOVE_CAP}, L-BFGS polish, Hessian-factor H₀)`, damping: 0.1, make: () => new SettleSolver({ finish: true }) },
  { id: 'settle-gershgorin', label: `settle, L-BFGS polish with the Gershgorin diagonal alone (before the Hessian factor)`, damping: 0.1, make: () => new SettleSolver({ finish: true, lbfgsPreconditioner: 'gershgorin' }) },
  { id: 'settle-newton', label: `settle, FIRE + Newton finish from ${FINISH_MIN_NODES} nodes (before L-BFGS)`, damping: 0.1, make: () => new SettleSolver({ finish: true, finishMethod: 'newton' }) },
  { id: 'settle-before', label: 'settle before the small-pattern rule (FIRE alone below 1000 nodes)', damping: 0.1, make: () => new SettleSolver({ finish: true, small: false }) },
  { id: 'settle-ramp', label: 'settle, ramp-in only', damping: 0.1, make: () => new SettleSolver({ moveCap: Infinity }) },
  { id: 'settle-cap', label: `settle, cap ${SETTLE_MOVE_CAP} only`, damping: 0.1, make: () => new SettleSolver({ rampDoublings: 0 }) },
  { id: 'paper-zeta0.45', label: "original's explicit, ζ 0.45", damping: 0.45, make: () => new CpuSolver() },
  { id: 'paper-zeta0.1', label: 'explicit, ζ 0.1', damping: 0.1, make: () => new CpuSolver() },
  { id: 'fire', label: 'FIRE alone', damping: 0.1, make: () => new FireSolver() },
];

function runRow(model: OrigamiModel, ref: Float64Array, params: SolverParams, percent: number, spec: (typeof SOLVERS)[number], budgetMs: number): SettleRow {
  // Warm-up on a throwaway copy with the same input, so that JIT compilation is not charged to a case's first row.
  const w = spec.make();
  w.load(model);
  w.setParams({ ...params, damping: spec.damping });
  for (let f = 0; f < RAMP_FRAMES + 10; f++) { w.setFoldPercent((percent * Math.min(f + 1, RAMP_FRAMES)) / RAMP_FRAMES); w.step(STEPS_PER_FRAME); }
  const s = spec.make();
  s.load(model);
  s.setParams({ ...params, damping: spec.damping });
  const thresholds = restThresholds(model, params);
  const diag = sheetDiagonal(model.restPositions);
  const sample = { kinetic: 0, residual: 0 };
  const prev = Float64Array.from(s.positions);
  const moves: number[] = [];
  let handOver: SettleRow['handOver'];
  let switchAt = -1;
  let steps = 0, ms = 0, cpuMs = 0, streak = 0, frame = 0;
  for (;;) {
    if (frame < RAMP_FRAMES) s.setFoldPercent((percent * (frame + 1)) / RAMP_FRAMES);
    const before = s instanceof SettleSolver ? s.method : null;
    const w0 = performance.now(), c0 = process.cpuUsage();
    s.step(STEPS_PER_FRAME);
    const cu = process.cpuUsage(c0);
    const counted = frame >= RAMP_FRAMES; // from the input's end
    if (counted) {
      ms += performance.now() - w0;
      cpuMs += (cu.user + cu.system) / 1000;
      steps += STEPS_PER_FRAME;
    }
    frame++;
    moves.push(maxNodeMove(prev, s.positions) / diag);
    prev.set(s.positions);
    if (s instanceof SettleSolver && before === 'explicit' && s.method === 'polish' && switchAt < 0) switchAt = moves.length - 1;
    // The hand-over: the largest move of any polish frame (ramp-in, capped frames, the finish), against the 3 before.
    if (switchAt >= 0) {
      const before = Math.max(...moves.slice(Math.max(0, switchAt - 3), switchAt));
      handOver = { frame: Math.max(handOver?.frame ?? 0, moves[moves.length - 1]), before };
    }
    if (!s.positions.every(Number.isFinite)) break;
    cpuRestSample(model.nodeMass, s.velocities, s.forces, null, sample);
    streak = isAtRest(sample, thresholds) ? streak + 1 : 0;
    if (counted && streak >= 2) {
      const err = alignedError(s.positions, ref).max / diag;
      const finish = s instanceof SettleSolver && s.lastFinish ? { accepted: s.lastFinish.accepted, ms: s.lastFinish.ms, move: s.lastFinish.move } : undefined;
      const l = s instanceof SettleSolver ? s.lastLbfgs : null;
      const lbfgs = l ? { converged: l.converged, iterations: l.iterations, ms: l.ms, move: l.move, factorizations: l.factorizations, factorMs: l.factorMs } : undefined;
      return { solver: spec.id, label: spec.label, steps, frames: frame - RAMP_FRAMES, cpuMs, ms, errorAtRest: err, handOver, finish, lbfgs, loadAverage: load1() };
    }
    if (steps >= MAX_STEPS || cpuMs >= budgetMs) break;
  }
  return { solver: spec.id, label: spec.label, steps: null, frames: null, cpuMs: null, ms: null, errorAtRest: null, handOver, budgetMs, loadAverage: load1() };
}

function referenceStart(c: CpuCase): string | undefined {
  if (c.referenceFromExplicit) return `from the app's explicit (ζ 0.1) ${c.referenceFromExplicit.steps.toLocaleString('en-US')} steps after the slider's stop`;
  if (c.referenceFromFireSteps) return `from ${c.referenceFromFireSteps.toLocaleString('en-US')} FIRE steps from flat`;
  return undefined;
}

const load1 = () => Math.round(loadavg()[0] * 100) / 100;

function main(argv: string[]): void {
  const arg = (name: string) => (argv.indexOf(name) >= 0 ? argv[argv.indexOf(name) + 1] : null);
  const only = arg('--case')?.split(',') ?? null;
  for (const id of only ?? []) {
    if (!CASES.some((c) => c.short === id)) throw new Error(`--case ${id}: not a case (known: ${CASES.map((c) => c.short).join(', ')})`);
  }
  // --budget-ms: CPU ms per row before it stops (reads — and "≥" in the ratio); the big cases' original rows.
  const budgetMs = Number(arg('--budget-ms') ?? DEFAULT_MAX_CPU_MS);
  if (!(budgetMs > 0)) throw new Error(`--budget-ms must be a positive number, got ${arg('--budget-ms')}`);
  const rowsArg = argv.indexOf('--rows') >= 0 ? argv[argv.indexOf('--rows') + 1].split(',') : null;
  for (const id of rowsArg ?? []) {
    if (!SOLVERS.some((x) => x.id === id)) throw new Error(`--rows ${id}: not a row (known: ${SOLVERS.map((x) => x.id).join(', ')})`);
  }
  const cases: SettleCase[] = [];
  for (const c of CASES) {
    if (only && !only.includes(c.short)) continue;
    const ref = newtonReference(c);
    console.error(`${c.name}: ${ref.method} reference, ${ref.iterations} it, residual ${ref.residual.toExponential(1)}, ${Math.round(ref.ms)} ms, load ${load1()}`);
    const rows: SettleRow[] = [];
    for (const spec of SOLVERS) {
      if (rowsArg && !rowsArg.includes(spec.id)) continue;
      const row = runRow(ref.model, ref.positions, c.params, c.percent, spec, budgetMs);
      console.error(`${c.name}: ${spec.label}: ${JSON.stringify(row)}`);
      rows.push(row);
    }
    cases.push({ name: c.name, nodes: ref.model.nodeCount, percent: c.percent, referenceIterations: ref.iterations, reference: { method: ref.method ?? 'newton', residual: ref.residual, energy: ref.energy ?? null, ms: ref.ms, from: referenceStart(c) }, rows });
  }
  const out = join(ROOT, 'bench', 'results', 'settle.json');
  // A run of some cases replaces those cases in settle.json and keeps the others (each row has its load average).
  let kept: SettleCase[] = [];
  if (only && existsSync(out)) {
    const old = JSON.parse(readFileSync(out, 'utf8')) as SettleResult;
    if (old.kind === 'origami-xr-settle' && old.stepsPerFrame === STEPS_PER_FRAME) {
      kept = old.cases.filter((c) => !cases.some((n) => n.name === c.name));
      // With --rows, a case's other rows stay from the earlier run (each with its own load average).
      for (const c of rowsArg ? cases : []) {
        const prior = old.cases.find((o) => o.name === c.name);
        if (prior) c.rows = SOLVERS.map((x) => c.rows.find((r) => r.solver === x.id) ?? prior.rows.find((r) => r.solver === x.id)).filter((r) => r !== undefined);
      }
    }
  }
  const order = (c: SettleCase) => CASES.findIndex((x) => x.name === c.name);
  const result: SettleResult = {
    kind: 'origami-xr-settle', date: new Date().toISOString(), machine: machineInfo(), stepsPerFrame: STEPS_PER_FRAME,
    rampFrames: RAMP_FRAMES, quietFrames: DEFAULT_QUIET_FRAMES, percent: PERCENT, budget: { steps: MAX_STEPS, cpuMs: DEFAULT_MAX_CPU_MS },
    cases: [...kept, ...cases].sort((a, b) => order(a) - order(b)),
  };
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, JSON.stringify(result, null, 1) + '\n');
  writeReport();
}

main(process.argv.slice(2));
