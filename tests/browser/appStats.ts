// window.origami.stats() from a test, and waiting on it: poll every 50 ms until a predicate holds, or fail with the
// last stats (so a timeout says what the app was doing). For app-level browser tests.
import type { Page } from 'playwright-core';

export type AppStats = Awaited<ReturnType<NonNullable<Window['origami']>['stats']>>;

export function appStats(page: Page): Promise<AppStats> {
  return page.evaluate(() => window.origami!.stats());
}

export async function untilStats(page: Page, pred: (s: AppStats) => boolean, what: string, timeoutMs = 60_000): Promise<AppStats> {
  const t0 = Date.now();
  for (;;) {
    const s = await appStats(page);
    if (pred(s)) return s;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}; stats: ${JSON.stringify({ ...s, warnings: undefined })}`);
    await new Promise((r) => setTimeout(r, 50));
  }
}
