// The two-controller crease grab and the panel's attachment, under IWER (an emulated Quest 3). One XR page, in order:
// on a strip with three parallel creases (CREASE_STRIP) the two controllers grip either side of the middle crease and
// turn ±45° about its line: that crease folds, its neighbours barely move, the highlight names it; hand folding
// turned on by the panel's Mode button (the default yield) keeps the fold after release; two tracked hands pinching
// fold it the same way; then the panel follows the left controller on the wrist and not in the world.
// Fold angles come from window.origami.positions() (the two triangles' normals), never from the app's XR code.
import { Quaternion, Vector3 } from 'three';
import { expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { add, dist, useXrPage, xrHelpers, type V3 } from './xrHelpers.ts';
import { CREASE_STRIP, STRIP_CREASE_EDGES } from './squareFold.ts';

let page: Page;
let errors: string[];
useXrPage((t) => {
  ({ page, errors } = t);
});
const { stats, until, frames, worldPositions, settle, setController, button, waitHand, aimRight, clickRight } = xrHelpers(() => page);

const DEG = 180 / Math.PI;
/** The strip's creases by their bottom vertex i (hinge i – 9+i; triangles [i−1, i, 9+i] and [i, 10+i, 9+i] beside it). */
const CREASES = { left: 2, middle: 4, right: 6 } as const;

/** Unsigned fold angle (degrees) of the strip crease at bottom vertex i, from pattern positions. */
function foldAngle(p: number[][], i: number): number {
  const v = (n: number) => new Vector3(...(p[n] as V3));
  const normal = (a: number, b: number, c: number) => v(b).sub(v(a)).cross(v(c).sub(v(a))).normalize();
  const n1 = normal(i - 1, i, 9 + i);
  const n2 = normal(i, 10 + i, 9 + i);
  return Math.acos(Math.min(1, Math.max(-1, n1.dot(n2)))) * DEG;
}
async function angles(): Promise<Record<keyof typeof CREASES, number>> {
  const p = await page.evaluate(() => window.origami!.positions());
  return { left: foldAngle(p, CREASES.left), middle: foldAngle(p, CREASES.middle), right: foldAngle(p, CREASES.right) };
}

type Pose = { p: Vector3; q: Quaternion };
/** Controllers (squeeze) or tracked hands (pinch): what grips, and the device object that moves it. */
type Input = 'controller' | 'hand';
async function inputPose(input: Input, hand: 'left' | 'right'): Promise<Pose> {
  const [x, y, z, qx, qy, qz, qw] = await page.evaluate(
    ([inp, hd]) => {
      const d = window.__xrDevice!;
      const c = inp === 'hand' ? d.hands[hd as 'left']! : d.controllers[hd as 'left']!;
      return [c.position.x, c.position.y, c.position.z, c.quaternion.x, c.quaternion.y, c.quaternion.z, c.quaternion.w];
    },
    [input, hand] as const,
  );
  return { p: new Vector3(x, y, z), q: new Quaternion(qx, qy, qz, qw) };
}
async function setPoses(input: Input, v: number[]): Promise<void> {
  await page.evaluate(
    ([inp, vals]) => {
      const d = window.__xrDevice!;
      for (const [i, hd] of (['left', 'right'] as const).entries()) {
        const c = inp === 'hand' ? d.hands[hd]! : d.controllers[hd]!;
        c.position.set(vals[7 * i], vals[7 * i + 1], vals[7 * i + 2]);
        c.quaternion.set(vals[7 * i + 3], vals[7 * i + 4], vals[7 * i + 5], vals[7 * i + 6]);
      }
    },
    [input, v] as const,
  );
}
async function grip(input: Input, hand: 'left' | 'right', v: number): Promise<void> {
  if (input === 'controller') return button(hand, 'squeeze', v);
  await page.evaluate(([hd, val]) => window.__xrDevice!.hands[hd as 'left']!.updatePinchValue(val as number), [hand, v] as const);
}

/**
 * Tracked hands: where each hand's pinch point (between thumb and index tips, fingers closed) sits relative to the
 * hand's position, read from the app's stats by a pinch in the air (a grip on empty space: the model stays put).
 */
async function pinchOffsets(): Promise<Record<'left' | 'right', V3>> {
  const air: Record<'left' | 'right', V3> = { left: [-0.05, 1.5, 0], right: [0.3, 1.5, 0] }; // above the sheet, clear of the panel
  await page.evaluate((a) => {
    const d = window.__xrDevice!;
    d.primaryInputMode = 'hand';
    d.hands.left!.position.set(...a.left);
    d.hands.right!.position.set(...a.right);
  }, air);
  await until((s) => s.xr.hands.left.mode === 'hand' && s.xr.hands.right.mode === 'hand', 'tracked hands');
  const out = {} as Record<'left' | 'right', V3>;
  for (const hand of ['left', 'right'] as const) {
    await grip('hand', hand, 1);
    const s = await waitHand(hand, (x) => x.kind === 'model', `${hand} pinch in the air`);
    out[hand] = [0, 1, 2].map((i) => s.xr.hands[hand].point[i] - air[hand][i]) as V3;
    await grip('hand', hand, 0);
    await waitHand(hand, (x) => x.kind === null, `${hand} pinch released`);
  }
  return out;
}

/**
 * Loads the strip flat, grips nodes 3 (1.5, 0) and 5 (2.5, 0) — either side of the middle crease — and turns each
 * controller (or hand) rigidly by `degrees` (45°) about the crease line, toward the sheet's +z side (a valley), in 18 steps.
 * `offsets`: for hands, each hand's pinch point relative to its position (pinchOffsets); the hand is put so that
 * the pinch point lands on the node.
 */
async function gripAndTurn(input: Input = 'controller', offsets?: Record<'left' | 'right', V3>, degrees = 45): Promise<void> {
  await page.evaluate(async (text) => {
    const o = window.origami!;
    await o.load(text);
    await o.setFoldPercent(0);
  }, JSON.stringify(CREASE_STRIP));
  await settle(500);
  const { world, matrix } = await worldPositions();
  const hinge = new Vector3(...world[4]);
  const axis = new Vector3(...world[13]).sub(hinge).normalize();
  const up = new Vector3(matrix[8], matrix[9], matrix[10]).normalize(); // the pattern's +z in the world
  const grips = { left: 3, right: 5 } as const;
  const start: Record<'left' | 'right', Pose & { sign: number }> = {} as never;
  for (const hand of ['left', 'right'] as const) {
    const node = grips[hand];
    if (input === 'controller') {
      await setController(hand, world[node]);
      await waitHand(hand, (x) => x.hover === node, `hover ${node}`);
    } else {
      const at = world[node].map((v, i) => v - offsets![hand][i]);
      await page.evaluate(([hd, x, y, z]) => window.__xrDevice!.hands[hd as 'left']!.position.set(x as number, y as number, z as number), [hand, ...at] as const);
      await frames(3);
    }
    const pose = await inputPose(input, hand);
    // +angle about the axis lifts this side toward +z when (axis × (node − hinge)) · up > 0.
    const sign = Math.sign(axis.clone().cross(new Vector3(...world[node]).sub(hinge)).dot(up));
    start[hand] = { ...pose, sign };
  }
  await grip(input, 'left', 1);
  await grip(input, 'right', 1);
  await waitHand('left', (x) => x.kind === 'pin' && x.node === grips.left, 'left pin');
  await waitHand('right', (x) => x.kind === 'pin' && x.node === grips.right, 'right pin');
  await until((s) => s.xr.creaseGrab !== null, 'the crease grab');
  for (let k = 1; k <= 18; k++) {
    const poses: number[] = [];
    for (const hand of ['left', 'right'] as const) {
      const s = start[hand];
      const r = new Quaternion().setFromAxisAngle(axis, (s.sign * degrees * k) / 18 / DEG);
      const p = s.p.clone().sub(hinge).applyQuaternion(r).add(hinge);
      const q = r.clone().multiply(s.q);
      poses.push(p.x, p.y, p.z, q.x, q.y, q.z, q.w);
    }
    await setPoses(input, poses);
    await frames(3); // the XR frames read the new poses and move the grips' pins
    await settle(200);
  }
  await settle(3000);
}

async function release(input: Input = 'controller'): Promise<void> {
  await grip(input, 'left', 0);
  await grip(input, 'right', 0);
  await until((s) => s.xr.creaseGrab === null && s.pins === 0, 'both grips released');
}

test('two controllers turning about the middle crease fold it; its neighbours move only elastically; it is highlighted', async () => {
  await page.waitForSelector('[data-testid=enter-vr]', { timeout: 30_000 });
  await page.evaluate(async (text) => {
    await window.origami!.load(text);
    await window.origami!.setFoldPercent(0);
  }, JSON.stringify(CREASE_STRIP));
  // A DOM click in the page: a Playwright click can stall waiting for its input ack once the session takes over the
  // frames on a loaded machine (IWER asks for no user activation).
  await page.evaluate(() => (document.querySelector('[data-testid=enter-vr]') as HTMLButtonElement).click());
  await until((s) => s.xr.presenting, 'a presenting session', 30_000);
  await settle(500);
  const before = await angles();
  await gripAndTurn();
  const s = await stats();
  expect(s.xr.creaseGrab?.edge).toBe(STRIP_CREASE_EDGES.middle);
  expect(s.xr.highlightEdge).toBe(STRIP_CREASE_EDGES.middle); // what CreaseHighlight draws
  const turned = await angles();
  console.log(`[crease grab] fold angles before ${JSON.stringify(before)}, turned ${JSON.stringify(turned)} (degrees)`);
  // The grips turned 90° relative to each other about the crease line.
  expect(turned.middle - before.middle).toBeGreaterThanOrEqual(60);
  // Nothing loads the flaps beyond x = 1 and x = 3 (no gravity): those creases' equilibrium is their target, flat at
  // 0 %; 5° covers the float32 solver's settling after the last turn step (the CPU test in tests/unit/xr sees < 2°).
  expect(Math.abs(turned.left - before.left)).toBeLessThan(5);
  expect(Math.abs(turned.right - before.right)).toBeLessThan(5);
  await release();
  expect((await stats()).xr.highlightEdge).toBeNull();
  expect(errors).toEqual([]);
});

test('the panel\'s Mode button turns on hand folding (default yield): the crease folded by two controllers keeps its angle, within 2°', async () => {
  const at = (await until((x) => x.xr.panel?.slider != null, 'the panel laid out')).xr.panel!;
  expect(at.labels).toContain('Mode: pattern');
  await aimRight(at.buttons.mode, at.slider!.normal);
  await clickRight();
  await until((x) => (x.xr.panel?.labels ?? []).includes('Mode: hand'), 'hand mode from the panel');
  await aimRight([0, 2.5, 0.5], [0, 0, 1]); // away from the panel
  await gripAndTurn();
  const held = (await angles()).middle;
  expect(held).toBeGreaterThanOrEqual(60);
  await release();
  await settle(6000);
  const after = (await angles()).middle;
  console.log(`[crease grab] plastic (controllers): held ${held.toFixed(2)}°, after release ${after.toFixed(2)}°`);
  // The default yield springs back at most half of itself (the valley way, as the middle crease is assigned): 1°.
  expect(Math.abs(after - held)).toBeLessThan(2);
  expect(errors).toEqual([]);
});

test('hand folding, a small bend: turned 0.3° a side, under the valley yield (1°), the crease springs back flat', async () => {
  expect((await stats()).xr.panel?.labels ?? []).toContain('Mode: hand'); // left on by the test above
  await gripAndTurn('controller', undefined, 0.3);
  const held = (await angles()).middle;
  await release();
  await settle(6000);
  const after = (await angles()).middle;
  console.log(`[crease grab] small bend (hand mode): held ${held.toFixed(3)}°, after release ${after.toFixed(3)}°`);
  // Held, the crease takes part of the 0.6° turn (the held patches give a little: 0.2° measured), far above the
  // float32 angle noise of the positions (≪ 0.01°); a plastic set would keep it (the 45° fold above kept all but 1°).
  // Released, elastic: back to its rest angle 0.
  expect(held).toBeGreaterThan(0.1);
  expect(held).toBeLessThan(1);
  expect(after).toBeLessThan(0.1 * held);
  expect(errors).toEqual([]);
});

test('two tracked hands pinching either side of the middle crease fold it, only it beyond its neighbours\' give, lit', async () => {
  // Elastic, as with the controllers above: in plastic hand mode at a 2° yield the free flaps' lag behind the
  // turning patches sets their creases too (each step's inertial bend past the yield is kept).
  await page.evaluate(() => window.origami!.setPlasticity({ mode: 'off', yieldDeg: 2 }));
  const offsets = await pinchOffsets();
  await gripAndTurn('hand', offsets);
  const s = await stats();
  expect(s.xr.creaseGrab?.edge).toBe(STRIP_CREASE_EDGES.middle);
  expect(s.xr.highlightEdge).toBe(STRIP_CREASE_EDGES.middle);
  const turned = await angles();
  console.log(`[crease grab] hands: fold angles turned ${JSON.stringify(turned)} (degrees)`);
  // As with the controllers: the pinch points turned 90° relative to each other about the crease line; the strip
  // was loaded flat (every angle 0 before), so the neighbours' angles are their elastic give (5°, as above).
  expect(turned.middle).toBeGreaterThanOrEqual(60);
  expect(Math.abs(turned.left)).toBeLessThan(5);
  expect(Math.abs(turned.right)).toBeLessThan(5);
  await release('hand');
  expect((await stats()).xr.highlightEdge).toBeNull();
  await page.evaluate(() => {
    window.__xrDevice!.primaryInputMode = 'controller';
  });
  await until((x) => x.xr.hands.right.mode === 'controller' && x.xr.hands.left.mode === 'controller', 'controllers back');
  expect(errors).toEqual([]);
});

test('the panel rides on the left controller in wrist mode and stays put in world mode', async () => {
  await page.evaluate(() => window.origami!.resume());
  const panel = async () => (await until((x) => x.xr.panel?.slider != null, 'the panel laid out')).xr.panel!;
  const leftAt: V3 = [-0.3, 1.0, -0.1];
  await setController('left', leftAt);
  await frames(3);
  const world = await panel();
  expect(world.attach).toBe('world');
  const move: V3 = [0.1, 0.05, 0];
  await setController('left', add(leftAt, move));
  await frames(5);
  expect(dist((await panel()).buttons.attach, world.buttons.attach)).toBeLessThan(1e-9);

  // The panel's own button, by the right controller's ray: to the wrist.
  await aimRight(world.buttons.attach, world.slider!.normal);
  await clickRight();
  await until((x) => x.xr.panel?.attach === 'wrist', 'the panel on the wrist');
  await aimRight([0, 2.5, 0.5], [0, 0, 1]); // away from the panel
  await frames(3);
  const on = await panel();
  const grip = add(leftAt, move);
  expect(dist(on.buttons.attach, grip)).toBeLessThan(0.3); // on the hand, not where it stood
  await setController('left', add(grip, move));
  await frames(5);
  const moved = await panel();
  // Rigidly attached, a pure translation of the controller moves every control by it.
  for (const name of Object.keys(on.buttons)) expect(dist(moved.buttons[name], add(on.buttons[name], move))).toBeLessThan(1e-4);
  expect(errors).toEqual([]);
});
