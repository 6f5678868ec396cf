// Steps per second of the app as a user runs it (index.html through window.origami): the frame loop stepping
// a solver (the GPU explicit one unless told otherwise) a fixed number of steps each frame and rendering the scene, as the original Origami
// Simulator's "100 steps a frame" figure is taken. Counted from outside the page over wall-clock windows
// (stats().stepsTotal and frames), so it includes everything a frame costs: React/R3F, the scene draw, the
// compositor. The sheet is kept awake (the app sleeps at rest): each window starts from the rest state.
import type { Browser, Page } from 'playwright-core';
import { DEFAULT_PARAMS } from '../app/model/types.ts';
import type { SolverChoice } from '../app/store.ts';
import type { RateRow } from './scaling.ts';

export interface AppWindow {
  steps: number;
  frames: number;
  ms: number;
  /** The sheet fell asleep inside the window (the window then undercounts: refused). */
  slept: boolean;
}

export interface AppRateOptions {
  stepsPerFrame: number;
  foldPercent: number;
  /** Wall ms per timed window, and how many windows (the fastest is reported). */
  windowMs: number;
  windows: number;
  /** Wall ms run before each window (first frames, shader compiles). */
  warmMs: number;
  /**
   * The app's solver choice; 'gpu' when left out. For 'cpu-worker' stepsPerFrame is the worker's cap per 60 Hz
   * period (its chunks are also cut to a time slice, app/worker/README.md), not a per-frame cost.
   */
  solver?: SolverChoice;
  /** The app page's URL (its index.html); left out, the index.html beside the lab page. */
  appUrl?: string;
}

/** The app's row from timed windows (pure): the fastest window that did not sleep. `solver` defaults to 'gpu-app'. */
export function appRow(
  base: Pick<RateRow, 'label' | 'source' | 'pattern' | 'nodes'> & { solver?: string },
  windows: readonly AppWindow[],
  viewport: string,
): RateRow {
  const ok = windows.filter((w) => !w.slept && w.steps > 0 && w.ms > 0);
  if (ok.length === 0) throw new Error(`appRow: ${base.pattern}: no window with steps (${windows.length} windows, ${windows.filter((w) => w.slept).length} slept)`);
  const best = ok.reduce((a, b) => (b.steps / b.ms > a.steps / a.ms ? b : a));
  const r3 = (x: number, d: number) => Math.round(x * 10 ** d) / 10 ** d;
  return {
    ...base,
    solver: base.solver ?? 'gpu-app',
    steps: best.steps,
    ms: r3(best.ms, 1),
    msPerStep: r3(best.ms / best.steps, 4),
    stepsPerSecond: Math.round((1000 * best.steps) / best.ms),
    repeatsMsPerStep: ok.map((w) => r3(w.ms / w.steps, 4)),
    framesPerSecond: r3((1000 * best.frames) / best.ms, 1),
    viewport,
  };
}

/** Opens the app beside the lab page (same browser, same viewport), loads `text`, and times `windows` windows. */
export async function measureApp(lab: Page, text: string, filename: string, o: AppRateOptions): Promise<{ windows: AppWindow[]; nodes: number; viewport: string; errors: string[] }> {
  const browser = lab.context().browser() as Browser;
  const size = lab.viewportSize() ?? { width: 800, height: 600 };
  const page = await browser.newPage({ viewport: size });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  try {
    // Started on the solver measured (not the renderer's default, app/engine/defaultSolver.ts): none built and dropped.
    await page.goto(new URL(`index.html?solver=${o.solver ?? 'gpu'}`, o.appUrl ?? lab.url()).href);
    // A second page of the browser can start hidden, and a hidden page's animation frames are throttled.
    await page.bringToFront();
    await page.waitForFunction(() => !!window.origami, undefined, { timeout: 60_000 });
    const nodes = await page.evaluate(async ({ text, filename, params, perFrame, solver }) => {
      const api = window.origami!;
      await api.ready();
      const format = filename.endsWith('.svg') ? 'svg' : filename.endsWith('.fold') ? 'fold' : undefined;
      const s = await api.load(text, format);
      await api.setSolver(solver);
      await api.setParams(params);
      await api.setStepsPerFrame(perFrame);
      return s.nodes;
    }, { text, filename, params: { ...DEFAULT_PARAMS }, perFrame: o.stepsPerFrame, solver: o.solver ?? 'gpu' });
    const windows: AppWindow[] = [];
    for (let w = 0; w < o.windows; w++) {
      windows.push(await page.evaluate(async ({ o }) => {
        const api = window.origami!;
        // No named helpers in here: tsx's keepNames would wrap them in a __name() the page does not have.
        await api.reset();
        await api.setFoldPercent(o.foldPercent === 0 ? 1 : 0); // a change, so the loop is awake whatever it was
        await api.setFoldPercent(o.foldPercent);
        await api.resume();
        await new Promise((r) => setTimeout(r, o.warmMs));
        const a = await api.stats();
        const t0 = performance.now();
        await new Promise((r) => setTimeout(r, o.windowMs));
        const b = await api.stats();
        const ms = performance.now() - t0;
        return { steps: b.stepsTotal - a.stepsTotal, frames: b.frames - a.frames, ms, slept: a.asleep || b.asleep || b.rest.wakes !== a.rest.wakes };
      }, { o }));
    }
    const visibility = await page.evaluate(() => document.visibilityState);
    if (visibility !== 'visible') errors.push(`the app page was ${visibility}: its frames are throttled`);
    return { windows, nodes, viewport: `${size.width}×${size.height}`, errors };
  } finally {
    await page.close();
    await lab.bringToFront(); // the lab's timed runs poll their readbacks with timers: keep its page in front
  }
}
