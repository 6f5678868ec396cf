// Inactive patterns and solvers release GPU memory (issue #7): three's renderer.info.memory, through
// window.origami.stats().gpuMemory, counts every live texture (render-target attachments included) and geometry.
// Counts are integers, so the oracle is exact equality with the state after the first load — no tolerance.
import { describe, expect, test } from 'vitest';
import { EXAMPLES } from '../../patterns/index.ts';
import { useAppPage } from './appPage.ts';
import type { TestPage } from './harness.ts';

let t: TestPage;

type Memory = { textures: number; geometries: number };

/**
 * In the page: load `id` (or switch solver), run 100 steps (health checks at 64, rest checks every 32: their lazily
 * made targets exist from then on), and wait for two drawn frames so the scene has swapped its geometry.
 */
async function settle(action: { example?: string; solver?: string }): Promise<Memory> {
  return t.page.evaluate(async (a) => {
    const o = window.origami!;
    if (a.solver) await o.setSolver(a.solver as Parameters<typeof o.setSolver>[0]);
    if (a.example) await o.loadExample(a.example);
    await o.pause();
    await o.step(100);
    for (let k = 0; k < 2; k++) {
      const f0 = (await o.stats()).frames;
      await o.step(1); // wakes: one frame is asked for
      while ((await o.stats()).frames === f0) await new Promise((r) => setTimeout(r, 20));
    }
    return (await o.stats()).gpuMemory;
  }, action);
}

useAppPage((page) => {
  t = page;
});

describe('GPU memory', () => {
  test('ten other examples, then the first again: the same textures and geometries as after its first load', async () => {
    const ids = EXAMPLES.map((e) => e.id);
    expect(ids.length).toBeGreaterThan(10);
    const first = await settle({ example: ids[0] });
    // Something is counted at all (the solver's state targets, the paper's geometry): else the check is empty.
    expect(first.textures).toBeGreaterThan(5);
    expect(first.geometries).toBeGreaterThan(1);
    const seen: Record<string, Memory> = {};
    for (const id of ids.slice(1, 11)) seen[id] = await settle({ example: id });
    const again = await settle({ example: ids[0] });
    expect(again, JSON.stringify({ first, seen })).toEqual(first);
    expect(t.errors).toEqual([]);
  });

  test('GPU explicit → FIRE → heavy ball → CPU → GPU explicit: back to the same counts', async () => {
    const start = await settle({ solver: 'gpu', example: 'waterbomb-base' });
    const path: Record<string, Memory> = {};
    for (const s of ['gpu-fire', 'gpu-heavy-ball', 'cpu', 'gpu']) path[s] = await settle({ solver: s });
    expect(path.gpu, JSON.stringify({ start, path })).toEqual(start);
    // The CPU path draws from its own upload texture, the GPU solvers' targets all released.
    expect(path.cpu.textures).toBeLessThan(start.textures);
    expect(t.errors).toEqual([]);
  });
});
