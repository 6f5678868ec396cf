// `npm run bench` (tsx bench/run.ts): convergence of every solver against a Newton reference, CPU (here) and GPU
// (Chromium, bench/gpu.ts) in one run, then scaling (steps/s against nodes) and the legacy comparison
// (bench/scaling.ts). Every convergence row runs on a step budget (cases), so a run repeats whatever the load.
//   --quick            small sheets and tight step budgets
//   --case <name>      run only the named case(s) (repeatable)
//   --skip <part>      skip a part: cpu, gpu (the GPU convergence rows), scaling, savings (repeatable)
//   --build            rebuild dist/ even when it looks fresh
//   --report           run nothing: rebuild the charts and docs/BENCHMARKS.md from bench/results/*.json
//   --force            let a --quick result replace a full run's file (refused otherwise, bench/resultGuard.ts)
// Progress (done/total rows, elapsed, ETA) goes to stderr; every result row records the load average at its end.
//   --import <file>    add a result file from another source and rebuild the report
// Results: bench/results/<source>-<case>.json (source "cpu" or "gpu"), bench/results/<case>.svg (error vs wall
// time, all sources), bench/results/scaling.json + scaling.svg (scaling-quick.* with --quick),
// bench/results/savings.json (savings-quick.json with --quick; the app itself: what sleeping, hidden strain, kFace 0, no readback and releasing GPU
// memory save, bench/savings.ts; not run with --case, which names convergence cases), docs/BENCHMARKS.md (tables for
// everything found in bench/results).
//
// The hook for other sources is `addResult` (or --import): it takes a CaseResult whose series came from anywhere,
// stores it beside the others and rebuilds the report. To build one: `newtonReference(case)` for the reference,
// `pointFromPositions` per readback (error, fold-angle error, strain, residual from positions alone),
// `thresholdsOf(points)`, then a BenchSeries with its own `source` label and a CaseResult with the same case name.
import { cpus, loadavg, platform, release, totalmem } from 'node:os';
import { existsSync, mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { lineChart } from './chart.ts';
import { formatDuration, load1, Progress } from './progress.ts';
import { ResultOverwriteError, overwriteProblem, writeResultFile } from './resultGuard.ts';
import { DEFAULT_PARAMS } from '../app/model/types.ts';
import { staticScalingMarkdown } from './staticScalingReport.ts';
import { LEGACY_PATTERNS, type ScalingResult, machineLine, scalingChart, scalingMarkdown, scalingSizes } from './scaling.ts';
import { type SavingsResult, savingsMarkdown } from './savingsReport.ts';
import { type SettleResult, settleMarkdown } from './settleReport.ts';
import {
  type CpuCase,
  type Reference,
  type SolverSpec,
  STIFF_PARAMS,
  THRESHOLDS,
  fire,
  heavyBall,
  caseModel,
  newtonReference,
  paper,
  runSolver,
} from './cpu.ts';

export interface BenchPoint {
  steps: number;
  /** Wall time spent stepping, ms (measurement excluded). */
  ms: number;
  /** CPU time of this process spent stepping, ms (null where the source cannot tell, e.g. a GPU). */
  cpuMs: number | null;
  /** Largest node distance to the reference after rigid alignment, panel lengths. */
  error: number;
  /** Largest |θ − θ_ref| over creases, degrees. */
  angleErrorDeg: number | null;
  /** Largest beam strain |Δl|/l0 of the state itself. */
  maxStrain: number | null;
  /** Relative residual (metrics.ts `residual`). */
  residual: number | null;
}

export interface Threshold {
  tol: number;
  /** First sample from which the error stays ≤ tol to the end of the run; null: never. */
  steps: number | null;
  ms: number | null;
  cpuMs: number | null;
}

export interface BenchSeries {
  /** Stable id, e.g. "fire", "paper-zeta0.45", "gpu-fire". */
  solver: string;
  label: string;
  /** Where it ran, e.g. "cpu-f64", "gpu-f32 (Chromium, SwiftShader)". */
  source: string;
  settings: Record<string, number>;
  sampleEvery: number;
  diverged: boolean;
  budget: { steps: number; cpuMs?: number; ms?: number };
  /** Why the run ended (GPU rows): tol, steps, time, stall, diverged. */
  stopped?: string;
  thresholds: Threshold[];
  final: BenchPoint | null;
  points: BenchPoint[];
  /** 1-minute load average when the row finished (os.loadavg()[0]): a loaded machine skews its wall times. */
  loadAverage?: number;
}

export interface Machine {
  cpu: string;
  cores: number;
  memoryGiB: number;
  os: string;
  node: string;
  /** 1-minute load average at the start: a loaded machine makes wall times unreliable. */
  loadAverage: number;
  /** 1-minute load average when the result was written. */
  loadAverageEnd?: number;
  gpu?: string;
  /** GPU rows: e.g. "Chromium 156.0.7632.0". */
  browser?: string;
  /** GPU rows: UNMASKED_RENDERER_WEBGL (RENDERER where the extension is missing). */
  webglRenderer?: string;
  webglVendor?: string;
  /** GPU rows: the renderer is a software rasteriser (SwiftShader…): a CPU emulating a GPU. */
  gpuEmulated?: boolean;
}

export interface CaseResult {
  kind: 'origami-xr-bench';
  version: 1;
  case: string;
  /** File prefix: "cpu", "gpu", … */
  source: string;
  description: string;
  /** Miura cases: generator, cells, a, b, gammaDeg; file cases: file. Both: foldPercent, nodes. */
  pattern: { generator?: string; file?: string; cells?: number; a?: number; b?: number; gammaDeg?: number; foldPercent: number; nodes?: number };
  params: Record<string, number>;
  errorUnit: string;
  reference: { solver: string; iterations: number; residual: number; ms: number };
  machine: Machine;
  date: string;
  quick: boolean;
  series: BenchSeries[];
  /**
   * Stiff cases: paper scheme (ζ 0.45) time to 1e-3, or its whole budget if never, over FIRE's time to 1e-3;
   * null when FIRE itself never got to 1e-3 in its budget (no honest ratio).
   */
  speedup?: Speedup | null;
  /** GPU rows: how dist/ was obtained. */
  build?: string;
}

export interface Speedup {
  basis: string;
  paperMs: number;
  paperReached: boolean;
  fireMs: number;
  /** paperMs / fireMs; a lower bound when the paper scheme never got there. */
  value: number;
  wall: { paperMs: number; fireMs: number; value: number };
}

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const RESULTS = join(ROOT, 'bench', 'results');
const DOC = join(ROOT, 'docs', 'BENCHMARKS.md');

export function machineInfo(): Machine {
  const cpu = cpus();
  return {
    cpu: cpu[0]?.model ?? 'unknown',
    cores: cpu.length,
    memoryGiB: Math.round(totalmem() / 2 ** 30),
    os: `${platform()} ${release()}`,
    node: process.version,
    loadAverage: Math.round(loadavg()[0] * 100) / 100,
  };
}

/** The large box-pleated case's pattern: the original app's own file (tests/fixtures/reference). */
export const BOX_PLEAT = 'tests/fixtures/reference/origamisimulator/Pleating/BoxPleatPyramid.fold';

/**
 * The convergence cases. Every budget is in steps (see CpuCase.maxSteps), sized so that the full run fits in about
 * 10 minutes on 2 idle cores (planRows' estimate): a row that converges stops at 1e-6 well inside its budget; the
 * rows that never converge (the stiff paper scheme and heavy ball, the box pleat's explicit rows) are what it caps.
 */
export function cases(quick: boolean): CpuCase[] {
  const base = 'Miura-ori, a = b = 1, γ 60°, every M/V crease driven to 50 % fold percent, from flat';
  // Per-row step budgets where a row needs far fewer steps than the case's (FIRE) or never converges (caps).
  type Caps = { zeta01?: number; fire?: number; fire15?: number; heavyBall?: number; explicit?: number };
  const solvers = (beta: number, k: Caps = {}) => {
    const cap = (s: SolverSpec, n: number | undefined): SolverSpec => (n === undefined ? s : { ...s, maxSteps: n });
    return [cap(paper(0.45), k.explicit), cap(paper(0.1), k.zeta01 ?? k.explicit), cap(fire(1), k.fire), cap(fire(1.5), k.fire15 ?? k.fire), cap(heavyBall(beta), k.heavyBall)];
  };
  const fileBase = 'every M/V crease driven to 50 % fold percent, from flat; default material';
  if (quick) {
    return [
      { name: 'miura4-default', description: `${base}; default material`, cells: 4, params: { ...DEFAULT_PARAMS }, percent: 50, maxSteps: 150_000, gpuSteps: { paper: 70_000, fire: 5_000, heavyBall: 5_000 }, solvers: solvers(0.99) },
      // The paper scheme and heavy ball never reach 1e-2 on the stiff sheet: 300,000 steps bound them.
      { name: 'miura3-stiff', description: `${base}; stiff material`, cells: 3, params: STIFF_PARAMS, percent: 50, maxSteps: 300_000, gpuSteps: { paper: 60_000, fire: 12_000, heavyBall: 12_000 }, solvers: solvers(0.999) },
    ];
  }
  return [
    // Default material: to 1e-6 paper ζ 0.45 takes 93,800 steps, ζ 0.1 18,250, heavy ball 4,900, FIRE 1,350.
    { name: 'miura10-default', description: `${base}; default material`, cells: 10, params: { ...DEFAULT_PARAMS }, percent: 50, maxSteps: 100_000, gpuSteps: { paper: 6_000, fire: 3_000, heavyBall: 6_000 }, solvers: solvers(0.99, { zeta01: 40_000, fire: 5_000, heavyBall: 15_000 }) },
    // Stiff: FIRE needs 39,200 steps to 1e-6; the paper scheme and heavy ball never reach 1e-2, so the paper
    // scheme's (ζ 0.45) 40,000 steps make the speedup a lower bound; ζ 0.1 and heavy ball, in no ratio, stop at 20,000.
    // GPU FIRE reaches 1e-3 at 14,250 steps; without the axial dashpot (an ablation) 1e-2 at 11,000, so 12,000 there.
    { name: 'miura10-stiff', description: `${base}; stiff material`, cells: 10, params: STIFF_PARAMS, percent: 50, maxSteps: 40_000, gpuSteps: { paper: 15_000, fire: 20_000, fireAxial0: 12_000, heavyBall: 5_000 }, solvers: solvers(0.999, { zeta01: 20_000, heavyBall: 20_000 }) },
    { name: 'waterbomb-default', description: `patterns/library/waterbomb-tessellation.fold (6 × 4 sheet), ${fileBase}`, cells: 0, file: 'patterns/library/waterbomb-tessellation.fold', params: { ...DEFAULT_PARAMS }, percent: 50, maxSteps: 50_000, gpuSteps: { paper: 25_000, fire: 5_000, heavyBall: 5_000 }, solvers: solvers(0.99, { fire: 5_000 }) },
    { name: 'crane-default', description: `patterns/library/crane.fold (1 × 1 sheet), ${fileBase}`, cells: 0, file: 'patterns/library/crane.fold', params: { ...DEFAULT_PARAMS }, percent: 50, maxSteps: 200_000, gpuSteps: { paper: 20_000, fire: 5_000, heavyBall: 5_000 }, solvers: solvers(0.99, { zeta01: 50_000, fire: 5_000, heavyBall: 10_000 }) },
    // The original app's 2,704-node box pleat (the #4 comparison's pattern), from the reference copies in
    // tests/fixtures/reference. FIRE reaches 1e-6 in 24,850 steps (dt_max 1.5: 19,650); the explicit rows and heavy ball are capped at
    // 2,000 (~1 ms a step here), the GPU rows at 500–800 (SwiftShader: ~7 ms a step): none of them gets within 1e-2
    // at 5,000 (CPU) or 2,000 (GPU) steps either, so the caps change only the final error shown. Multistable:
    // Newton from flat lands 0.58 (of a 1.41-wide sheet) from the equilibrium every solver folds into, so Newton
    // starts from FIRE's state.
    { name: 'boxpleat-default', description: `Origami Simulator's Pleating/BoxPleatPyramid.fold (${BOX_PLEAT}), ${fileBase}. Multistable at 50 %: the reference is the equilibrium the CPU float64 solvers fold into; Newton from flat lands on another one 0.58 away (of a 1.41-wide sheet), and GPU float32 FIRE ends 0.58 away too (its rows here: apparently that other branch, not checked), so an error near 0.58 means another branch, not slow convergence`, cells: 0, file: BOX_PLEAT, params: { ...DEFAULT_PARAMS }, percent: 50, maxSteps: 30_000, gpuSteps: { paper: 500, fire: 800, heavyBall: 500 }, solvers: solvers(0.99, { explicit: 2_000, heavyBall: 2_000, fire: 27_000, fire15: 22_000 }), referenceFromFireSteps: 12_000 },
  ];
}

export interface StepCost {
  cpuPerNodeMs: number;
  newtonMs: number;
  newtonPerNode3Ms: number;
  gpuMs: number;
  gpuPerNodeMs: number;
  scalingSizeMs: number;
  legacyPatternMs: number;
  savingsUnitMs: number;
}

/**
 * What a step costs, ms, on 2 idle cores (SwiftShader for the GPU): planRows' estimates. Calibrated on the CPU time
 * of each unit of the full run, measured on the shared machine at load 7–16 (bench/experiments/benchCost.ts,
 * 2026-12-18; bench/results/notes.md §Full bench time): on an idle machine a unit takes about its CPU time.
 */
export const STEP_COST: StepCost = {
  /** CPU float64 step, per node, the error samples and warm-up included: 0.40–0.48 µs measured (Miura 10×10, crane, box pleat). */
  cpuPerNodeMs: 0.45e-3,
  /**
   * A case's Newton reference: a fixed part and one growing with nodes³. The box pleat's whole reference, its 12,000
   * FIRE steps included, took 14 s of CPU; the stiff 10×10 Miura's 2.9 s.
   */
  newtonMs: 3_000,
  newtonPerNode3Ms: 0.1e-6,
  /**
   * GPU step under SwiftShader, CPU time of Chromium's processes: a fixed part and a per-node part (measured 0.33 ms
   * on the 56-node crane, 1.1–1.9 ms on the 441-node Miura, 6.6–7.5 ms on the 2,704-node box pleat).
   */
  gpuMs: 0.3,
  gpuPerNodeMs: 2.5e-3,
  /**
   * Scaling: a sheet size (measured 10–15 s), a legacy pattern (20 and 38 s; both time windows); a savings pattern
   * (the whole savings part, two patterns and the memory rows, took 127 s of wall time at load 14–18).
   */
  scalingSizeMs: 15_000,
  legacyPatternMs: 45_000,
  savingsUnitMs: 60_000,
};

export interface PlannedRow {
  what: string;
  /** Estimated ms (an upper bound for rows that stop early at 1e-6). */
  ms: number;
}

/**
 * The run's units in order, each with its estimated cost (pure): CPU rows (steps × nodes), GPU rows, then scaling
 * units and the savings part. Progress weighs its ETA by these, so that one slow GPU row does not make the rest look free.
 */
export function planRows(
  list: readonly CpuCase[],
  nodesOf: (c: CpuCase) => number,
  /** savingsPatterns: how many the savings part measures (one unit in all; 0: skipped). */
  parts: { cpu: boolean; gpu: boolean; scaling: { sizes: number; legacy: number } | null; savingsPatterns: number },
  cost: StepCost = STEP_COST,
): PlannedRow[] {
  const rows: PlannedRow[] = [];
  // A case's Newton reference is made once, before its first row (its CPU rows, else its GPU rows).
  const reference = (c: CpuCase): PlannedRow => {
    const n = nodesOf(c);
    return { what: `${c.name} reference`, ms: (c.referenceFromFireSteps ?? 0) * n * cost.cpuPerNodeMs + cost.newtonMs + cost.newtonPerNode3Ms * n ** 3 };
  };
  if (parts.cpu) {
    for (const c of list) {
      rows.push(reference(c));
      for (const s of c.solvers) rows.push({ what: `${c.name} ${s.label} [cpu]`, ms: (s.maxSteps ?? c.maxSteps) * nodesOf(c) * cost.cpuPerNodeMs });
    }
  }
  if (parts.gpu) {
    for (const c of list) {
      if (!parts.cpu) rows.push(reference(c));
      const g = c.gpuSteps;
      for (const [k, steps] of [['paper', g.paper], ['fire', g.fire], ['fire axial 0', g.fireAxial0 ?? g.fire], ['heavy ball', g.heavyBall]] as const) {
        rows.push({ what: `${c.name} ${k} [gpu]`, ms: steps * (cost.gpuMs + nodesOf(c) * cost.gpuPerNodeMs) });
      }
    }
  }
  for (let i = 0; i < (parts.scaling?.sizes ?? 0); i++) rows.push({ what: 'scaling size', ms: cost.scalingSizeMs });
  for (let i = 0; i < (parts.scaling?.legacy ?? 0); i++) rows.push({ what: 'legacy pattern', ms: cost.legacyPatternMs });
  if (parts.savingsPatterns > 0) rows.push({ what: 'savings', ms: parts.savingsPatterns * cost.savingsUnitMs });
  return rows.map((r) => ({ ...r, ms: Math.max(1, Math.round(r.ms)) }));
}

export function reference(c: CpuCase, log: (s: string) => void = console.log): Reference {
  log(`${c.name}: Newton reference…`);
  const ref = newtonReference(c);
  log(`  ${ref.model.nodeCount} nodes, ${ref.iterations} iterations, residual ${ref.residual.toExponential(2)}, ${ref.ms.toFixed(0)} ms`);
  return ref;
}

/** What every source's result of a case says about the case itself. */
export function caseHeader(c: CpuCase, ref: Reference): Pick<CaseResult, 'description' | 'pattern' | 'errorUnit' | 'reference'> {
  return {
    description: c.description,
    pattern: c.file
      ? { file: c.file, foldPercent: c.percent, nodes: ref.model.nodeCount }
      : { generator: 'patterns/generators/miura.ts', cells: c.cells, a: 1, b: 1, gammaDeg: 60, foldPercent: c.percent, nodes: ref.model.nodeCount },
    errorUnit: c.file ? 'the file\'s own units (model units × model.scale)' : 'panel lengths (Miura a = b = 1); model units × model.scale',
    reference: { solver: `Newton (app/model/staticSolver.ts)${c.referenceFromFireSteps ? `, started from CPU FIRE's state after ${c.referenceFromFireSteps.toLocaleString('en-US')} steps from flat (from flat itself Newton lands on another equilibrium)` : ''}`, iterations: ref.iterations, residual: ref.residual, ms: Math.round(ref.ms) },
  };
}

export function runCpuCase(
  c: CpuCase,
  quick: boolean,
  log: (s: string) => void = console.log,
  ref: Reference = reference(c, log),
  onRow?: (what: string) => void,
): CaseResult {
  const machine = machineInfo();
  const series: BenchSeries[] = [];
  for (const spec of c.solvers) {
    const s = runSolver(c, ref, spec);
    const t = s.thresholds.map((x) => `${x.tol}: ${x.steps ?? '—'}`).join(', ');
    log(`  ${spec.label}: steps to ${t}; final error ${s.final?.error.toExponential(2)} after ${s.final?.steps} steps, ${s.final?.cpuMs} ms CPU`);
    series.push({ ...s, loadAverage: load1() });
    onRow?.(`${c.name} ${spec.label} [cpu]`);
  }
  const result: CaseResult = {
    kind: 'origami-xr-bench',
    version: 1,
    case: c.name,
    source: 'cpu',
    ...caseHeader(c, ref),
    params: { ...c.params },
    machine: { ...machine, loadAverageEnd: machineInfo().loadAverage },
    date: new Date().toISOString(),
    quick,
    series,
  };
  if (c.params.EA !== DEFAULT_PARAMS.EA) result.speedup = speedup(series);
  return result;
}

/**
 * Paper scheme (ζ 0.45) vs FIRE (dt_max 1) to 1e-3: CPU time where both series have it (wall time beside it),
 * else wall time (the GPU, where process CPU time says nothing). The paper scheme's whole run stands in when it
 * never got there, making the value a lower bound. Null when FIRE did not reach 1e-3 either.
 */
export function speedup(series: readonly BenchSeries[], ids = { paper: 'paper-zeta0.45', fire: 'fire' }): Speedup | null {
  const p = series.find((s) => s.solver === ids.paper);
  const f = series.find((s) => s.solver === ids.fire);
  const pt = p?.thresholds.find((t) => t.tol === 1e-3), ft = f?.thresholds.find((t) => t.tol === 1e-3);
  if (!p || !f || !pt || !ft || ft.ms === null || !p.final) return null;
  const reached = pt.ms !== null;
  const paperWall = pt.ms ?? p.final.ms;
  const wall = { paperMs: paperWall, fireMs: ft.ms, value: round3(paperWall / ft.ms) };
  const paperCpu = reached ? pt.cpuMs : p.final.cpuMs;
  if (ft.cpuMs !== null && paperCpu !== null) {
    return {
      basis: 'CPU ms stepping to error 1e-3 (paper scheme: its whole run when it never got there)',
      paperMs: paperCpu,
      paperReached: reached,
      fireMs: ft.cpuMs,
      value: round3(paperCpu / ft.cpuMs),
      wall,
    };
  }
  return {
    basis: 'wall ms stepping to error 1e-3 (paper scheme: its whole run when it never got there)',
    paperMs: paperWall,
    paperReached: reached,
    fireMs: ft.ms,
    value: wall.value,
    wall,
  };
}

/**
 * The report's Speedup line of one result (undefined: none computed). A paper scheme that never reached 1e-3 gives a
 * lower bound; when its budget ended before FIRE got there (bound < 1) the bound says nothing about which is faster,
 * so the line says the paper scheme did not get there within its budget instead of printing "≥ 0.6×".
 */
export function speedupLine(source: string, sp: Speedup | null | undefined): string | null {
  if (sp === null) return `**Speedup** (\`${source}\`): none — FIRE (dt_max 1) did not reach error 1e-3 within its budget, so there is no time to divide by.`;
  if (!sp) return null;
  if (!sp.paperReached && sp.value < 1) {
    return `**Speedup** (\`${source}\`, ${sp.basis}): not reached within the budget — the paper scheme ζ 0.45 did not reach error 1e-3 in its` +
      ` ${fmtInt(sp.paperMs)} ms, which ended before FIRE reached it (${fmtInt(sp.fireMs)} ms): no ratio.`;
  }
  return `**Speedup** (\`${source}\`, ${sp.basis}): paper scheme ζ 0.45 ${fmtInt(sp.paperMs)} ms${sp.paperReached ? '' : ' (never reached: lower bound)'}` +
    ` / FIRE ${fmtInt(sp.fireMs)} ms = **${sp.paperReached ? '' : '≥ '}${sp.value}×** (wall: ${sp.wall.value}×).`;
}

/**
 * The hook for other sources: stores `result` as bench/results/<source>-<case>.json and rebuilds the report. A quick
 * result never replaces a full run's file unless `force` (bench/resultGuard.ts).
 */
export function addResult(result: CaseResult, force = false): void {
  if (result.kind !== 'origami-xr-bench' || !result.case || !result.source || !Array.isArray(result.series)) {
    throw new Error('addResult: not an origami-xr-bench result (needs kind, case, source, series)');
  }
  if (!/^[\w.-]+$/.test(result.case) || !/^[\w.-]+$/.test(result.source)) {
    throw new Error(`addResult: case and source must be plain names (got "${result.case}", "${result.source}")`);
  }
  mkdirSync(RESULTS, { recursive: true });
  writeResultFile(join(RESULTS, `${result.source}-${result.case}.json`), JSON.stringify(result, null, 1) + '\n', result.quick, force, ROOT);
  writeReport();
}

export function loadResults(): CaseResult[] {
  let names: string[] = [];
  try { names = readdirSync(RESULTS).filter((n) => n.endsWith('.json')).sort(); } catch { return []; }
  const out: CaseResult[] = [];
  for (const n of names) {
    try {
      const r = JSON.parse(readFileSync(join(RESULTS, n), 'utf8')) as CaseResult;
      if (r.kind === 'origami-xr-bench' && Array.isArray(r.series)) out.push(r);
    } catch (e) {
      console.warn(`bench/results/${n}: skipped (${(e as Error).message})`);
    }
  }
  return out;
}

/** Rebuilds bench/results/<case>.svg and docs/BENCHMARKS.md from every result file. */
export function writeReport(results: CaseResult[] = loadResults()): void {
  const byCase = new Map<string, CaseResult[]>();
  for (const r of results) byCase.set(r.case, [...(byCase.get(r.case) ?? []), r]);
  // Largest sheets first; default material before stiff.
  const key = (n: string) => {
    const r = (byCase.get(n) ?? [])[0];
    return [-(r?.pattern.cells ?? 0), r && r.params.EA !== DEFAULT_PARAMS.EA ? 1 : 0];
  };
  const caseNames = [...byCase.keys()].sort((a, b) => {
    const ka = key(a), kb = key(b);
    return ka[0] - kb[0] || ka[1] - kb[1] || a.localeCompare(b);
  });
  for (const name of caseNames) {
    const all = (byCase.get(name) ?? []).flatMap((r) => r.series);
    const svg = lineChart({
      title: `${name}: error vs wall time`,
      xLabel: 'wall time stepping, ms',
      yLabel: 'max node error, panel lengths',
      yGuides: [...THRESHOLDS],
      series: all.map((s) => ({
        label: `${s.label} [${s.source}]`,
        points: s.points.map((p) => [p.ms, p.error] as const),
        dashed: s.thresholds.every((t) => t.steps === null),
      })),
    });
    mkdirSync(RESULTS, { recursive: true });
    writeFileSync(join(RESULTS, `${name}.svg`), svg);
  }
  const scaling: [ScalingResult, string][] = [];
  for (const name of ['scaling', 'scaling-quick']) {
    const r = loadScaling(name);
    if (!r) continue;
    writeFileSync(join(RESULTS, `${name}.svg`), scalingChart(r));
    scaling.push([r, `${name}.svg`]);
  }
  mkdirSync(dirname(DOC), { recursive: true });
  // The full scaling run when there is one; the quick one only in its absence.
  writeFileSync(DOC, markdown(caseNames.map((n) => [n, byCase.get(n) ?? []] as const), scaling.slice(0, 1), loadSavings(), loadSettle()));
}

/** bench/results/savings.json (savings-quick.json with --quick, so a quick run does not replace the full one). */
export function saveSavings(r: SavingsResult): void {
  mkdirSync(RESULTS, { recursive: true });
  writeResultFile(join(RESULTS, r.quick ? 'savings-quick.json' : 'savings.json'), JSON.stringify(r, null, 1) + '\n', r.quick, false, ROOT);
}

/** The full savings run when there is one; the quick one only in its absence. */
function loadSavings(): SavingsResult | null {
  for (const name of ['savings.json', 'savings-quick.json']) {
    try {
      const r = JSON.parse(readFileSync(join(RESULTS, name), 'utf8')) as SavingsResult;
      if (r.kind === 'origami-xr-savings') return r;
    } catch {
      // absent or unreadable: try the next
    }
  }
  return null;
}

/** bench/results/settle.json (bench/settle.ts), or null. */
function loadSettle(): SettleResult | null {
  try {
    const r = JSON.parse(readFileSync(join(RESULTS, 'settle.json'), 'utf8')) as SettleResult;
    return r.kind === 'origami-xr-settle' ? r : null;
  } catch {
    return null;
  }
}

export function saveScaling(r: ScalingResult): void {
  mkdirSync(RESULTS, { recursive: true });
  writeResultFile(join(RESULTS, `${r.quick ? 'scaling-quick' : 'scaling'}.json`), JSON.stringify(r, null, 1) + '\n', r.quick, false, ROOT);
}

function loadScaling(name: string): ScalingResult | null {
  try {
    const r = JSON.parse(readFileSync(join(RESULTS, `${name}.json`), 'utf8')) as ScalingResult;
    return r.kind === 'origami-xr-scaling' ? r : null;
  } catch {
    return null;
  }
}

export function markdown(
  groups: readonly (readonly [string, CaseResult[]])[],
  scaling: readonly [ScalingResult, string][],
  savings: SavingsResult | null = null,
  settle: SettleResult | null = null,
): string {
  const L: string[] = [];
  L.push('# Benchmarks', '');
  L.push('<!-- Generated by `npm run bench` (bench/run.ts) from bench/results/*.json. Edit the generator, not this file. -->', '');
  L.push('## How to run', '');
  L.push('```sh');
  L.push('npm run bench              # full: CPU and GPU convergence (Miura 10×10 default/stiff, waterbomb, crane, box pleat), scaling, legacy, savings');
  L.push('npm run bench -- --quick   # 4×4 default and 3×3 stiff, capped; fewer sizes and shorter timings; savings on one pattern');
  L.push('npm run bench -- --skip cpu --skip scaling   # parts: cpu, gpu, scaling, savings; --case <name> for one case (no savings)');
  L.push('npm run bench -- --report  # rebuild this file and the charts from bench/results/*.json (runs nothing)');
  L.push('npm run bench -- --import some-result.json   # add another source (same JSON shape), rebuild');
  L.push('```', '');
  L.push('Every convergence row stops on a step budget (or at error 1e-6), never on time, so a run does the same work');
  L.push('on a loaded machine as on an idle one; the full run is planned at about 10 minutes on 2 idle cores.');
  L.push('Progress (rows done / total, elapsed, ETA weighted by each row\'s estimated cost) goes to stderr. Every result row records the 1-minute load average');
  L.push('when it finished (`loadAverage`). A `--quick` result never replaces a full run\'s file (quick runs write');
  L.push('`*-quick` files or quick-only cases); `--force` overrides that.', '');
  L.push('One run does the CPU rows (node) and the GPU rows (Chromium driving bench.html → tests/browser/lab/page.ts through');
  L.push('tests/browser/harness.ts). It first runs `vite build` unless dist/index.html and dist/bench.html are both');
  L.push('newer than every file under app/, bench/, patterns/, public/ and the root HTML/config files (mtimes; `--build`');
  L.push('forces it). GPU rows under SwiftShader are a CPU emulating a GPU: compare them with each other in one run, never');
  L.push('read them as GPU speed. One JSON per source and case, `bench/results/<source>-<case>.json`.', '');
  L.push('Each solver folds the sheet from flat; every 50 steps its state is compared with a Newton reference');
  L.push('(app/model/staticSolver.ts, relative residual ≤ 1e-9). **Error** = largest node distance after best rigid');
  L.push('alignment (Kabsch), in panel lengths (a = b = 1). A threshold counts as reached at the first sample from which');
  L.push('the error stays below it to the end of the run; "—" = never within the budget. Times are spent stepping only');
  L.push('(measurement excluded); CPU ms (process.cpuUsage) is the robust figure on a shared machine, wall ms is what a');
  L.push('user waits. Per-node Gershgorin masses (app/model/nodeMasses.ts) make dt = 1 stable for FIRE and heavy ball.');
  L.push('');
  L.push("The explicit (animation) mode's damping, ζ 0.45 to 0.02 on the 10×10 Miura and the crane, and the app's default:");
  L.push('[DAMPING.md](DAMPING.md) (`npx tsx bench/dampingSweep.ts`).');
  L.push('');
  L.push('Self-contact: what it costs per step against contact off (box pleat, 50×50 Miura) and the intersecting pairs it');
  L.push('removes while folding: [CONTACT.md](CONTACT.md) (`npx tsx bench/contact.ts`).');
  L.push('');
  L.push('Its GPU figures (SwiftShader) are in §Self-contact cost per step below.');
  L.push('');
  L.push('The static solvers (Newton with envelope Cholesky or Newton–Krylov, against CPU FIRE) on the large patterns:');
  L.push('§Static solvers at scale at the end (`npx tsx bench/staticScaling.ts`).');
  L.push('');
  for (const [name, results] of groups) {
    const first = results[0];
    L.push(`## ${name}`, '');
    const size = first.pattern.cells ? ` ${first.pattern.cells}×${first.pattern.cells} cells.` : '';
    L.push(`${first.description}.${size}${first.pattern.nodes ? ` ${first.pattern.nodes} nodes.` : ''} Material: ${paramText(first.params)}. Error unit: ${first.errorUnit}.`);
    L.push(`Reference: ${first.reference.solver}, ${first.reference.iterations} iterations, residual ${first.reference.residual.toExponential(1)}.`, '');
    for (const r of results) {
      const m = r.machine;
      const legacyGpu = !m.webglRenderer && m.gpu ? ` GPU ${m.gpu}.` : '';
      L.push(`- \`${r.source}\` (${r.date.slice(0, 10)}${r.quick ? ', quick' : ''}): ${machineLine(m)}${legacyGpu}${r.build ? ` Build: ${r.build}.` : ''}`);
    }
    L.push('');
    const tols = THRESHOLDS.map((t) => t.toExponential(0).replace('e-', 'e−'));
    L.push(`| solver | source | steps to ${tols.join(' / ')} | CPU ms to ${tols.slice(0, 3).join(' / ')} | wall ms to ${tols.slice(0, 3).join(' / ')} | final: steps, error, max strain, max fold-angle error |`);
    L.push('|---|---|---|---|---|---|');
    for (const r of results) {
      for (const s of r.series) {
        const th = (tol: number) => s.thresholds.find((t) => t.tol === tol);
        const steps = THRESHOLDS.map((t) => fmtInt(th(t)?.steps ?? null)).join(' / ');
        const cpu = THRESHOLDS.slice(0, 3).map((t) => fmtInt(th(t)?.cpuMs ?? null)).join(' / ');
        const wall = THRESHOLDS.slice(0, 3).map((t) => fmtInt(th(t)?.ms ?? null)).join(' / ');
        const f = s.final;
        const fin = f
          ? `${fmtInt(f.steps)}, ${f.error.toExponential(1)}, ${f.maxStrain === null ? '—' : f.maxStrain.toExponential(1)}, ${f.angleErrorDeg === null ? '—' : f.angleErrorDeg.toExponential(1) + '°'}`
          : '—';
        L.push(`| ${s.label}${s.diverged ? ' (diverged)' : ''} | ${s.source} | ${steps} | ${cpu} | ${wall} | ${fin} |`);
      }
    }
    L.push('');
    for (const r of results) {
      const line = speedupLine(r.source, r.speedup);
      if (line) L.push(line, '');
    }
    L.push(`![${name}](../bench/results/${name}.svg)`, '');
  }
  for (const [r, svg] of scaling) L.push(...scalingMarkdown(r, svg));
  if (savings) L.push(...savingsMarkdown(savings, machineLine(savings.machine)));
  if (settle) L.push(...settleMarkdown(settle, machineLine(settle.machine)));
  // Hand-run measurements that no bench part repeats (e.g. before/after a change), kept verbatim.
  const notes = join(RESULTS, 'notes.md');
  if (existsSync(notes)) L.push(readFileSync(notes, 'utf8').trimEnd(), '');
  L.push(...staticScalingMarkdown(join(RESULTS, 'static-scaling.json')));
  if (groups.length === 0 && scaling.length === 0 && !savings) L.push('No results yet: run `npm run bench -- --quick`.', '');
  return L.join('\n');
}

function paramText(p: Record<string, number>): string {
  return ['EA', 'kFold', 'kFacet', 'kFace'].map((k) => `${k} ${p[k]}`).join(', ');
}

function fmtInt(x: number | null): string {
  if (x === null) return '—';
  return Math.round(x).toLocaleString('en-US');
}

function round3(x: number): number {
  return Math.round(x * 1000) / 1000;
}

const PARTS = ['cpu', 'gpu', 'scaling', 'savings'] as const;
type Part = (typeof PARTS)[number];

async function main(argv: string[]): Promise<number> {
  const quick = argv.includes('--quick');
  const only: string[] = [];
  const skip = new Set<Part>();
  let forceBuild = false;
  let force = false;
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--case') only.push(argv[++i] ?? '');
    else if (a === '--skip') {
      const p = argv[++i] as Part;
      if (!PARTS.includes(p)) { console.error(`--skip takes one of ${PARTS.join(', ')} (got "${p ?? ''}")`); return 2; }
      skip.add(p);
    } else if (a === '--build') forceBuild = true;
    else if (a === '--force') force = true;
    else if (a === '--import') {
      const file = argv[++i];
      if (!file) { console.error('--import needs a file'); return 2; }
      addResult(JSON.parse(readFileSync(file, 'utf8')) as CaseResult, argv.includes('--force'));
      console.log(`imported ${file}; report rebuilt`);
      return 0;
    } else if (a === '--report') {
      writeReport();
      console.log('report rebuilt from bench/results/*.json');
      return 0;
    } else if (a !== '--quick') {
      console.error(`unknown argument "${a}" (use --quick, --case <name>, --skip cpu|gpu|scaling|savings, --build, --force, --report, --import <file>)`);
      return 2;
    }
  }
  const list = cases(quick).filter((c) => only.length === 0 || only.includes(c.name));
  if (list.length === 0) { console.error(`no case named ${only.join(', ')}`); return 2; }
  // Refused before anything runs, not after the rows it would have thrown away (the write guards again).
  if (quick && !force) {
    const targets = [
      ...(skip.has('cpu') ? [] : list.map((c) => `cpu-${c.name}.json`)),
      ...(skip.has('gpu') ? [] : list.map((c) => `gpu-${c.name}.json`)),
      ...(skip.has('scaling') ? [] : ['scaling-quick.json']),
      ...(skip.has('savings') || only.length > 0 ? [] : ['savings-quick.json']),
    ];
    for (const name of targets) {
      const path = join(RESULTS, name);
      const problem = overwriteProblem(relative(ROOT, path), existsSync(path) ? readFileSync(path, 'utf8') : null, true, false);
      if (problem) throw new ResultOverwriteError(problem);
    }
  }
  const t0 = performance.now();
  const m = machineInfo();
  console.log(`${m.cpu}, ${m.cores} cores, node ${m.node}, load ${m.loadAverage}`);
  // Savings measure the app, not a case: a run limited to named cases leaves them out.
  if (only.length > 0) skip.add('savings');
  const nodes = new Map<string, number>();
  const nodesOf = (c: CpuCase) => {
    let n = nodes.get(c.name);
    if (n === undefined) { n = caseModel(c).nodeCount; nodes.set(c.name, n); }
    return n;
  };
  const plan = planRows(list, nodesOf, {
    cpu: !skip.has('cpu'),
    gpu: !skip.has('gpu'),
    scaling: skip.has('scaling') ? null : { sizes: scalingSizes(quick).length, legacy: LEGACY_PATTERNS.length },
    savingsPatterns: skip.has('savings') ? 0 : (await import('./savings.ts')).savingsPatterns(quick).length,
  });
  const planned = plan.reduce((t, r) => t + r.ms, 0);
  console.log(
    `${plan.length} units, every convergence row on a step budget; estimated ${formatDuration(planned)} on 2 idle cores ` +
      '(rows that converge stop sooner; a loaded machine takes longer)',
  );
  const progress = new Progress(plan.map((r) => r.ms));
  const tick = (what: string) => progress.tick(what);
  const refs = new Map<string, Reference>();
  const ref = (c: CpuCase) => {
    let r = refs.get(c.name);
    if (!r) { r = reference(c); refs.set(c.name, r); tick(`${c.name} reference`); }
    return r;
  };
  if (!skip.has('cpu')) for (const c of list) addResult(runCpuCase(c, quick, console.log, ref(c), tick), force);

  let build: { built: boolean; reason: string } | null = null;
  const needBuild = async () => {
    if (build) return build;
    // Loaded here so that --report and CPU-only runs need neither vite nor Chromium.
    const { ensureBuild } = await import('./gpu.ts');
    build = await ensureBuild(forceBuild, console.log);
    console.log(`build: ${build.built ? 'rebuilt' : 'reused'} (${build.reason})`);
    return build;
  };
  if (!skip.has('gpu') || !skip.has('scaling')) {
    const { labMachine, openLab, runGpuCase } = await import('./gpu.ts');
    const { runScaling } = await import('./scaling.ts');
    const build = await needBuild();
    const lab = await openLab();
    try {
      console.log(`${lab.browser}, WebGL renderer "${lab.renderer}"${lab.emulated ? ' (emulated: a CPU running the shaders)' : ''}`);
      if (!skip.has('gpu')) {
        for (const c of list) {
          const r = ref(c);
          console.log(`${c.name}: GPU rows`);
          const machine = labMachine(machineInfo(), lab);
          const g = await runGpuCase(lab, c, r, quick, machine, console.log, tick);
          const result: CaseResult = { ...g, ...caseHeader(c, r), build: build.reason, machine: { ...machine, loadAverageEnd: machineInfo().loadAverage } };
          if (c.params.EA !== DEFAULT_PARAMS.EA) result.speedup = speedup(result.series, { paper: 'gpu-paper-zeta0.45', fire: 'gpu-fire' });
          addResult(result, force);
        }
      }
      if (!skip.has('scaling')) {
        console.log('scaling and legacy comparison');
        const machine = labMachine(machineInfo(), lab);
        const s = await runScaling({ page: lab.page, gpuSource: `gpu-f32 (${lab.renderer})`, log: console.log, onUnit: tick }, quick, machine);
        s.machine.loadAverageEnd = machineInfo().loadAverage;
        saveScaling(s);
        writeReport();
      }
      if (lab.errors.length) console.warn(`page errors:\n  ${lab.errors.join('\n  ')}`);
    } finally {
      await lab.harness.close();
    }
  }
  if (!skip.has('savings')) {
    const { runSavings } = await import('./savings.ts');
    const b = await needBuild();
    console.log('savings (the app: sleep, strain, kFace 0, readback, GPU memory, texture sizes)');
    const r = await runSavings({ quick, machine: machineInfo(), build: b.reason, log: console.log });
    for (const f of r.findings) console.log(`  finding: ${f}`);
    saveSavings(r);
    tick('savings');
    writeReport();
  }
  console.log(`wrote bench/results/ and docs/BENCHMARKS.md in ${((performance.now() - t0) / 1000).toFixed(0)} s`);
  return 0;
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  main(process.argv.slice(2)).then(
    (code) => { process.exitCode = code; },
    (e) => {
      console.error(e instanceof ResultOverwriteError ? `bench: ${e.message}` : e);
      process.exitCode = 1;
    },
  );
}
