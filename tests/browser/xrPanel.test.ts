// The in-headset panel (uikit) under IWER, and undo/redo. One XR page, tests in order: the panel's labels, the fold
// slider by controller ray and by a tracked hand's fingertip poke (with hover and press colours), undo/redo restoring exact states, the frame budget at 72 and 90 Hz;
// then a desktop page: undo/redo from the keyboard and the 'history' folder. Where the panel's slider and buttons
// are comes from stats().xr.panel (read from the uikit components); the fold percent a point on the track gives
// is the slider's spec: −100 at its left end, +100 at its right, linear.
import { describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import type { Harness } from './harness.ts';
import { add, dist, scale, useXrPage, xrHelpers, type V3 } from './xrHelpers.ts';

let h: Harness;
let page: Page;
let errors: string[];

useXrPage((t, harness) => {
  ({ page, errors } = t);
  h = harness;
});

const { stats, until, frames, worldPositions, settle, setController, button, waitHand, aimRight, clickRight } = xrHelpers(() => page);

const lerp = (a: readonly number[], b: readonly number[], t: number): V3 => [0, 1, 2].map((i) => a[i] + (b[i] - a[i]) * t) as V3;
async function panel() {
  const s = await until((x) => x.xr.panel?.slider != null, 'the panel laid out');
  return s.xr.panel!;
}
const fold = async () => (await stats()).foldPercent;

describe('in the headset', () => {
  test('the panel shows in the session with readable labels: the pattern title, the fold percent, the controls', async () => {
    await page.waitForSelector('[data-testid=enter-vr]', { timeout: 30_000 });
    await page.evaluate(() => window.origami!.loadExample('miura-ori'));
    // A DOM click in the page (as xrCreaseGrab.test.ts): a Playwright click can stall waiting for its input ack once
    // the session takes over the frames on a loaded machine.
    await page.evaluate(() => (document.querySelector('[data-testid=enter-vr]') as HTMLButtonElement).click());
    await until((s) => s.xr.presenting, 'a presenting session', 30_000);
    await page.evaluate(() => window.origami!.setFoldPercent(40));
    const p = await until((s) => (s.xr.panel?.labels ?? []).includes('Fold 40 %'), 'the fold label');
    const labels = p.xr.panel!.labels;
    expect(labels).toContain('Miura-ori'); // the catalogue's title of the example loaded
    for (const l of ['Undo', 'Redo', 'Reset', 'Strain off', 'Contact off', 'Mode: pattern', 'Panel: in world']) expect(labels).toContain(l);
    expect(p.xr.panel!.attach).toBe('world');
    await h.screenshot(page, 'xr-panel');
    expect(errors).toEqual([]);
  });

  test('the fold slider follows a controller ray: trigger at 3/4 of the track gives 50 %, dragged to 1/4 −50 %', async () => {
    const { slider, colors } = await panel();
    const { left, right, normal } = slider!;
    const idle = colors.slider;
    await aimRight(lerp(left, right, 0.75), normal);
    const hover = (await until((s) => s.xr.panel?.colors.slider !== idle, 'hover feedback on the ray')).xr.panel!.colors.slider;
    await button('right', 'trigger', 1);
    await until((s) => s.foldPercent === 50, 'fold 50 % from the ray');
    const pressed = (await panel()).colors.slider;
    expect(new Set([idle, hover, pressed]).size).toBe(3); // idle, hovered and pressed look different
    await aimRight(lerp(left, right, 0.25), normal);
    await until((s) => s.foldPercent === -50, 'fold −50 % after the drag');
    await button('right', 'trigger', 0);
    await until((s) => s.history.last === 'fold', 'the release recorded as a fold step');
    // Released: moving the ray no longer drags.
    await aimRight(lerp(left, right, 0.9), normal);
    await frames(5);
    expect(await fold()).toBe(-50);
    await aimRight([0, 2.5, 0.5], [0, 0, 1]); // away from the panel
    await until((s) => s.xr.panel?.colors.slider === idle, 'the slider idle again');
    expect(errors).toEqual([]);
  });

  test('a tracked hand pokes the panel: the index tip hovers, presses the slider at 0.6 (20 %), slides to 0.9 (80 %), taps Strain', async () => {
    const { slider, buttons, colors } = await panel();
    const { left, right, normal } = slider!;
    const idle = colors.slider;
    await page.evaluate(() => {
      const d = window.__xrDevice!;
      d.primaryInputMode = 'hand';
      d.hands.right!.poseId = 'point'; // index finger out, as one pokes
    });
    await until((s) => s.xr.hands.right.mode === 'hand', 'tracked hands');
    await frames(3);
    // Where the runtime puts the right index tip relative to the hand's position, read from an XRFrame's joint pose
    // (the hand's orientation stays as it is, so the offset holds wherever the hand goes).
    const tipOffset = await page.evaluate(async () => {
      const d = window.__xrDevice!;
      const session = d.activeSession!;
      const ref = await session.requestReferenceSpace('local-floor' as never);
      const hp = d.hands.right!.position;
      const tip = await new Promise<number[]>((res, rej) =>
        session.requestAnimationFrame((_t, frame) => {
          const src = Array.from(session.inputSources).find((x) => x.hand && x.handedness === 'right');
          const j = src?.hand?.get('index-finger-tip' as never);
          const pose = j && frame.getJointPose ? frame.getJointPose(j, ref) : undefined;
          if (!pose) return rej(new Error('no index-tip pose'));
          const p = pose.transform.position;
          res([p.x, p.y, p.z]);
        }),
      );
      return [tip[0] - hp.x, tip[1] - hp.y, tip[2] - hp.z];
    });
    const tipAt = async (p: readonly number[]) => {
      await page.evaluate(([x, y, z]) => window.__xrDevice!.hands.right!.position.set(x, y, z), [p[0] - tipOffset[0], p[1] - tipOffset[1], p[2] - tipOffset[2]]);
      await frames(3);
    };
    // Points at `depth` metres in front of the panel's plane (negative: behind it, the finger pressed in).
    const onTrack = (t: number, depth: number) => add(lerp(left, right, t), scale(normal, depth));
    const onButton = (name: string, depth: number) => add(buttons[name], scale(normal, depth));
    await tipAt(onTrack(0.6, 0.2)); // beyond the touch pointer's 10 cm hover sphere
    await frames(3);
    const before = await fold();
    expect((await panel()).colors.slider).toBe(idle);
    await tipAt(onTrack(0.6, 0.06)); // hovering 6 cm in front: lit, not pressed
    const hover = (await until((s) => s.xr.panel?.colors.slider !== idle, 'hover feedback on the poke')).xr.panel!.colors.slider;
    expect(await fold()).toBe(before);
    await tipAt(onTrack(0.6, -0.002)); // touching (2 mm in)
    await until((s) => s.foldPercent === 20, 'fold 20 % from the poke');
    expect(before).not.toBe(20);
    const pressed = (await panel()).colors.slider;
    expect(new Set([idle, hover, pressed]).size).toBe(3);
    await tipAt(onTrack(0.9, -0.002));
    await until((s) => s.foldPercent === 80, 'fold 80 % after sliding the finger');
    await tipAt(onTrack(0.9, 0.08)); // lifted (released past 3 cm + the 2 mm pressed in: the capture keeps that offset)
    await tipAt(onTrack(0.9, 0.2));
    await until((s) => s.history.last === 'fold' && s.xr.panel?.colors.slider === idle, 'the poke released and recorded');
    await frames(5);
    expect(await fold()).toBe(80);

    // A button: each tap (in and out again) on Strain toggles it once: off → on → off.
    const tapStrain = async () => {
      await tipAt(onButton('strain', 0.06));
      await tipAt(onButton('strain', -0.002));
      await tipAt(onButton('strain', 0.06)); // out of the 3 cm press distance, still over the button: released on it
      await tipAt(onButton('strain', 0.2));
    };
    const labels = async () => (await panel()).labels;
    expect(await labels()).toContain('Strain off');
    await tapStrain();
    await until((s) => (s.xr.panel?.labels ?? []).includes('Strain on'), 'strain on by a tap');
    await frames(5);
    expect(await labels()).toContain('Strain on');
    await tapStrain();
    await until((s) => (s.xr.panel?.labels ?? []).includes('Strain off'), 'strain off by a second tap');
    await page.evaluate(() => {
      const d = window.__xrDevice!;
      d.hands.right!.poseId = 'default';
      d.primaryInputMode = 'controller';
    });
    await until((s) => s.xr.hands.right.mode === 'controller', 'controllers back');
    expect(errors).toEqual([]);
  });

  test('undo restores the state before the last step exactly (positions, fold); redo the step after', async () => {
    await page.evaluate(() => window.origami!.loadExample('miura-ori'));
    await settle(3000);
    // Step 1: a grab. The right controller squeezes a corner, lifts it 5 cm, lets go (the solver paused: the state
    // recorded at the release is the state read right after it).
    const { world } = await worldPositions();
    await setController('right', world[0]);
    await waitHand('right', (x) => x.hover === 0, 'hover 0');
    await button('right', 'squeeze', 1);
    await waitHand('right', (x) => x.kind === 'pin', 'pin');
    const up = add(world[0], [0, 0.05, 0]);
    await setController('right', up);
    await waitHand('right', (x) => dist(x.point, up) < 1e-6, 'lifted');
    await frames(2);
    await settle(800);
    const size0 = (await stats()).history.size;
    await button('right', 'squeeze', 0);
    const g = await until((s) => s.history.size === size0 + 1 && s.history.last === 'grab' && s.pins === 0, 'the grab recorded');
    const afterGrab = await page.evaluate(() => window.origami!.positions());
    const foldAfterGrab = g.foldPercent;
    // Step 2: the slider (ray) to 0 %, then the sheet moves on.
    const { slider } = await panel();
    await aimRight(lerp(slider!.left, slider!.right, 0.5), slider!.normal);
    await button('right', 'trigger', 1);
    await until((s) => s.foldPercent === 0, 'fold 0 %');
    await button('right', 'trigger', 0);
    await until((s) => s.history.size === size0 + 2 && s.history.last === 'fold', 'the fold recorded');
    await settle(1500);
    const moved = await page.evaluate(() => window.origami!.positions());
    expect(moved).not.toEqual(afterGrab);
    expect(foldAfterGrab).not.toBe(0);
    // Undo with the panel's button (ray, trigger press and release).
    const undoAt = (await panel()).buttons.undo;
    await aimRight(undoAt, slider!.normal);
    await clickRight();
    await until((s) => s.history.index === g.history.index, 'undone');
    await frames(2);
    expect(await page.evaluate(() => window.origami!.positions())).toEqual(afterGrab); // bit-identical
    expect(await fold()).toBe(foldAfterGrab);
    // Redo: the fold step's state (recorded with the solver paused: the same positions, fold 0).
    const redoAt = (await panel()).buttons.redo;
    await aimRight(redoAt, slider!.normal);
    await clickRight();
    await until((s) => s.history.index === g.history.index + 1, 'redone');
    expect(await fold()).toBe(0);
    expect(await page.evaluate(() => window.origami!.positions())).toEqual(afterGrab);
    await aimRight([0, 2.5, 0.5], [0, 0, 1]);
    await page.evaluate(() => window.origami!.resume());
    expect(errors).toEqual([]);
  });

  test('the adaptive steps per frame at 72 Hz and 90 Hz: share of frames over the budget (reported, not asserted)', async () => {
    await page.evaluate(() => window.origami!.loadExample('miura-ori'));
    const lines: string[] = [];
    for (const rate of [72, 90]) {
      await page.evaluate((r) => window.__xrDevice!.activeSession!.updateTargetFrameRate(r), rate);
      await until((s) => Math.abs(s.xr.budgetMs - 1000 / rate) < 1e-9, `the ${rate} Hz budget`);
      const s = await until((x) => x.xr.budgetFrames >= 100, `100 frames at ${rate} Hz`, 70_000);
      const share = s.xr.overBudgetFrames / s.xr.budgetFrames;
      lines.push(
        `${rate} Hz: budget ${s.xr.budgetMs.toFixed(2)} ms, ${s.xr.overBudgetFrames}/${s.xr.budgetFrames} frames over ` +
          `(${(100 * share).toFixed(1)} %), mean frame ${s.xr.meanFrameMs?.toFixed(2)} ms, steps/frame ${s.xr.stepsPerFrame}`,
      );
      expect(s.xr.budgetFrames).toBeGreaterThanOrEqual(100);
      expect(s.xr.stepsPerFrame).toBeGreaterThan(0);
    }
    console.log(`[xr frame budget] ${lines.join('; ')}`);
    // Leave the session (and the solver paused) so the desktop page below has the cores.
    await page.evaluate(() => window.__xrDevice!.activeSession!.end());
    await until((s) => !s.xr.presenting, 'the session to end');
    await page.evaluate(() => window.origami!.pause());
    expect(errors).toEqual([]);
  });
});

describe('on the desktop', () => {
  test('Ctrl+Z undoes a fold step exactly, Ctrl+Shift+Z and the history folder redo/undo, a new step drops the redo', async () => {
    const t = await h.openPage('/index.html?solver=gpu');
    const p = t.page;
    const { stats: st, until: waitFor } = xrHelpers(() => p);
    const pos = () => p.evaluate(() => window.origami!.positions());
    await p.evaluate(() => window.origami!.ready());
    await p.evaluate(async () => {
      const o = window.origami!;
      await o.loadExample('miura-ori');
      await o.pause();
      await o.reset();
    });
    const loaded = await waitFor((s) => s.history.size === 1, 'a fresh history');
    const rest = await pos(); // the load's state: the rest shape
    await p.evaluate(() => window.origami!.step(1500));
    const beforeFold = await pos();
    await p.evaluate(() => window.origami!.setFoldPercent(20));
    await waitFor((s) => s.history.size === 2 && s.history.last === 'fold', 'the fold recorded after it settled');
    await p.evaluate(() => window.origami!.step(1500));
    expect(await pos()).not.toEqual(beforeFold);

    await p.locator('canvas').first().focus().catch(() => undefined);
    await p.keyboard.press('Control+z');
    await waitFor((s) => s.history.index === 0, 'undone');
    expect(await pos()).toEqual(rest);
    expect((await st()).foldPercent).toBe(loaded.foldPercent);

    await p.keyboard.press('Control+Shift+z');
    await waitFor((s) => s.history.index === 1, 'redone');
    expect(await pos()).toEqual(beforeFold);
    expect((await st()).foldPercent).toBe(20);

    await p.locator('#leva__root').getByRole('button', { name: 'undo', exact: true }).click();
    await waitFor((s) => s.history.index === 0, 'undone by the button');
    expect(await pos()).toEqual(rest);
    await p.locator('#leva__root').getByRole('button', { name: 'redo', exact: true }).click();
    await waitFor((s) => s.history.index === 1, 'redone by the button');
    await p.keyboard.press('Control+z');
    await waitFor((s) => s.history.index === 0, 'undone again');

    // A new step after undo starts a new branch: nothing to redo, Ctrl+Y leaves it.
    await p.evaluate(() => window.origami!.setFoldPercent(-30));
    await waitFor((s) => s.history.size === 2 && s.history.index === 1 && !s.history.canRedo, 'the new branch');
    await p.keyboard.press('Control+y');
    await p.waitForTimeout(200);
    const s = await st();
    expect(s.history.index).toBe(1);
    expect(s.foldPercent).toBe(-30);
    expect(t.errors).toEqual([]);
  });
});
