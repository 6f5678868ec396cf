// The savings part of `npm run bench` (issue #7, "skip what a scene doesn't need — each measured"): opens the real
// app (dist/index.html through tests/browser/harness.ts), drives it only through `window.origami`, and measures
// with the in-page probe (bench/savingsProbe.ts: WebGL2 calls counted, rAF callbacks timed) what each saving
// saves: strain hidden vs shown, kFace 0.2 vs 0, no readback vs positions() every frame, asleep vs awake (passes
// per frame, ms per frame, steps/s), GPU memory when another pattern or solver replaces the current one, and the
// texture sizes packModel picks (bench/savingsLayout.ts). Awake windows keep the model moving the way a user does:
// the fold percent slides a little every animation frame (a driver on the page's own rAF, not counted as a frame).
import { load1 } from './progress.ts';
import { readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { CDPSession, Page } from 'playwright-core';
import { startHarness } from '../tests/browser/harness.ts';
import { caseModel } from './cpu.ts';
import { isEmulatedRenderer } from './gpu.ts';
import { BOX_PLEAT, type Machine } from './run.ts';
import { layoutRow, type LayoutRow } from './savingsLayout.ts';
import { probeScript, type Probe, type ProbeCounts, type ProbeFrame } from './savingsProbe.ts';
import {
  type MemoryRow,
  type SavingsResult,
  type SavingsRow,
  type WindowSample,
  memoryRow,
  savingsFindings,
  summarizeWindow,
} from './savingsReport.ts';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');

declare global {
  interface Window {
    __probe?: Probe;
    __driver?: { stop(): void };
  }
}

/** A pattern the awake windows run on: an example id, or a file loaded as text; its steps per frame. */
interface SavingsPattern {
  name: string;
  example?: string;
  file?: string;
  stepsPerFrame: number;
  foldPercent: number;
  /** Measure the asleep window (false: the sheet takes minutes of emulated-GPU steps to come to rest). */
  sleeps: boolean;
}

/** The app's default example; in the full run also the original app's 2,704-node box pleat, at fewer steps a frame. */
export function savingsPatterns(quick: boolean): SavingsPattern[] {
  const miura: SavingsPattern = { name: 'miura-ori', example: 'miura-ori', stepsPerFrame: 200, foldPercent: 55, sleeps: true };
  const box: SavingsPattern = { name: 'BoxPleatPyramid', file: BOX_PLEAT, stepsPerFrame: 20, foldPercent: 50, sleeps: false };
  return quick ? [miura] : [miura, box];
}

export function layoutPatterns(): { name: string; file: string }[] {
  return [
    { name: 'crane', file: 'patterns/library/crane.fold' },
    { name: 'waterbomb-tessellation', file: 'patterns/library/waterbomb-tessellation.fold' },
    { name: 'miura-ori (example)', file: 'patterns/library/miura-ori.fold' },
    { name: 'BoxPleatPyramid', file: BOX_PLEAT },
    { name: 'BoxPleatTessellation', file: 'tests/fixtures/reference/origamisimulator/Pleating/BoxPleatTessellation.fold' },
  ];
}

const sleep = (ms: number) => new Promise((r) => setTimeout(r, ms));

interface Ctx {
  page: Page;
  cdp: CDPSession;
  log: (s: string) => void;
}

/**
 * One end of a window, read in one page task so no frame falls between the counters, the stats and the switch of
 * frame recording: `start` empties the frame and read logs and starts recording, the end stops it and returns them.
 */
async function sample(c: Ctx, start: boolean): Promise<WindowSample & { frames: ProbeFrame[]; reads: Record<string, number> }> {
  const { metrics } = (await c.cdp.send('Performance.getMetrics')) as { metrics: { name: string; value: number }[] };
  const task = metrics.find((m) => m.name === 'TaskDuration')?.value;
  const s = await c.page.evaluate(async (start) => {
    const st = await window.origami!.stats();
    const p = window.__probe!;
    const out = {
      counts: { ...p.counts },
      now: performance.now(),
      stats: { stepsTotal: st.stepsTotal, frames: st.frames, asleep: st.asleep, stepsPerSecond: st.stepsPerSecond },
      frames: p.frames,
      reads: p.reads,
    };
    p.frames = [];
    p.reads = {};
    p.recording = start;
    return out;
  }, start);
  return { ...s, taskSeconds: task ?? null };
}

async function counts(c: Ctx): Promise<ProbeCounts> {
  return c.page.evaluate(() => ({ ...window.__probe!.counts }));
}

/** One measured window of `ms` after `warmMs` of settling into the configuration. */
async function measureWindow(c: Ctx, ms: number, warmMs: number) {
  await sleep(warmMs);
  const a = await sample(c, true);
  await sleep(ms);
  const b = await sample(c, false);
  return { ...summarizeWindow(a, b, b.frames), readSizes: b.reads };
}

/**
 * Slides the fold percent at a constant 10 %/s between base ± 5 (a triangle wave: never stationary, so the model never
 * comes to rest) every animation frame, and with `readback` asks for positions every frame.
 */
async function startDriver(c: Ctx, base: number, readback: boolean): Promise<void> {
  await c.page.evaluate(({ base, readback }) => {
    window.__driver?.stop();
    let on = true, pending = false;
    const tick = (t: number) => {
      if (!on) return;
      const phase = (t / 2000) % 1;
      void window.origami!.setFoldPercent(base - 5 + 10 * (phase < 0.5 ? 2 * phase : 2 - 2 * phase));
      if (readback && !pending) {
        pending = true;
        window.origami!.positions().then(() => { pending = false; }, () => { pending = false; });
      }
      window.__probe!.rawRaf(tick);
    };
    window.__probe!.rawRaf(tick);
    window.__driver = { stop: () => { on = false; } };
  }, { base, readback });
}

async function stopDriver(c: Ctx): Promise<void> {
  await c.page.evaluate(() => window.__driver?.stop());
}

async function loadPattern(c: Ctx, p: { example?: string; file?: string; name: string }): Promise<number> {
  if (p.example) return c.page.evaluate((id) => window.origami!.loadExample(id).then((s) => s.nodes), p.example);
  const text = readFileSync(join(ROOT, p.file!), 'utf8');
  return c.page.evaluate(({ text, name }) => window.origami!.load(text, name.endsWith('.svg') ? 'svg' : 'fold').then((s) => s.nodes), { text, name: p.file! });
}

async function untilAsleep(c: Ctx, timeoutMs: number): Promise<boolean> {
  const t0 = Date.now();
  while (Date.now() - t0 < timeoutMs) {
    if (await c.page.evaluate(() => window.origami!.stats().then((s) => s.asleep))) return true;
    await sleep(100);
  }
  return false;
}

/** The awake / strain / kFace 0 / readback / asleep / awake-again windows on one pattern. */
async function patternRows(c: Ctx, p: SavingsPattern, windowMs: number, rounds: number): Promise<SavingsRow[]> {
  const nodes = await loadPattern(c, p);
  await c.page.evaluate(async (n) => {
    const o = window.origami!;
    await o.setSolver('gpu');
    await o.setStrain(false);
    await o.setStepsPerFrame(n);
    await o.resume();
  }, p.stepsPerFrame);
  const kFace = (await c.page.evaluate(() => window.origami!.setParams({}))).kFace;
  const rows: SavingsRow[] = [];
  let round: number | undefined;
  const run = async (config: string, label: string, setup: () => Promise<void>, undo: () => Promise<void>, readback = false) => {
    await setup();
    await startDriver(c, p.foldPercent, readback);
    const f = await measureWindow(c, windowMs, 700);
    await stopDriver(c);
    await undo();
    rows.push({ pattern: p.name, nodes, config, label, ...(round ? { round } : {}), ...f, loadAverage: load1() });
    c.log(`  ${p.name}, ${label}${round ? ` (round ${round})` : ''}: ${f.framesPerSecond} frames/s (${f.simFrames} sim frames), ${f.solverPassesPerFrame ?? '—'} passes/frame, ${f.stepsPerSecond} steps/s, interval ${f.frameIntervalMs ?? '—'} ms, rAF ${f.rafMsPerFrame ?? '—'} ms/frame`);
  };
  const none = async () => undefined;
  const evalApi = (fn: (k: number) => Promise<unknown>) => async () => { await c.page.evaluate(fn, kFace); };
  // Rounds of baseline, strain, kFace 0, readback: drift of a shared machine hits every configuration alike.
  for (let k = 1; k <= rounds; k++) {
    round = rounds > 1 ? k : undefined;
    await run('awake', `awake (GPU explicit, strain hidden, kFace ${kFace}, no readback)`, none, none);
    await run('strain', 'strain shown', evalApi(() => window.origami!.setStrain(true)), evalApi(() => window.origami!.setStrain(false)));
    await run('kface0', 'kFace 0 (face terms skipped inside the node pass)', evalApi(() => window.origami!.setParams({ kFace: 0 })), evalApi((k) => window.origami!.setParams({ kFace: k })));
    await run('readback', 'positions() read back every frame', none, none, true);
  }
  round = undefined;
  if (!p.sleeps) return rows;
  // Asleep: the driver stopped, the fold percent held; the model settles and the solver should stop.
  await c.page.evaluate((f) => window.origami!.setFoldPercent(f), p.foldPercent);
  const slept = await untilAsleep(c, 90_000);
  if (!slept) c.log(`  ${p.name}: did not fall asleep within 90 s`);
  const f = await measureWindow(c, windowMs, 300);
  rows.push({ pattern: p.name, nodes, config: 'asleep', label: slept ? 'asleep (at rest, nothing changing)' : 'at rest? (did not fall asleep in 90 s)', ...f, loadAverage: load1() });
  c.log(`  ${p.name}, asleep: ${f.appFrames} frames, ${f.solverPassesPerSecond} passes/s, ${f.stepsPerSecond} steps/s, main thread ${f.mainThreadMsPerSecond ?? '—'} ms/s`);
  await run('awake-again', 'awake again (baseline repeated: run-to-run noise)', none, none);
  return rows;
}

/** Live GPU objects after each step of a load / switch cycle; a step named "X again" must hold what "X" held. */
async function memoryRows(c: Ctx, box: { name: string; file: string }): Promise<MemoryRow[]> {
  const rows: MemoryRow[] = [];
  await c.page.evaluate(() => window.origami!.pause());
  // After each change: steps (a health check and a rest check allocate their targets lazily), then let the async
  // reads land and a frame or two draw.
  const settle = async (step: string, pattern: string, nodes: number) => {
    await c.page.evaluate(() => window.origami!.step(130));
    await sleep(800);
    // Async reads hold a pixel-pack buffer while in flight (the health flag, the rest metric, the overlay's max
    // strain): the least of three looks 150 ms apart is what stays.
    const looks: ProbeCounts[] = [];
    for (let k = 0; k < 3; k++) {
      looks.push(await counts(c));
      await sleep(150);
    }
    const least = { ...looks[0] };
    for (const l of looks) for (const k of Object.keys(least) as (keyof ProbeCounts)[]) least[k] = Math.min(least[k], l[k]);
    rows.push({ ...memoryRow(step, pattern, nodes, least), loadAverage: load1() });
    const r = rows[rows.length - 1];
    c.log(`  memory, ${r.step}: ${r.liveTextures} textures, ${r.textureBytes} B; ${r.liveBuffers} buffers, ${r.bufferBytes} B; ${r.liveFramebuffers} framebuffers`);
  };
  const miura = { name: 'miura-ori', example: 'miura-ori' };
  let n = await loadPattern(c, miura);
  await c.page.evaluate(async () => { await window.origami!.setSolver('gpu'); await window.origami!.setStrain(false); });
  await settle('miura-ori', 'miura-ori', n);
  const nb = await loadPattern(c, box);
  await settle('box pleat loaded', box.name, nb);
  n = await loadPattern(c, miura);
  await settle('miura-ori again (after the box pleat)', 'miura-ori', n);
  await loadPattern(c, box);
  await settle('box pleat loaded again', box.name, nb);
  await loadPattern(c, miura);
  await settle('miura-ori again (second cycle)', 'miura-ori', n);
  await c.page.evaluate(() => window.origami!.setStrain(true));
  await settle('strain shown', 'miura-ori', n);
  await c.page.evaluate(() => window.origami!.setStrain(false));
  await settle('miura-ori again (strain hidden again)', 'miura-ori', n);
  await c.page.evaluate(() => window.origami!.setSolver('gpu-fire'));
  await settle('GPU FIRE', 'miura-ori', n);
  await c.page.evaluate(() => window.origami!.setSolver('gpu'));
  await settle('miura-ori again (back to GPU explicit)', 'miura-ori', n);
  await c.page.evaluate(() => window.origami!.resume());
  return rows;
}

export const SAVINGS_METHOD =
  'The app itself (dist/index.html) in headless Chromium, driven only through `window.origami`. An init script wraps ' +
  'WebGL2RenderingContext.prototype (bench/savingsProbe.ts): draws into an offscreen framebuffer count as solver passes, ' +
  'draws to the canvas as scene draws; readPixels, buffer uploads, and texture/buffer/renderbuffer creation, storage and ' +
  'deletion are counted; every requestAnimationFrame callback is timed, and a tick that drew to the canvas is an app frame. ' +
  'Awake windows: the fold percent slides at a constant 10 %/s between its value ± 5 % (a triangle wave, set every animation ' +
  'frame: a user dragging the fold slider; the model never comes to rest), GPU explicit solver at the pattern\'s steps per ' +
  'frame. Each configuration: 0.7 s to settle, then one window; the awake configurations run in rounds (full run: 2). ' +
  'Timings on a shared, loaded machine are noisy: the pass and readback counts are exact, the ms and steps/s are not. ' +
  '"rAF ms / frame" is main-thread time inside the app\'s frame callbacks (issuing the work); "frame interval" is the ' +
  'median time between app frames (includes the emulated GPU\'s work); main thread ms/s is CDP TaskDuration per wall second. ' +
  'steps/s: stats().stepsTotal over the window. Under SwiftShader the GPU is the CPU: read ratios within one run.';

export interface SavingsOptions {
  quick: boolean;
  machine: Machine;
  build?: string;
  log?: (s: string) => void;
}

export async function runSavings(opts: SavingsOptions): Promise<SavingsResult> {
  const log = opts.log ?? console.log;
  const layouts: LayoutRow[] = layoutPatterns().map((p) => layoutRow(p.name, caseModel({ cells: 0, file: p.file })));
  const h = await startHarness();
  try {
    // The GPU solver from the start (under SwiftShader the app would start on the CPU worker): the probe counts its passes.
    const { page, errors } = await h.openPage('/index.html?solver=gpu');
    // The probe must see the context being created: install it, then load the app again under it.
    await page.addInitScript({ content: probeScript() });
    await page.reload({ waitUntil: 'load' });
    page.setDefaultTimeout(120_000);
    await page.waitForFunction(() => !!window.origami && !!window.__probe);
    await page.evaluate(() => window.origami!.ready());
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Performance.enable');
    const c: Ctx = { page, cdp, log };
    const gl = await page.evaluate(() => {
      const ctx = document.createElement('canvas').getContext('webgl2');
      const ext = ctx?.getExtension('WEBGL_debug_renderer_info');
      return {
        renderer: ctx ? String(ctx.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : ctx.RENDERER)) : 'no WebGL2',
        vendor: ctx ? String(ctx.getParameter(ext ? ext.UNMASKED_VENDOR_WEBGL : ctx.VENDOR)) : '',
      };
    });
    const machine: Machine = {
      ...opts.machine, gpu: gl.renderer, browser: `Chromium ${h.browser.version()}`, webglRenderer: gl.renderer,
      webglVendor: gl.vendor, gpuEmulated: isEmulatedRenderer(gl.renderer),
    };
    const windowMs = opts.quick ? 1500 : 2000;
    const rows: SavingsRow[] = [];
    for (const p of savingsPatterns(opts.quick)) rows.push(...(await patternRows(c, p, windowMs, opts.quick ? 1 : 2)));
    const memory = await memoryRows(c, { name: 'BoxPleatPyramid', file: BOX_PLEAT });
    return {
      kind: 'origami-xr-savings',
      version: 1,
      date: new Date().toISOString(),
      quick: opts.quick,
      machine: { ...machine, loadAverageEnd: Math.round(loadavg()[0] * 100) / 100 },
      ...(opts.build ? { build: opts.build } : {}),
      method: SAVINGS_METHOD,
      rows,
      memory,
      layouts,
      findings: savingsFindings(rows, memory),
      pageErrors: [...errors],
    };
  } finally {
    await h.close();
  }
}
