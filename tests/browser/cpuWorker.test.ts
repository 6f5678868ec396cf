// The CPU solver in a Web Worker ('cpu-worker', app/worker) through window.origami on the production build: the same
// float64 answers as the main-thread 'cpu' solver, pins that hold and drag, step/load/switch while it is busy, sleep
// at rest, the blow-up reset path (non-finite or past the bound), and a main thread that stays free while the worker steps the box pleat.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { useAppPage } from './appPage.ts';
import { appStats, untilStats, type AppStats } from './appStats.ts';
import type { Harness, TestPage } from './harness.ts';
import { ORIGAMI_SIMULATOR_DIR } from '../fixtures/reference.ts';

const reference = ORIGAMI_SIMULATOR_DIR;
const BOX_PLEAT = readFileSync(resolve(reference, 'Pleating/BoxPleatPyramid.fold'), 'utf8');

let t: TestPage;
let h: Harness;
useAppPage((page, harness) => {
  t = page;
  h = harness;
});

const stats = (): Promise<AppStats> => appStats(t.page);
const until = (pred: (s: AppStats) => boolean, what: string) => untilStats(t.page, pred, what);
const sleepMs = (ms: number) => new Promise((r) => setTimeout(r, ms));

const allFinite = (p: number[][]) => p.every((q) => q.every((v) => Number.isFinite(v)));

describe('cpu-worker', () => {
  test('parity: step(n) from rest gives the main-thread cpu solver’s positions to float64 rounding', async () => {
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.pause();
      await o.loadExample('miura-ori');
      await o.setFoldPercent(70);
      const out: Record<string, { p: number[][]; solver: string; steps: number }> = {};
      for (const s of ['cpu', 'cpu-worker'] as const) {
        await o.setSolver(s); // the model restarts from rest in the new solver
        const a = (await o.stats()).stepsTotal;
        await o.step(300);
        const st = await o.stats();
        out[s] = { p: await o.positions(), solver: st.solver, steps: st.stepsTotal - a };
      }
      return out;
    });
    expect(r['cpu-worker'].solver).toBe('cpu-worker');
    expect(r.cpu.solver).toBe('cpu');
    expect(r['cpu-worker'].steps).toBe(300);
    const a = r.cpu.p;
    const b = r['cpu-worker'].p;
    expect(b.length).toBe(a.length);
    // Same code, same order of operations, positions travel as Float64Array: identical but for the last bit at most
    // (bound 1e-12 of the sheet's extent). The fold moved the sheet, so equality is not the rest state's.
    let extent = 0;
    let diff = 0;
    let moved = 0;
    for (let i = 0; i < a.length; i++) {
      for (let d = 0; d < 3; d++) {
        extent = Math.max(extent, Math.abs(a[i][d]));
        diff = Math.max(diff, Math.abs(a[i][d] - b[i][d]));
      }
      moved = Math.max(moved, Math.abs(a[i][2]));
    }
    expect(moved).toBeGreaterThan(1e-3 * extent);
    expect(diff).toBeLessThanOrEqual(1e-12 * extent);
    expect(t.errors).toEqual([]);
  });

  test('a pin holds its vertex exactly at the target; a target moved every frame drags the sheet', async () => {
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.pause();
      await o.setSolver('cpu-worker');
      await o.loadExample('valley-fold');
      await o.setFoldPercent(0);
      const rest = await o.positions();
      let extent = 0;
      for (const q of rest) extent = Math.max(extent, Math.abs(q[0]), Math.abs(q[1]));
      const target: [number, number, number] = [rest[0][0], rest[0][1], rest[0][2] + 0.1 * extent];
      await o.pin(0, target);
      await o.step(100);
      const held = (await o.positions())[0];
      // Drag: free-running with no practical cap (chunks end on the worker's time slice, back to back), the target
      // rises a little every animation frame for ~1 s; each pin set must get in between chunks.
      await o.setStepsPerFrame(100_000);
      await o.resume();
      let last: [number, number, number] = target;
      for (let f = 0; f < 60; f++) {
        await new Promise((res) => requestAnimationFrame(() => res(null)));
        last = [target[0], target[1], target[2] + (0.5 * extent * (f + 1)) / 60];
        await o.pin(0, last);
      }
      // How long a command waits behind the running chunks: a read sent now, answered (printed, not asserted).
      const r0 = performance.now();
      await o.positions();
      const readMs = performance.now() - r0;
      await new Promise((res) => setTimeout(res, 300));
      await o.pause();
      const p = await o.positions();
      await o.unpin(0);
      await o.setStepsPerFrame(1000);
      return { extent, target, held, last, p, rest, readMs, steps: (await o.stats()).stepsTotal };
    });
    console.log(`[cpuWorker] valley-fold drag, slice-bound chunks: a read answered in ${r.readMs.toFixed(1)} ms`);
    // Pattern → internal → pattern frame: a few roundings of numbers of size `extent`.
    for (let d = 0; d < 3; d++) expect(Math.abs(r.held[d] - r.target[d])).toBeLessThanOrEqual(1e-12 * r.extent);
    for (let d = 0; d < 3; d++) expect(Math.abs(r.p[0][d] - r.last[d])).toBeLessThanOrEqual(1e-12 * r.extent);
    // The rest of the sheet followed the corner up: its mean lift is a good part of the corner's 0.6·extent.
    const lift = r.p.slice(1).reduce((s, q, i) => s + (q[2] - r.rest[i + 1][2]), 0) / (r.p.length - 1);
    expect(lift).toBeGreaterThan(0.05 * r.extent);
    expect(allFinite(r.p)).toBe(true);
    expect(t.errors).toEqual([]);
  });

  test('step(n) while free-running, a load while busy and a solver switch while busy: the right pattern, finite', async () => {
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.setSolver('cpu-worker');
      await o.loadExample('miura-ori');
      await o.resume();
      await o.setFoldPercent(40);
      const a = (await o.stats()).stepsTotal;
      await o.step(500);
      const afterStep = (await o.stats()).stepsTotal - a;
      // A long step in flight, then another pattern: positions() must be the new pattern's, never a mix.
      void o.step(3000);
      const summary = await o.loadExample('waterbomb-base');
      const p1 = await o.positions();
      const s1 = await o.stats();
      // Busy again, then a switch to the main-thread solver, then back to the worker.
      void o.step(3000);
      await o.setSolver('cpu');
      const p2 = await o.positions();
      const s2 = await o.stats();
      void o.step(1000);
      await o.setSolver('cpu-worker');
      await o.loadExample('miura-ori');
      const p3 = await o.positions();
      const s3 = await o.stats();
      await o.pause();
      return { afterStep, summary, p1, s1, p2, s2, p3, s3 };
    });
    expect(r.afterStep).toBeGreaterThanOrEqual(500); // its own 500, plus what the free-running loop took meanwhile
    expect(r.p1.length).toBe(r.summary.nodes);
    expect(r.s1.nodes).toBe(r.summary.nodes);
    expect(r.s1.pattern).toBe('waterbomb-base.fold');
    expect(allFinite(r.p1)).toBe(true);
    expect(r.s2.solver).toBe('cpu');
    expect(r.p2.length).toBe(r.summary.nodes);
    expect(allFinite(r.p2)).toBe(true);
    expect(r.s3.solver).toBe('cpu-worker');
    expect(r.p3.length).toBe(r.s3.nodes);
    expect(r.s3.pattern).toBe('miura-ori.fold');
    expect(allFinite(r.p3)).toBe(true);
    expect(r.s3.lastError).toBeNull();
    expect(t.errors).toEqual([]);
  });

  test('falls asleep at rest (no steps, no frames), and wakes on a fold-% change', async () => {
    await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.setSolver('cpu-worker');
      await o.loadExample('valley-fold');
      await o.resume();
      await o.setFoldPercent(60);
    });
    const s = await until((x) => x.asleep, 'asleep');
    expect(s.solver).toBe('cpu-worker');
    expect(s.rest.last.kinetic).toBeLessThan(s.rest.thresholds.kinetic);
    expect(s.rest.last.residual).toBeLessThan(s.rest.thresholds.residual);
    await sleepMs(300); // the worker's last chunk and its frame land
    const a = await stats();
    await sleepMs(1500);
    const b = await stats();
    expect(b.asleep).toBe(true);
    expect(b.stepsTotal).toBe(a.stepsTotal);
    expect(b.frames).toBe(a.frames);
    expect(b.stepsLastSecond).toBe(0);
    await t.page.evaluate(() => window.origami!.setFoldPercent(20));
    // Woken (counted, by the fold). Not "still awake when read": the worker may settle the few-node sheet again
    // before this read's round trip returns on a loaded machine (seen with three browser files in parallel).
    const woke = await stats();
    expect(woke.rest.wakes).toBeGreaterThan(b.rest.wakes);
    expect(woke.rest.lastWake).toBe('fold');
    await until((x) => x.stepsTotal > b.stepsTotal, 'steps after the fold change');
    await until((x) => x.asleep, 'asleep again');
    await t.page.evaluate(() => window.origami!.pause());
    expect(t.errors).toEqual([]);
  });

  test('a blow-up (non-finite or past the bound) is reset to rest and said in plain words', async () => {
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.setSolver('cpu-worker');
      await o.loadExample('miura-ori');
      await o.setParams({ dtFactor: 50 }); // 50× the stable explicit step: diverges within a few hundred steps
      await o.setFoldPercent(80);
      await o.resume();
      const t0 = performance.now();
      while (!(await o.stats()).lastError && performance.now() - t0 < 30_000) await new Promise((res) => setTimeout(res, 50));
      const s = await o.stats();
      await o.setParams({ dtFactor: 1 });
      await o.pause();
      return { s, p: await o.positions() };
    });
    expect(r.s.lastError).toMatch(/unstable \((non-finite positions|positions far outside the sheet)\)/);
    expect(r.s.paused).toBe(true);
    expect(allFinite(r.p)).toBe(true);
    await t.page.evaluate(() => window.origami!.setFoldPercent(0));
  });

  for (const mode of ['throws', 'cannot start'] as const) {
    test(`a worker that ${mode === 'throws' ? 'throws' : 'cannot start'}: a plain-words banner, and the app goes on with the main-thread CPU solver`, async () => {
      // The app's worker swapped in the page, without a hook in the app: 'throws' loads a script that throws on its
      // first command (the real path: an uncaught exception in the worker reaches Worker.onerror); 'cannot start'
      // makes the Worker constructor throw (as a CSP or a missing feature would).
      const page = await h.browser.newPage({ viewport: { width: 800, height: 600 } });
      try {
        await page.addInitScript((m) => {
          const Real = window.Worker;
          const src = "self.onmessage = () => { throw new Error('injected failure'); };";
          window.Worker = class extends Real {
            constructor(url: string | URL, opts?: WorkerOptions) {
              const ours = String(url).includes('cpuSolver.worker');
              if (ours && m === 'cannot start') throw new Error('injected: no workers here');
              super(ours ? URL.createObjectURL(new Blob([src], { type: 'text/javascript' })) : url, opts);
            }
          };
        }, mode);
        await page.goto(`${h.baseUrl}/index.html?solver=gpu`, { waitUntil: 'load' }); // starts on the GPU, then switches
        const r = await page.evaluate(async () => {
          const o = window.origami!;
          await o.ready();
          await o.pause();
          await o.loadExample('valley-fold');
          await o.setSolver('cpu-worker');
          let stepError = '';
          try {
            await o.step(10);
          } catch (e) {
            stepError = (e as Error).message;
          }
          const t0 = performance.now();
          while ((await o.stats()).solverChoice !== 'cpu' && performance.now() - t0 < 20_000) await new Promise((res) => setTimeout(res, 50));
          const a = (await o.stats()).stepsTotal;
          await o.step(10);
          const s = await o.stats();
          return { stepError, s, steps: s.stepsTotal - a, p: await o.positions() };
        });
        if (mode === 'throws') {
          expect(r.s.lastError).toMatch(/worker solver failed .*injected failure.*main-thread CPU solver/);
          expect(r.stepError).toMatch(/injected failure/); // the step that waited on it says why
        } else {
          expect(r.s.lastError).toMatch(/worker solver could not start .*no workers here.*main-thread CPU solver/);
          expect(r.stepError).toBe(''); // it never ran on the worker: the step went to the CPU solver
        }
        expect(r.s.solverChoice).toBe('cpu');
        expect(r.s.solver).toBe('cpu');
        expect(r.steps).toBe(10);
        expect(r.p.length).toBe(r.s.nodes);
        expect(allFinite(r.p)).toBe(true);
      } finally {
        await page.close();
      }
    });
  }

  test('the page stays responsive while the worker steps the 2,704-node box pleat', async () => {
    const run = (solver: 'cpu-worker' | 'cpu') =>
      t.page.evaluate(
        async ({ text, solver }) => {
          const o = window.origami!;
          await o.pause();
          await o.setSolver(solver);
          await o.load(text, 'fold');
          await o.setStepsPerFrame(100);
          await new Promise((res) => setTimeout(res, 200));
          const long: number[] = [];
          const obs = new PerformanceObserver((l) => {
            for (const e of l.getEntries()) long.push(e.duration);
          });
          obs.observe({ type: 'longtask' });
          const a = await o.stats();
          await o.setFoldPercent(a.foldPercent === 60 ? 61 : 60);
          await o.resume();
          // A 50 ms timer: how late it fires while the solver runs (printed; the assertion is on long tasks).
          let late = 0;
          let prev = performance.now();
          const t0 = prev;
          await new Promise<void>((res) => {
            const id = setInterval(() => {
              const now = performance.now();
              late = Math.max(late, now - prev - 50);
              prev = now;
              if (now - t0 > 3000) {
                clearInterval(id);
                res();
              }
            }, 50);
          });
          await o.pause();
          obs.disconnect();
          const b = await o.stats();
          return { long, late, steps: b.stepsTotal - a.stepsTotal, frames: b.frames - a.frames, nodes: b.nodes, solver: b.solver };
        },
        { text: BOX_PLEAT, solver },
      );
    const w = await run('cpu-worker');
    const c = await run('cpu');
    console.log(
      `[cpuWorker] box pleat 3 s, 100 steps/frame: worker ${JSON.stringify({ ...w, long: w.long.map(Math.round) })}; ` +
        `main-thread cpu ${JSON.stringify({ ...c, long: c.long.length, maxLong: Math.round(Math.max(0, ...c.long)) })}`,
    );
    expect(w.nodes).toBe(2704);
    expect(w.solver).toBe('cpu-worker');
    expect(w.steps).toBeGreaterThan(0);
    expect(w.frames).toBeGreaterThan(0);
    // Behaviour, not a benchmark: the main thread only draws and uploads, so long tasks (≥ 50 ms) fill a small share
    // of its 3 s, where the main-thread solver at 100 steps a frame fills most of it (printed above for contrast). A
    // share, not a single task's time: a loaded machine may stretch any one task.
    const busy = (long: number[]) => long.reduce((a, b) => a + b, 0) / 3000;
    expect(busy(w.long)).toBeLessThan(0.25);
    expect(busy(c.long)).toBeGreaterThan(busy(w.long));
    expect(t.errors).toEqual([]);
  });
});
