// Robustness of the GPU solver: stiff material with the default dt rule, no damping, fold percent jumping to
// ±100 % — never a NaN in the positions texture that is rendered; an unstable dt is caught on the GPU and recovered.
import { expect, test } from 'vitest';
import { useLabPage } from './labPage.ts';

const t = useLabPage();

/** Steps in chunks, reading the rendered position texture back after each: returns the count of non-finite reads. */
async function stress(params: Record<string, number>, percents: number[], chunks: number, perChunk: number) {
  return t.page.evaluate(async ({ params, percents, chunks, perChunk }) => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 4, cellsY: 4 });
    const gpu = lab.gpu;
    gpu.reset();
    gpu.setParams({ EA: 20, kFold: 0.7, kFacet: 0.7, kFace: 0.2, damping: 0.45, dtFactor: 1, ...params });
    let bad = 0, maxAbs = 0;
    for (let i = 0; i < chunks; i++) {
      gpu.setFoldPercent(percents[i % percents.length]);
      gpu.step(perChunk);
      const x = await gpu.readPositions();
      for (const v of x) {
        if (!Number.isFinite(v)) bad++;
        else maxAbs = Math.max(maxAbs, Math.abs(v));
      }
    }
    await gpu.settleHealth();
    return { bad, maxAbs, health: { ...gpu.health } };
  }, { params, percents, chunks, perChunk });
}

test('EA 1e6, ζ 0, fold ±100 % instantly: finite throughout', async () => {
  const r = await stress({ EA: 1e6, damping: 0 }, [100, -100], 12, 150);
  expect(r.bad).toBe(0);
  expect(r.maxAbs).toBeLessThan(10); // the sheet (size ~1 in the internal frame) stayed in place
});

test('an unstable step (dtFactor 40) is detected on the GPU, the last good state restored, dt reduced', async () => {
  const r = await stress({ dtFactor: 40, damping: 0 }, [100, -100], 12, 128);
  expect(r.bad).toBe(0); // the node pass never writes NaN/Inf into the rendered texture
  expect(r.health.recoveries).toBeGreaterThan(0);
  expect(r.health.dtScale).toBeLessThan(1);
  // The node pass holds any node that would leave the blow-up bound (1e3 × the sheet's extent ≤ 1).
  expect(r.maxAbs).toBeLessThanOrEqual(1e3);
});

test('a healthy run reports clean checks and no recoveries', async () => {
  const r = await stress({}, [50], 4, 128);
  expect(r.bad).toBe(0);
  expect(r.health.checks).toBeGreaterThan(0);
  expect(r.health.recoveries).toBe(0);
  expect(r.health.dtScale).toBe(1);
});

test('no page errors', () => {
  expect(t.errors).toEqual([]);
});
