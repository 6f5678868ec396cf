// The app (index.html, window.origami) for one test file: a harness and one page, ready (and paused unless asked
// otherwise), opened before the file's tests and closed after them. The app-level test files share this instead of
// repeating the hooks. The page is opened with `?solver=gpu` unless `path` says otherwise: under SwiftShader the app
// starts on the CPU worker (app/engine/defaultSolver.ts), and these tests are what keeps the GPU solver tested in CI.
import { afterAll, beforeAll } from 'vitest';
import type { Page } from 'playwright-core';
import { startHarness, type Harness, type TestPage } from './harness.ts';

/** The path the app tests open: the GPU solver, whatever the renderer. */
export const GPU_APP_PATH = '/index.html?solver=gpu';

export function useAppPage(
  onReady: (page: TestPage, harness: Harness) => void,
  options: { pause?: boolean; path?: string } = {},
): void {
  let h: Harness | undefined;
  beforeAll(async () => {
    h = await startHarness();
    const t = await h.openPage(options.path ?? GPU_APP_PATH);
    await t.page.evaluate(() => window.origami!.ready());
    if (options.pause ?? true) await t.page.evaluate(() => window.origami!.pause());
    onReady(t, h);
  });
  afterAll(async () => {
    await h?.close();
  });
}

/** Types the paper's front and back colours ('#rrggbb') into the panel's view folder (which must be open). */
export async function setPaperColours(page: Page, front: string, back: string): Promise<void> {
  for (const [id, hex] of [['view.paperFront', front], ['view.paperBack', back]]) {
    const input = page.locator(`#leva__root input[id="${id}"]`);
    await input.fill(hex);
    await input.press('Enter');
  }
}
