// The GPU explicit solver's slow creep near rest survives float32 (Kahan-compensated position update, see
// app/shaders/node.frag.glsl): on a 4×4 Miura the plain float32 update freezes at ~4e-4 panel lengths from the
// Newton reference (every |dt·v| below half an ulp of |x|: bench/experiments/f32Creep.ts reproduces it in node, 3.996e-4 from
// step ~13,000 on, 100 % of updates lost), while the compensated one keeps converging as float64 does.
import { expect, test } from 'vitest';
import { useLabPage } from './labPage.ts';

const t = useLabPage();

/** Error (panel lengths) of the GPU explicit solver vs the Newton reference after `steps`, from flat. */
async function errorAfter(compensated: boolean, steps: number) {
  return t.page.evaluate(async ({ compensated, steps }) => {
    const lab = window.lab;
    lab.gpu.compensatedPositions = compensated;
    lab.loadMiura({ cellsX: 4, cellsY: 4 });
    const r = await lab.convergence({
      solver: 'gpu', foldPercent: 50, maxSteps: steps, sampleEvery: steps / 4, tols: [0], stopAtLast: false,
    });
    lab.gpu.compensatedPositions = true;
    return { errors: r.points.map((p) => p.error), diverged: r.diverged };
  }, { compensated, steps });
}

test('4×4 Miura, 50 %: the compensated update gets within 1e-4 of the static reference, the plain one stalls', async () => {
  // 16,000 steps: float64 reaches ~1e-5 by then (bench/experiments/f32Creep.ts: 6.4e-6 at 15,500, the float32 emulation with
  // compensation the same), the plain float32 update sits at its 4.0e-4 floor from ~13,000 on. 1e-4 leaves the
  // GPU's own float32 force rounding (not emulated) a factor 10 over float64 and is still 4× under the floor.
  const fixed = await errorAfter(true, 16_000);
  const plain = await errorAfter(false, 16_000);
  console.log(`4×4 Miura error at 4k/8k/12k/16k steps: compensated ${fixed.errors.map((e) => e.toExponential(2))}, plain ${plain.errors.map((e) => e.toExponential(2))}`);
  expect(fixed.diverged).toBe(false);
  expect(fixed.errors[3]).toBeLessThan(1e-4);
  // The contrast that makes the case worth testing: without compensation the same run stays above 2e-4.
  expect(plain.errors[3]).toBeGreaterThan(2e-4);
  expect(t.errors).toEqual([]);
});
