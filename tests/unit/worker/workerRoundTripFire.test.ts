// The worker hosting FireSolver ('cpu-fire-worker'): the same script as the explicit one, told by its first message.
// The oracle is FireSolver stepped directly with the same commands: same code, same order, so equal to the bit —
// positions and the rest sample the worker computes from FIRE's velocities and forces.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, test } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { FireSolver } from '../../../app/model/fireSolver.ts';
import type { OrigamiModel } from '../../../app/model/types.ts';
import { cpuRestSample, isAtRest, restThresholds } from '../../../app/engine/sleep.ts';
import { APP_DEFAULT_PARAMS } from '../../../app/store.ts';
import { WorkerSolver } from '../../../app/worker/workerSolver.ts';
import { startFakeWorker, type FakeWorkerRig } from './fakeWorker.ts';

let model: OrigamiModel;
let rig: FakeWorkerRig;
let ws: WorkerSolver;

/** FireSolver's force array (protected): the worker's rest sample reads the same one. */
const forcesOf = (s: FireSolver) => (s as unknown as { f: Float64Array }).f;

beforeAll(async () => {
  rig = await startFakeWorker();
  const text = readFileSync(new URL('../../../patterns/library/miura-ori.fold', import.meta.url), 'utf8');
  model = compileModel(importPattern(text, { filename: 'miura-ori.fold' }).fold);
  ws = new WorkerSolver(rig.hooks, rig.fake as unknown as Worker, 'fire');
});

describe('worker round trip, FIRE', () => {
  test('hosts FireSolver: positions and rest sample equal FireSolver stepped directly, bit for bit', async () => {
    expect(ws.kind).toBe('fire');
    const ref = new FireSolver();
    ref.load(model);
    ref.setParams(APP_DEFAULT_PARAMS);
    ref.setFoldPercent(60);
    ref.step(150);
    // A mid-run change restarts FIRE (v = 0, dt and α reset): the worker must see it between the same steps.
    const pins = [{ node: 3, x: 0.1, y: 0.2, z: 0.3 }];
    ref.setPins(pins);
    ref.setFoldPercent(80);
    ref.step(100);
    ws.load(model);
    ws.setParams(APP_DEFAULT_PARAMS);
    ws.setFoldPercent(60);
    await ws.stepAndWait(150);
    ws.setPins(pins);
    ws.setFoldPercent(80);
    rig.frames.length = 0;
    await ws.stepAndWait(100);
    const p = await ws.readPositions();
    expect(Array.from(p)).toEqual(Array.from(ref.positions));
    // Not the explicit solver's answer to the same commands: the first message really chose FIRE.
    const explicit = new CpuSolver();
    explicit.load(model);
    explicit.setParams(APP_DEFAULT_PARAMS);
    explicit.setFoldPercent(60);
    explicit.step(150);
    explicit.setPins(pins);
    explicit.setFoldPercent(80);
    explicit.step(100);
    expect(Array.from(p)).not.toEqual(Array.from(explicit.positions));
    // The last frame's rest sample is FIRE's own: max ½m|v|² and max |F| over free nodes (node 3 is pinned).
    const last = rig.frames.filter((x) => x.f.steps > 0).at(-1)!.f;
    const fixed = new Uint8Array(model.nodeCount);
    fixed[3] = 1;
    const want = cpuRestSample(model.nodeMass, ref.velocities, forcesOf(ref), fixed);
    expect([last.kinetic, last.residual]).toEqual([want.kinetic, want.residual]);
    expect([p[9], p[10], p[11]]).toEqual([0.1, 0.2, 0.3]); // the pin holds exactly
  });

  test('at FIRE’s rest the worker’s sample is under the app’s sleep thresholds (float64: no float32 floor)', async () => {
    ws.setPins([]);
    ws.reset();
    ws.setFoldPercent(50);
    const th = restThresholds(model, APP_DEFAULT_PARAMS);
    const ref = new FireSolver();
    ref.load(model);
    ref.setParams(APP_DEFAULT_PARAMS);
    ref.setFoldPercent(50);
    // Well past FIRE's settle time on this 10×10 Miura (a few hundred steps; the explicit scheme takes thousands).
    ref.step(3000);
    rig.frames.length = 0;
    await ws.stepAndWait(3000);
    const last = rig.frames.filter((x) => x.f.steps > 0).at(-1)!.f;
    const want = cpuRestSample(model.nodeMass, ref.velocities, forcesOf(ref), null);
    expect([last.kinetic, last.residual]).toEqual([want.kinetic, want.residual]);
    expect(isAtRest(last, th)).toBe(true);
    // And early on it is not (the test can fail): the first chunk's sample is far above the force threshold.
    const first = rig.frames.find((x) => x.f.steps > 0)!.f;
    expect(isAtRest(first, th)).toBe(false);
  });
});
