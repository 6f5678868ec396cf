// The GPU half of `npm run bench`: makes sure dist/ holds a build of the current sources, opens the solver lab
// (bench.html → tests/browser/lab/page.ts) in Chromium through the browser tests' harness (tests/browser/harness.ts), and runs
// the GPU convergence rows of every case against the same Newton reference as the CPU rows.
import { load1 } from './progress.ts';
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from 'playwright-core';
import { DEFAULT_PARAMS } from '../app/model/types.ts';
import type { LabSolverId } from '../app/engine/solvers.ts';
import { startHarness, type Harness } from '../tests/browser/harness.ts';
import { type CpuCase, type Reference, THRESHOLDS, pointFromPositions } from './cpu.ts';
import type { BenchSeries, CaseResult, Machine } from './run.ts';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');

/** What goes into dist/: a source newer than the oldest page of the build makes the build stale. */
const BUILD_INPUTS = ['app', 'bench', 'tests/browser/lab', 'patterns', 'public', 'index.html', 'bench.html', 'vite.config.ts', 'package.json', 'package-lock.json'];
const BUILD_OUTPUTS = ['dist/index.html', 'dist/bench.html'];

/** Newest mtime (ms) of the files under `paths` (relative to `root`); bench/results is output, not input. */
export function newestMtime(root: string, paths: readonly string[]): { ms: number; file: string } {
  let best = { ms: 0, file: '' };
  const walk = (rel: string) => {
    const abs = join(root, rel);
    if (!existsSync(abs) || rel === join('bench', 'results')) return;
    const st = statSync(abs);
    if (st.isDirectory()) for (const n of readdirSync(abs)) walk(join(rel, n));
    else if (st.mtimeMs > best.ms) best = { ms: st.mtimeMs, file: rel };
  };
  for (const p of paths) walk(p);
  return best;
}

/**
 * Whether dist/ can be reused (pure): every output exists and is newer than the newest input. A clock tie counts
 * as stale (a rebuild is cheap next to a wrong benchmark).
 */
export function buildIsFresh(outputMtimes: readonly (number | null)[], newestInputMs: number): boolean {
  return outputMtimes.length > 0 && outputMtimes.every((m) => m !== null && m > newestInputMs);
}

export interface BuildInfo {
  built: boolean;
  reason: string;
}

/** Runs `vite build` unless dist/ is fresh (or `force`). A failed build with an older dist/ present: uses it, says so. */
export async function ensureBuild(force: boolean, log: (s: string) => void): Promise<BuildInfo> {
  const newest = newestMtime(ROOT, BUILD_INPUTS);
  const outputs = BUILD_OUTPUTS.map((p) => (existsSync(join(ROOT, p)) ? statSync(join(ROOT, p)).mtimeMs : null));
  if (!force && buildIsFresh(outputs, newest.ms)) {
    return { built: false, reason: `dist/ is newer than every source (newest: ${newest.file})` };
  }
  const why = force ? '--build given' : outputs.includes(null) ? 'dist/ has no build' : `${newest.file} is newer than dist/`;
  log(`vite build (${why})…`);
  const { build } = await import('vite');
  try {
    await build({ root: ROOT, logLevel: 'warn' });
    return { built: true, reason: why };
  } catch (e) {
    if (outputs.includes(null)) throw new Error(`vite build failed and there is no older dist/: ${(e as Error).message}`);
    const msg = `vite build failed (${(e as Error).message.split('\n')[0]}); benchmarking the older dist/ (STALE)`;
    log(msg);
    return { built: false, reason: msg };
  }
}

/** A renderer string that names a software rasteriser: the "GPU" is the CPU. */
export function isEmulatedRenderer(renderer: string): boolean {
  return /swiftshader|llvmpipe|softpipe|software|microsoft basic render/i.test(renderer);
}

export interface Lab {
  harness: Harness;
  page: Page;
  errors: string[];
  browser: string;
  renderer: string;
  vendor: string;
  emulated: boolean;
}

export async function openLab(): Promise<Lab> {
  const harness = await startHarness();
  try {
    const { page, errors } = await harness.openPage('/bench.html');
    await page.waitForFunction(() => !!window.lab, undefined, { timeout: 60_000 });
    page.setDefaultTimeout(0); // long runs are bounded by their own step and time budgets
    const gl = await page.evaluate(() => window.lab.glInfo());
    return {
      harness,
      page,
      errors,
      browser: `Chromium ${harness.browser.version()}`,
      renderer: gl.renderer,
      vendor: gl.vendor,
      emulated: isEmulatedRenderer(gl.renderer),
    };
  } catch (e) {
    await harness.close();
    throw e;
  }
}

export function labMachine(base: Machine, lab: Lab): Machine {
  return {
    ...base,
    gpu: lab.renderer,
    browser: lab.browser,
    webglRenderer: lab.renderer,
    webglVendor: lab.vendor,
    gpuEmulated: lab.emulated,
  };
}

export interface GpuSpec {
  id: string;
  solver: Extract<LabSolverId, `gpu${string}`>;
  params: { damping?: number };
  axialDamping?: number;
  /** gpu-heavy-ball: its momentum β. */
  beta?: number;
  sampleEvery: number;
  maxSteps: number;
  stallSteps: number;
}

/**
 * The GPU rows of a case: the paper's scheme (ζ 0.45), GPU FIRE with and without its axial dashpot, and GPU heavy
 * ball with the β of the case's CPU heavy-ball row (0.99 default material, 0.999 stiff), for comparison. Every row
 * stops on the case's step budget (`gpuSteps`), a stall or error 1e-6, never on time, so a slow or busy machine runs
 * the same steps. The stiff paper row never gets to 1e-3: its whole run stands in, and the speedup is a lower bound.
 */
export function gpuSpecs(c: CpuCase): GpuSpec[] {
  const stiff = c.params.EA !== DEFAULT_PARAMS.EA;
  // Each sample drains the pipeline (fence, readback): at 25 steps a sample that doubled SwiftShader's measured
  // FIRE step, so the stiff rows (~14,000 steps to converge) sample every 250, keeping the thresholds within 2 %.
  const fireEvery = stiff ? 250 : 25;
  // FIRE's error can sit on a plateau for thousands of steps between restarts (CPU stiff: 10,800 → 19,600 steps
  // from 1e-2 to 1e-3), so its stall window is wide; the float32 floor is what it is meant to catch.
  const fireStall = stiff ? 20_000 : 10_000;
  const beta = c.solvers.find((s) => s.settings.beta !== undefined)?.settings.beta ?? (stiff ? 0.999 : 0.99);
  const b = c.gpuSteps;
  return [
    { id: 'gpu-paper-zeta0.45', solver: 'gpu', params: { damping: 0.45 }, sampleEvery: stiff ? 1000 : 250, maxSteps: b.paper, stallSteps: stiff ? 1e9 : 30_000 },
    { id: 'gpu-fire', solver: 'gpu-fire', params: {}, axialDamping: 0.3, sampleEvery: fireEvery, maxSteps: b.fire, stallSteps: fireStall },
    { id: 'gpu-fire-axial0', solver: 'gpu-fire', params: {}, axialDamping: 0, sampleEvery: fireEvery, maxSteps: b.fireAxial0 ?? b.fire, stallSteps: fireStall },
    { id: `gpu-heavy-ball-beta${beta}`, solver: 'gpu-heavy-ball', params: {}, beta, sampleEvery: stiff ? 250 : 25, maxSteps: b.heavyBall, stallSteps: fireStall },
  ];
}

type PageSeries = BenchSeries & { finalPositions: number[] | null; stopped: string };

/** One case on the GPU: loads the case's pattern into the page, runs every spec, measures the final states here. */
export async function runGpuCase(
  lab: Lab,
  c: CpuCase,
  ref: Reference,
  quick: boolean,
  machine: Machine,
  log: (s: string) => void,
  onRow?: (what: string) => void,
): Promise<Omit<CaseResult, 'description' | 'pattern' | 'errorUnit' | 'reference' | 'speedup'>> {
  const { page } = lab;
  const nodes = c.file
    ? await page.evaluate(({ text, name }) => window.lab.importText(text, name).nodeCount, { text: readFileSync(join(ROOT, c.file), 'utf8'), name: c.file })
    : await page.evaluate((n) => window.lab.loadMiura({ cellsX: n, cellsY: n }).nodeCount, c.cells);
  if (nodes !== ref.model.nodeCount) throw new Error(`${c.name}: the page compiled ${nodes} nodes, node ${ref.model.nodeCount}`);
  const series: BenchSeries[] = [];
  for (const spec of gpuSpecs(c)) {
    const s = (await page.evaluate(
      (o) => window.lab.convergence(o),
      {
        solver: spec.solver,
        params: { ...c.params, ...spec.params },
        foldPercent: c.percent,
        maxSteps: spec.maxSteps,
        sampleEvery: spec.sampleEvery,
        tols: [...THRESHOLDS],
        stallSteps: spec.stallSteps,
        ...(spec.axialDamping === undefined ? {} : { axialDamping: spec.axialDamping }),
        ...(spec.beta === undefined ? {} : { beta: spec.beta }),
      },
    )) as unknown as PageSeries;
    const { finalPositions, ...rest } = s;
    const out: BenchSeries = { ...rest, solver: spec.id };
    // The page measures error only; strain, fold-angle error and residual of the final state come from here.
    if (finalPositions && out.final) {
      const f = pointFromPositions(c, ref, finalPositions, out.final.steps, out.final.ms, null);
      out.final = { ...f, error: out.final.error };
      out.points[out.points.length - 1] = out.final;
    }
    const t = out.thresholds.map((x) => `${x.tol}: ${x.steps ?? '—'}`).join(', ');
    log(`  ${out.label} [gpu]: steps to ${t}; final error ${out.final?.error.toExponential(2)} after ${out.final?.steps} steps, ${out.final?.ms} ms (stopped: ${s.stopped})`);
    series.push({ ...out, loadAverage: load1() });
    onRow?.(`${c.name} ${out.label} [gpu]`);
  }
  return { kind: 'origami-xr-bench', version: 1, case: c.name, source: 'gpu', params: { ...c.params }, machine, date: new Date().toISOString(), quick, series };
}
