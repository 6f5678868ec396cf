// `npx vite build && BROWSER_EVALUATE_LIMIT_S=1200 npx tsx bench/gpuContact.ts [--quick] [--case box|miura]`:
// what self-contact costs on the GPU explicit solver (app/gpgpu/GpuContact.ts), in the solver lab page (bench.html)
// under this machine's WebGL2 (SwiftShader here). Three solvers on one model and one state: contact off; on with the
// session-9 list (skin t, culled, leash 0.45 skin, every uploaded pair drawn each step, built on the page's main
// thread: "before"); on with the defaults (the adaptive leash drawing a prefix of the list ordered by build distance,
// lists built in the worker: "after"). One solver is folded first (box pleat:
// to 50 % and 90 %; Miura: 50 %), with contact on, or off where that would take too long; the others start from its
// positions (setState). They are then timed in interleaved rounds of frames (a fence after each, so the list's
// asynchronous reads land as they do in the app), and the pair and gather passes alone are timed per contact
// solver, and the pair texels drawn per step in the timed rounds counted. Writes bench/results/gpuContact.json (with --case, the other cases' rows are kept); the tables go in
// bench/results/notes.md and docs/CONTACT.md by hand.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { importPattern } from '../app/fold/import.ts';
import { compileModel } from '../app/model/compile.ts';
import { defaultThickness } from '../app/model/contact.ts';
import type { CreasePattern } from '../app/fold/types.ts';
import { APP_DEFAULT_PARAMS } from '../app/store.ts';
import { miuraOri } from '../patterns/generators/miura.ts';
import { startHarness } from '../tests/browser/harness.ts';

const quick = process.argv.includes('--quick');
const REF = 'tests/fixtures/reference/origamisimulator';

interface Case {
  name: string;
  pattern: CreasePattern;
  /** Fold percent, reached with contact on (at the defaults) or off. */
  percent: number;
  warmContact: boolean;
  warmSteps: number;
  /** Steps per timed frame, and frames per round. */
  steps: number;
  frames: number;
}

const box = importPattern(readFileSync(`${REF}/Pleating/BoxPleatPyramid.fold`, 'utf8'), { filename: 'BoxPleatPyramid.fold' }).fold;
const cells = quick ? 20 : 50;
const cases: Case[] = [
  { name: 'BoxPleatPyramid.fold', pattern: box, percent: 50, warmContact: true, warmSteps: quick ? 1000 : 3000, steps: 200, frames: quick ? 1 : 2 },
  // Further folded, with pairs within the list's reach.
  { name: 'BoxPleatPyramid.fold at 90 %', pattern: box, percent: 90, warmContact: true, warmSteps: quick ? 1000 : 3000, steps: 200, frames: quick ? 1 : 2 },
  // Folding the 10,201-node Miura with contact on would take many minutes here: folded without, then timed.
  { name: `Miura ${cells}×${cells}`, pattern: miuraOri({ cellsX: cells, cellsY: cells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern, percent: 50, warmContact: false, warmSteps: 1000, steps: quick ? 100 : 20, frames: 1 },
];

const only = process.argv.includes('--case') ? process.argv[process.argv.indexOf('--case') + 1] : null;
const run = cases.filter((c) => !only || c.name.toLowerCase().startsWith(only));
if (run.length === 0) throw new Error(`--case ${String(only)}: no such case (box, miura)`);

/** One contact solver's figures (before: the session-9 list, every pair drawn; after: the defaults). */
interface Side {
  msOn: number;
  ratio: number;
  /** The pair and gather passes alone, ms per step. */
  msForces: number;
  contacts: number;
  minGap: number;
  listedAtBuild: number;
  uploaded: number;
  /** Pair-pass texels drawn per step in the timed rounds (mean), and the leash radius at the end, in skins. */
  drawnPerStep: number;
  leashSkins: number;
  rebuilds: number;
}
interface Row {
  pattern: string;
  date: string;
  thickness: number;
  percent: number;
  warmContact: boolean;
  timedSteps: number;
  nodes: number;
  msOff: number;
  before: Side;
  after: Side;
  loadAverage: number;
}

const h = await startHarness();
const { page } = await h.openPage('/bench.html');
await page.waitForFunction(() => !!window.lab);
const renderer = await page.evaluate(() => window.lab.glInfo());
const rows: Row[] = [];
for (const c of run) {
  const model = compileModel(c.pattern);
  const thickness = defaultThickness(model);
  const row = await page.evaluate(async ({ pattern, thickness, params, percent, warmContact, warmSteps, steps, frames }) => {
    const lab = window.lab;
    lab.loadPattern(pattern);
    const model = lab.model!;
    // Three fresh explicit GPU solvers on the lab's renderer (none wired to the page), none ever toggled while timed.
    const Gpu = lab.gpu.constructor as new (r: unknown) => typeof lab.gpu;
    const r = (lab.gpu as unknown as { renderer: unknown }).renderer;
    const off = new Gpu(r), before = new Gpu(r), after = new Gpu(r);
    for (const s of [off, before, after]) s.load(model);
    for (const s of [off, before, after]) {
      s.reset();
      s.setParams(params);
      s.setFoldPercent(percent);
    }
    const warm = warmContact ? after : off;
    if (warmContact) after.setContact({ thickness });
    for (let k = 0; k < warmSteps; k += 200) {
      warm.step(200);
      await warm.fence();
    }
    const x = await warm.readPositions();
    type Inner = {
      adaptive: boolean; inWorker: boolean; workerBuilds: number; listedAtBuild: number; pairCount: number; drawnTexels: number; forceRuns: number; leashRadius: number; skin: number;
      compute: (fn: () => void) => void; runForces: (p: unknown) => unknown;
    };
    after.setContact({ thickness });
    before.setContact({ thickness });
    (before as unknown as { contact: Inner }).contact.adaptive = false;
    (before as unknown as { contact: Inner }).contact.inWorker = false;
    for (const s of [off, before, after]) s.setState(x);
    // A frame each first: the lists of the rebuilds it asks for land before the timing.
    for (const s of [off, before, after]) {
      s.step(steps);
      await s.fence();
    }
    const rebuilds0 = [before.contactRebuilds, after.contactRebuilds];
    const inner = [before, after].map((s) => (s as unknown as { contact: Inner }).contact);
    const drawn0 = inner.map((c) => [c.drawnTexels, c.forceRuns]);
    const best = [Infinity, Infinity, Infinity];
    for (let round = 0; round < 3; round++) {
      for (const [i, s] of [off, before, after].entries()) {
        const t0 = performance.now();
        for (let k = 0; k < frames; k++) {
          s.step(steps);
          await s.fence();
        }
        best[i] = Math.min(best[i], (performance.now() - t0) / (steps * frames));
      }
    }
    const drawnPerStep = inner.map((c, i) => (c.drawnTexels - drawn0[i][0]) / Math.max(1, c.forceRuns - drawn0[i][1]));
    // The pair and gather passes alone, at the current positions: 20 of them, then a fence.
    const forcesMs = [0, 0];
    for (const [i, s] of [before, after].entries()) {
      const c = (s as unknown as { contact: Inner }).contact;
      const pos = (s as unknown as { loaded: { state: { read: { textures: unknown[] } } } }).loaded.state.read.textures[0];
      await s.fence();
      let ms = Infinity;
      for (let round = 0; round < 3; round++) {
        const t0 = performance.now();
        c.compute(() => {
          for (let k = 0; k < 20; k++) c.runForces(pos);
        });
        await s.fence();
        ms = Math.min(ms, (performance.now() - t0) / 20);
      }
      forcesMs[i] = ms;
    }
    const out = [before, after].map((s, i) => {
      const st = s.contactStats!, c = (s as unknown as { contact: Inner }).contact;
      return {
        msOn: best[i + 1], ratio: best[i + 1] / best[0], msForces: forcesMs[i], contacts: st.contacts, minGap: st.minGap,
        listedAtBuild: c.listedAtBuild, uploaded: c.pairCount, drawnPerStep: drawnPerStep[i], leashSkins: c.leashRadius / c.skin,
        rebuilds: s.contactRebuilds - rebuilds0[i],
      };
    });
    for (const s of [off, before, after]) s.dispose();
    return { nodes: model.nodeCount, msOff: best[0], before: out[0], after: out[1] };
  }, { pattern: c.pattern, thickness, params: { ...APP_DEFAULT_PARAMS }, percent: c.percent, warmContact: c.warmContact, warmSteps: c.warmSteps, steps: c.steps, frames: c.frames });
  const full: Row = { pattern: c.name, date: new Date().toISOString(), thickness, percent: c.percent, warmContact: c.warmContact, timedSteps: 3 * c.steps * c.frames, ...row, loadAverage: loadavg()[0] };
  for (const [k, v] of [['before', row.before], ['after', row.after]] as const) {
    console.error(`gpu contact ${k}: ${c.name}: ${row.msOff.toFixed(3)} → ${v.msOn.toFixed(3)} ms/step (${v.ratio.toFixed(2)}×), pair+gather ${v.msForces.toFixed(3)} ms, ${v.listedAtBuild} listed, ${v.uploaded} uploaded, ${v.drawnPerStep.toFixed(0)} texels drawn/step, leash ${v.leashSkins.toFixed(2)} skin, ${v.contacts} in contact, ${v.rebuilds} rebuilds, load ${full.loadAverage.toFixed(2)}`);
  }
  rows.push(full);
}
await h.close();
// With --case, the other cases' rows of the last run are kept (each row says its own date and load).
const RESULT = 'bench/results/gpuContact.json';
const kept = only && existsSync(RESULT) ? (JSON.parse(readFileSync(RESULT, 'utf8')) as { rows: { pattern: string }[] }).rows.filter((r) => !rows.some((n) => n.pattern === r.pattern)) : [];
const out = { cpu: cpus()[0]?.model, cores: cpus().length, renderer, quick, rows: [...kept, ...rows] };
writeFileSync(RESULT, JSON.stringify(out, null, 2) + '\n');
for (const r of rows) {
  for (const [k, v] of [['before', r.before], ['after', r.after]] as const) {
    console.log(`| ${r.pattern} | ${r.nodes} | ${k} | ${r.msOff.toFixed(3)} | ${v.msOn.toFixed(3)} | ${v.ratio.toFixed(2)}× | ${v.msForces.toFixed(3)} | ${v.contacts} | ${v.listedAtBuild} | ${v.uploaded} | ${v.drawnPerStep.toFixed(0)} | ${v.rebuilds} | ${r.loadAverage.toFixed(2)} |`);
  }
}
