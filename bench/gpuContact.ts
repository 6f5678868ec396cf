// `npx vite build && npx tsx bench/gpuContact.ts [--quick]`: what self-contact costs on the GPU explicit solver
// (app/gpgpu/GpuContact.ts), in the solver lab page (bench.html) under this machine's WebGL2 (SwiftShader here).
// Two solvers on the same model, one with contact off and one on, each folded to 50 % first, then timed in
// interleaved rounds of app-sized frames (200 steps, then a 1×1 fence, so the list's asynchronous reads land as
// they do in the app). Writes bench/results/gpuContact.json; the table goes in docs/CONTACT.md by hand.
import { readFileSync, writeFileSync } from 'node:fs';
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
  warmFrames: number;
  frames: number;
}

const box = importPattern(readFileSync(`${REF}/Pleating/BoxPleatPyramid.fold`, 'utf8'), { filename: 'BoxPleatPyramid.fold' }).fold;
const cells = quick ? 20 : 50;
const cases: Case[] = [
  { name: 'BoxPleatPyramid.fold', pattern: box, warmFrames: quick ? 5 : 15, frames: quick ? 2 : 5 },
  { name: `Miura ${cells}×${cells}`, pattern: miuraOri({ cellsX: cells, cellsY: cells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern, warmFrames: quick ? 3 : 5, frames: quick ? 1 : 2 },
];

const h = await startHarness();
const { page } = await h.openPage('/bench.html');
await page.waitForFunction(() => !!window.lab);
const renderer = await page.evaluate(() => window.lab.glInfo());
const rows = [];
for (const c of cases) {
  const model = compileModel(c.pattern);
  const thickness = defaultThickness(model);
  const row = await page.evaluate(async ({ pattern, thickness, params, warmFrames, frames }) => {
    const lab = window.lab;
    lab.loadPattern(pattern);
    const model = lab.model!;
    // A second explicit GPU solver on the lab's renderer: one stays off, the other on, so neither is ever toggled.
    const Gpu = lab.gpu.constructor as new (r: unknown) => typeof lab.gpu;
    const on = new Gpu((lab.gpu as unknown as { renderer: unknown }).renderer);
    const off = lab.gpu;
    on.load(model);
    for (const s of [off, on]) {
      s.reset();
      s.setParams(params);
      s.setFoldPercent(50);
    }
    on.setContact({ thickness });
    // No named functions in here: tsx would wrap them in a helper the page does not have.
    for (let k = 0; k < 2 * warmFrames; k++) {
      const s = k % 2 === 0 ? off : on;
      s.step(200);
      await s.fence();
    }
    const rebuilds0 = on.contactRebuilds;
    let bestOff = Infinity, bestOn = Infinity;
    for (let r = 0; r < 3; r++) {
      for (const s of [off, on]) {
        const t0 = performance.now();
        for (let k = 0; k < frames; k++) {
          s.step(200);
          await s.fence();
        }
        const ms = (performance.now() - t0) / (200 * frames);
        if (s === on) bestOn = Math.min(bestOn, ms);
        else bestOff = Math.min(bestOff, ms);
      }
    }
    await on.settleHealth();
    const stats = { ...on.contactStats! };
    const rebuilds = on.contactRebuilds - rebuilds0;
    on.dispose();
    return { nodes: model.nodeCount, msOff: bestOff, msOn: bestOn, ratio: bestOn / bestOff, contacts: stats.contacts, listed: stats.candidates, minGap: stats.minGap, rebuilds };
  }, { pattern: c.pattern, thickness, params: { ...APP_DEFAULT_PARAMS }, warmFrames: c.warmFrames, frames: c.frames });
  const full = { pattern: c.name, thickness, ...row, loadAverage: loadavg()[0] };
  console.error(`gpu contact: ${c.name}: ${row.msOff.toFixed(3)} → ${row.msOn.toFixed(3)} ms/step (${row.ratio.toFixed(2)}×), ${row.listed} listed, ${row.contacts} in contact, ${row.rebuilds} rebuilds, load ${full.loadAverage.toFixed(1)}`);
  rows.push(full);
}
await h.close();
const out = { date: new Date().toISOString().slice(0, 10), cpu: cpus()[0]?.model, cores: cpus().length, renderer, quick, rows };
writeFileSync('bench/results/gpuContact.json', JSON.stringify(out, null, 2) + '\n');
for (const r of rows) {
  console.log(`| ${r.pattern} | ${r.nodes} | ${r.thickness.toFixed(4)} | ${r.msOff.toFixed(3)} | ${r.msOn.toFixed(3)} | ${r.ratio.toFixed(2)}× | ${r.contacts} | ${r.listed} | ${r.rebuilds} | ${r.loadAverage.toFixed(1)} |`);
}
