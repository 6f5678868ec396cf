// The app as it runs (index.html, bench/appRate.ts measureApp) with each solver choice on the original Origami
// Simulator's two reference patterns (182-node Miura SVG, 2,704-node box pleat), in ONE browser run so the ratios
// compare: GPU explicit and CPU explicit on the main thread at N steps a frame, the CPU solver in its Web Worker at
// the same N as its cap per 60 Hz period, and the worker at its own default budget (1000 a period: time-slice bound).
// Then the solver alone: API step(n) while paused (no frames drawn), main-thread 'cpu' against 'cpu-worker'.
// Needs dist/ (npx vite build). Usage: npx tsx bench/experiments/appSolvers.ts [stepsPerFrame=100] [windows=2]
import { readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { startHarness } from '../../tests/browser/harness.ts';
import { DEFAULT_STEPS_PER_FRAME, type SolverChoice } from '../../app/store.ts';
import { appRow, measureApp } from '../appRate.ts';

const REF = 'tests/fixtures/reference/origamisimulator';
// The Miura settles (and the app sleeps) within ~2 s on the CPU solvers: short windows there, or none would count.
const FILES = [
  { file: 'Tessellations/miura-ori.svg', windowMs: 1000, warmMs: 300, steps: 3000 },
  { file: 'Pleating/BoxPleatPyramid.fold', windowMs: 2500, warmMs: 800, steps: 300 },
];
const perFrame = Number(process.argv[2] ?? 100);
const windows = Number(process.argv[3] ?? 2);
const runs: { solver: SolverChoice; steps: number }[] = [
  { solver: 'gpu', steps: perFrame },
  { solver: 'cpu', steps: perFrame },
  { solver: 'cpu-worker', steps: perFrame },
  { solver: 'cpu-worker', steps: DEFAULT_STEPS_PER_FRAME['cpu-worker'] },
];

const h = await startHarness();
console.log(`load average at start: ${loadavg().map((x) => x.toFixed(2)).join(' ')}`);
try {
  const { page: lab } = await h.openPage('/bench.html');
  for (const { file, windowMs, warmMs, steps } of FILES) {
    const text = readFileSync(`${REF}/${file}`, 'utf8');
    for (const r of runs) {
      const m = await measureApp(lab, text, file, { stepsPerFrame: r.steps, foldPercent: 50, windowMs, windows, warmMs, solver: r.solver });
      const name = `${r.solver} @${r.steps}`;
      try {
        const row = appRow({ solver: name, label: name, source: 'app', pattern: file, nodes: m.nodes }, m.windows, m.viewport);
        console.log(`${file} (${m.nodes} nodes) ${name}: ${row.stepsPerSecond} steps/s, ${row.framesPerSecond} frames/s; windows ${m.windows.map((w) => Math.round((1000 * w.steps) / w.ms)).join(', ')} steps/s${m.errors.length ? `; errors: ${m.errors.join('; ')}` : ''}`);
      } catch (e) {
        console.log(`${file} ${name}: ${(e as Error).message}`);
      }
    }
    const app = await h.openPage('/index.html');
    const paused = await app.page.evaluate(async ({ text, file, steps }) => {
      const o = window.origami!;
      await o.ready();
      await o.pause();
      await o.load(text, file.endsWith('.svg') ? 'svg' : 'fold');
      await o.setFoldPercent(50);
      const out: string[] = [];
      for (const solver of ['cpu', 'cpu-worker', 'cpu', 'cpu-worker'] as const) {
        await o.setSolver(solver);
        await o.step(steps); // warm: a new solver is a new worker, its JIT starts cold
        const t0 = performance.now();
        await o.step(steps);
        out.push(`${solver} ${Math.round((1000 * steps) / (performance.now() - t0))}`);
      }
      return out.join(', ');
    }, { text, file, steps });
    console.log(`${file} paused step(${steps}), steps/s: ${paused}`);
    await app.page.close();
  }
} finally {
  await h.close();
}
console.log(`load average at end: ${loadavg().map((x) => x.toFixed(2)).join(' ')}`);
