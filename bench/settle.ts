// Time to rest of the settle solver against the single methods (docs/BENCHMARKS.md §Settle), CPU float64 in node:
// the fold slider ramps 0 → 50 % over RAMP_FRAMES frames, then each solver steps frames until the app's rest rule
// holds; measured from the ramp's end, error against the Newton reference. Writes bench/results/settle.json and
// rebuilds docs/BENCHMARKS.md. `npx tsx bench/settle.ts [--case miura10|crane|huffmanWaterbomb|boxpleat]`.
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadavg } from 'node:os';
import { CpuSolver } from '../app/model/cpuSolver.ts';
import { FireSolver } from '../app/model/fireSolver.ts';
import { SettleSolver } from '../app/model/settleSolver.ts';
import { DEFAULT_QUIET_FRAMES } from '../app/model/settlePolicy.ts';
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
const MAX_CPU_MS = 90_000;
const HAND_OVER_FRAMES = 8;
const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');

type Steppable = Solver & { readonly positions: Float64Array; readonly velocities: Float64Array; readonly forces: Float64Array };

const base = { cells: 0, params: { ...DEFAULT_PARAMS }, percent: PERCENT, maxSteps: 0, gpuSteps: { paper: 0, fire: 0, heavyBall: 0 }, solvers: [] };
const CASES: (CpuCase & { short: string })[] = [
  { ...base, short: 'miura10', name: 'Miura-ori 10×10', description: '', cells: 10 },
  { ...base, short: 'crane', name: 'crane', description: '', file: 'patterns/library/crane.fold' },
  { ...base, short: 'huffmanWaterbomb', name: 'huffmanWaterbomb', description: '', file: 'patterns/library/origamisimulator/Tessellations/huffmanWaterbomb.svg' },
  // Multistable at 50 %: Newton from FIRE's state, as bench/run.ts's boxpleat-default does.
  { ...base, short: 'boxpleat', name: 'BoxPleatPyramid', description: '', file: BOX_PLEAT, referenceFromFireSteps: 12_000 },
];

const SOLVERS: { id: string; label: string; damping: number; make: () => Steppable }[] = [
  { id: 'settle', label: 'settle', damping: 0.1, make: () => new SettleSolver() },
  { id: 'paper-zeta0.45', label: "original's explicit, ζ 0.45", damping: 0.45, make: () => new CpuSolver() },
  { id: 'paper-zeta0.1', label: 'explicit, ζ 0.1', damping: 0.1, make: () => new CpuSolver() },
  { id: 'fire', label: 'FIRE alone', damping: 0.1, make: () => new FireSolver() },
];

function runRow(model: OrigamiModel, ref: Float64Array, params: SolverParams, spec: (typeof SOLVERS)[number]): SettleRow {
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
    if (frame < RAMP_FRAMES) s.setFoldPercent((PERCENT * (frame + 1)) / RAMP_FRAMES);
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
    // The hand-over window: the polish's first HAND_OVER_FRAMES frames (its ramp-in and after), against the 3 before.
    if (switchAt >= 0 && !handOver && moves.length >= switchAt + HAND_OVER_FRAMES) {
      handOver = { frame: Math.max(...moves.slice(switchAt, switchAt + HAND_OVER_FRAMES)), before: Math.max(...moves.slice(switchAt - 3, switchAt)) };
    }
    if (!s.positions.every(Number.isFinite)) break;
    cpuRestSample(model.nodeMass, s.velocities, s.forces, null, sample);
    streak = isAtRest(sample, thresholds) ? streak + 1 : 0;
    if (counted && streak >= 2) {
      const err = alignedError(s.positions, ref).max / diag;
      return { solver: spec.id, label: spec.label, steps, cpuMs, ms, errorAtRest: err, handOver, loadAverage: load1() };
    }
    if (steps >= MAX_STEPS || cpuMs >= MAX_CPU_MS) break;
  }
  return { solver: spec.id, label: spec.label, steps: null, cpuMs: null, ms: null, errorAtRest: null, handOver, loadAverage: load1() };
}

const load1 = () => Math.round(loadavg()[0] * 100) / 100;

function main(argv: string[]): void {
  const only = argv.indexOf('--case') >= 0 ? argv[argv.indexOf('--case') + 1] : null;
  if (only !== null && !CASES.some((c) => c.short === only)) {
    throw new Error(`--case ${only}: not a case (known: ${CASES.map((c) => c.short).join(', ')})`);
  }
  const cases: SettleCase[] = [];
  for (const c of CASES) {
    if (only && c.short !== only) continue;
    const ref = newtonReference(c);
    const rows: SettleRow[] = [];
    for (const spec of SOLVERS) {
      const row = runRow(ref.model, ref.positions, c.params, spec);
      console.error(`${c.name}: ${spec.label}: ${JSON.stringify(row)}`);
      rows.push(row);
    }
    cases.push({ name: c.name, nodes: ref.model.nodeCount, referenceIterations: ref.iterations, rows });
  }
  const result: SettleResult = {
    kind: 'origami-xr-settle', date: new Date().toISOString(), machine: machineInfo(), stepsPerFrame: STEPS_PER_FRAME,
    rampFrames: RAMP_FRAMES, quietFrames: DEFAULT_QUIET_FRAMES, percent: PERCENT, budget: { steps: MAX_STEPS, cpuMs: MAX_CPU_MS }, cases,
  };
  const out = join(ROOT, 'bench', 'results', only ? `settle-${only}.json` : 'settle.json');
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, JSON.stringify(result, null, 1) + '\n');
  writeReport();
}

main(process.argv.slice(2));
