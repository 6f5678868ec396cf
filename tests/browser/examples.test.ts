// Every example of the library loads through window.origami.loadExample and runs steps without NaN; one
// is also picked from the panel's grouped menu. One page for the file.
//
// BIG_NODES: patterns this large (the box pleats, the dense curved ones, the big mazes: a dozen of ~100) step 150
// times, not 400. A SwiftShader step costs about its node count, so at 400 they took half the loop's time; 150 steps
// still run past the GPU health checks (every 64 steps), which is where a float32 blow-up shows first.
import { describe, expect, test } from 'vitest';
import { DEFAULT_PARAMS } from '../../app/model/types.ts';
import { EXAMPLES } from '../../patterns/index.ts';
import { useAppPage } from './appPage.ts';
import type { TestPage } from './harness.ts';

let t: TestPage;

useAppPage((page) => {
  t = page;
});

const BIG_NODES = 1500;

describe('examples', () => {
  test('each example loads, folds at its opening percent for 400 steps (150 if big) and stays finite', async () => {
    const results: { id: string; nodes: number; finite: boolean; moved: number; error: string | null; ms: number }[] = [];
    for (const ex of EXAMPLES) {
      const r = await t.page.evaluate(async ({ id, big }) => {
        const o = window.origami!;
        const t0 = performance.now();
        const summary = await o.loadExample(id);
        const rest = await o.positions();
        // Step with folding on, whatever the example's own opening percent (the kirigami one opens flat).
        const st = await o.stats();
        if (st.foldPercent === 0) await o.setFoldPercent(50);
        await o.step(summary.nodes >= big ? 150 : 400);
        const p = await o.positions();
        let moved = 0;
        for (let i = 0; i < p.length; i++) moved = Math.max(moved, Math.hypot(p[i][0] - rest[i][0], p[i][1] - rest[i][1], p[i][2] - rest[i][2]));
        const error = (await o.stats()).lastError;
        return { nodes: summary.nodes, finite: p.every((q) => q.every(Number.isFinite)), moved, error, ms: performance.now() - t0 };
      }, { id: ex.id, big: BIG_NODES });
      results.push({ id: ex.id, ...r });
    }
    // Where the time goes (the loop is most of this file's run time).
    const slow = [...results].sort((a, b) => b.ms - a.ms).slice(0, 5);
    const total = results.reduce((s, r) => s + r.ms, 0) / 1000;
    console.log(`examples: ${results.length} in ${total.toFixed(1)} s; slowest ${slow.map((r) => `${r.id} (${r.nodes} nodes) ${(r.ms / 1000).toFixed(1)} s`).join(', ')}`);
    for (const r of results) {
      expect(r.nodes, r.id).toBeGreaterThan(2);
      expect(r.finite, r.id).toBe(true);
      expect(r.error, r.id).toBeNull();
    }
    // Most examples fold visibly in 400 steps; all of them staying put would mean stepping does nothing.
    expect(results.filter((r) => r.moved > 0).length).toBeGreaterThan(EXAMPLES.length / 2);
    expect(t.errors).toEqual([]);
  });

  test('an example brings its material: the Kresling tower its soft creases, the next example the defaults', async () => {
    const tower = EXAMPLES.find((e) => e.id === 'kresling-tower');
    expect(tower?.params?.kFold).toBeDefined();
    const r = await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.setParams({ EA: 55 }); // a user's own setting, replaced by the example's material
      await o.loadExample('kresling-tower');
      const soft = await o.setParams({});
      await o.loadExample('miura-ori');
      const plain = await o.setParams({});
      return { soft, plain };
    });
    expect(r.soft.kFold).toBe(tower!.params!.kFold);
    expect(r.soft.EA).toBe(DEFAULT_PARAMS.EA);
    expect(r.plain.kFold).toBe(DEFAULT_PARAMS.kFold);
  });

  test('every solver of the panel menu runs the waterbomb base: it folds, stays finite, no error', async () => {
    const menu = t.page.locator('#leva__root select[id="solver.solver"]');
    const labels = await menu.locator('option').allTextContents();
    // The menu is data-driven (SOLVERS in app/engine/solvers.ts): at least a GPU and the CPU explicit solver.
    expect(labels.length).toBeGreaterThanOrEqual(2);
    const seen = new Set<string>();
    for (const label of labels) {
      await menu.selectOption({ label });
      const r = await t.page.evaluate(async () => {
        const o = window.origami!;
        await o.loadExample('waterbomb-base');
        await o.pause();
        await o.setFoldPercent(70);
        await o.step(1500);
        const p = await o.positions();
        const st = await o.stats();
        const z = p.map((q) => q[2]);
        return { choice: st.solverChoice, solver: st.solver, error: st.lastError, finite: p.every((q) => q.every(Number.isFinite)), lift: Math.max(...z) - Math.min(...z) };
      });
      seen.add(r.solver);
      expect(r.error, label).toBeNull();
      expect(r.finite, label).toBe(true);
      // 1500 steps at 70 % lift the flaps well out of the plane (the sheet is 1 unit or more across): > 1 %.
      expect(r.lift, `${label} (${r.solver})`).toBeGreaterThan(0.01);
    }
    // Each menu entry ran a different solver.
    expect(seen.size).toBe(labels.length);
    await t.page.evaluate(() => window.origami!.setSolver('gpu'));
    expect(t.errors).toEqual([]);
  });

  test('the menu groups examples by category and loading one from it shows that pattern', async () => {
    const labels = await t.page.locator('#leva__root select#pattern option').allTextContents();
    expect(labels.length).toBe(EXAMPLES.length);
    // Grouped: each category's entries are contiguous.
    const cats = labels.map((l) => l.split(':')[0]);
    const seen = new Set<string>();
    cats.forEach((c, i) => {
      if (i > 0 && c !== cats[i - 1]) {
        expect(seen.has(c), `category ${c} appears twice apart`).toBe(false);
      }
      seen.add(c);
    });
    await t.page.locator('#leva__root select#pattern').selectOption({ label: 'Bases: Waterbomb base' });
    await expect.poll(async () => (await t.page.evaluate(() => window.origami!.stats())).pattern, { timeout: 10_000 }).toBe('waterbomb-base.fold');
    expect(t.errors).toEqual([]);
  });
});
