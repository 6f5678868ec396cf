// Before/after of GPU FIRE's precise state on stiff material (the lab page in Chromium, SwiftShader via the test
// harness; needs a fresh `npx vite build`): error vs steps against the Newton reference on an n×n Miura (γ 60°,
// 50 %, EA 1e5, kFold 0.1, kFacet 1e4) with GpuFireSolver.compensatedPositions false (float32 state and geometry)
// and true (compensated state, two-float stretch and hinge), for each axial dashpot ζ asked for.
// bench/f32Fire.ts is the float32 emulation of the same comparison in node.
//   npx tsx bench/f32FireGpu.ts [cells=10] [maxSteps=30000] [zetas=0,0.3] [variants=plain,precise]
import { startHarness } from '../tests/browser/harness.ts';

const cells = Number(process.argv[2] ?? 10);
const maxSteps = Number(process.argv[3] ?? 30_000);
const zetas = (process.argv[4] ?? '0,0.3').split(',').map(Number);
const variants = (process.argv[5] ?? 'plain,precise').split(',');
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
  if (errors.length) console.log('page errors:', errors);
} finally {
  await h.close();
}
