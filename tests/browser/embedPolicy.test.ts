// The embedding policy of the postMessage bridge (app/api/README.md, "Embedding policy") and the CSP, against the
// production build. The app is served by the harness (http://127.0.0.1:A); embedding pages come from a second
// server on another port (http://127.0.0.1:B: another origin), or, for the same-origin case, are answered by
// Playwright at a URL of the app's origin (dist/ is the build's, not the tests'). What the pages pushed is checked
// from the app side: Playwright evaluates in the app's frame or window, where window.origami is same-origin.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { startHarness, type Harness } from './harness.ts';
import { appFrame as appFrameOf, startSecondOrigin, type SecondOrigin } from './secondOrigin.ts';
import { SQUARE } from './squareFold.ts';

/**
 * The embedding page: frames or opens the app and calls it with `{ id, method, args }`. Every call gives up after
 * `ms` instead of hanging; `answering()` asks `ready` until the app's listener exists (earlier messages are lost).
 */
const EMBEDDER = `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><title>embedder</title><body><script>
let next = 1;
let target = null;
function frameApp(src) {
  document.querySelectorAll('iframe.app').forEach((f) => f.remove());
  const f = document.createElement('iframe');
  f.className = 'app'; f.src = src; f.width = 400; f.height = 300;
  f.allow = 'xr-spatial-tracking'; // what an embedder that wants VR grants; without it the app's XR probe logs an error
  document.body.append(f);
  target = f.contentWindow;
}
function openApp(src) { target = window.open(src, '_blank'); return target !== null; }
function call(method, args = [], ms = 60000) {
  return new Promise((resolve, reject) => {
    const id = 'embedder-' + next++;
    const timer = setTimeout(() => { removeEventListener('message', on); reject(new Error('no reply to ' + method + ' in ' + ms + ' ms')); }, ms);
    function on(ev) {
      if (ev.source !== target || !ev.data || ev.data.id !== id) return;
      clearTimeout(timer);
      removeEventListener('message', on);
      resolve(ev.data);
    }
    addEventListener('message', on);
    target.postMessage({ id, method, args }, '*');
  });
}
async function answering() {
  for (let i = 0; ; i++) {
    try { return await call('ready', [], 500); } catch (e) { if (i > 180) throw e; }
  }
}
</script></body>`;

type Reply = { id: string; result?: unknown; error?: string };
type EmbedderWindow = Window & {
  frameApp(src: string): void;
  openApp(src: string): boolean;
  call(method: string, args?: unknown[], ms?: number): Promise<Reply>;
  answering(): Promise<Reply>;
};

let h: Harness;
let other: SecondOrigin;
/** The second origin, e.g. http://127.0.0.1:45678. */
let otherOrigin = '';

beforeAll(async () => {
  h = await startHarness();
  other = await startSecondOrigin({ '/embedder.html': EMBEDDER });
  otherOrigin = other.origin;
});

afterAll(async () => {
  await h?.close();
  await other?.close();
});

/** A fresh page (own context) at `url`, collecting console errors of it and its frames. */
async function openEmbedder(url: string, prepare?: (page: Page) => Promise<void>): Promise<{ page: Page; errors: string[] }> {
  const page = await h.browser.newPage({ viewport: { width: 800, height: 600 } });
  const errors: string[] = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(`console: ${m.text()}`));
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  if (prepare) await prepare(page);
  await page.goto(url, { waitUntil: 'load' });
  return { page, errors };
}

/** The app's frame inside an embedder page. */
const appFrame = (page: Page) => appFrameOf(page, h.baseUrl);

/** Methods that read the user's work or run long, with arguments that would succeed for an allowed caller. */
const GATED: [string, unknown[]][] = [
  ['positions', []],
  ['stats', []],
  ['screenPoint', [0]],
  ['worldMatrix', []],
  ['step', [10]],
  ['setParams', [{ EA: 20 }]],
  ['setStepsPerFrame', [5]],
  ['pin', [0, [0, 0, 0]]],
];

const escapeRe = (s: string) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

describe('embedding policy', () => {
  test('a cross-origin parent pushes and views but cannot read, also when it names itself in ?allowOrigin=; other windows are ignored', async () => {
    const { page, errors } = await openEmbedder(`${otherOrigin}/embedder.html`);
    try {
      // The framing page writes the URL: it tries to grant itself reads through ?allowOrigin=.
      const src = `${h.baseUrl}/index.html?pattern=square-base&solver=gpu&allowOrigin=${encodeURIComponent(otherOrigin)}`;
      const r = await page.evaluate(
        async ({ src, gated, text }) => {
          const w = window as unknown as EmbedderWindow;
          w.frameApp(src);
          await w.answering();
          const open = {
            pause: await w.call('pause'),
            fold: await w.call('setFoldPercent', [42]),
            strain: await w.call('setStrain', [false]),
            unknown: await w.call('explode'),
          };
          const refused: Record<string, Reply> = {};
          for (const [method, args] of gated) refused[method] = await w.call(method, args);
          // 17 MiB of text: over the 16 MiB a message may carry.
          const huge = await w.call('load', ['x'.repeat(17 * 2 ** 20)]);
          const load = await w.call('load', [text]);
          return { open, refused, huge, load };
        },
        { src, gated: GATED, text: JSON.stringify(SQUARE) },
      );
      expect(r.open.pause.error).toBeUndefined();
      expect(r.open.fold.error).toBeUndefined();
      expect(r.open.strain.error).toBeUndefined();
      expect(r.open.unknown.error).toMatch(/unknown method "explode"/);
      for (const [method] of GATED) {
        expect(r.refused[method].result).toBeUndefined();
        expect(r.refused[method].error).toMatch(new RegExp(`^${method}: refused for origin ${escapeRe(otherOrigin)}:`));
      }
      expect(r.huge.error).toMatch(/^load: the pattern text is 17\.0 MiB .*at most 16\.0 MiB/);
      expect(r.load.error).toBeUndefined();
      expect(r.load.result).toMatchObject({ nodes: 5, faces: 4 });

      // A window that neither framed nor opened the app (a sibling frame of the same origin as the parent) is not
      // answered and changes nothing. Its message is sent before the parent's `ready`, which then gets its reply.
      const sibling = await page.evaluate(async () => {
        const w = window as unknown as EmbedderWindow;
        const f = document.createElement('iframe');
        f.srcdoc = '<p>sibling</p>';
        const loaded = new Promise((res) => (f.onload = res));
        document.body.append(f);
        await loaded;
        const sw = f.contentWindow as Window & { replies: unknown[] };
        sw.replies = [];
        sw.addEventListener('message', (ev) => sw.replies.push(ev.data));
        // Runs in the sibling's realm, so the app sees the sibling as the source.
        (sw as unknown as { eval(s: string): void }).eval(
          "parent.document.querySelector('iframe.app').contentWindow.postMessage({ id: 'sibling', method: 'loadExample', args: ['crane'] }, '*')",
        );
        const after = await w.call('ready');
        return { after, replies: sw.replies };
      });
      expect(sibling.after.error).toBeUndefined();
      expect(sibling.replies).toEqual([]);

      // The app shows what the parent pushed, at the fold it set; the sibling's example never loaded.
      const app = await appFrame(page).evaluate(() => window.origami!.stats());
      expect(app.nodes).toBe(5);
      expect(app.pattern).toBe('pattern');
      expect(app.foldPercent).toBe(42);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  test('an origin the deployment allows reads; a message step is chunked and takes exactly n steps; ?allowOrigin= narrows', async () => {
    // The deployment's allow-list in the served page (a host that edited index.html), for this test's second origin.
    const { page, errors } = await openEmbedder(`${otherOrigin}/embedder.html`, async (p) => {
      await p.route(
        (url) => url.href.startsWith(`${h.baseUrl}/index.html`),
        async (route) => {
          const response = await route.fetch();
          const body = (await response.text()).replace('<head>', `<head><meta name="origami-allowed-origins" content="${otherOrigin}">`);
          await route.fulfill({ response, body });
        },
      );
    });
    try {
      const src = `${h.baseUrl}/index.html?pattern=square-base&solver=gpu`;
      await page.evaluate(async (src) => {
        const w = window as unknown as EmbedderWindow;
        w.frameApp(src);
        await w.answering();
        const p = await w.call('pause');
        if (p.error) throw new Error(p.error);
      }, src);
      // App side: on the step message, queue a task that reads the step count; it runs between two chunks.
      await appFrame(page).evaluate(() => {
        const w = window as unknown as { midStep?: Promise<number> };
        addEventListener('message', (ev) => {
          if (ev.data?.method !== 'step' || w.midStep) return;
          w.midStep = new Promise((resolve) => {
            const ch = new MessageChannel();
            ch.port1.onmessage = () => resolve(window.origami!.stats().then((s) => s.stepsTotal));
            ch.port2.postMessage(null);
          });
        });
      });
      const r = await page.evaluate(async () => {
        const w = window as unknown as EmbedderWindow;
        const before = await w.call('stats');
        const step = await w.call('step', [5000]);
        const after = await w.call('stats');
        return {
          before,
          step,
          after,
          positions: await w.call('positions'),
          matrix: await w.call('worldMatrix'),
          tooMany: await w.call('step', [1_000_001]),
        };
      });
      const mid = await appFrame(page).evaluate(() => (window as unknown as { midStep: Promise<number> }).midStep);
      for (const k of ['before', 'step', 'after', 'positions', 'matrix'] as const) expect(r[k].error).toBeUndefined();
      const s0 = r.before.result as { stepsTotal: number; nodes: number; pattern: string };
      const s1 = r.after.result as { stepsTotal: number };
      expect(s0.pattern).toBe('square-base.fold');
      // Paused: exactly the 5000 asked for, and the read between chunks saw a part of them (not 0, not all).
      expect(s1.stepsTotal - s0.stepsTotal).toBe(5000);
      expect(mid).toBeGreaterThan(s0.stepsTotal);
      expect(mid).toBeLessThan(s0.stepsTotal + 5000);
      expect((r.positions.result as number[][]).length).toBe(s0.nodes);
      expect((r.matrix.result as number[]).length).toBe(16);
      expect(r.tooMany.error).toMatch(/^step: a message may ask for at most 1000000 steps, got 1000001/);

      // The URL can only narrow the deployment's list: naming another origin there shuts this one out.
      const narrowed = await page.evaluate(async (src) => {
        const w = window as unknown as EmbedderWindow;
        w.frameApp(`${src}&allowOrigin=${encodeURIComponent('https://elsewhere.example')}`);
        await w.answering();
        return { stats: await w.call('stats'), fold: await w.call('setFoldPercent', [10]) };
      }, src);
      expect(narrowed.stats.error).toMatch(new RegExp(`^stats: refused for origin ${escapeRe(otherOrigin)}:`));
      expect(narrowed.fold.error).toBeUndefined();
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  test('a same-origin parent reads', async () => {
    // The embedder answered by Playwright at a URL of the app's origin (the served dist/ has no such page).
    const { page, errors } = await openEmbedder(`${h.baseUrl}/embedder.html`, async (p) => {
      await p.route(`${h.baseUrl}/embedder.html`, (route) => route.fulfill({ contentType: 'text/html', body: EMBEDDER }));
    });
    try {
      const r = await page.evaluate(async () => {
        const w = window as unknown as EmbedderWindow;
        w.frameApp('/index.html?pattern=square-base&solver=gpu');
        await w.answering();
        await w.call('pause');
        return { stats: await w.call('stats'), positions: await w.call('positions'), step: await w.call('step', [10]) };
      });
      expect(r.stats.error).toBeUndefined();
      expect(r.step.error).toBeUndefined();
      const nodes = (r.stats.result as { nodes: number }).nodes;
      expect(nodes).toBeGreaterThan(3);
      expect((r.positions.result as number[][]).length).toBe(nodes);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  test('a cross-origin opener pushes a pattern that then shows; it cannot read it back', async () => {
    const { page, errors } = await openEmbedder(`${otherOrigin}/embedder.html`);
    let popup: Page | undefined;
    const popupErrors: string[] = [];
    try {
      const opened = page.waitForEvent('popup');
      expect(await page.evaluate((src) => (window as unknown as EmbedderWindow).openApp(src), `${h.baseUrl}/index.html?solver=gpu`)).toBe(true);
      popup = await opened;
      popup.on('console', (m) => m.type() === 'error' && popupErrors.push(`console: ${m.text()}`));
      popup.on('pageerror', (e) => popupErrors.push(`pageerror: ${e.message}`));
      const r = await page.evaluate(async (text) => {
        const w = window as unknown as EmbedderWindow;
        await w.answering();
        return { pause: await w.call('pause'), load: await w.call('load', [text, 'fold']), positions: await w.call('positions') };
      }, JSON.stringify(SQUARE));
      expect(r.pause.error).toBeUndefined();
      expect(r.load.result).toMatchObject({ nodes: 5, faces: 4 });
      expect(r.positions.error).toMatch(new RegExp(`^positions: refused for origin ${escapeRe(otherOrigin)}:`));
      // App side: the pushed square is the model, vertex by vertex at the file's coordinates (paused: at rest).
      const app = await popup.evaluate(async () => {
        const o = window.origami!;
        // The app's own window posting to itself is its own origin: every method answers.
        const self = await new Promise<Reply>((resolve) => {
          addEventListener('message', function on(ev) {
            if (ev.data?.id !== 'self' || !('result' in ev.data || 'error' in ev.data)) return;
            removeEventListener('message', on);
            resolve(ev.data);
          });
          postMessage({ id: 'self', method: 'stats', args: [] }, location.origin);
        });
        return { stats: await o.stats(), positions: await o.positions(), self };
      });
      expect(app.stats.nodes).toBe(5);
      expect(app.stats.pattern).toBe('pattern.fold');
      app.positions.forEach((p, i) => {
        expect(Math.abs(p[0] - SQUARE.vertices_coords[i][0])).toBeLessThan(1e-6);
        expect(Math.abs(p[1] - SQUARE.vertices_coords[i][1])).toBeLessThan(1e-6);
      });
      expect(app.self.error).toBeUndefined();
      expect((app.self.result as { nodes: number }).nodes).toBe(5);
      expect(errors).toEqual([]);
      expect(popupErrors).toEqual([]);
    } finally {
      await popup?.close();
      await page.close();
    }
  });

  test('the CSP is in force: served as a header and a meta tag, an injected inline script is refused, the app runs with no violation', async () => {
    const response = await fetch(`${h.baseUrl}/index.html`);
    const header = response.headers.get('content-security-policy') ?? '';
    expect(header).toMatch(/script-src 'self' 'wasm-unsafe-eval';/);
    expect(await response.text()).toMatch(/<meta http-equiv="Content-Security-Policy" content="default-src 'self'; script-src 'self' 'wasm-unsafe-eval';/);
    const page = await h.browser.newPage({ viewport: { width: 800, height: 600 } });
    try {
      const errors: string[] = [];
      page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
      page.on('pageerror', (e) => errors.push(e.message));
      await page.addInitScript(() => {
        const w = window as unknown as { violations: string[] };
        w.violations = [];
        document.addEventListener('securitypolicyviolation', (e) => w.violations.push(`${e.effectiveDirective} ${e.blockedURI}`));
      });
      // The default start: the settle CPU worker under SwiftShader (a module worker), then the GPU solver.
      await page.goto(`${h.baseUrl}/index.html`, { waitUntil: 'load' });
      const r = await page.evaluate(async () => {
        const o = window.origami!;
        await o.ready();
        await o.loadExample('crane');
        await o.step(20);
        const worker = (await o.stats()).solverChoice;
        await o.setSolver('gpu');
        await o.step(20);
        const w = window as unknown as { violations: string[]; injected?: boolean };
        const clean = [...w.violations];
        const refused = new Promise((res) => document.addEventListener('securitypolicyviolation', res, { once: true }));
        const s = document.createElement('script');
        s.textContent = 'window.injected = true;';
        document.head.append(s);
        await refused;
        return { worker, clean, injected: w.injected === true, violations: w.violations, lastError: (await o.stats()).lastError };
      });
      expect(r.worker).toBe('cpu-settle-worker');
      expect(r.clean).toEqual([]);
      expect(r.lastError).toBeNull();
      expect(r.injected).toBe(false);
      // The header and the meta are two policies: each may report the refused script (a violation, a console line).
      expect(r.violations.length).toBeGreaterThan(0);
      for (const v of r.violations) expect(v).toBe('script-src-elem inline');
      for (const e of errors) expect(e).toMatch(/Executing inline script violates the following Content Security Policy/);
    } finally {
      await page.close();
    }
  });
});
