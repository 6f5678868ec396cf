// `npx vite build && npx tsx docs/screenshots/take.ts`: the README's screenshots, taken from the production build in
// headless Chromium (SwiftShader) through window.origami and the panel, as a user would set them up.
import { writeFileSync } from 'node:fs';
import { startHarness } from '../../tests/browser/harness.ts';

const h = await startHarness();
try {
  const { page } = await h.openPage('/index.html?solver=gpu');
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.evaluate(() => window.origami!.ready());
  // The crane at 100 % with self-contact: no layer passes through another.
  await page.evaluate(async () => {
    const o = window.origami!;
    await o.pause();
    await o.loadExample('crane');
    await o.setContact({ enabled: true, thickness: 0.005 });
    for (let k = 1; k <= 20; k++) {
      await o.setFoldPercent(5 * k);
      await o.step(1000);
    }
  });
  await page.locator('#leva__root').getByText('view', { exact: true }).click();
  await page.locator('#leva__root').getByText('iso', { exact: true }).click();
  await page.waitForTimeout(500);
  writeFileSync('docs/screenshots/crane-contact.png', await page.screenshot());
} finally {
  await h.close();
}
