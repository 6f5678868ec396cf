// The app (index.html, window.origami) for one test file: a harness and one page, ready (and paused unless asked
// otherwise), opened before the file's tests and closed after them. The app-level test files share this instead of
// repeating the hooks.
import { afterAll, beforeAll } from 'vitest';
import { startHarness, type Harness, type TestPage } from './harness';

export function useAppPage(onReady: (page: TestPage, harness: Harness) => void, options: { pause?: boolean } = {}): void {
  let h: Harness | undefined;
  beforeAll(async () => {
    h = await startHarness();
    const t = await h.openPage('/index.html');
    await t.page.evaluate(() => window.origami!.ready());
    if (options.pause ?? true) await t.page.evaluate(() => window.origami!.pause());
    onReady(t, h);
  });
  afterAll(async () => {
    await h?.close();
  });
}
