// `npx tsx bench/experiments/passShare.ts [--before DIR] [--original DIR] [--quick]`: issue #19's per-pass table.
// On the crane, the Miura-ori, the Huffman waterbomb and the box pleat (the original app's own files), in one
// browser and one run: SwiftShader ms of each pass of the GPU explicit step alone (crease, node) and of the whole
// step, main-thread µs per pass and per step, gl calls per step, and steps/s of the app as it runs (100 steps a
// frame, 1280×800); with --original (a work tree of amandaghassaei/OrigamiSimulator) the same for the original app
// (each of its five programs alone, its step, its page as it runs); with --before (a work tree of an older commit,
// e.g. `git worktree add /tmp/before HEAD~3`: this tree's page files are copied into it and node_modules linked) the
// same for that commit's app/, built beside this one and interleaved.
import { copyFileSync, existsSync, mkdtempSync, readFileSync, rmSync, symlinkSync } from 'node:fs';
import type { AddressInfo } from 'node:net';
import { loadavg, tmpdir } from 'node:os';
import { dirname, isAbsolute, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import react from '@vitejs/plugin-react';
import { chromium, type Browser, type Page } from 'playwright-core';
import { build, preview, type PreviewServer } from 'vite';
import { cspPlugin } from '../../app/api/csp.ts';
import { xrProfilesPlugin } from '../../app/xr/profilesPlugin.ts';
import { CHROMIUM_FLAGS, chromiumPath } from '../../tests/browser/harness.ts';
import { appRow, measureApp } from '../appRate.ts';
import { serveDir } from './serveDir.ts';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const REF = 'tests/fixtures/reference/origamisimulator/';
const PATTERNS = [
  { name: 'crane', file: 'Origami/traditionalCrane.svg' },
  { name: 'miura-ori', file: 'Tessellations/miura-ori.svg' },
  { name: 'huffmanWaterbomb', file: 'Tessellations/huffmanWaterbomb.svg' },
  { name: 'BoxPleatPyramid', file: 'Pleating/BoxPleatPyramid.fold' },
] as const;
const VIEWPORT = { width: 1280, height: 800 };
const load1 = () => loadavg()[0].toFixed(2);
/** The page that passShare drives, as this tree has it. */
const PAGE_FILES = ['bench/experiments/passCost.html', 'bench/experiments/passCostPage.ts'];

/**
 * Builds the app and the pass-cost page of the work tree `root` into a temporary folder and serves it. Another tree
 * (--before) gets this tree's page files copied in and this tree's node_modules linked, so that only app/ differs.
 */
async function buildTree(root: string): Promise<{ server: PreviewServer; url: string; outDir: string }> {
  if (root !== ROOT) {
    for (const f of PAGE_FILES) copyFileSync(join(ROOT, f), join(root, f));
    if (!existsSync(join(root, 'node_modules'))) symlinkSync(join(ROOT, 'node_modules'), join(root, 'node_modules'));
  }
  const outDir = mkdtempSync(join(tmpdir(), 'origami-passshare-'));
  await build({
    root, configFile: false, base: './', logLevel: 'warn', plugins: [react(), xrProfilesPlugin(), cspPlugin()],
    build: {
      outDir, emptyOutDir: true, chunkSizeWarningLimit: 8000,
      rollupOptions: { input: { index: join(root, 'index.html'), passCost: join(root, 'bench/experiments/passCost.html') } },
    },
  });
  const server = await preview({
    root, configFile: false, logLevel: 'error', build: { outDir },
    preview: { host: '127.0.0.1', port: 0, strictPort: true, open: false },
  });
  return { server, url: `http://127.0.0.1:${(server.httpServer.address() as AddressInfo).port}/`, outDir };
}

// The original app's page, driven through its own globals (js/globals.js, js/model.js, js/dynamic/GPUMath.js): its
// GPUMath.step wrapped so that one program alone can run (the others skipped), and its steps counted. Its
// model.step(n) ends in a synchronous readPixels, so wall time around it is the GPU's time; the same call with
// n = 0 (that readback alone) is subtracted. A string, so that no bundler rewrites it.
const ORIGINAL_SCRIPT = String.raw`window.__share = (function () {
  var g = globals, gm = g.gpuMath, real = Object.getPrototypeOf(gm).step, only = null, count = 0;
  gm.step = function (name) {
    if (name === 'positionCalc') count++;
    if (only !== null && name !== only && name !== 'packToBytes') return;
    return real.apply(this, arguments);
  };
  function wall(n) { var t0 = performance.now(); g.model.step(n); return performance.now() - t0; }
  return {
    nodes: function () { return g.model.getNodes().length; },
    prepare: function () { g.model.pause(); g.creasePercent = 0.5; g.shouldChangeCreasePercent = true; only = null; g.model.step(50); },
    timed: function (name, n) {
      only = name;
      var base = Math.min(wall(0), wall(0), wall(0));
      var t = wall(n);
      only = null;
      return Math.max(1e-6, (t - base) / n);
    },
    count: function () { return count; },
    resume: function () { only = null; g.model.resume(); },
  };
})(); true`;
const ORIGINAL_PROGRAMS = ['normalCalc', 'thetaCalc', 'updateCreaseGeo', 'velocityCalc', 'positionCalc'] as const;

interface Tree {
  label: string;
  url: string;
  page: Page;
}

async function openLab(browser: Browser, url: string, errors: string[]): Promise<Page> {
  const page = await browser.newPage({ viewport: VIEWPORT });
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(`${url}bench/experiments/passCost.html`);
  await page.waitForFunction(() => !!window.passCost, undefined, { timeout: 60_000 });
  return page;
}

const sleep = (ms: number) => new Promise((r) => setTimeout(r, ms));
/** Progress on stderr: a run takes minutes. */
const note = (what: string) => process.stderr.write(`${new Date().toISOString().slice(11, 19)} ${what} (load ${load1()})\n`);

function bad(name: string): never {
  throw new Error(`no pattern "${name}" (${PATTERNS.map((p) => p.name).join(', ')})`);
}

async function main(args: string[]): Promise<void> {
  const opt = (name: string) => {
    const i = args.indexOf(name);
    return i >= 0 ? resolve(args[i + 1]) : null;
  };
  const before = opt('--before');
  const original = opt('--original');
  const quick = args.includes('--quick');
  const repeats = quick ? 2 : 3;
  const windows = quick ? 2 : 3;
  const only = args.filter((a, i) => !a.startsWith('--') && !(i > 0 && args[i - 1].startsWith('--') && args[i - 1] !== '--quick'));
  const patterns = only.length ? only.map((n) => PATTERNS.find((p) => p.name === n) ?? bad(n)) : PATTERNS;
  for (const d of [before, original]) if (d && !isAbsolute(d)) throw new Error(`not a path: ${d}`);
  console.log(`load average ${load1()} at start; building ${before ? 'before and after' : 'this tree'}…`);
  const builds = [{ label: 'after', ...(await buildTree(ROOT)) }];
  if (before) builds.unshift({ label: 'before', ...(await buildTree(before)) });
  const orig = original ? await serveDir(original) : null;
  const browser = await chromium.launch({ executablePath: chromiumPath(), args: [...CHROMIUM_FLAGS] });
  const errors: string[] = [];
  try {
    const trees: Tree[] = [];
    for (const b of builds) trees.push({ label: b.label, url: b.url, page: await openLab(browser, b.url, errors) });
    console.log(`${await trees[0].page.evaluate(() => window.passCost.renderer)}; load average ${load1()}`);
    for (const pat of patterns) {
      const text = readFileSync(join(ROOT, REF, pat.file), 'utf8');
      let nodes = 0;
      for (const t of trees) nodes = await t.page.evaluate((l) => window.passCost.load(l), { text, filename: pat.file });
      const n = nodes > 1000 ? 100 : 500;
      const best: Record<string, Record<string, number>> = {};
      const keep = (who: string, k: string, v: number) => {
        const row = (best[who] ??= {});
        row[k] = Math.min(row[k] ?? Infinity, v);
      };
      let origPage: Page | null = null;
      if (orig) {
        origPage = await browser.newPage({ viewport: VIEWPORT });
        origPage.on('pageerror', (e) => errors.push(`original: ${e.message}`));
        await origPage.goto(`${orig.url}index.html?model=${pat.file}`);
        await origPage.waitForFunction(() => {
          const g = (globalThis as { globals?: { model?: { getNodes(): unknown[] } } }).globals;
          return !!g?.model && g.model.getNodes().length > 0;
        }, undefined, { timeout: 60_000 });
        await origPage.evaluate(ORIGINAL_SCRIPT);
        await origPage.evaluate('__share.prepare()');
        keep('original', 'nodes', await origPage.evaluate('__share.nodes()'));
        // Its render loop keeps drawing the scene while paused: hidden (behind a lab page), it gets no frames and
        // takes no CPU from the other timings. Its own timings need none.
        await trees[0].page.bringToFront();
      }
      note(`${pat.name}: timing passes`);
      for (let r = 0; r < repeats; r++) {
        for (const t of trees) {
          const p = t.page;
          await p.bringToFront(); // a hidden page's timers (the readback polls) are throttled
          const s = await p.evaluate((n) => window.passCost.stepsSync(n), n);
          keep(t.label, 'step', 1000 * s.msPerStep);
          for (const name of ['crease', 'node'] as const) {
            const x = await p.evaluate(({ name, n }) => window.passCost.passAlone(name, n), { name, n });
            keep(t.label, name, 1000 * x.msPerPass);
          }
        }
        if (origPage) {
          await origPage.bringToFront();
          for (const prog of [...ORIGINAL_PROGRAMS, null]) {
            const ms = (await origPage.evaluate(`__share.timed(${prog ? `'${prog}'` : 'null'}, ${n})`)) as number;
            keep('original', prog ?? 'step', 1000 * ms);
          }
        }
      }
      note(`${pat.name}: JS and gl calls`);
      // JS issuing bursts of 25 (the mean of `bursts`; each burst waits for the GPU first, so a large model's take long).
      const bursts = nodes > 1000 || quick ? 8 : 40;
      for (const t of trees) {
        const p = t.page;
        await p.bringToFront();
        keep(t.label, 'jsStep', 1000 * (await p.evaluate((b) => window.passCost.issueSteps('current', 25, b), bursts)));
        for (const name of ['crease', 'node'] as const) {
          keep(t.label, `js ${name}`, 1000 * (await p.evaluate(({ name, b }) => window.passCost.issuePasses(name, 25, b), { name, b: bursts })));
        }
        const calls = await p.evaluate(() => window.passCost.callsPerStep('current', 64));
        keep(t.label, 'gl', Object.values(calls).reduce((a, b) => a + b, 0));
        for (const name of ['crease', 'node'] as const) {
          const c = await p.evaluate((name) => window.passCost.callsPerPass(name, 64), name);
          keep(t.label, `gl ${name}`, Object.values(c).reduce((a, b) => a + b, 0));
        }
        keep(t.label, 'load', Number(load1()));
      }
      note(`${pat.name}: as run`);
      // As it runs: the app's page (index.html?solver=gpu, 100 steps a frame) and the original's, one after another.
      for (const t of trees) {
        const m = await measureApp(t.page, text, pat.file, { stepsPerFrame: 100, foldPercent: 50, windowMs: 2000, windows, warmMs: 1000, solver: 'gpu', appUrl: t.url });
        errors.push(...m.errors.map((e) => `${t.label} app: ${e}`));
        const row = appRow({ label: 'app', source: 'gpu', pattern: pat.name, nodes: m.nodes }, m.windows, m.viewport);
        keep(t.label, 'asRun', -row.stepsPerSecond); // kept as the best (largest) rate
        keep(t.label, 'fps', -(row.framesPerSecond ?? 0));
        keep(t.label, 'loadAsRun', Number(load1()));
      }
      if (origPage) {
        await origPage.bringToFront();
        await origPage.evaluate('__share.resume()');
        for (let w = 0; w < windows; w++) {
          await sleep(1000);
          const c0 = (await origPage.evaluate('__share.count()')) as number;
          const t0 = performance.now();
          await sleep(2000);
          const c1 = (await origPage.evaluate('__share.count()')) as number;
          keep('original', 'asRun', -((c1 - c0) * 1000) / (performance.now() - t0));
        }
        keep('original', 'loadAsRun', Number(load1()));
        await origPage.close();
        await trees[0].page.bringToFront();
      }
      print(pat.name, nodes, n, repeats, best, trees.map((t) => t.label), !!origPage);
      if (trees.length === 2) {
        // Bit-identity of the two builds' trajectories: the same steps from the same start, positions compared exactly.
        for (const method of ['explicit', 'fire'] as const) {
          const steps = (nodes > 1000 ? 500 : 2000) / (quick ? 2 : 1);
          const runs: number[][] = [];
          for (const t of trees) {
            await t.page.bringToFront();
            runs.push(await t.page.evaluate(({ method, steps }) => window.passCost.dump(method, steps), { method, steps }));
          }
          const [a, b] = runs;
          let differ = 0, worst = 0;
          for (let i = 0; i < a.length; i++) {
            if (!Object.is(a[i], b[i])) differ++;
            worst = Math.max(worst, Math.abs(a[i] - b[i]));
          }
          console.log(`${method}, ${steps} steps (a pull, a fixed pin): ${differ === 0 ? 'bit-identical' : `${differ} of ${a.length} coordinates differ, by at most ${worst.toExponential(2)}`}`);
        }
      }
    }
    if (errors.length) console.log(`page errors:\n  ${[...new Set(errors)].join('\n  ')}`);
  } finally {
    await browser.close();
    for (const b of builds) {
      await new Promise<void>((res) => b.server.httpServer.close(() => res()));
      rmSync(b.outDir, { recursive: true, force: true });
    }
    orig?.server.close();
    console.log(`load average ${load1()} at end`);
  }
}

function print(name: string, nodes: number, n: number, repeats: number, best: Record<string, Record<string, number>>, labels: string[], withOriginal: boolean): void {
  const f = (x: number | undefined, d = 0) => (x === undefined || !Number.isFinite(x) ? '—' : x.toFixed(d));
  console.log(`\n${name} (${nodes} nodes; ${n} passes or steps per timed run, best of ${repeats}; SwiftShader)`);
  console.log('| build | crease pass µs | node pass µs | step µs | JS µs crease / node / step | gl calls crease / node / step | as run steps/s (frames/s) | load |');
  console.log('|---|---|---|---|---|---|---|---|');
  for (const l of labels) {
    const b = best[l];
    console.log(`| ${l} | ${f(b.crease)} | ${f(b.node)} | ${f(b.step)} | ${f(b['js crease'], 1)} / ${f(b['js node'], 1)} / ${f(b.jsStep, 1)} | ` +
      `${f(b['gl crease'], 1)} / ${f(b['gl node'], 1)} / ${f(b.gl, 1)} | ${f(-b.asRun)} (${f(-b.fps, 1)}) | ${f(b.load, 2)}, ${f(b.loadAsRun, 2)} |`);
  }
  if (!withOriginal) return;
  const o = best.original;
  console.log(`| original (${f(o.nodes)} nodes) | thetaCalc ${f(o.thetaCalc)} + updateCreaseGeo ${f(o.updateCreaseGeo)} + normalCalc ${f(o.normalCalc)} | ` +
    `velocityCalc ${f(o.velocityCalc)} + positionCalc ${f(o.positionCalc)} | ${f(o.step)} | — | — | ${f(-o.asRun)} | —, ${f(o.loadAsRun, 2)} |`);
  for (const l of labels) console.log(`${l}: as run ${(best[l].asRun / o.asRun).toFixed(2)}× the original; step ${(o.step / best[l].step).toFixed(2)}× its rate`);
}

main(process.argv.slice(2)).catch((e) => {
  console.error(e);
  process.exitCode = 1;
});
