// The solver worker's script (app/worker/cpuSolver.worker.ts) and its main-thread side (WorkerSolver) wired together
// in node through a fake Worker (fakeWorker.ts: MessagePorts, the browser's transfer lists). The oracle for positions
// is CpuSolver itself, stepped directly: same code, same order, so equal to the bit.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, test } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import type { OrigamiModel } from '../../../app/model/types.ts';
import { WorkerSolver, type WorkerSolverHooks } from '../../../app/worker/workerSolver.ts';
import { startFakeWorker, type FakeWorkerRig } from './fakeWorker.ts';

let model: OrigamiModel;
let rig: FakeWorkerRig;
let fake: FakeWorkerRig['fake'];
let frames: FakeWorkerRig['frames'];
let failures: string[];
let hooks: WorkerSolverHooks;
let ws: WorkerSolver;
const nextFrame = () => rig.nextFrame();

beforeAll(async () => {
  rig = await startFakeWorker();
  ({ fake, frames, failures, hooks } = rig);
  const text = readFileSync(new URL('../../../patterns/library/miura-ori.fold', import.meta.url), 'utf8');
  model = compileModel(importPattern(text, { filename: 'miura-ori.fold' }).fold);
  ws = new WorkerSolver(hooks, fake as unknown as Worker);
});

const wait = (ms: number) => new Promise((r) => setTimeout(r, ms));

describe('worker round trip', () => {
  test('step(n) then readPositions equals CpuSolver stepped directly, bit for bit', async () => {
    const ref = new CpuSolver();
    ref.load(model);
    ref.setParams({ damping: 0.1 });
    ref.setFoldPercent(60);
    ref.step(250);
    ws.load(model);
    ws.setParams({ damping: 0.1 });
    ws.setFoldPercent(60);
    frames.length = 0;
    await ws.stepAndWait(250);
    const p = await ws.readPositions();
    expect(Array.from(p)).toEqual(Array.from(ref.positions));
    // Every step was reported in frames before 'done' arrived, with a finite rest sample.
    const stepped = frames.filter((x) => x.f.steps > 0);
    expect(stepped.reduce((s, x) => s + x.f.steps, 0)).toBe(250);
    expect(stepped.every((x) => x.current && x.f.explicit && Number.isFinite(x.f.kinetic) && x.f.kinetic > 0)).toBe(true);
    // The newest frame holds the same state.
    const f = ws.take();
    expect(f?.buf && Array.from(f.buf)).toEqual(Array.from(ref.positions));
    ws.recycle(f!);
  });

  test('plasticity reaches the hosted solver in order: a hand-mode pull and release equals CpuSolver, bit for bit', async () => {
    const plastic = { mode: 'hand', yieldDeg: 4 } as const;
    const pull = [{ node: 5, x: 0.3, y: -0.2, z: 0.6, stiffness: 2 }];
    const ref = new CpuSolver();
    ref.load(model);
    ref.setParams({ damping: 0.1 });
    ref.setPlasticity(plastic);
    ref.setPins(pull);
    ref.step(200);
    ref.setPins([]);
    ref.step(200);
    const elastic = new CpuSolver();
    elastic.load(model);
    elastic.setParams({ damping: 0.1 });
    elastic.setPins(pull);
    elastic.step(200);
    elastic.setPins([]);
    elastic.step(200);
    ws.load(model);
    ws.setParams({ damping: 0.1 }); // as the first test left it; fold percent 0
    ws.setFoldPercent(0);
    ws.setPlasticity(plastic);
    ws.setPins(pull);
    await ws.stepAndWait(200);
    ws.setPins([]);
    await ws.stepAndWait(200);
    expect(Array.from(await ws.readPositions())).toEqual(Array.from(ref.positions));
    // The plastic run differs from the elastic one (the message did something).
    expect(Array.from(ref.positions)).not.toEqual(Array.from(elastic.positions));
    expect(() => ws.setPlasticity({ mode: 'hand', yieldDeg: -1 })).toThrow(/yieldDeg/);
    ws.setPlasticity(null);
  });

  test('a fixed pin is applied before a read sent after it; reset restores rest with the pin', async () => {
    const target = { node: 3, x: 0.1, y: 0.2, z: 0.3 };
    ws.setPins([target]);
    const p = await ws.readPositions();
    expect([p[9], p[10], p[11]]).toEqual([0.1, 0.2, 0.3]);
    ws.reset();
    const q = await ws.readPositions();
    for (let i = 0; i < model.nodeCount; i++) {
      if (i === 3) continue;
      for (let d = 0; d < 3; d++) expect(q[3 * i + d]).toBe(model.restPositions[3 * i + d]);
    }
    expect(q[11]).toBe(0.3);
    ws.setPins([]);
  });

  test('frames of a load or reset no longer shown are not current and never become the newest', async () => {
    frames.length = 0;
    void ws.stepAndWait(50);
    ws.reset(); // the 50 steps' frames come back with the old gen
    await ws.readPositions();
    const stale = frames.filter((x) => x.f.steps > 0);
    expect(stale.length).toBeGreaterThan(0);
    expect(stale.every((x) => !x.current)).toBe(true);
    const f = ws.take();
    // The newest is the reset's own frame (0 steps) or nothing yet.
    if (f) {
      expect(f.steps).toBe(0);
      ws.recycle(f);
    }
  });

  test('free-running: chunks of at most the cap, tagged with the epoch; stopping stops the frames', async () => {
    frames.length = 0;
    ws.setRunning(true, 7, 42);
    await wait(300);
    ws.setRunning(false, 7, 42);
    await ws.readPositions(); // every chunk before the stop has been posted by now
    const n = frames.length;
    const free = frames.filter((x) => x.f.steps > 0);
    expect(free.length).toBeGreaterThan(2);
    expect(free.every((x) => !x.f.explicit && x.f.steps <= 7 && x.f.epoch === 42)).toBe(true);
    // Paced: at most 7 steps a 60 Hz period (+1 period of slack for the first chunk).
    const steps = free.reduce((s, x) => s + x.f.steps, 0);
    expect(steps).toBeLessThanOrEqual(7 * Math.ceil(300 / (1000 / 60) + 2));
    await wait(100);
    expect(frames.length).toBe(n);
    // Buffers went back and forth (the main side recycles): still one to post.
    const f = ws.take();
    if (f) ws.recycle(f);
  });

  test('a load ends the old model’s pending steps at once, in order, instead of waiting for them', async () => {
    frames.length = 0;
    const big = ws.stepAndWait(1_000_000); // minutes of steps on this model
    const queued = ws.stepAndWait(1_000_000);
    for (let i = 0; i < 3; i++) await nextFrame(); // it has started on them
    ws.load(model);
    await big;
    await queued;
    const p = await ws.readPositions();
    const taken = frames.reduce((s, x) => s + x.f.steps, 0);
    expect(taken).toBeGreaterThan(0); // it had started
    expect(taken).toBeLessThan(100_000); // not the 2,000,000 asked for: the load ended them
    expect(Array.from(p)).toEqual(Array.from(model.restPositions)); // the new load, from rest
  });

  test('a failure rejects what waits, says so once, and dispose settles steps', async () => {
    const w2 = new WorkerSolver(hooks, { ...fake, postMessage() {}, terminate() {} } as unknown as Worker);
    const step = w2.stepAndWait(10);
    const read = w2.readPositions();
    (w2 as unknown as { receive(m: unknown): void }).receive({ type: 'error', message: 'boom' });
    await expect(step).rejects.toThrow(/boom/);
    await expect(read).rejects.toThrow(/boom/);
    expect(failures).toEqual(['boom']);
    const w3 = new WorkerSolver(hooks, { ...fake, postMessage() {}, terminate() {} } as unknown as Worker);
    const s3 = w3.stepAndWait(10);
    const r3 = w3.readPositions();
    w3.dispose();
    await expect(s3).resolves.toBeUndefined();
    await expect(r3).rejects.toThrow(/replaced/);
  });
});
