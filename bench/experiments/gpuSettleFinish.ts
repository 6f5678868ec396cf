// The GPU settle with and without its float64 finish (docs/decisions/gpu-settle-finish.md), in ONE browser run: per
// pattern, the time from a fold change (0 → 50 %) to the app falling asleep, the steps, and the final shape's error
// against the Newton reference (solved here in node on the same model), on two pages: `?solver=gpu-settle` and
// `?solver=gpu-settle&finish=0`, alternated. Timed in the page (performance.now() around the change, 20 ms stats poll).
// Needs dist/ (npx vite build). Usage: npx tsx bench/experiments/gpuSettleFinish.ts [capSeconds=120]
// [patterns=crane,miura10] [params JSON over the app's defaults, e.g. '{"EA":1e5,"kFold":0.1,"kFacet":1e4}'] [rounds=2]
import { readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { startHarness } from '../../tests/browser/harness.ts';
import { importPattern } from '../../app/fold/import.ts';
import { compileModel } from '../../app/model/compile.ts';
import { solveStatic } from '../../app/model/staticSolver.ts';
import { alignedError, sheetDiagonal } from '../../app/model/metrics.ts';
import { APP_DEFAULT_PARAMS } from '../../app/store.ts';
import { miuraOri } from '../../patterns/generators/miura.ts';
import { BOX_PLEAT } from '../run.ts';

const capS = Number(process.argv[2] ?? 120);
const wanted = (process.argv[3] ?? 'crane,miura10').split(',');
const params = { ...APP_DEFAULT_PARAMS, ...(JSON.parse(process.argv[4] ?? '{}') as Partial<typeof APP_DEFAULT_PARAMS>) };
const rounds = Number(process.argv[5] ?? 2);
const load = () => loadavg().map((x) => x.toFixed(2)).join(' ');

const PATTERNS: Record<string, () => string> = {
  crane: () => readFileSync('patterns/library/crane.fold', 'utf8'),
  miura10: () => JSON.stringify(miuraOri({ cellsX: 10, cellsY: 10, a: 1, b: 1, gamma: Math.PI / 3 }).pattern),
  boxpleat: () => readFileSync(BOX_PLEAT, 'utf8'),
  miuraSvg: () => readFileSync('tests/fixtures/reference/origamisimulator/Tessellations/miura-ori.svg', 'utf8'),
};

const h = await startHarness();
console.log(`load average at start: ${load()}`);
try {
  const pages = {
    finish: await h.openPage('/index.html?solver=gpu-settle'),
    fire: await h.openPage('/index.html?solver=gpu-settle&finish=0'),
  };
  for (const p of Object.values(pages)) await p.page.evaluate(() => window.origami!.ready());
  for (const name of wanted) {
    const text = PATTERNS[name]();
    const format = (name === 'miuraSvg' ? 'svg' : 'fold') as 'svg' | 'fold';
    const model = compileModel(importPattern(text, { format, filename: `${name}.${format}` }).fold);
    const t0 = performance.now();
    const ref = solveStatic(model, params, 50);
    console.log(`${name}: ${model.nodeCount} nodes, params ${JSON.stringify(params)}; Newton reference ${ref.converged ? 'converged' : `NOT converged (${ref.residual.toExponential(1)})`} in ${((performance.now() - t0) / 1000).toFixed(1)} s`);
    const diag = sheetDiagonal(model.restPositions);
    for (let round = 1; round <= rounds; round++) {
      for (const [label, p] of Object.entries(pages)) {
        const r = await p.page.evaluate(async ({ text, capS, format, params }) => {
          const o = window.origami!;
          // Polls written out (no named helper: tsx would wrap it in a __name() the page does not have).
          await o.pause();
          await o.load(text, format);
          await o.setParams(params);
          await o.setFoldPercent(0);
          const tFlat = performance.now();
          await o.resume();
          for (let end = performance.now() + 30_000; !(await o.stats()).asleep && performance.now() < end; ) {
            await new Promise((res) => setTimeout(res, 20));
          }
          const a = await o.stats();
          const t0 = performance.now();
          const flatMs = t0 - tFlat, flat = a.gpuFinish ? { ...a.gpuFinish, timeline: a.gpuFinish.timeline.slice() } : null;
          await o.setFoldPercent(50);
          for (let end = t0 + capS * 1000; !(await o.stats()).asleep && performance.now() < end; ) {
            await new Promise((res) => setTimeout(res, 20));
          }
          const ms = performance.now() - t0;
          const b = await o.stats();
          await o.pause();
          const positions = await o.positions();
          return { ms, t0, tFlat, flatMs, flat, steps: b.stepsTotal - a.stepsTotal, asleep: b.asleep, finish: b.gpuFinish ?? null, positions, err: b.lastError };
        }, { text, capS, format, params });
        const { scale, center } = model;
        const x = new Float64Array(3 * r.positions.length);
        r.positions.forEach((q, i) => q.forEach((v, d) => (x[3 * i + d] = (v - center[d]) / scale)));
        const error = alignedError(x, ref.positions).max / diag;
        const f = r.finish;
        const fin = f
          ? `; finish ${f.method} ${f.iterations} it, solve ${f.solveMs.toFixed(0)} ms, read→written ${f.handOverMs.toFixed(0)} ms, start residual ${f.residualBefore.toExponential(1)}, move ${f.move.toExponential(2)}, ${f.blendFrames} frame(s), largest frame move ${f.maxFrameMove.toExponential(2)} (started ${f.started}, applied ${f.applied}, refused ${f.refused}, unheld ${f.unheld}${f.error ? `, ${f.error}` : ''})`
          : '';
        console.log(`${name} round ${round} ${label}: ${r.asleep ? 'asleep after' : 'NOT asleep (cap) after'} ${(r.ms / 1000).toFixed(2)} s, ${r.steps} steps, error ${error.toExponential(2)} of the diagonal${fin}${r.err ? `; error: ${r.err}` : ''}; load ${load()}`);
        // The finish's timeline (stage entered: ms after the fold change, host steps run; rest samples' max |F| over the threshold).
        const fl = r.flat;
        console.log(`  flat load (0 %) asleep after ${(r.flatMs / 1000).toFixed(2)} s${fl ? `; its finish: ${fl.stage}, ${fl.error ?? ''}; timeline ${fl.timeline.map((e) => `${e.stage} ${(e.at - r.tFlat).toFixed(0)}${Number.isNaN(e.residual) ? '' : ` (${e.residual.toExponential(1)}×)`}`).join(', ')}` : ''}`);
        if (f?.timeline.length) {
          console.log(`  timeline: ${f.timeline.map((e) => `${e.stage} ${(e.at - r.t0).toFixed(0)} ms/${e.steps}${Number.isNaN(e.residual) ? '' : ` (|F| ${e.residual.toFixed(2)}×)`}`).join(', ')}`);
        }
      }
    }
  }
  for (const [label, p] of Object.entries(pages)) if (p.errors.length) console.log(`${label} page errors: ${p.errors.join('; ')}`);
} finally {
  await h.close();
}
