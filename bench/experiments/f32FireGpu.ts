// Before/after of GPU FIRE's precise state on stiff material (the lab page in Chromium, SwiftShader via the test
// harness; needs a fresh `npx vite build`): error vs steps against the Newton reference on an n×n Miura (γ 60°,
// 50 %, EA 1e5, kFold 0.1, kFacet 1e4) with the FIRE host's compensatedPositions false (float32 state and geometry)
// and true (compensated state, two-float stretch and hinge), for each axial dashpot ζ asked for.
// bench/experiments/f32Fire.ts is the float32 emulation of the same comparison in node. Then the cost per step of each
// (alternating timed runs of `timing` steps, median; 0 skips it).
//   npx tsx bench/experiments/f32FireGpu.ts [cells=10] [maxSteps=30000] [zetas=0,0.3] [variants=plain,precise] [timing=0] [reps=5]
import { startHarness } from '../../tests/browser/harness.ts';

const cells = Number(process.argv[2] ?? 10);
const maxSteps = Number(process.argv[3] ?? 30_000);
const zetas = (process.argv[4] ?? '0,0.3').split(',').map(Number);
const variants = (process.argv[5] ?? 'plain,precise').split(',');
const timing = Number(process.argv[6] ?? 0);
const reps = Number(process.argv[7] ?? 5);
const STIFF = { EA: 1e5, kFold: 0.1, kFacet: 1e4, kFace: 0.2, damping: 0.45, dtFactor: 1 };

const h = await startHarness();
try {
  const { page, errors } = await h.openPage('/bench.html');
  await page.waitForFunction(() => !!window.lab);
  console.log(`renderer: ${await page.evaluate(() => window.lab.renderer)}; ${cells}×${cells} stiff, ${maxSteps} steps`);
  for (const variant of variants) {
    for (const zeta of zetas) {
      const r = await page.evaluate(async ({ compensated, cells, maxSteps, zeta, params }) => {
        const lab = window.lab;
        lab.gpuFire.compensatedPositions = compensated;
        lab.loadMiura({ cellsX: cells, cellsY: cells });
        const out = await lab.convergence({
          solver: 'gpu-fire', params, foldPercent: 50, maxSteps, sampleEvery: 250, tols: [1e-2, 1e-3, 1e-4],
          axialDamping: zeta,
        });
        lab.gpuFire.compensatedPositions = true;
        return out;
      }, { compensated: variant === 'precise', cells, maxSteps, zeta, params: STIFF });
      const t = r.thresholds.map((x) => `${x.tol} at ${x.steps ?? 'never'}`).join(', ');
      console.log(`\n${variant}, axial ζ ${zeta}: ${t}; final ${r.final?.error.toExponential(3)} at ${r.final?.steps} ` +
        `(${r.final?.ms} ms, stopped: ${r.stopped}, restarts ${r.fireState?.restarts}, recoveries ${r.health?.recoveries})`);
      console.log(r.points.map((p) => `${p.steps}:${p.error.toExponential(2)}`).join(' '));
    }
  }
  if (timing > 0) {
    const cost = await page.evaluate(async ({ cells, timing, reps, params }) => {
      const lab = window.lab;
      const out: Record<string, number[]> = { plain: [], precise: [] };
      for (let rep = 0; rep < reps; rep++) {
        for (const compensated of [false, true]) {
          lab.gpuFire.compensatedPositions = compensated;
          lab.loadMiura({ cellsX: cells, cellsY: cells });
          await lab.run({ solver: 'gpu-fire', steps: 200, foldPercent: 50, params }); // warm-up: shader compile
          const r = await lab.run({ solver: 'gpu-fire', steps: timing, foldPercent: 50, params });
          out[compensated ? 'precise' : 'plain'].push((1e6 * r.seconds) / timing);
        }
      }
      lab.gpuFire.compensatedPositions = true;
      return out;
    }, { cells, timing, reps, params: STIFF });
    const median = (a: number[]) => [...a].sort((x, y) => x - y)[a.length >> 1];
    const fmt = (a: number[]) => `${median(a).toFixed(1)} [${a.map((c) => c.toFixed(1))}]`;
    console.log(`\ncost per step (µs, ${timing} steps × ${reps} alternating, median): plain ${fmt(cost.plain)}, precise ${fmt(cost.precise)}`);
  }
  if (errors.length) console.log('page errors:', errors);
} finally {
  await h.close();
}
