// The settle solvers (app/model/settlePolicy.ts) in the app, on every backend: fold 50 % and wait — the solver
// switched to the polish, reached rest (the app sleeps), and the shape is within 1e-3 of the sheet's diagonal of the
// static Newton reference (app/model/staticSolver.ts, in node on the same pattern and params); moving the fold
// again switches back to explicit, and it polishes to rest once more; so does a pull (mouse drag, XR grab).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { importPattern } from '../../app/fold/import.ts';
import { compileModel } from '../../app/model/compile.ts';
import { solveStatic } from '../../app/model/staticSolver.ts';
import { alignedError, sheetDiagonal } from '../../app/model/metrics.ts';
import type { OrigamiModel } from '../../app/model/types.ts';
import { APP_DEFAULT_PARAMS } from '../../app/store.ts';
import { useAppPage } from './appPage.ts';
import { untilStats } from './appStats.ts';
import type { TestPage } from './harness.ts';
import { ORIGAMI_SIMULATOR_DIR } from '../fixtures/reference.ts';
import { SETTLE_MOVE_CAP } from '../../app/model/settlePolicy.ts';

const MIURA_SVG = readFileSync(resolve(ORIGAMI_SIMULATOR_DIR, 'Tessellations/miura-ori.svg'), 'utf8');

let t: TestPage;
useAppPage((page) => (t = page), { path: '/index.html?solver=gpu-settle' });

/** The model the app compiles from the same text (app/api load: format 'svg'). */
const model: OrigamiModel = compileModel(importPattern(MIURA_SVG, { format: 'svg', filename: 'pattern.svg' }).fold);

/** The app's positions (pattern frame) back in the internal frame, as the node solvers hold them. */
function internal(p: number[][]): Float64Array {
  const { scale, center } = model;
  const out = new Float64Array(3 * p.length);
  p.forEach((q, i) => q.forEach((v, d) => (out[3 * i + d] = (v - center[d]) / scale)));
  return out;
}

describe('settle: explicit while the fold moves, the polish once it is still', () => {
  for (const solver of ['gpu-settle', 'cpu-settle-worker', 'cpu-settle'] as const) {
    test(`${solver}: polishes to the Newton reference at 50 %, back to explicit on the next move`, { timeout: 180_000 }, async () => {
      await t.page.evaluate(async ({ solver, text }) => {
        const o = window.origami!;
        await o.setSolver(solver);
        await o.load(text, 'svg');
        await o.setFoldPercent(50);
        await o.resume();
      }, { solver, text: MIURA_SVG });
      const early = await untilStats(t.page, (s) => s.stepsTotal > 0, 'first steps');
      expect(early.solverChoice).toBe(solver);
      const rested = await untilStats(t.page, (s) => s.asleep, 'rest at 50 %', 150_000);
      expect(rested.settle).toBe('polish');
      expect(rested.lastError).toBeNull();

      const ref = solveStatic(model, { ...APP_DEFAULT_PARAMS }, 50);
      expect(ref.converged).toBe(true);
      const diag = sheetDiagonal(model.restPositions);
      const x = internal(await t.page.evaluate(() => window.origami!.positions()));
      expect(alignedError(model.restPositions, ref.positions).max / diag).toBeGreaterThan(0.05); // far from flat
      expect(alignedError(x, ref.positions).max / diag).toBeLessThan(1e-3);

      // Paused, so that the quiet frames cannot pass before the check: the move, one frame of steps, explicit.
      const moving = await t.page.evaluate(async () => {
        const o = window.origami!;
        await o.pause();
        await o.setFoldPercent(55);
        await o.step(1);
        const s = await o.stats();
        await o.resume();
        return s;
      });
      expect(moving.settle).toBe('explicit');
      expect(moving.foldPercent).toBe(55);
      const again = await untilStats(t.page, (s) => s.asleep && s.settle === 'polish', 'rest at 55 %', 150_000);
      expect(again.lastError).toBeNull();

      // A pull (the path of a mouse drag and an XR grab: Engine.pin) is an input too.
      const pulled = await t.page.evaluate(async () => {
        const o = window.origami!;
        await o.pause();
        const p0 = (await o.positions())[0];
        await o.pull(0, [p0[0], p0[1], p0[2] + 0.05], 10);
        await o.step(1);
        const s = await o.stats();
        await o.unpin(0);
        return s;
      });
      expect(pulled.pins).toBe(1);
      expect(pulled.settle).toBe('explicit');
      await t.page.evaluate(() => window.origami!.pause());
    });
  }
});

describe('settle: the hand-over does not snap', () => {
  // The crane snapped before the cap: its first full polish frames moved 6.4e-2 of the diagonal (docs/BENCHMARKS.md).
  // One o.step(200) is one solver frame on the GPU and on the main thread (the worker splits a step into chunks, so it
  // is checked in node: tests/unit/model/settlePolicy.test.ts).
  for (const solver of ['gpu-settle', 'cpu-settle'] as const) {
    test(`${solver}: crane 0 → 50 %, no polish frame moves a node more than SETTLE_MOVE_CAP of the diagonal`, { timeout: 180_000 }, async () => {
      const r = await t.page.evaluate(async ({ solver }) => {
        const o = window.origami!;
        await o.setSolver(solver);
        await o.loadExample('crane');
        await o.pause();
        await o.setFoldPercent(0);
        await o.reset();
        let prev = await o.positions();
        const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
        for (const q of prev) for (let d = 0; d < 3; d++) { lo[d] = Math.min(lo[d], q[d]); hi[d] = Math.max(hi[d], q[d]); }
        const diag = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
        const moves: number[] = [], methods: (string | null)[] = [];
        for (let f = 0; f < 400; f++) {
          if (f < 30) await o.setFoldPercent((50 * (f + 1)) / 30);
          await o.step(200);
          const p = await o.positions();
          let m = 0;
          for (let i = 0; i < p.length; i++) m = Math.max(m, Math.hypot(p[i][0] - prev[i][0], p[i][1] - prev[i][1], p[i][2] - prev[i][2]));
          moves.push(m / diag);
          methods.push((await o.stats()).settle);
          prev = p;
          if (methods.length > 60 && methods[f] === 'polish' && moves.slice(-5).every((x) => x < 1e-7)) break;
        }
        return { moves, methods, lastError: (await o.stats()).lastError };
      }, { solver });
      const first = r.methods.indexOf('polish');
      expect(first, JSON.stringify(r.methods)).toBeGreaterThanOrEqual(30);
      expect(r.methods.slice(first).every((m) => m === 'polish')).toBe(true);
      const explicit = Math.max(...r.moves.slice(0, first));
      expect(explicit).toBeGreaterThan(1e-3); // the fold animated before the polish
      // The cap is a per-step speed limit of cap/steps; the realized frame move differs from the sum of the steps by
      // the compensated remainders (≤ an ulp of a coordinate, ~1e-7 of the diagonal in float32): 1e-3 relative slack.
      expect(Math.max(...r.moves.slice(first))).toBeLessThanOrEqual(SETTLE_MOVE_CAP * (1 + 1e-3));
      expect(r.moves[r.moves.length - 1]).toBeLessThan(1e-5); // and it came to rest
      expect(r.lastError).toBeNull();
    });
  }
});
