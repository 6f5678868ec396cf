// Before/after of the compensated position update on the GPU explicit solver (the lab page in Chromium,
// SwiftShader via the test harness; needs a fresh `npx vite build`): error vs steps against the Newton reference
// on an n×n Miura (γ 60°, 50 %, default material) with GpuSolver.compensatedPositions false and true, then the
// cost per step of each (alternating timed runs of `timing` steps, median).
//   npx tsx bench/experiments/f32CreepGpu.ts [cells=10] [maxSteps=120000] [timing=4000] [reps=5]
import { startHarness } from '../../tests/browser/harness.ts';

const cells = Number(process.argv[2] ?? 10);
const maxSteps = Number(process.argv[3] ?? 120_000);
const timing = Number(process.argv[4] ?? 4000);
const reps = Number(process.argv[5] ?? 5);

const h = await startHarness();
try {
  const { page, errors } = await h.openPage('/bench.html');
  await page.waitForFunction(() => !!window.lab);
  console.log(`renderer: ${await page.evaluate(() => window.lab.renderer)}`);
  for (const compensated of [false, true]) {
    const r = await page.evaluate(async ({ compensated, cells, maxSteps }) => {
      const lab = window.lab;
      lab.gpu.compensatedPositions = compensated;
      lab.loadMiura({ cellsX: cells, cellsY: cells });
      return lab.convergence({
        solver: 'gpu', foldPercent: 50, maxSteps, sampleEvery: 1000, tols: [1e-2, 1e-3, 1e-4], stopAtLast: false,
      });
    }, { compensated, cells, maxSteps });
    console.log(`\ncompensated ${compensated}: ${r.thresholds.map((t) => `${t.tol} at ${t.steps ?? 'never'}`).join(', ')}; final ${r.final?.error.toExponential(3)} at ${r.final?.steps}`);
    console.log(r.points.map((p) => `${p.steps}:${p.error.toExponential(2)}`).join(' '));
  }
  const cost = await page.evaluate(async ({ cells, timing, reps }) => {
    const lab = window.lab;
    const out: Record<string, number[]> = { plain: [], compensated: [] };
    for (let rep = 0; rep < reps; rep++) {
      for (const compensated of [false, true]) {
        lab.gpu.compensatedPositions = compensated;
        lab.loadMiura({ cellsX: cells, cellsY: cells });
        await lab.run({ solver: 'gpu', steps: 200, foldPercent: 50 }); // warm-up: shader compile
        const r = await lab.run({ solver: 'gpu', steps: timing, foldPercent: 50 });
        out[compensated ? 'compensated' : 'plain'].push((1e6 * r.seconds) / timing);
      }
    }
    lab.gpu.compensatedPositions = true;
    return out;
  }, { cells, timing, reps });
  const median = (a: number[]) => [...a].sort((x, y) => x - y)[a.length >> 1];
  console.log(`\ncost per step (µs, ${timing} steps × ${reps} alternating, median): plain ${median(cost.plain).toFixed(1)} [${cost.plain.map((c) => c.toFixed(1))}], compensated ${median(cost.compensated).toFixed(1)} [${cost.compensated.map((c) => c.toFixed(1))}]`);
  if (errors.length) console.log('page errors:', errors);
} finally {
  await h.close();
}
