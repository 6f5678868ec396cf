// Scaling: steps per second against node count (Miura-ori sheets of growing size) for the GPU explicit solver,
// GPU FIRE (both in Chromium through tests/browser/lab/page.ts) and the CPU explicit solver (float64, here in node); and the
// comparison with the original Origami Simulator: our GPU explicit solver with that app's per-frame synchronous
// readback (tests/browser/lab/legacy.ts) on its own 182-node Miura-ori and on a 2,704-node box pleat, next to the figures
// the issue quotes (measured elsewhere). Pure parts (rates, chart, tables) are unit-tested; timing is not.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from 'playwright-core';
import { CpuSolver } from '../app/model/cpuSolver.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../app/model/types.ts';
import { load1 } from './progress.ts';
import { lineChart } from './chart.ts';
import { caseModel, miuraModel } from './cpu.ts';
import { appRow, measureApp } from './appRate.ts';
import type { Machine } from './run.ts';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');

/** One measured rate: `steps` steps in one go, `ms` of wall time for them (best of the repeats). */
export interface RateRow {
  /** "gpu", "gpu-fire", "cpu", "gpu-legacy-readback", "gpu-app", "cpu-worker-app". */
  solver: string;
  label: string;
  /** Where it ran: "gpu-f32 (<renderer>)", "cpu-f64 (node)". */
  source: string;
  pattern: string;
  nodes: number;
  steps: number;
  ms: number;
  msPerStep: number;
  stepsPerSecond: number;
  /** ms per step of every timed repeat, in order (the row reports the fastest). */
  repeatsMsPerStep: number[];
  /** GPU: health-monitor recoveries during the timed runs (a recovery changes dt, hence the work). */
  recoveries?: number;
  /** 1-minute load average when the row was finished (os.loadavg()[0]): a loaded machine skews its wall times. */
  loadAverage?: number;
  /** Legacy emulation: synchronous full readbacks per timed run. */
  readbacks?: number;
  /** The app as it runs (gpu-app): frames per second and the canvas size in CSS px. */
  framesPerSecond?: number;
  viewport?: string;
  error?: string;
}

export interface IssueFigure {
  what: string;
  nodes: number;
  stepsPerSecond: [number, number];
}

/** The original app's figures as the issue gives them (SwiftShader, this kind of machine): not measured here. */
export const ISSUE_FIGURES: readonly IssueFigure[] = [
  { what: 'original app, its 182-node Miura-ori, render loop paused', nodes: 182, stepsPerSecond: [1850, 1850] },
  { what: 'original app, its 182-node Miura-ori, as the app runs it (100 steps a frame, rendering)', nodes: 182, stepsPerSecond: [800, 800] },
  { what: 'original app, a 2,704-node box-pleating pattern', nodes: 2704, stepsPerSecond: [170, 320] },
];

/** The original app's own patterns (tests/fixtures/reference) for the legacy comparison. */
export const LEGACY_PATTERNS = [
  { name: 'miura-ori.svg (the original app\'s)', file: 'tests/fixtures/reference/origamisimulator/Tessellations/miura-ori.svg' },
  { name: 'BoxPleatPyramid.fold', file: 'tests/fixtures/reference/origamisimulator/Pleating/BoxPleatPyramid.fold' },
] as const;

export const STEPS_PER_FRAME = 100;
export const FOLD_PERCENT = 50;

export interface ScalingResult {
  kind: 'origami-xr-scaling';
  version: 1;
  date: string;
  quick: boolean;
  machine: Machine;
  method: string;
  rows: RateRow[];
  legacy: { rows: RateRow[]; issueFigures: readonly IssueFigure[]; note: string };
}

/**
 * Miura cells a side. The full run stops at 100×100 (40,401 nodes, 7× the largest library pattern): 200×200 took a
 * minute of CPU for 2 steps/s, a tenth of the 10-minute run (bench/results/notes.md §Full bench time).
 */
export function scalingSizes(quick: boolean): number[] {
  return quick ? [5, 20, 50] : [5, 20, 50, 100];
}

/** A row from one best timed run and all repeats (pure). */
export function rateRow(
  base: Pick<RateRow, 'solver' | 'label' | 'source' | 'pattern' | 'nodes'>,
  steps: number,
  repeatsMs: readonly number[],
  extra: Partial<Pick<RateRow, 'recoveries' | 'readbacks'>> = {},
): RateRow {
  if (!(steps > 0) || repeatsMs.length === 0) throw new Error(`rateRow: ${base.solver} on ${base.pattern}: no timed run`);
  const ms = Math.min(...repeatsMs);
  return {
    ...base,
    steps,
    ms: round(ms, 1),
    msPerStep: round(ms / steps, 4),
    stepsPerSecond: Math.round((1000 * steps) / ms),
    repeatsMsPerStep: repeatsMs.map((m) => round(m / steps, 4)),
    ...extra,
  };
}

/**
 * Steps for a timed run of about `targetMs`, from a calibration run (pure): at least `min`, at most `max`,
 * rounded up to a multiple of `multiple` (the legacy emulation times whole frames).
 */
export function stepsFor(targetMs: number, calibSteps: number, calibMs: number, min: number, max: number, multiple = 1): number {
  const per = Math.max(calibMs, 1e-3) / calibSteps;
  const n = Math.min(max, Math.max(min, Math.round(targetMs / per)));
  return Math.ceil(n / multiple) * multiple;
}

interface Timing {
  targetMs: number;
  repeats: number;
}

export function timing(quick: boolean): Timing {
  return quick ? { targetMs: 800, repeats: 1 } : { targetMs: 1500, repeats: 2 };
}

type TimedRun = (steps: number) => Promise<{ ms: number; recoveries?: number; readbacks?: number }>;

/** A warm-up run, a calibration run, then `repeats` timed runs of the calibrated length (at least 20 steps). */
async function measure(run: TimedRun, t: Timing, calibSteps: number, multiple = 1) {
  await run(calibSteps); // shaders compiled, JIT warm: the calibration below is not charged for it
  const calib = await run(calibSteps);
  const steps = stepsFor(t.targetMs, calibSteps, calib.ms, Math.max(20, multiple), 200_000, multiple);
  const ms: number[] = [];
  let recoveries = 0, readbacks: number | undefined;
  for (let r = 0; r < t.repeats; r++) {
    const x = await run(steps);
    ms.push(x.ms);
    recoveries += x.recoveries ?? 0;
    readbacks = x.readbacks;
  }
  return { steps, ms, recoveries, readbacks };
}

/** CPU explicit (float64, the paper's scheme) in this process, from flat towards 50 %. */
function cpuRun(model: OrigamiModel): TimedRun {
  const s = new CpuSolver();
  s.load(model);
  return async (steps) => {
    s.reset();
    s.setParams({ ...DEFAULT_PARAMS });
    s.setFoldPercent(FOLD_PERCENT);
    const t0 = performance.now();
    s.step(steps);
    return { ms: performance.now() - t0 };
  };
}

/** A GPU solver in the page: lab.run times the steps up to a 1×1 readback (tests/browser/lab/page.ts timedSteps). */
function gpuRun(page: Page, solver: 'gpu' | 'gpu-fire'): TimedRun {
  return (steps) =>
    page.evaluate(
      async ({ solver, steps, percent }) => {
        const r = await window.lab.run({ solver, steps, foldPercent: percent });
        if (!r.positions.every(Number.isFinite)) throw new Error(`${solver}: non-finite positions after ${steps} steps`);
        return { ms: r.seconds * 1000, recoveries: r.health?.recoveries ?? 0 };
      },
      { solver, steps, percent: FOLD_PERCENT },
    );
}

/** Our GPU explicit solver with a synchronous full readback every 100 steps (lab.legacy). */
function legacyRun(page: Page): TimedRun {
  return (steps) =>
    page.evaluate(
      async ({ steps, perFrame, percent }) => {
        const r = await window.lab.legacy({ steps, stepsPerFrame: perFrame, foldPercent: percent });
        if (!r.finite) throw new Error(`legacy: non-finite positions after ${steps} steps`);
        return { ms: r.seconds * 1000, recoveries: r.health.recoveries, readbacks: r.readbacks };
      },
      { steps, perFrame: STEPS_PER_FRAME, percent: FOLD_PERCENT },
    );
}

export interface ScalingContext {
  page: Page;
  /** "gpu-f32 (<renderer>)" */
  gpuSource: string;
  log: (s: string) => void;
  /** Called after each unit of scalingUnits (a sheet size, a legacy pattern): progress. */
  onUnit?: (what: string) => void;
}

const LABELS = {
  gpu: 'GPU explicit (paper scheme), f32',
  'gpu-fire': 'GPU FIRE, f32',
  cpu: 'CPU explicit (paper scheme), f64',
  'gpu-legacy-readback': 'legacy emulation: GPU explicit + sync full readback every 100 steps',
  'gpu-app': 'the app as it runs (index.html): GPU explicit, 100 steps a frame, rendering',
  'cpu-worker-app': 'the app as it runs (index.html): CPU explicit f64 in a Web Worker, ≤100 steps a frame period, rendering',
} as const;

type AppRowId = 'gpu-app' | 'cpu-worker-app';
type Which = Exclude<keyof typeof LABELS, AppRowId>;

async function measureAll(ctx: ScalingContext, pattern: string, model: OrigamiModel, which: readonly Which[], t: Timing): Promise<RateRow[]> {
  const rows: RateRow[] = [];
  for (const solver of which) {
    const base = {
      solver,
      label: LABELS[solver],
      source: solver === 'cpu' ? 'cpu-f64 (node)' : ctx.gpuSource,
      pattern,
      nodes: model.nodeCount,
    };
    try {
      const run = solver === 'cpu' ? cpuRun(model) : solver === 'gpu-legacy-readback' ? legacyRun(ctx.page) : gpuRun(ctx.page, solver);
      const calib = solver === 'gpu-legacy-readback' ? STEPS_PER_FRAME : model.nodeCount > 20_000 ? 10 : 50;
      const m = await measure(run, t, calib, solver === 'gpu-legacy-readback' ? STEPS_PER_FRAME : 1);
      const row = rateRow(base, m.steps, m.ms, {
        ...(solver === 'cpu' ? {} : { recoveries: m.recoveries }),
        ...(m.readbacks === undefined ? {} : { readbacks: m.readbacks }),
      });
      ctx.log(`  ${pattern} (${model.nodeCount} nodes) ${row.label}: ${row.msPerStep} ms/step, ${row.stepsPerSecond} steps/s (${row.steps} steps)`);
      rows.push({ ...row, loadAverage: load1() });
    } catch (e) {
      const msg = (e as Error).message.split('\n')[0];
      ctx.log(`  ${pattern} ${LABELS[solver]}: FAILED ${msg}`);
      rows.push({ ...base, steps: 0, ms: 0, msPerStep: NaN, stepsPerSecond: 0, repeatsMsPerStep: [], error: msg, loadAverage: load1() });
    }
  }
  return rows;
}

/**
 * The app as it runs (bench/appRate.ts) on one of the original app's patterns, GPU explicit ('gpu-app') or the CPU
 * solver in its Web Worker ('cpu-worker-app'); a failure becomes an error row.
 */
async function appRateRow(ctx: ScalingContext, p: (typeof LEGACY_PATTERNS)[number], nodes: number, quick: boolean, id: AppRowId = 'gpu-app'): Promise<RateRow> {
  const worker = id === 'cpu-worker-app';
  const base = { solver: id, label: LABELS[id], source: worker ? 'cpu-f64 (Web Worker), Chromium page' : `${ctx.gpuSource}, Chromium page`, pattern: p.name, nodes };
  const solver = worker ? ('cpu-worker' as const) : ('gpu' as const);
  try {
    const text = readFileSync(join(ROOT, p.file), 'utf8');
    // The 182-node Miura settles within ~1 s at the CPU worker's rate (the app then sleeps and the window is refused):
    // short windows there, as bench/experiments/appSolvers.ts has them.
    const small = nodes < 1000;
    const o = quick
      ? { stepsPerFrame: STEPS_PER_FRAME, foldPercent: FOLD_PERCENT, windowMs: small ? 1000 : 1500, windows: 1, warmMs: small ? 300 : 800, solver }
      : { stepsPerFrame: STEPS_PER_FRAME, foldPercent: FOLD_PERCENT, windowMs: small ? 1000 : 3000, windows: 3, warmMs: small ? 300 : 1000, solver };
    const m = await measureApp(ctx.page, text, p.file, o);
    if (m.nodes !== nodes) throw new Error(`the app compiled ${m.nodes} nodes, node ${nodes}`);
    if (m.errors.length) throw new Error(`page errors: ${m.errors.join('; ')}`);
    const row = appRow(base, m.windows, m.viewport);
    ctx.log(`  ${p.name} (${nodes} nodes) ${row.label}: ${row.stepsPerSecond} steps/s, ${row.framesPerSecond} frames/s (${m.viewport})`);
    return { ...row, loadAverage: load1() };
  } catch (e) {
    const msg = (e as Error).message.split('\n')[0];
    ctx.log(`  ${p.name} ${LABELS[id]}: FAILED ${msg}`);
    return { ...base, steps: 0, ms: 0, msPerStep: NaN, stepsPerSecond: 0, repeatsMsPerStep: [], error: msg, loadAverage: load1() };
  }
}

/** Loads `model`'s pattern into the page (the same compile as here, so the same node count). */
async function loadInPage(page: Page, spec: { cells: number } | { file: string }): Promise<number> {
  if ('cells' in spec) {
    return page.evaluate((n) => window.lab.loadMiura({ cellsX: n, cellsY: n }).nodeCount, spec.cells);
  }
  const text = readFileSync(join(ROOT, spec.file), 'utf8');
  return page.evaluate(({ text, name }) => window.lab.importText(text, name).nodeCount, { text, name: spec.file });
}

/** Progress units of runScaling: one per sheet size and one per legacy pattern. */
export function scalingUnits(quick: boolean): number {
  return scalingSizes(quick).length + LEGACY_PATTERNS.length;
}

export async function runScaling(ctx: ScalingContext, quick: boolean, machine: Machine): Promise<ScalingResult> {
  const t = timing(quick);
  const rows: RateRow[] = [];
  for (const n of scalingSizes(quick)) {
    const model = miuraModel(n);
    const pattern = `Miura ${n}×${n}`;
    try {
      const pageNodes = await loadInPage(ctx.page, { cells: n });
      if (pageNodes !== model.nodeCount) throw new Error(`page compiled ${pageNodes} nodes, node ${model.nodeCount}`);
    } catch (e) {
      ctx.log(`  ${pattern}: could not load in the page (${(e as Error).message.split('\n')[0]}); GPU rows skipped`);
      rows.push(...(await measureAll(ctx, pattern, model, ['cpu'], t)));
      ctx.onUnit?.(`scaling ${pattern}`);
      continue;
    }
    rows.push(...(await measureAll(ctx, pattern, model, ['gpu', 'gpu-fire', 'cpu'], t)));
    ctx.onUnit?.(`scaling ${pattern}`);
  }
  const legacyRows: RateRow[] = [];
  for (const p of LEGACY_PATTERNS) {
    const model = caseModel({ cells: 0, file: p.file });
    const pageNodes = await loadInPage(ctx.page, { file: p.file });
    if (pageNodes !== model.nodeCount) throw new Error(`${p.name}: page compiled ${pageNodes} nodes, node ${model.nodeCount}`);
    legacyRows.push(...(await measureAll(ctx, p.name, model, ['gpu', 'gpu-legacy-readback', 'gpu-fire', 'cpu'], t)));
    legacyRows.push(await appRateRow(ctx, p, model.nodeCount, quick));
    legacyRows.push(await appRateRow(ctx, p, model.nodeCount, quick, 'cpu-worker-app'));
    ctx.onUnit?.(`legacy ${p.name}`);
  }
  return {
    kind: 'origami-xr-scaling',
    version: 1,
    date: new Date().toISOString(),
    quick,
    machine,
    method:
      `Default material, every M/V crease driven to ${FOLD_PERCENT} % from flat, no pins. Each row: a warm-up run ` +
      `(shaders compiled, JIT warm), a calibration run, then ${t.repeats} timed run(s) of about ${t.targetMs} ms ` +
      '(at least 20 steps) from the rest state, fastest reported. GPU explicit / FIRE: all steps issued in one call, timed up to a 1×1 readback ' +
      '(gl.finish does not block in Chromium), minus the cost of one more 1×1 readback. Legacy emulation: the same GPU ' +
      `explicit solver, frames of ${STEPS_PER_FRAME} steps each ending in a synchronous full readback ` +
      '(readRenderTargetPixels) of the position texture, wall time of the whole, nothing subtracted. CPU: ' +
      'app/model/cpuSolver.ts in node, performance.now around step(n). The app as it runs (bench/appRate.ts): ' +
      `index.html in the same browser and viewport, window.origami: the pattern loaded, GPU explicit at ${STEPS_PER_FRAME} ` +
      `steps a frame, or the CPU solver in its Web Worker (the app's start solver under software WebGL) capped at ` +
      `${STEPS_PER_FRAME} steps a 60 Hz period, default material, from rest to ${FOLD_PERCENT} %; steps and frames ` +
      `counted from outside over ${quick ? '1 window of 1.5 s' : '3 windows of 3 s'} (each after a reset and ` +
      `${quick ? '0.8' : '1'} s of warm-up; on the 182-node Miura windows of 1 s after 0.3 s, since the worker settles ` +
      'it in about a second), fastest reported.',
    rows,
    legacy: {
      rows: legacyRows,
      issueFigures: ISSUE_FIGURES,
      note: 'Issue figures: the original Origami Simulator (WebGL1, five passes a step, a synchronous full readback ' +
        'each frame of 100 steps) under SwiftShader on this kind of machine, measured elsewhere, not in this run.',
    },
  };
}

/** Log–log chart: nodes against ms per step, one polyline per solver (pure). */
export function scalingChart(r: Pick<ScalingResult, 'rows' | 'quick'>): string {
  const solvers = [...new Set(r.rows.map((x) => x.solver))];
  return lineChart({
    title: `Scaling on Miura-ori sheets${r.quick ? ' (quick)' : ''}: time per step vs nodes`,
    xLabel: 'nodes',
    yLabel: 'ms per step',
    series: solvers.map((s) => {
      const rows = r.rows.filter((x) => x.solver === s && !x.error).sort((a, b) => a.nodes - b.nodes);
      return { label: `${rows[0]?.label ?? s} [${rows[0]?.source ?? ''}]`, points: rows.map((x) => [x.nodes, x.msPerStep] as const) };
    }),
  });
}

/** The BENCHMARKS.md section for a scaling result (pure). */
export function scalingMarkdown(r: ScalingResult, svgName: string): string[] {
  const L: string[] = [];
  const m = r.machine;
  L.push(`## Scaling${r.quick ? ' (quick)' : ''}`, '');
  L.push(`${r.date.slice(0, 10)}: ${machineLine(m)}`, '');
  L.push(r.method, '');
  const patterns = [...new Set(r.rows.map((x) => x.pattern))];
  const solvers = [...new Set(r.rows.map((x) => x.solver))];
  const label = (s: string) => r.rows.find((x) => x.solver === s)?.label ?? s;
  L.push(`| pattern | nodes | ${solvers.map((s) => `${label(s)}: ms/step (steps/s)`).join(' | ')} |`);
  L.push(`|---|---|${solvers.map(() => '---|').join('')}`);
  for (const p of patterns) {
    const rows = r.rows.filter((x) => x.pattern === p);
    const cells = solvers.map((s) => cell(rows.find((x) => x.solver === s)));
    L.push(`| ${p} | ${fmt(rows[0].nodes)} | ${cells.join(' | ')} |`);
  }
  L.push('');
  const ratios = patterns.map((p) => {
    const g = r.rows.find((x) => x.pattern === p && x.solver === 'gpu' && !x.error);
    const c = r.rows.find((x) => x.pattern === p && x.solver === 'cpu' && !x.error);
    return g && c ? `${p} ${round(c.msPerStep / g.msPerStep, 2)}×` : null;
  }).filter((x) => x !== null);
  if (ratios.length) L.push(`GPU explicit over CPU explicit, steps/s: ${ratios.join(', ')}.`, '');
  L.push(`![scaling](../bench/results/${svgName})`, '');

  L.push(`## Against the original app${r.quick ? ' (quick)' : ''}`, '');
  L.push(r.legacy.note, '');
  L.push('| pattern | nodes | solver | steps/s | ms/step | note |', '|---|---|---|---|---|---|');
  for (const x of r.legacy.rows) {
    const note = x.error ? `failed: ${x.error}`
      : x.readbacks !== undefined ? `${x.readbacks} full readbacks in ${fmt(x.steps)} steps`
      : x.framesPerSecond !== undefined ? `${fmt(x.steps)} steps in ${round(x.ms / 1000, 1)} s, ${x.framesPerSecond} frames/s, canvas ${x.viewport ?? '?'}`
      : `${fmt(x.steps)} steps`;
    L.push(`| ${x.pattern} | ${fmt(x.nodes)} | ${x.label} [${x.solver === 'cpu' ? 'node, f64' : x.solver === 'cpu-worker-app' ? 'Chromium worker, f64' : 'Chromium, f32'}] | ${x.error ? '—' : fmt(x.stepsPerSecond)} | ${x.error ? '—' : x.msPerStep} | ${note} |`);
  }
  for (const f of r.legacy.issueFigures) {
    const sps = f.stepsPerSecond[0] === f.stepsPerSecond[1] ? `~${fmt(f.stepsPerSecond[0])}` : `~${fmt(f.stepsPerSecond[0])}–${fmt(f.stepsPerSecond[1])}`;
    L.push(`| (figures from the issue, measured elsewhere) | ${fmt(f.nodes)} | ${f.what} | ${sps} | — | not measured in this run |`);
  }
  L.push('');
  for (const p of LEGACY_PATTERNS) {
    const g = r.legacy.rows.find((x) => x.pattern === p.name && x.solver === 'gpu' && !x.error);
    const l = r.legacy.rows.find((x) => x.pattern === p.name && x.solver === 'gpu-legacy-readback' && !x.error);
    if (g && l) {
      L.push(`${p.name}: the per-frame synchronous readback costs ${round(100 * (1 - g.msPerStep / l.msPerStep), 1)} % of ` +
        `our GPU explicit solver's steps/s (${fmt(g.stepsPerSecond)} → ${fmt(l.stepsPerSecond)}).`);
    }
  }
  L.push(...issueRatios(r.legacy.rows, r.legacy.issueFigures));
  L.push('');
  return L;
}

/**
 * Our rows over the issue's figures for the original app, like for like (pure): the lab's GPU explicit row against
 * "render loop paused", the app row against "as the app runs it" (182 nodes) or the box-pleat range (2,704).
 */
export function issueRatios(rows: readonly RateRow[], figures: readonly IssueFigure[]): string[] {
  const L: string[] = [];
  for (const f of figures) {
    const app = /as the app runs|box-pleating/.test(f.what);
    // The app figures against each of the app's rows: GPU explicit, and the CPU worker it starts on under software WebGL.
    const solvers = app ? ['gpu-app', 'cpu-worker-app'] : ['gpu'];
    for (const solver of solvers) {
      const ours = rows.find((x) => x.nodes === f.nodes && !x.error && x.solver === solver);
      if (!ours) continue;
      const [lo, hi] = f.stepsPerSecond;
      const ratio = lo === hi ? `${round(ours.stepsPerSecond / lo, 2)}×` : `${round(ours.stepsPerSecond / hi, 2)}–${round(ours.stepsPerSecond / lo, 2)}×`;
      L.push(`- ${ours.label} on ${fmt(f.nodes)} nodes: ${fmt(ours.stepsPerSecond)} steps/s against the issue's ${f.what} ` +
        `(~${lo === hi ? fmt(lo) : `${fmt(lo)}–${fmt(hi)}`}): **${ratio}**.`);
    }
  }
  if (L.length) L.unshift('Against the issue\'s figures (different runs, same kind of machine; ratios are indicative):', '');
  if (L.length) L.push('');
  return L;
}

export function machineLine(m: Machine): string {
  const gpu = m.webglRenderer
    ? `, ${m.browser ?? 'browser ?'}, WebGL renderer "${m.webglRenderer}" (${m.gpuEmulated ? 'emulated GPU: a CPU running the shaders; use ratios within one run, not as GPU speed' : 'real GPU'})`
    : '';
  return `${m.cpu}, ${m.cores} cores, ${m.os}, node ${m.node}${gpu}, load average ${m.loadAverage} at start` +
    `${m.loadAverageEnd !== undefined ? `, ${m.loadAverageEnd} at end` : ''}.`;
}

function cell(x: RateRow | undefined): string {
  if (!x) return '—';
  if (x.error) return `failed: ${x.error}`;
  return `${x.msPerStep} (${fmt(x.stepsPerSecond)})`;
}

function fmt(x: number): string {
  return Math.round(x).toLocaleString('en-US');
}

function round(x: number, digits: number): number {
  const f = 10 ** digits;
  return Math.round(x * f) / f;
}
