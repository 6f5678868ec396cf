// `npm run bench` (tsx bench/run.ts): convergence of every solver on the Miura-ori against a Newton reference.
//   --quick            small sheets and tight caps (a few minutes on 2 cores)
//   --case <name>      run only the named case(s) (repeatable)
//   --report           run nothing: rebuild the charts and docs/BENCHMARKS.md from bench/results/*.json
//   --import <file>    add a result file from another source (e.g. the GPU page) and rebuild the report
// Results: bench/results/<source>-<case>.json (source "cpu" here), bench/results/<case>.svg (error vs wall time,
// all sources), docs/BENCHMARKS.md (tables for every case found in bench/results).
//
// The hook for other sources is `addResult` (or --import): it takes a CaseResult whose series came from anywhere
// (bench/page.ts in Chromium for the GPU), stores it beside the CPU one and rebuilds the report. To build one:
// `newtonReference(case)` for the reference, `pointFromPositions` per readback (error, fold-angle error, strain,
// residual from positions alone), `thresholdsOf(points)`, then a BenchSeries with its own `source` label
// ("gpu-f32 …") and a CaseResult with source "gpu" and the same case name (all in bench/cpu.ts and here).
import { cpus, loadavg, platform, release, totalmem } from 'node:os';
import { mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { lineChart } from './chart.ts';
import { DEFAULT_PARAMS } from '../app/model/types.ts';
import {
  type CpuCase,
  STIFF_PARAMS,
  THRESHOLDS,
  fire,
  heavyBall,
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
  thresholds: Threshold[];
  final: BenchPoint | null;
  points: BenchPoint[];
}

export interface Machine {
  cpu: string;
  cores: number;
  memoryGiB: number;
  os: string;
  node: string;
  /** 1-minute load average at the start: a loaded machine makes wall times unreliable. */
  loadAverage: number;
  gpu?: string;
}

export interface CaseResult {
  kind: 'origami-xr-bench';
  version: 1;
  case: string;
  /** File prefix: "cpu", "gpu", … */
  source: string;
  description: string;
  pattern: { generator: string; cells: number; a: number; b: number; gammaDeg: number; foldPercent: number };
  params: Record<string, number>;
  errorUnit: string;
  reference: { solver: string; iterations: number; residual: number; ms: number };
  machine: Machine;
  date: string;
  quick: boolean;
  series: BenchSeries[];
  /** Stiff cases: paper scheme (ζ 0.45) time to 1e-3, or its whole budget if never, over FIRE's time to 1e-3. */
  speedup?: Speedup;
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

export function cases(quick: boolean): CpuCase[] {
  const base = 'Miura-ori, a = b = 1, γ 60°, every M/V crease driven to 50 % fold percent, from flat';
  const solvers = (beta: number) => [paper(0.45), paper(0.1), fire(1), fire(1.5), heavyBall(beta)];
  if (quick) {
    return [
      { name: 'miura4-default', description: `${base}; default material`, cells: 4, params: { ...DEFAULT_PARAMS }, percent: 50, maxSteps: 150_000, maxCpuMs: 20_000, solvers: solvers(0.99) },
      { name: 'miura3-stiff', description: `${base}; stiff material`, cells: 3, params: STIFF_PARAMS, percent: 50, maxSteps: 3_000_000, maxCpuMs: 45_000, solvers: solvers(0.999) },
    ];
  }
  return [
    { name: 'miura10-default', description: `${base}; default material`, cells: 10, params: { ...DEFAULT_PARAMS }, percent: 50, maxSteps: 200_000, maxCpuMs: 240_000, solvers: solvers(0.99) },
    { name: 'miura10-stiff', description: `${base}; stiff material`, cells: 10, params: STIFF_PARAMS, percent: 50, maxSteps: 400_000, maxCpuMs: 200_000, solvers: solvers(0.999) },
  ];
}

export function runCpuCase(c: CpuCase, quick: boolean, log: (s: string) => void = console.log): CaseResult {
  const machine = machineInfo();
  log(`${c.name}: Newton reference…`);
  const ref = newtonReference(c);
  log(`  ${ref.iterations} iterations, residual ${ref.residual.toExponential(2)}, ${ref.ms.toFixed(0)} ms`);
  const series: BenchSeries[] = [];
  for (const spec of c.solvers) {
    const s = runSolver(c, ref, spec);
    const t = s.thresholds.map((x) => `${x.tol}: ${x.steps ?? '—'}`).join(', ');
    log(`  ${spec.label}: steps to ${t}; final error ${s.final?.error.toExponential(2)} after ${s.final?.steps} steps, ${s.final?.cpuMs} ms CPU`);
    series.push(s);
  }
  const result: CaseResult = {
    kind: 'origami-xr-bench',
    version: 1,
    case: c.name,
    source: 'cpu',
    description: c.description,
    pattern: { generator: 'patterns/generators/miura.ts', cells: c.cells, a: 1, b: 1, gammaDeg: 60, foldPercent: c.percent },
    params: { ...c.params },
    errorUnit: 'panel lengths (Miura a = b = 1); model units × model.scale',
    reference: { solver: 'Newton (app/model/staticSolver.ts)', iterations: ref.iterations, residual: ref.residual, ms: Math.round(ref.ms) },
    machine,
    date: new Date().toISOString(),
    quick,
    series,
  };
  if (c.params.EA !== DEFAULT_PARAMS.EA) result.speedup = speedup(series) ?? undefined;
  return result;
}

/** Paper scheme (ζ 0.45) vs FIRE (dt_max 1) to 1e-3, CPU time (wall time beside it). */
export function speedup(series: readonly BenchSeries[]): Speedup | null {
  const p = series.find((s) => s.solver === 'paper-zeta0.45');
  const f = series.find((s) => s.solver === 'fire');
  const pt = p?.thresholds.find((t) => t.tol === 1e-3), ft = f?.thresholds.find((t) => t.tol === 1e-3);
  if (!p || !f || !pt || !ft || ft.cpuMs === null || ft.ms === null || !p.final) return null;
  const reached = pt.cpuMs !== null;
  const paperMs = pt.cpuMs ?? (p.final.cpuMs as number);
  const paperWall = pt.ms ?? p.final.ms;
  return {
    basis: 'CPU ms stepping to error 1e-3 (paper scheme: its whole run when it never got there)',
    paperMs,
    paperReached: reached,
    fireMs: ft.cpuMs,
    value: round3(paperMs / ft.cpuMs),
    wall: { paperMs: paperWall, fireMs: ft.ms, value: round3(paperWall / ft.ms) },
  };
}

/** The hook for other sources: stores `result` as bench/results/<source>-<case>.json and rebuilds the report. */
export function addResult(result: CaseResult): void {
  if (result.kind !== 'origami-xr-bench' || !result.case || !result.source || !Array.isArray(result.series)) {
    throw new Error('addResult: not an origami-xr-bench result (needs kind, case, source, series)');
  }
  if (!/^[\w.-]+$/.test(result.case) || !/^[\w.-]+$/.test(result.source)) {
    throw new Error(`addResult: case and source must be plain names (got "${result.case}", "${result.source}")`);
  }
  mkdirSync(RESULTS, { recursive: true });
  writeFileSync(join(RESULTS, `${result.source}-${result.case}.json`), JSON.stringify(result, null, 1) + '\n');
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
  mkdirSync(dirname(DOC), { recursive: true });
  writeFileSync(DOC, markdown(caseNames.map((n) => [n, byCase.get(n) ?? []] as const)));
}

function markdown(groups: readonly (readonly [string, CaseResult[]])[]): string {
  const L: string[] = [];
  L.push('# Benchmarks', '');
  L.push('<!-- Generated by `npm run bench` (bench/run.ts) from bench/results/*.json. Edit the generator, not this file. -->', '');
  L.push('## How to run', '');
  L.push('```sh');
  L.push('npm run bench              # full: 10×10 Miura-ori, default and stiff material (tens of minutes)');
  L.push('npm run bench -- --quick   # 4×4 default and 3×3 stiff, capped (a few minutes on 2 cores)');
  L.push('npm run bench -- --report  # rebuild this file and the charts from bench/results/*.json');
  L.push('npm run bench -- --import some-gpu-result.json   # add another source (same JSON shape), rebuild');
  L.push('```', '');
  L.push('Other sources (the GPU solver through bench/page.ts) add rows with `addResult` in bench/run.ts or `--import`:');
  L.push('one JSON per source and case, `bench/results/<source>-<case>.json`, same shape as the CPU ones.', '');
  L.push('Each solver folds the sheet from flat; every 50 steps its state is compared with a Newton reference');
  L.push('(app/model/staticSolver.ts, relative residual ≤ 1e-9). **Error** = largest node distance after best rigid');
  L.push('alignment (Kabsch), in panel lengths (a = b = 1). A threshold counts as reached at the first sample from which');
  L.push('the error stays below it to the end of the run; "—" = never within the budget. Times are spent stepping only');
  L.push('(measurement excluded); CPU ms (process.cpuUsage) is the robust figure on a shared machine, wall ms is what a');
  L.push('user waits. Per-node Gershgorin masses (app/model/nodeMasses.ts) make dt = 1 stable for FIRE and heavy ball.');
  L.push('');
  for (const [name, results] of groups) {
    const first = results[0];
    L.push(`## ${name}`, '');
    L.push(`${first.description}. ${first.pattern.cells}×${first.pattern.cells} cells. Material: ${paramText(first.params)}.`);
    L.push(`Reference: ${first.reference.solver}, ${first.reference.iterations} iterations, residual ${first.reference.residual.toExponential(1)}.`, '');
    for (const r of results) {
      const m = r.machine;
      L.push(`- \`${r.source}\` (${r.date.slice(0, 10)}${r.quick ? ', quick' : ''}): ${m.cpu}, ${m.cores} cores, ${m.os}, node ${m.node}` +
        `${m.gpu ? `, GPU ${m.gpu}` : ''}, load average ${m.loadAverage} at start.`);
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
      if (!r.speedup) continue;
      const sp = r.speedup;
      L.push(`**Speedup** (\`${r.source}\`, ${sp.basis}): paper scheme ζ 0.45 ${fmtInt(sp.paperMs)} ms${sp.paperReached ? '' : ' (never reached: lower bound)'}` +
        ` / FIRE ${fmtInt(sp.fireMs)} ms = **${sp.paperReached ? '' : '≥ '}${sp.value}×** (wall: ${sp.wall.value}×).`, '');
    }
    L.push(`![${name}](../bench/results/${name}.svg)`, '');
  }
  if (groups.length === 0) L.push('No results yet: run `npm run bench -- --quick`.', '');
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

async function main(argv: string[]): Promise<number> {
  const quick = argv.includes('--quick');
  const only: string[] = [];
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--case') only.push(argv[++i] ?? '');
    else if (a === '--import') {
      const file = argv[++i];
      if (!file) { console.error('--import needs a file'); return 2; }
      addResult(JSON.parse(readFileSync(file, 'utf8')) as CaseResult);
      console.log(`imported ${file}; report rebuilt`);
      return 0;
    } else if (a === '--report') {
      writeReport();
      console.log('report rebuilt from bench/results/*.json');
      return 0;
    } else if (a !== '--quick') {
      console.error(`unknown argument "${a}" (use --quick, --case <name>, --report, --import <file>)`);
      return 2;
    }
  }
  const list = cases(quick).filter((c) => only.length === 0 || only.includes(c.name));
  if (list.length === 0) { console.error(`no case named ${only.join(', ')}`); return 2; }
  const m = machineInfo();
  console.log(`${m.cpu}, ${m.cores} cores, node ${m.node}, load ${m.loadAverage}`);
  for (const c of list) addResult(runCpuCase(c, quick));
  console.log(`wrote bench/results/ and docs/BENCHMARKS.md`);
  return 0;
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  main(process.argv.slice(2)).then((code) => { process.exitCode = code; });
}
