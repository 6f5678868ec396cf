// The fold-anywhere blank square under IWER: two controllers fold it in half, the left grip holding the left
// edge's middle, the right carrying the right edge's middle 160° round the centre line in 10° moves. Elastic
// (plasticity off) the fold springs back flat once both let go; in plastic hand mode (the panel's Mode button, the
// default yield) it stays folded. How far folded: the span between the two grabbed nodes over the flat width, from
// window.origami.positions() (the CPU twin of this test: tests/unit/patterns/blankSquare.test.ts).
import { Quaternion, Vector3 } from 'three';
import { expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { blankSquare, blankVertex } from '../../patterns/generators/blankSquare.ts';
import { useXrPage, xrHelpers } from './xrHelpers.ts';

let page: Page;
let errors: string[];
useXrPage((t) => {
  ({ page, errors } = t);
});
const { until, frames, worldPositions, settle, setController, button, waitHand, aimRight, clickRight } = xrHelpers(() => page);

const N = 8;
const L = blankVertex(N, 0, N / 2), R = blankVertex(N, N, N / 2), C = blankVertex(N, N / 2, N / 2), TOP = blankVertex(N, N / 2, N);
const span = (p: number[][]) => Math.hypot(p[L][0] - p[R][0], p[L][1] - p[R][1], p[L][2] - p[R][2]);

/** Loads the blank flat, folds it with the two controllers and lets go; the span over the flat width, held and after. */
async function foldInHalf(): Promise<{ held: number; after: number }> {
  await page.evaluate(async (text) => {
    await window.origami!.load(text);
    await window.origami!.setFoldPercent(0);
  }, JSON.stringify(blankSquare(N)));
  await settle(300);
  const flat = span(await page.evaluate(() => window.origami!.positions()));
  const { world, matrix } = await worldPositions();
  const centre = new Vector3(...world[C]);
  const axis = new Vector3(...world[TOP]).sub(centre).normalize();
  const up = new Vector3(matrix[8], matrix[9], matrix[10]).normalize();
  const right = new Vector3(...world[R]).sub(centre);
  const sign = Math.sign(axis.clone().cross(right).dot(up)); // turning by +sign·angle lifts the right half toward +z
  for (const [hand, node] of [['left', L], ['right', R]] as const) {
    await setController(hand, world[node]);
    await waitHand(hand, (x) => x.hover === node, `hover ${node}`);
  }
  await button('left', 'squeeze', 1);
  await button('right', 'squeeze', 1);
  await waitHand('left', (x) => x.kind === 'pin' && x.node === L, 'left pin');
  await waitHand('right', (x) => x.kind === 'pin' && x.node === R, 'right pin');
  for (let k = 1; k <= 16; k++) {
    const p = right.clone().applyQuaternion(new Quaternion().setFromAxisAngle(axis, (sign * k * 10 * Math.PI) / 180)).add(centre);
    await setController('right', [p.x, p.y, p.z]);
    await frames(3);
    await settle(300);
  }
  await settle(3000);
  const held = span(await page.evaluate(() => window.origami!.positions())) / flat;
  await button('left', 'squeeze', 0);
  await button('right', 'squeeze', 0);
  await until((s) => s.pins === 0, 'both grips released');
  await settle(12000);
  const after = span(await page.evaluate(() => window.origami!.positions())) / flat;
  return { held, after };
}

test('elastic, the blank folded in half by two grips springs back flat', async () => {
  await page.waitForSelector('[data-testid=enter-vr]', { timeout: 30_000 });
  await page.evaluate(() => (document.querySelector('[data-testid=enter-vr]') as HTMLButtonElement).click());
  await until((s) => s.xr.presenting, 'a presenting session', 30_000);
  const { held, after } = await foldInHalf();
  console.log(`[fold anywhere] elastic: span held ${held.toFixed(3)}, after release ${after.toFixed(3)} of the width`);
  // Held: the grips are pins, so the span is the arc's √((½ + ½cos160°)² + (½ sin160°)²) ≈ 0.17 (float32 pins).
  expect(held).toBeLessThan(0.2);
  // The CPU twin reaches 1.000 in as many steps.
  expect(after).toBeGreaterThan(0.95);
  expect(errors).toEqual([]);
});

test('in hand mode (the panel\'s Mode button, default yield) the blank folded in half stays folded', async () => {
  const at = (await until((x) => x.xr.panel?.slider != null, 'the panel laid out')).xr.panel!;
  await aimRight(at.buttons.mode, at.slider!.normal);
  await clickRight();
  await until((x) => (x.xr.panel?.labels ?? []).includes('Mode: hand'), 'hand mode from the panel');
  const { held, after } = await foldInHalf();
  console.log(`[fold anywhere] hand mode: span held ${held.toFixed(3)}, after release ${after.toFixed(3)} of the width`);
  expect(held).toBeLessThan(0.2);
  // The CPU twin keeps 0.20; flat is 1. 0.35 allows for the float32 solver and the XR frames' pin timing.
  expect(after).toBeLessThan(0.35);
  expect(errors).toEqual([]);
});
