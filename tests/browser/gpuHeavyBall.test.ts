// GPU heavy ball (app/gpgpu/methods/heavyBall.ts, float32 under WebGL2) against H's CPU heavy ball (float64,
// app/model/heavyBall.ts) step for step, and against the Newton reference (app/model/staticSolver.ts).
import { expect, test } from 'vitest';
import { useLabPage } from './labPage.ts';

const t = useLabPage();

/** float32 unit roundoff. */
const EPS32 = 2 ** -24;
const DEFAULT = { EA: 20, kFold: 0.7, kFacet: 0.7, kFace: 0.2, damping: 0.45, dtFactor: 1 };

/** Both heavy balls from flat, chunk by chunk: the largest node distance between them and how far the CPU moved. */
async function lockstep(o: { cells: number; percent: number; beta: number; betaGpu?: number; chunk: number; steps: number }) {
  return t.page.evaluate(async (o) => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: o.cells, cellsY: o.cells });
    const rest = lab.model!.restPositions;
    const out: { steps: number; diff: number; moved: number; extent: number; step: number }[] = [];
    // lab.run with reset: rest state, params, no pins, fold percent — the same start for both.
    const start = { params: { EA: 20, kFold: 0.7, kFacet: 0.7, kFace: 0.2 }, foldPercent: o.percent, beta: o.beta };
    const bg = o.betaGpu ?? o.beta;
    let xg = (await lab.run({ ...start, beta: bg, solver: 'gpu-heavy-ball', steps: 0 })).positions;
    let xc = (await lab.run({ ...start, solver: 'cpu-heavy-ball', steps: 0 })).positions;
    for (let steps = o.chunk; steps <= o.steps; steps += o.chunk) {
      const cont = { steps: o.chunk, reset: false, beta: o.beta };
      const prev = xc;
      xg = (await lab.run({ ...cont, beta: bg, solver: 'gpu-heavy-ball' })).positions;
      xc = (await lab.run({ ...cont, solver: 'cpu-heavy-ball' })).positions;
      let diff = 0, moved = 0, extent = 0, step = 0;
      for (let v = 0; v < xc.length / 3; v++) {
        let d2 = 0, m2 = 0, s2 = 0;
        for (let k = 0; k < 3; k++) {
          d2 += (xg[3 * v + k] - xc[3 * v + k]) ** 2;
          m2 += (xc[3 * v + k] - rest[3 * v + k]) ** 2;
          s2 += (xc[3 * v + k] - prev[3 * v + k]) ** 2;
          extent = Math.max(extent, Math.abs(xc[3 * v + k]));
        }
        diff = Math.max(diff, Math.sqrt(d2));
        moved = Math.max(moved, Math.sqrt(m2));
        step = Math.max(step, Math.sqrt(s2) / o.chunk);
      }
      out.push({ steps, diff, moved, extent, step });
    }
    return out;
  }, o);
}

/** The lockstep bound (see below) from a run's own scales. */
function bound(r: Awaited<ReturnType<typeof lockstep>>, beta: number) {
  const extent = Math.max(...r.map((p) => p.extent));
  // Mean per-step displacement of the busiest chunk: dt·|v| (chunk means underestimate the peak; ×4 margin).
  const stepMax = 4 * Math.max(...r.map((p) => p.step));
  return (steps: number) => 2 * steps * EPS32 * (extent + stepMax / (1 - beta));
}

test('GPU heavy ball follows the CPU heavy ball step for step (Miura 3×3, 50 %, β 0.99)', async () => {
  const beta = 0.99, N = 400;
  const r = await lockstep({ cells: 3, percent: 50, beta, chunk: 20, steps: N });
  expect(r.length).toBe(N / 20);
  const tolAt = bound(r, beta);
  for (const p of r) {
    // Per step float32 rounds x once (≤ ε·|x|; a position error is not amplified: the modes are stable) and
    // v and the force once each (≤ a few ε of dt·|v| in x per step), and the momentum sums a velocity error
    // over ~1/(1 − β) steps. No discrete decision can part the trajectories, so the bound holds throughout:
    // 2·n·ε·(extent + dt|v|/(1 − β)).
    // (Measured: ≤ 4.6e-7 model units against a bound of ~2e-4 at 400 steps; the 1/(1 − β) term is the loose one.)
    expect(p.diff, `after ${p.steps} steps`).toBeLessThan(tolAt(p.steps));
  }
  expect(r[r.length - 1].moved).toBeGreaterThan(100 * tolAt(N)); // the sheet really folded (~0.19 model units)
  expect(t.errors).toEqual([]);
});

test('the lockstep bound has power: β 0.985 on the GPU against 0.99 on the CPU breaks it', async () => {
  const N = 400;
  const r = await lockstep({ cells: 3, percent: 50, beta: 0.99, betaGpu: 0.985, chunk: 40, steps: N });
  expect(r[r.length - 1].diff).toBeGreaterThan(bound(r, 0.99)(N));
});

test('GPU heavy ball converges to the Newton reference on the default material, as fast as the CPU (Miura 4×4)', async () => {
  const r = await t.page.evaluate(async (params) => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 4, cellsY: 4 });
    const o = { params, foldPercent: 50, maxSteps: 6000, sampleEvery: 50, tols: [1e-2, 1e-3, 1e-4], beta: 0.99 };
    const g = await lab.convergence({ ...o, solver: 'gpu-heavy-ball' });
    const c = await lab.convergence({ ...o, solver: 'cpu-heavy-ball' });
    return { g: g.thresholds.map((t) => t.steps), c: c.thresholds.map((t) => t.steps), final: g.final?.error, label: g.label };
  }, DEFAULT);
  // CPU bench (docs/BENCHMARKS.md, miura4-default): β 0.99 reaches 1e-4 in 2,000 steps; float32's floor on this
  // 81-node sheet is far below 1e-4 (~1e-6: ε × a few panel lengths × condition), so the GPU must get there too.
  expect(r.final).toBeLessThanOrEqual(1e-4);
  expect(r.label).toContain('β 0.99');
  // Above the float32 floor the two iterations are the same map: thresholds within one sample (50 steps).
  for (let k = 0; k < 3; k++) {
    expect(r.g[k]).not.toBeNull();
    expect(Math.abs(r.g[k]! - r.c[k]!)).toBeLessThanOrEqual(50);
  }
  expect(t.errors).toEqual([]);
});
