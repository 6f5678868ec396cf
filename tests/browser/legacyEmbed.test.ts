// The original Origami Simulator's embed protocol (app/api/legacyProtocol.ts): a page of another origin frames the
// app, waits for its { from: 'OrigamiSimulator', status: 'ready' }, pushes { op: 'importFold' } and { op: 'importSVG' }
// and a broken one; what the app shows is read in the app's frame (same origin as window.origami).
import { afterAll, beforeAll, expect, test } from 'vitest';
import { startHarness, type Harness } from './harness.ts';
import { appFrame, startSecondOrigin, type SecondOrigin } from './secondOrigin.ts';
import { SQUARE } from './squareFold.ts';

/** Frames the app and keeps every message its frame posts; `ready()` resolves at the first ready message. */
const EMBEDDER = `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><title>legacy embedder</title><body><script>
const seen = [];
let frameWin = null;
let onReady = null;
const readyP = new Promise((r) => (onReady = r));
addEventListener('message', (ev) => {
  if (ev.source !== frameWin) return;
  seen.push(ev.data);
  if (ev.data && ev.data.from === 'OrigamiSimulator' && ev.data.status === 'ready') onReady();
});
function frameApp(src) {
  const f = document.createElement('iframe');
  f.src = src; f.width = 400; f.height = 300; f.allow = 'xr-spatial-tracking';
  document.body.append(f);
  frameWin = f.contentWindow;
}
function send(msg) { frameWin.postMessage(msg, '*'); }
function ready() { return readyP.then(() => seen.slice()); }
</script></body>`;

type EmbedderWindow = Window & { frameApp(src: string): void; send(msg: unknown): void; ready(): Promise<unknown[]> };

/** Two crease lines crossing in a 100 × 100 square: 4 corners, 4 ends on the sides and the crossing, 9 vertices. */
const CROSS_SVG = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <rect x="0" y="0" width="100" height="100" stroke="#000" fill="none"/>
  <line x1="50" y1="0" x2="50" y2="100" stroke="#00f"/>
  <line x1="0" y1="50" x2="100" y2="50" stroke="#f00"/>
</svg>`;

let h: Harness;
let other: SecondOrigin;

beforeAll(async () => {
  h = await startHarness();
  other = await startSecondOrigin({ '/embedder.html': EMBEDDER });
});

afterAll(async () => {
  await h?.close();
  await other?.close();
});

test('a cross-origin parent gets ready, pushes importFold and importSVG, and a broken message goes to the banner', async () => {
  const page = await h.browser.newPage({ viewport: { width: 800, height: 600 } });
  const errors: string[] = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(`console: ${m.text()}`));
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  try {
    await page.goto(`${other.origin}/embedder.html`, { waitUntil: 'load' });
    const seen = await page.evaluate(async (src) => {
      const w = window as unknown as EmbedderWindow;
      w.frameApp(src);
      return w.ready();
    }, `${h.baseUrl}/index.html?pattern=square-base&solver=gpu`);
    expect(seen).toEqual([{ from: 'OrigamiSimulator', status: 'ready' }]);
    const app = appFrame(page, h.baseUrl);
    const stats = () => app.evaluate(() => window.origami!.stats());
    // Ready comes once the start pattern shows, so what is pushed now is not replaced by it.
    expect((await stats()).pattern).toMatch(/square-base/);

    await page.evaluate((fold) => (window as unknown as EmbedderWindow).send({ op: 'importFold', fold }), { ...SQUARE, file_title: 'five' });
    await expect.poll(async () => (await stats()).pattern, { timeout: 30_000 }).toBe('five.fold');
    expect((await stats()).nodes).toBe(5);

    await page.evaluate((svg) => (window as unknown as EmbedderWindow).send({ op: 'importSVG', svg, filename: 'cross' }), CROSS_SVG);
    await expect.poll(async () => (await stats()).pattern, { timeout: 30_000 }).toBe('cross.svg');
    expect((await stats()).nodes).toBe(9);
    expect((await stats()).lastError).toBeNull();

    // No reply channel: a broken message shows on the app's banner, and the pattern stays.
    await page.evaluate(() => (window as unknown as EmbedderWindow).send({ op: 'importSVG', svg: 42 }));
    const banner = app.getByTestId('error-banner');
    await expect.poll(() => banner.isVisible(), { timeout: 30_000 }).toBe(true);
    expect(await banner.innerText()).toMatch(/importSVG message: "svg" must be the SVG file as a non-empty string/);
    expect((await stats()).nodes).toBe(9);
    // The app's own { id, method, args } protocol still answers beside it.
    const reply = await page.evaluate(
      () =>
        new Promise((resolve) => {
          addEventListener('message', (ev) => ev.data && ev.data.id === 'still' && resolve(ev.data));
          (window as unknown as EmbedderWindow).send({ id: 'still', method: 'ready', args: [] });
        }),
    );
    expect(reply).toEqual({ id: 'still' });
    expect(errors).toEqual([]);
  } finally {
    await page.close();
  }
});
