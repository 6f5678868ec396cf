// The GPU settle's float64 finish (app/gpgpu/methods/settle.ts, finishHandOver.ts, app/worker/finish.worker.ts) in the
// app: after a fold change and rest the GPU state is the float64 Newton reference (solved here in node on the same
// model, params and fold), which the same settle without the finish (`?finish=0`, FIRE in float32 alone) misses; the
// hand-over moves no node more than SETTLE_MOVE_CAP of the diagonal a frame; an input while the solve is out drops
// its result; and the finish reads positions back exactly once per rest, never asleep, never while the input moves.
//
// Tolerance TOL = 2e-7 of the diagonal: the result reaches the GPU as float32 coordinates, each rounded by ≤ 2⁻²⁴ of
// itself (≤ 6e-8 of the diagonal at the sheet's far corner; measured 1.2–1.7e-8 here), and the Newton solves (finish
// and reference) stop at a relative residual ≤ 1e-9, ~3e-9 of the sheet in position (tests/unit/model/lbfgs.test.ts):
// ≥ 3× margin. FIRE alone (float32, the same settle with `?finish=0`) rests 7e-7 away on the crane at 50 % (one run,
// SwiftShader, load 12), asserted above TOL, so a finish that did nothing fails. On the original's Miura FIRE in
// float32 already rests at ~5e-8, float32's own level: there the test checks the finish only.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { importPattern } from '../../app/fold/import.ts';
import { compileModel } from '../../app/model/compile.ts';
import { solveStatic } from '../../app/model/staticSolver.ts';
import { alignedError, sheetDiagonal } from '../../app/model/metrics.ts';
import type { OrigamiModel } from '../../app/model/types.ts';
import { APP_DEFAULT_PARAMS } from '../../app/store.ts';
import { SETTLE_MOVE_CAP } from '../../app/model/settlePolicy.ts';
import { layoutFor } from '../../app/gpgpu/textureLayout.ts';
import { useAppPage } from './appPage.ts';
import { appStats, untilStats } from './appStats.ts';
import type { Harness, TestPage } from './harness.ts';
import { ORIGAMI_SIMULATOR_DIR } from '../fixtures/reference.ts';

const MIURA_SVG = readFileSync(resolve(ORIGAMI_SIMULATOR_DIR, 'Tessellations/miura-ori.svg'), 'utf8');
const CRANE_FOLD = readFileSync(resolve(import.meta.dirname, '../../patterns/library/crane.fold'), 'utf8');
const TOL = 2e-7;

let t: TestPage;
let harness: Harness;
useAppPage((page, h) => { t = page; harness = h; }, { path: '/index.html?solver=gpu-settle' });

const PATTERNS = {
  miura: { text: MIURA_SVG, format: 'svg' as const },
  crane: { text: CRANE_FOLD, format: 'fold' as const },
};
type PatternName = keyof typeof PATTERNS;
/** The model the app compiles from the same text (app/api load). */
const models = Object.fromEntries(Object.entries(PATTERNS).map(([k, p]) => [
  k, compileModel(importPattern(p.text, { format: p.format, filename: `pattern.${p.format}` }).fold),
])) as Record<PatternName, OrigamiModel>;
const model = models.miura;
const refs = new Map<string, Float64Array>();
function reference(percent: number, name: PatternName = 'miura'): Float64Array {
  const key = `${name} ${percent}`;
  let r = refs.get(key);
  if (!r) {
    const s = solveStatic(models[name], { ...APP_DEFAULT_PARAMS }, percent);
    expect(s.converged).toBe(true);
    refs.set(key, (r = s.positions));
  }
  return r;
}

/** The app's positions (pattern frame) back in the internal frame of `m`. */
function internal(p: number[][], m: OrigamiModel): Float64Array {
  const { scale, center } = m;
  const out = new Float64Array(3 * p.length);
  p.forEach((q, i) => q.forEach((v, d) => (out[3 * i + d] = (v - center[d]) / scale)));
  return out;
}
async function errorAgainst(page: TestPage['page'], percent: number, name: PatternName = 'miura'): Promise<number> {
  const m = models[name];
  const x = internal(await page.evaluate(() => window.origami!.positions()), m);
  return alignedError(x, reference(percent, name)).max / sheetDiagonal(m.restPositions);
}

async function loadPattern(page: TestPage['page'], fold: number, run: boolean, name: PatternName = 'miura'): Promise<void> {
  await page.evaluate(async ({ text, format, fold, run }) => {
    const o = window.origami!;
    await o.pause();
    await o.load(text, format);
    await o.setFoldPercent(fold);
    if (run) await o.resume();
  }, { ...PATTERNS[name], fold, run });
}
const loadMiura = (page: TestPage['page'], fold: number, run: boolean) => loadPattern(page, fold, run, 'miura');

describe('GPU settle: the float64 finish', () => {
  test('after each fold change and rest the GPU shape is the Newton reference; FIRE alone misses it', { timeout: 240_000 }, async () => {
    await loadMiura(t.page, 50, true);
    const a = await untilStats(t.page, (s) => s.asleep && (s.gpuFinish?.applied ?? 0) >= 1, 'rest at 50 % with a finish applied', 150_000);
    expect(a.solver).toBe('gpu-settle');
    expect(a.settle).toBe('polish');
    expect(a.lastError).toBeNull();
    expect(a.gpuFinish!.method).toBe('newton');
    const e50 = await errorAgainst(t.page, 50);
    expect(alignedError(model.restPositions, reference(50)).max / sheetDiagonal(model.restPositions)).toBeGreaterThan(0.05); // far from flat
    expect(e50).toBeLessThan(TOL);

    await t.page.evaluate(() => window.origami!.setFoldPercent(60));
    const b = await untilStats(t.page, (s) => s.asleep && s.gpuFinish!.applied > a.gpuFinish!.applied, 'rest at 60 % with a finish applied', 150_000);
    expect(b.foldPercent).toBe(60);
    const e60 = await errorAgainst(t.page, 60);
    expect(e60).toBeLessThan(TOL);

    // The crane at 50 %: with the finish, and the same settle without it (float32 FIRE's own rest error).
    await loadPattern(t.page, 50, true, 'crane');
    const c = await untilStats(t.page, (s) => s.asleep && s.gpuFinish!.applied > b.gpuFinish!.applied, 'crane at rest at 50 % with a finish applied', 150_000);
    expect(c.lastError).toBeNull();
    const eCrane = await errorAgainst(t.page, 50, 'crane');
    expect(eCrane).toBeLessThan(TOL);
    const fire = await harness.openPage('/index.html?solver=gpu-settle&finish=0');
    await fire.page.evaluate(() => window.origami!.ready());
    const fireAlone: Record<string, number> = {};
    for (const name of ['miura', 'crane'] as const) {
      await loadPattern(fire.page, 50, true, name);
      const f = await untilStats(fire.page, (s) => s.asleep && s.settle === 'polish', `FIRE alone: ${name} at rest at 50 %`, 150_000);
      expect(f.gpuFinish).toBeUndefined();
      fireAlone[name] = await errorAgainst(fire.page, 50, name);
    }
    console.log(`finish: Miura error ${e50.toExponential(2)} (50 %), ${e60.toExponential(2)} (60 %), crane ${eCrane.toExponential(2)}; FIRE alone: Miura ${fireAlone.miura.toExponential(2)}, crane ${fireAlone.crane.toExponential(2)}; Miura solve ${a.gpuFinish!.solveMs.toFixed(0)} ms, read to written ${a.gpuFinish!.handOverMs.toFixed(0)} ms`);
    expect(fireAlone.crane).toBeGreaterThan(TOL);
    expect(fire.errors).toEqual([]);
    await fire.page.close();
    expect(t.errors).toEqual([]);
  });

  test('the hand-over moves no node more than SETTLE_MOVE_CAP of the diagonal in a frame', { timeout: 180_000 }, async () => {
    // Paused: one o.step(200) is one solver frame, and every frame's positions are read (they are what is drawn).
    await loadMiura(t.page, 0, false);
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.reset();
      let prev = await o.positions();
      const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
      for (const q of prev) for (let d = 0; d < 3; d++) { lo[d] = Math.min(lo[d], q[d]); hi[d] = Math.max(hi[d], q[d]); }
      const diag = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
      const moves: number[] = [], stages: string[] = [], settle: (string | null)[] = [];
      const applied0 = (await o.stats()).gpuFinish!.applied;
      let applied = 0;
      for (let f = 0; f < 600; f++) {
        if (f < 30) await o.setFoldPercent((50 * (f + 1)) / 30);
        await o.step(200);
        const p = await o.positions();
        let m = 0;
        for (let i = 0; i < p.length; i++) m = Math.max(m, Math.hypot(p[i][0] - prev[i][0], p[i][1] - prev[i][1], p[i][2] - prev[i][2]));
        prev = p;
        const s = await o.stats();
        moves.push(m / diag);
        stages.push(s.gpuFinish!.stage);
        settle.push(s.settle);
        applied = s.gpuFinish!.applied - applied0;
        if (applied >= 1 && s.gpuFinish!.stage === 'holding' && stages.length > 3 && stages.slice(-3).every((x) => x === 'holding')) break;
        // A read or solve in flight lands between frames: give it the time a free-running page would.
        if (s.gpuFinish!.stage === 'reading' || s.gpuFinish!.stage === 'solving') await new Promise((res) => setTimeout(res, 20));
      }
      const report = (await o.stats()).gpuFinish!;
      return { moves, stages, settle, report, applied, lastError: (await o.stats()).lastError };
    });
    expect(r.lastError).toBeNull();
    expect(r.applied, JSON.stringify(r.stages)).toBe(1);
    const firstPolish = r.settle.indexOf('polish');
    expect(firstPolish).toBeGreaterThanOrEqual(30);
    // The frames that wrote the result back: each 'blending' frame and the one that ended it (stage then 'holding').
    const writes = r.stages.map((s, i) => (s === 'blending' || (s === 'holding' && r.stages[i - 1] !== 'holding') ? i : -1)).filter((i) => i >= 0);
    expect(writes.length).toBeGreaterThanOrEqual(1);
    const handOver = Math.max(...writes.map((i) => r.moves[i]));
    // A frame that began with the read or the solve out, or holding, moves nothing at all (the state is kept as shown;
    // a stage is recorded after its frame, so the frame began in the previous frame's stage or a later one).
    const out = (s: string) => s === 'reading' || s === 'solving';
    r.stages.forEach((s, i) => {
      if (i > 0 && out(r.stages[i - 1]) && out(s)) expect(r.moves[i]).toBe(0);
      if (i > 0 && r.stages[i - 1] === 'holding' && s === 'holding') expect(r.moves[i]).toBe(0);
    });
    console.log(`hand-over: largest frame move ${handOver.toExponential(2)} of the diagonal over ${writes.length} frame(s); result moved ${r.report.move.toExponential(2)} from the read state`);
    // Same slack as settle.test.ts: the drawn texture holds float32 coordinates (≤ 1e-7 of the diagonal off).
    expect(handOver).toBeLessThanOrEqual(SETTLE_MOVE_CAP * (1 + 1e-3));
    expect(Math.max(...r.moves.slice(firstPolish))).toBeLessThanOrEqual(SETTLE_MOVE_CAP * (1 + 1e-3));
    expect(r.report.move).toBeGreaterThan(0);
    expect(t.errors).toEqual([]);
  });

  test('an input while the solve is out drops its result: nothing is written back', { timeout: 180_000 }, async () => {
    await loadMiura(t.page, 50, false);
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      const before = (await o.stats()).gpuFinish!;
      let stage = before.stage;
      for (let f = 0; f < 600 && stage !== 'solving' && stage !== 'blending'; f++) {
        await o.step(200);
        await new Promise((res) => setTimeout(res, 5)); // the async reads land on tasks, not microtasks
        stage = (await o.stats()).gpuFinish!.stage;
      }
      const caught = stage;
      await o.setFoldPercent(55);
      await o.step(1);
      const after = (await o.stats());
      return { before, caught, stageAfter: after.gpuFinish!.stage, settleAfter: after.settle };
    });
    expect(['solving', 'blending']).toContain(r.caught);
    expect(r.stageAfter).toBe('off');
    expect(r.settleAfter).toBe('explicit');
    // The worker's answer lands and is dropped (or was pending and dropped by the input itself).
    const s = await untilStats(t.page, (x) => x.gpuFinish!.dropped > r.before.dropped, 'the stale result dropped', 60_000);
    expect(s.gpuFinish!.applied).toBe(r.before.applied);
    expect(s.gpuFinish!.stage).toBe('off');
    expect(s.settle).toBe('explicit');
    // and the next rest at 55 % finishes from the new input.
    await t.page.evaluate(() => window.origami!.resume());
    const rest = await untilStats(t.page, (x) => x.asleep && x.gpuFinish!.applied === r.before.applied + 1, 'rest at 55 %', 150_000);
    expect(rest.foldPercent).toBe(55);
    expect(await errorAgainst(t.page, 55)).toBeLessThan(TOL);
    expect(t.errors).toEqual([]);
  });

  test('readback: one finish read of the positions and crease angles per rest, none asleep, none while the input moves', { timeout: 240_000 }, async () => {
    await loadMiura(t.page, 50, true);
    // One finish reads the position texture and the crease texture (the unwrapped angles), each whole.
    const texelsOf = (count: number) => { const l = layoutFor(count); return l.width * l.height; };
    const texels = texelsOf(model.nodeCount) + texelsOf(model.creaseCount);
    expect(model.creaseCount).toBeGreaterThan(0);
    await untilStats(t.page, (s) => s.asleep && s.gpuFinish!.stage === 'holding', 'rest at 50 %', 150_000);
    // Past the reads a rest itself asks for (undo's record of the fold, the camera's framing after a load).
    await new Promise((res) => setTimeout(res, 1000));
    const a = await appStats(t.page);
    await new Promise((res) => setTimeout(res, 1500));
    const asleep = await appStats(t.page);
    expect(a.asleep && asleep.asleep).toBe(true);
    expect(asleep.gpuReadback!.byPurpose.finish).toBe(a.gpuReadback!.byPurpose.finish); // no finish read asleep
    expect(asleep.gpuFinish!.started).toBe(a.gpuFinish!.started);

    // The input moves: a new fold percent every animation frame for 2 s (never 6 quiet frames: no polish).
    await t.page.evaluate(async () => {
      const o = window.origami!;
      const t0 = performance.now();
      let k = 0;
      await new Promise<void>((done) => {
        const tick = () => {
          void o.setFoldPercent(40 + (k++ % 11));
          if (performance.now() - t0 < 2000) requestAnimationFrame(tick);
          else done();
        };
        requestAnimationFrame(tick);
      });
    });
    const moving = await appStats(t.page);
    expect(moving.asleep).toBe(false);
    expect(moving.gpuReadback!.byPurpose.finish).toBe(a.gpuReadback!.byPurpose.finish);
    expect(moving.gpuFinish!.started).toBe(a.gpuFinish!.started);

    // Still again: one rest, one finish, one read of the whole position and crease textures.
    const b = await untilStats(t.page, (s) => s.asleep && s.gpuFinish!.stage === 'holding', 'rest after the moves', 150_000);
    expect(b.gpuFinish!.started).toBe(a.gpuFinish!.started + 1);
    expect(b.gpuFinish!.applied).toBe(a.gpuFinish!.applied + 1);
    expect(b.gpuReadback!.byPurpose.finish - a.gpuReadback!.byPurpose.finish).toBe(texels);
    expect(t.errors).toEqual([]);
  });
});
