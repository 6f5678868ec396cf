// Helpers shared by the IWER browser tests (xr, xrBistable, xrPanel, xrScene): drive the emulated Quest 3's
// controllers through window.__xrDevice and read the app back through window.origami only.
import { afterAll, beforeAll } from 'vitest';
import type { Page } from 'playwright-core';
import { startHarness, type Harness, type TestPage } from './harness.ts';
import type { OrigamiApi } from '../../app/api/origamiApi.ts';

export type V3 = [number, number, number];
type Stats = Awaited<ReturnType<OrigamiApi['stats']>>;
export type HandStats = Stats['xr']['hands']['left'];

/** Pattern → world with the column-major matrix of worldMatrix(). */
export function toWorld(m: number[], p: readonly number[]): V3 {
  return [
    m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12],
    m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
    m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14],
  ];
}
export const dist = (a: readonly number[], b: readonly number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
export const add = (a: readonly number[], b: readonly number[]): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const scale = (a: readonly number[], k: number): V3 => [a[0] * k, a[1] * k, a[2] * k];
/** The unit quaternion turning +z onto the unit vector n (a controller's ray, −z, then points along −n). */
export function facing(n: readonly number[]): [number, number, number, number] {
  const [x, y, z, w] = [-n[1], n[0], 0, 1 + n[2]];
  const l = Math.hypot(x, y, z, w);
  return [x / l, y / l, z / l, w / l];
}

/** The page-bound helpers; `getPage` is read on every call, so a test file may open its page in beforeAll. */
export function xrHelpers(getPage: () => Page) {
  async function stats(): Promise<Stats> {
    return getPage().evaluate(() => window.origami!.stats());
  }
  /** Polls `pred` on stats() (evaluated in node) until it holds; fails with the last stats after `timeoutMs`. */
  async function until(pred: (s: Stats) => boolean, what: string, timeoutMs = 20_000) {
    const t0 = Date.now();
    for (;;) {
      const s = await stats();
      if (pred(s)) return s;
      if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}; xr stats: ${JSON.stringify(s.xr)}`);
      await new Promise((r) => setTimeout(r, 25));
    }
  }
  /** Waits for n XR frames to have passed (the app counts them). */
  async function frames(n: number) {
    const start = (await stats()).xr.frames;
    await until((s) => s.xr.frames >= start + n, `${n} XR frames`);
  }
  async function worldPositions(): Promise<{ world: V3[]; matrix: number[] }> {
    return getPage()
      .evaluate(async () => {
        const o = window.origami!;
        return { world: [] as [number, number, number][], matrix: await o.worldMatrix(), pattern: await o.positions() };
      })
      .then((r: any) => ({ matrix: r.matrix, world: r.pattern.map((p: number[]) => toWorld(r.matrix, p)) }));
  }
  /** Settles the sheet with the solver paused (frames still apply the XR pins): the test steps it itself. */
  async function settle(n: number) {
    await getPage().evaluate(async (k) => {
      await window.origami!.pause();
      await window.origami!.step(k);
    }, n);
  }
  async function setController(hand: 'left' | 'right', p: readonly number[]) {
    await getPage().evaluate(([hd, x, y, z]) => window.__xrDevice!.controllers[hd as 'left']!.position.set(x as number, y as number, z as number), [hand, ...p]);
  }
  async function button(hand: 'left' | 'right', id: 'squeeze' | 'trigger', v: number) {
    await getPage().evaluate(([hd, b, val]) => window.__xrDevice!.controllers[hd as 'left']!.updateButtonValue(b as string, val as number), [hand, id, v] as const);
  }
  async function waitHand(hand: 'left' | 'right', pred: (h: HandStats) => boolean, what: string) {
    return until((s) => pred(s.xr.hands[hand]), `${hand} hand: ${what}`);
  }
  /** Points the right controller's ray at `at` from `back` metres along `normal` (a panel control's front). */
  async function aimRight(at: readonly number[], normal: readonly number[], back = 0.3) {
    const p = add(at, scale(normal, back));
    const q = facing(normal);
    await getPage().evaluate(
      ([x, y, z, qx, qy, qz, qw]) => {
        const c = window.__xrDevice!.controllers.right!;
        c.position.set(x, y, z);
        c.quaternion.set(qx, qy, qz, qw);
      },
      [...p, ...q],
    );
    await frames(3);
  }
  /** A trigger press and release of the right controller inside the page, held for at least three XR frames and
   * 400 ms: longer than pointer-events' 300 ms click window, since a panel button must act on a slow, deliberate pull. */
  async function clickRight() {
    await getPage().evaluate(async () => {
      const d = window.__xrDevice!;
      const c = d.controllers.right!;
      const session = d.activeSession!;
      const frame = () => new Promise((r) => session.requestAnimationFrame(() => r(null)));
      c.updateButtonValue('trigger', 1);
      const pressedAt = performance.now();
      for (let i = 0; i < 3 || performance.now() - pressedAt < 400; i++) await frame();
      c.updateButtonValue('trigger', 0);
      for (let i = 0; i < 2; i++) await frame();
    });
  }
  return { stats, until, frames, worldPositions, settle, setController, button, waitHand, aimRight, clickRight };
}

/** The emulated-headset app page (?xr=emulate, GPU solver) for one test file, ready; opened before its tests. */
export function useXrPage(onReady: (t: TestPage, h: Harness) => void): void {
  let h: Harness | undefined;
  beforeAll(async () => {
    h = await startHarness();
    const t = await h.openPage('/index.html?xr=emulate&solver=gpu');
    await t.page.waitForFunction(() => !!window.origami && !!window.__xrDevice);
    await t.page.evaluate(() => window.origami!.ready());
    onReady(t, h);
  });
  afterAll(async () => {
    await h?.close();
  });
}
