// The engine's load path in node on the real main-thread CPU backend and the app's store (no WebGL, no Worker: imports
// run inline): a load the solver refuses keeps the previous model, shown and stepping; a bad file keeps it too; loads
// land in the order asked.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { cpuBackend } from '../../../app/engine/cpuBackend.ts';
import { createEngine, type Engine } from '../../../app/engine/engine.ts';
import type { Solver } from '../../../app/model/types.ts';
import { useOrigami } from '../../../app/store.ts';
import { ImportClient } from '../../../app/worker/importClient.ts';

const library = (f: string) => readFileSync(new URL(`../../../patterns/library/${f}`, import.meta.url), 'utf8');
const MIURA = library('miura-ori.fold');
const VALLEY = library('valley-fold.fold');

let sim: Engine;
beforeAll(() => {
  useOrigami.getState().setSolver('cpu');
  useOrigami.getState().setPaused(true);
  sim = createEngine({ backends: { cpu: cpuBackend }, settings: useOrigami, importer: new ImportClient(null) });
  sim.attach();
});

const solverOf = (s: Engine) => (s as unknown as { backend: { solver: Solver } }).backend.solver;

describe('engine load on the CPU backend', () => {
  it('a model the solver refuses leaves the previous one shown, loaded in the solver and stepping', async () => {
    const miura = sim.load(MIURA, { filename: 'miura-ori.fold' });
    const solver = solverOf(sim);
    const load = solver.load.bind(solver);
    // A backend that cannot take the valley fold (as a GPU whose textures are too small would refuse a large model).
    solver.load = (m) => {
      if (m.nodeCount !== miura.nodeCount) throw new Error('the solver refused it');
      load(m);
    };
    try {
      expect(() => sim.load(VALLEY, { filename: 'valley-fold.fold' })).toThrow(/valley-fold\.fold: the solver refused it/);
      await expect(sim.loadAsync(VALLEY, { filename: 'valley-fold.fold' })).rejects.toThrow(/the solver refused it/);
    } finally {
      solver.load = load;
    }
    expect(sim.currentModel).toBe(miura);
    expect(useOrigami.getState().current?.name).toBe('miura-ori.fold');
    expect(useOrigami.getState().lastError).toMatch(/the solver refused it/);
    // The solver holds the Miura again, from rest, and steps it.
    expect(Array.from((await sim.positions()).flat()).length).toBe(3 * miura.nodeCount);
    useOrigami.getState().setFoldPercent(60);
    await sim.step(50);
    const moved = await sim.positions();
    expect(moved.some((p) => Math.abs(p[2]) > 1e-6)).toBe(true);
  });

  it('a bad file keeps the previous model and names the file', async () => {
    const before = sim.currentModel;
    await expect(sim.loadAsync('{"file_spec": 1.1, "vertices_coords": [[0,0]], "edges_vertices": [[0, 9]]}', { filename: 'bad.fold' })).rejects.toThrow(/bad\.fold/);
    expect(sim.currentModel).toBe(before);
  });

  it('loads land in the order asked, the last one shown', async () => {
    const a = sim.loadAsync(VALLEY, { filename: 'first.fold' });
    const b = sim.loadAsync(MIURA, { filename: 'second.fold' });
    const names: string[] = [];
    await Promise.all([a.then(() => names.push('first')), b.then(() => names.push('second'))]);
    expect(names).toEqual(['first', 'second']);
    expect(useOrigami.getState().current?.name).toBe('second.fold');
    expect(useOrigami.getState().importing).toBeNull();
  });
});
