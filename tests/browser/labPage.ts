// The solver lab page (bench.html, window.lab) for one test file: a harness and the page, opened before the
// file's tests and closed after them. The GPU test files share this instead of repeating the hooks.
import { afterAll, beforeAll } from 'vitest';
import type { Page } from 'playwright-core';
import { startHarness, type Harness } from './harness';

export function useLabPage(onReady: (page: Page, errors: string[]) => void): void {
  let h: Harness | undefined;
  beforeAll(async () => {
    h = await startHarness();
    const { page, errors } = await h.openPage('/bench.html');
    await page.waitForFunction(() => !!window.lab);
    onReady(page, errors);
  });
  afterAll(async () => {
    await h?.close();
  });
}
