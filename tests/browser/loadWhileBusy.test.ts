// A new pattern or solver while the old solver still has GPU readbacks in flight must leave the page responsive.
// The wedge this catches: step(n) issues health-flag reads; the app then waits for them (to report a recovery while
// the frame loop is stopped); a load() disposed that health monitor before its read landed, the wait never ended
// and spun in microtasks, so the page's main thread never yielded again (a full-suite run hit its 300 s limit in
// examples.test.ts). Here the load follows step() in the same task, so a read is always in flight: deterministic.
import { afterAll, afterEach, beforeAll, beforeEach, describe, expect, test } from 'vitest';
import type { SolverChoice } from '../../app/store.ts';
import { startHarness, type Harness, type TestPage } from './harness.ts';

let h: Harness;
let t: TestPage;

/**
 * Whether the page runs a macrotask (a 0 ms timer) within `ms`. A wedged main thread never does; 20 s is two
 * orders of magnitude above what a 400-step batch of a small model takes on SwiftShader under load.
 */
async function responsive(ms = 20_000): Promise<boolean> {
  let timer: ReturnType<typeof setTimeout> | undefined;
  const late = new Promise<false>((res) => (timer = setTimeout(() => res(false), ms)));
  const ok = t.page.evaluate(() => new Promise<true>((res) => setTimeout(() => res(true), 0)));
  try {
    return await Promise.race([ok, late]);
  } finally {
    clearTimeout(timer);
  }
}

beforeAll(async () => {
  h = await startHarness();
});
// A page per test: a wedged page must fail its own test only.
beforeEach(async () => {
  t = await h.openPage('/index.html?solver=gpu');
  await t.page.evaluate(() => window.origami!.ready());
  await t.page.evaluate(() => window.origami!.pause());
});
afterEach(async () => {
  await t.page.close().catch(() => undefined);
});
afterAll(async () => {
  await h?.close();
});

/**
 * Loads `example` on `solver`, then calls step(400) and at once, with no await between, loads `next.example` or
 * switches to `next.solver`: the reads step() issued are still in flight. The page must still answer.
 */
async function stepThen(solver: SolverChoice, example: string, next: { example: string } | { solver: SolverChoice }): Promise<void> {
  await t.page.evaluate(async ({ s, e }) => {
    const o = window.origami!;
    await o.setSolver(s);
    await o.loadExample(e);
  }, { s: solver, e: example });
  await t.page.evaluate((n) => {
    const o = window.origami!;
    void o.step(400);
    if ('example' in n) void o.loadExample(n.example);
    else void o.setSolver(n.solver);
  }, next);
  expect(await responsive()).toBe(true);
  expect(t.errors).toEqual([]);
}

describe('load, solver switch and step while GPU reads are in flight', () => {
  for (const solver of ['gpu', 'gpu-fire', 'gpu-heavy-ball'] as const) {
    test(`${solver}: step(400) then at once another example: the page still answers`, async () => {
      await stepThen(solver, 'waterbomb-base', { example: 'miura-ori' });
    });
  }

  test('step(400) then a solver switch at once: the page still answers', async () => {
    await stepThen('gpu', 'square-base', { solver: 'cpu' });
  });

  test('step() resolves while asleep, paused, and right after a load', async () => {
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.setSolver('gpu');
      await o.loadExample('valley-fold');
      await o.step(200);
      const a = (await o.stats()).stepsTotal;
      void o.loadExample('diagonal-fold');
      await o.step(200);
      return { before: a, after: (await o.stats()).stepsTotal };
    });
    expect(r.after - r.before).toBe(200);
    expect(await responsive()).toBe(true);
    expect(t.errors).toEqual([]);
  });
});
