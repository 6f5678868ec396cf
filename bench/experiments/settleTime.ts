// Time from a fold-% change (0 → 50 %) to the app falling asleep, per solver choice, on the original Origami
// Simulator's two reference patterns, in ONE browser run (app/worker/README.md "Settle time"). Timed in the page
// (performance.now() around the change and a 20 ms stats poll): wall seconds and the solver steps taken.
// Needs dist/ (npx vite build). Usage: npx tsx bench/experiments/settleTime.ts [capSeconds=120] [solvers=cpu-worker,cpu-fire-worker,gpu-fire]
import { readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { startHarness } from '../../tests/browser/harness.ts';

const REF = 'tests/fixtures/reference/origamisimulator';
const FILES = ['Tessellations/miura-ori.svg', 'Pleating/BoxPleatPyramid.fold'];
const capS = Number(process.argv[2] ?? 120);
const solvers = (process.argv[3] ?? 'cpu-worker,cpu-fire-worker,gpu-fire').split(',');
const load = () => loadavg().map((x) => x.toFixed(2)).join(' ');

const h = await startHarness();
console.log(`load average at start: ${load()}`);
try {
  const app = await h.openPage('/index.html');
  await app.page.evaluate(() => window.origami!.ready());
  for (const file of FILES) {
    const text = readFileSync(`${REF}/${file}`, 'utf8');
    for (const solver of solvers) {
      const r = await app.page.evaluate(async ({ text, file, solver, capS }) => {
        const o = window.origami!;
        // Polls written out (no named helper: tsx would wrap it in a __name() the page does not have).
        await o.pause();
        await o.setSolver(solver as Parameters<typeof o.setSolver>[0]);
        await o.load(text, file.endsWith('.svg') ? 'svg' : 'fold');
        await o.setFoldPercent(0);
        await o.resume();
        for (let end = performance.now() + 10_000; !(await o.stats()).asleep && performance.now() < end; ) {
          await new Promise((res) => setTimeout(res, 20)); // the flat sheet is at rest at once
        }
        const a = await o.stats();
        const t0 = performance.now();
        await o.setFoldPercent(50);
        for (let end = t0 + capS * 1000; !(await o.stats()).asleep && performance.now() < end; ) {
          await new Promise((res) => setTimeout(res, 20));
        }
        const ms = performance.now() - t0;
        const b = await o.stats();
        await o.pause();
        return { ms, steps: b.stepsTotal - a.stepsTotal, asleep: b.asleep, nodes: b.nodes, name: b.solver, rest: b.rest, err: b.lastError };
      }, { text, file, solver, capS });
      const what = r.asleep ? 'asleep after' : `NOT asleep (cap) after`;
      console.log(`${file} (${r.nodes} nodes) ${solver} [${r.name}]: ${what} ${(r.ms / 1000).toFixed(2)} s, ${r.steps} steps; last residual ${r.rest.last.residual.toExponential(2)} / threshold ${r.rest.thresholds.residual.toExponential(2)}${r.err ? `; error: ${r.err}` : ''}; load ${load()}`);
    }
  }
  if (app.errors.length) console.log(`page errors: ${app.errors.join('; ')}`);
} finally {
  await h.close();
}
