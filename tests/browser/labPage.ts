// The solver lab page (bench.html, window.lab) for one test file: a harness and the page, opened before the
// file's tests and closed after them. The GPU test files share this instead of repeating the hooks.
import { afterAll, beforeAll } from 'vitest';
import { startHarness, type Harness, type TestPage } from './harness.ts';

/** The file's page and the errors it logged; read them inside tests (the page opens in `beforeAll`). */
export function useLabPage(): TestPage {
  let h: Harness | undefined;
  let opened: TestPage | undefined;
  beforeAll(async () => {
    h = await startHarness();
    const t = await h.openPage('/bench.html');
    await t.page.waitForFunction(() => !!window.lab);
    opened = t;
  });
  afterAll(async () => {
    await h?.close();
  });
  const open = (): TestPage => {
    if (!opened) throw new Error('the lab page is not open yet: use it inside a test, after beforeAll');
    return opened;
  };
  return {
    get page() {
      return open().page;
    },
    get errors() {
      return open().errors;
    },
  };
}
