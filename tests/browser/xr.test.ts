// Immersive mode under IWER (an emulated Meta Quest 3, installed by ?xr=emulate before the app starts) in
// headless Chromium against the production build. One page for the whole file, tests in order: enter VR,
// grab with a controller, two controllers, a hand pinch, a trigger pull on the Kresling storey, exit.
// Controllers and hands are moved through IWER's device object; where a node is in the world comes from
// window.origami.positions() and worldMatrix(), never from the app's XR code.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import type { Harness } from './harness.ts';
import { add, dist, useXrPage, xrHelpers } from './xrHelpers.ts';

let h: Harness;
let page: Page;
let errors: string[];

type V3 = [number, number, number];

useXrPage((t, harness) => {
  ({ page, errors } = t);
  h = harness;
});

const { stats, until, frames, worldPositions, settle, setController, button, waitHand } = xrHelpers(() => page);

let desktopMatrix: number[] = [];

test('Enter VR appears, enters an immersive-vr session, and renders in stereo', async () => {
  await page.waitForSelector('[data-testid=enter-vr]', { timeout: 30_000 });
  await page.evaluate(() => window.origami!.loadExample('miura-ori'));
  desktopMatrix = await page.evaluate(() => window.origami!.worldMatrix());
  await page.click('[data-testid=enter-vr]');
  await until((s) => s.xr.presenting && s.xr.views === 2, 'a presenting stereo session', 30_000);
  await frames(3);
  const s = await stats();
  // Two views, one per eye, drawn side by side into the two halves of the one XR framebuffer.
  expect(s.xr.views).toBe(2);
  expect(s.xr.eyes).toEqual(['left', 'right']);
  const [w, hgt] = s.xr.framebuffer!;
  expect(s.xr.viewports).toEqual([
    [0, 0, w / 2, hgt],
    [w / 2, 0, w / 2, hgt],
  ]);
  expect(await page.$('[data-testid=enter-vr]')).toBeNull(); // hidden while in the session
  expect(s.xr.hands.left.mode).toBe('controller');
  expect(s.xr.hands.right.mode).toBe('controller');
  await h.screenshot(page, 'xr-stereo');
  expect(errors).toEqual([]);
});

test('squeeze near a node pins it to the controller; it follows a 10 cm move; released, it is free again', async () => {
  await page.evaluate(() => window.origami!.loadExample('miura-ori'));
  await settle(4000);
  const { world } = await worldPositions();
  const n = world.length;
  // The grabbed node: a corner; the anchor: the node farthest from it, pinned through the API (a hand
  // holding the other side), so the released sheet has something to relax against.
  const node = 0;
  let anchor = 0;
  for (let i = 0; i < n; i++) if (dist(world[i], world[node]) > dist(world[anchor], world[node])) anchor = i;
  const pattern0 = await page.evaluate(() => window.origami!.positions());
  await page.evaluate(([a, p]) => window.origami!.pin(a as number, p as [number, number, number]), [anchor, pattern0[anchor]] as const);

  await setController('right', world[node]);
  await waitHand('right', (x) => x.hover === node, `hover ${node}`);
  const pulses0 = (await stats()).xr.hapticPulses;
  await button('right', 'squeeze', 1);
  await waitHand('right', (x) => x.kind === 'pin' && x.node === node, `pin ${node}`);
  expect((await stats()).xr.hapticPulses).toBe(pulses0 + 1);
  const target = add(world[node], [0, 0.1, 0]);
  await setController('right', target);
  await waitHand('right', (x) => dist(x.point, target) < 1e-6, 'controller at the target');
  await frames(2);
  await settle(1500);
  const held = (await worldPositions()).world[node];
  // A pin is exact in the solver (float32): |error| ≲ 1e-6 m at ~1 m coordinates; 0.5 mm leaves room for the
  // grab-time offset taken from a read-back of a sheet at rest (it moves < 1e-5 m per read).
  expect(dist(held, target)).toBeLessThan(5e-4);
  expect((await stats()).pins).toBe(2);

  await button('right', 'squeeze', 0);
  await waitHand('right', (x) => x.kind === null, 'released');
  await frames(2);
  expect((await stats()).pins).toBe(1);
  await settle(3000);
  const relaxed = (await worldPositions()).world[node];
  // Free again: the bent sheet springs back toward its folded shape, away from where the hand left it.
  expect(dist(relaxed, target)).toBeGreaterThan(0.01);
  await page.evaluate((a) => window.origami!.unpin(a), anchor);
  expect(errors).toEqual([]);
});

/** The library's Miura-ori FOLD (a clean file: its vertex indices are the app's). */
const miura = JSON.parse(readFileSync(resolve(__dirname, '../../patterns/library/miura-ori.fold'), 'utf8')) as {
  vertices_coords: number[][];
  edges_vertices: [number, number][];
};
const restLen = miura.edges_vertices.map(([a, b]) => dist([...miura.vertices_coords[a], 0], [...miura.vertices_coords[b], 0]));
/** Largest |l/l0 − 1| over the file's edges (all of them are bars of the model). */
function maxEdgeStrain(p: number[][]): number {
  let m = 0;
  miura.edges_vertices.forEach(([a, b], e) => (m = Math.max(m, Math.abs(dist(p[a], p[b]) / restLen[e] - 1))));
  return m;
}
/** Shortest rest length of an edge path between two vertices (Dijkstra). */
function restGeodesic(from: number, to: number): number {
  const n = miura.vertices_coords.length;
  const d = new Array(n).fill(Infinity);
  const done = new Array(n).fill(false);
  d[from] = 0;
  for (;;) {
    let u = -1;
    for (let i = 0; i < n; i++) if (!done[i] && (u < 0 || d[i] < d[u])) u = i;
    if (u < 0 || d[u] === Infinity) break;
    done[u] = true;
    miura.edges_vertices.forEach(([a, b], e) => {
      const v = a === u ? b : b === u ? a : -1;
      if (v >= 0 && d[u] + restLen[e] < d[v]) d[v] = d[u] + restLen[e];
    });
  }
  return d[to];
}

test('two controllers grab two nodes at once and pull them apart: both follow, strain rises', async () => {
  await page.evaluate(() => window.origami!.loadExample('miura-ori'));
  await settle(4000);
  const { world, matrix } = await worldPositions();
  const pattern0 = await page.evaluate(() => window.origami!.positions());
  expect(pattern0.length).toBe(miura.vertices_coords.length);
  const a = 0;
  const b = miura.vertices_coords.length - 1; // opposite corners
  const strain0 = maxEdgeStrain(pattern0);
  await setController('right', world[a]);
  await setController('left', world[b]);
  await waitHand('right', (x) => x.hover === a, `hover ${a}`);
  await waitHand('left', (x) => x.hover === b, `hover ${b}`);
  await button('right', 'squeeze', 1);
  await button('left', 'squeeze', 1);
  await waitHand('right', (x) => x.kind === 'pin' && x.node === a, `pin ${a}`);
  await waitHand('left', (x) => x.kind === 'pin' && x.node === b, `pin ${b}`);
  // Pull them apart along their line until they are 15% farther apart than any path of paper between them
  // allows at rest: then some edge on every path must stretch by ≥ 15% (triangle inequality along the path).
  const k = Math.hypot(matrix[0], matrix[1], matrix[2]); // world metres per pattern unit
  const want = 1.15 * restGeodesic(a, b) * k;
  const now = dist(world[a], world[b]);
  const u = [0, 1, 2].map((i) => (world[a][i] - world[b][i]) / now);
  const ta = add(world[a], u.map((x) => (x * (want - now)) / 2));
  const tb = add(world[b], u.map((x) => (-x * (want - now)) / 2));
  await setController('right', ta);
  await setController('left', tb);
  await waitHand('right', (x) => dist(x.point, ta) < 1e-6, 'right at its target');
  await waitHand('left', (x) => dist(x.point, tb) < 1e-6, 'left at its target');
  await frames(2);
  await settle(2000);
  const after = await worldPositions();
  const pattern1 = await page.evaluate(() => window.origami!.positions());
  // Pins are exact (float32); 0.5 mm as in the one-hand test.
  expect(dist(after.world[a], ta)).toBeLessThan(5e-4);
  expect(dist(after.world[b], tb)).toBeLessThan(5e-4);
  // The pull, not the fold, makes the strain: at rest after 4,000 steps at 60 % the Miura carries about 2 % (its face
  // springs in the original app's units, docs/NUMERICS.md §Units and triangulation), far under the 14.7 % asked below.
  expect(strain0).toBeLessThan(0.05);
  // ≥ 15% minus the 0.5 mm slack over a ~0.5 m span (0.1%).
  expect(maxEdgeStrain(pattern1)).toBeGreaterThan(0.149 - 0.002);
  await button('right', 'squeeze', 0);
  await button('left', 'squeeze', 0);
  await until((s) => s.xr.hands.left.kind === null && s.xr.hands.right.kind === null && s.pins === 0, 'both released');
  expect(errors).toEqual([]);
});

test('a hand pinch grabs like a grip: the pinched node follows the hand', async () => {
  await page.evaluate(() => window.origami!.loadExample('miura-ori'));
  await settle(4000);
  const P: V3 = [0.3, 1.4, -0.2]; // in the air, well above the sheet (y 1.1)
  await page.evaluate(([x, y, z]) => {
    window.__xrDevice!.primaryInputMode = 'hand';
    window.__xrDevice!.hands.right!.position.set(x, y, z);
  }, P);
  await until((s) => s.xr.hands.right.mode === 'hand' && dist(s.xr.hands.right.point, P) < 0.3, 'a tracked right hand');
  // Where the pinch point (between thumb and index tips) sits relative to the hand with the fingers closed.
  // A pinch in the air is a grip on empty space (a model grab); not moving while held leaves the model put.
  await page.evaluate(() => window.__xrDevice!.hands.right!.updatePinchValue(1));
  const air = await waitHand('right', (x) => x.kind === 'model', 'a pinch in the air grabs the model');
  const delta = [0, 1, 2].map((i) => air.xr.hands.right.point[i] - P[i]);
  await page.evaluate(() => window.__xrDevice!.hands.right!.updatePinchValue(0));
  const rel = await waitHand('right', (x) => x.kind === null, 'pinch released');
  rel.xr.modelTransform.forEach((v, i) => expect(v).toBeCloseTo(i % 5 === 0 ? 1 : 0, 9));
  expect(air.xr.hapticPulses).toBeGreaterThan(0);

  const { world } = await worldPositions();
  const node = 60; // the middle node of the 11×11 grid
  const handAt = (p: readonly number[]) =>
    page.evaluate(([x, y, z]) => window.__xrDevice!.hands.right!.position.set(x, y, z), [p[0] - delta[0], p[1] - delta[1], p[2] - delta[2]] as V3);
  await handAt(world[node]);
  await frames(3);
  await page.evaluate(() => window.__xrDevice!.hands.right!.updatePinchValue(1));
  const g = await waitHand('right', (x) => x.kind === 'pin', 'a pinch grab');
  expect(g.xr.hands.right.node).toBe(node);
  expect(dist(g.xr.hands.right.point, world[node])).toBeLessThan(1e-4);
  const move: V3 = [0.03, 0.1, 0];
  await handAt(add(world[node], move));
  await waitHand('right', (x) => dist(x.point, add(world[node], move)) < 1e-4, 'hand moved');
  await frames(2);
  await settle(1500);
  // Held like a grip: the node sits at the pinch point, moved with the hand (0.5 mm as for the controller).
  const after = (await worldPositions()).world[node];
  expect(dist(after, add(world[node], move))).toBeLessThan(5e-4);
  await page.evaluate(() => window.__xrDevice!.hands.right!.updatePinchValue(0));
  await until((s) => s.xr.hands.right.kind === null && s.pins === 0, 'pinch released');
  await page.evaluate(() => {
    window.__xrDevice!.primaryInputMode = 'controller';
  });
  await until((s) => s.xr.hands.right.mode === 'controller', 'controllers back');
  expect(errors).toEqual([]);
});

test('exit the session: the desktop view and the model state are intact', async () => {
  await page.evaluate(() => window.origami!.loadExample('miura-ori'));
  await settle(2000);
  // Carry the model away with a grip on empty space first, so there is an XR placement to undo.
  await setController('right', [0.5, 1.6, 0.2]);
  await frames(2);
  await button('right', 'squeeze', 1);
  await waitHand('right', (x) => x.kind === 'model', 'model grab');
  await setController('right', [0.6, 1.7, 0.1]);
  const carried = await until((s) => Math.abs(s.xr.modelTransform[13] - 0.1) < 1e-6, 'the model carried 10 cm up');
  expect(carried.xr.modelTransform[12]).toBeCloseTo(0.1, 6);
  await button('right', 'squeeze', 0);
  await waitHand('right', (x) => x.kind === null, 'released');
  const before = await page.evaluate(() => window.origami!.positions());
  await page.evaluate(() => window.__xrDevice!.activeSession!.end());
  await until((s) => !s.xr.presenting, 'the session to end');
  await page.waitForSelector('[data-testid=enter-vr]', { timeout: 10_000 });
  const after = await page.evaluate(async () => ({ p: await window.origami!.positions(), m: await window.origami!.worldMatrix() }));
  expect(after.p).toEqual(before); // paused: not one step in between, so bit-identical
  expect(after.m).toEqual(desktopMatrix); // same pattern, desktop placement, no XR transform
  const s = await stats();
  expect(s.pins).toBe(0);
  expect(s.xrStepsPerFrame).toBe(0);
  await page.evaluate(() => window.origami!.resume());
  await h.screenshot(page, 'xr-after-exit');
  expect(errors).toEqual([]);
});
