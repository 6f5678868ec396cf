// The one way browser tests reach the app: the production build (dist/, made by `vite build` in the
// `test:browser` script) served by vite's preview server on 127.0.0.1 at a free port, driven through
// playwright-core with the system Chromium (SwiftShader WebGL2, no GPU needed).
//
//   const h = await startHarness();
//   const { page, errors } = await h.openPage('/index.html');
//   ...; expect(errors).toEqual([]);
//   await h.screenshot(page, 'default-view');   // → test-artifacts/default-view.png
//   await h.close();
import { existsSync, mkdirSync } from 'node:fs';
import type { AddressInfo } from 'node:net';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { inflateSync } from 'node:zlib';
import { chromium, type Browser, type Page } from 'playwright-core';
import { preview, type PreviewServer } from 'vite';

const repoRoot = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
export const artifactsDir = resolve(repoRoot, 'test-artifacts');

/** Chromium flags: SwiftShader's software WebGL2 (no GPU needed), and no background dialling out (the machines are offline). */
export const CHROMIUM_FLAGS: readonly string[] = [
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-sync',
  '--disable-quic',
  '--disable-background-networking',
  '--disable-component-update',
  '--no-first-run',
];

export interface HarnessOptions {
  /** Extra Chromium flags (e.g. '--disable-blink-features=WebXR' for IWER route A). */
  extraArgs?: string[];
  /** Viewport of every page; 800×600 by default (small: SwiftShader renders on the CPU). */
  viewport?: { width: number; height: number };
}

export interface TestPage {
  page: Page;
  /** Console errors and uncaught page errors, in order; tests assert this is empty. */
  errors: string[];
}

export interface Harness {
  /** e.g. http://127.0.0.1:41234 (no trailing slash). */
  readonly baseUrl: string;
  readonly browser: Browser;
  /** Opens `path` (relative to the served dist/, e.g. '/index.html?pattern=x') and waits for the load event. */
  openPage(path: string): Promise<TestPage>;
  /** Writes test-artifacts/<name>.png and returns the PNG bytes. */
  screenshot(page: Page, name: string): Promise<Buffer>;
  close(): Promise<void>;
}

/**
 * A page.evaluate still pending after this long fails its test with a message naming the script it waited on, well
 * before vitest's per-test limit and the runner's per-file one. BROWSER_EVALUATE_LIMIT_S overrides it.
 */
export const EVALUATE_LIMIT_MS = Number(process.env.BROWSER_EVALUATE_LIMIT_S ?? 120) * 1000;

/** Puts the EVALUATE_LIMIT_MS bound on every page.evaluate of `page`; `slowest` keeps the longest one taken. */
function boundEvaluate(page: Page, slowest: { ms: number; script: string }): void {
  const evaluate = page.evaluate.bind(page) as (fn: unknown, arg?: unknown) => Promise<unknown>;
  const bounded = (fn: unknown, arg?: unknown): Promise<unknown> => {
    const script = String(fn).replace(/\s+/g, ' ').slice(0, 200);
    const t0 = Date.now();
    let timer: ReturnType<typeof setTimeout> | undefined;
    const limit = new Promise<never>((_, reject) => {
      timer = setTimeout(
        () => reject(new Error(`page.evaluate still pending after ${EVALUATE_LIMIT_MS / 1000} s, waiting on: ${script}`)),
        EVALUATE_LIMIT_MS,
      );
    });
    return Promise.race([evaluate(fn, arg), limit]).finally(() => {
      clearTimeout(timer);
      const ms = Date.now() - t0;
      if (ms > slowest.ms) Object.assign(slowest, { ms, script });
    });
  };
  page.evaluate = bounded as Page['evaluate'];
}

export function chromiumPath(): string {
  return process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
}

export async function startHarness(options: HarnessOptions = {}): Promise<Harness> {
  const exe = chromiumPath();
  // Fail loudly, never skip: a browser test that silently does nothing is worse than a red one.
  if (!existsSync(exe)) {
    throw new Error(
      `Chromium not found at ${exe}. Install it (Debian: apt-get install -y chromium) ` +
        'or set CHROMIUM_PATH to a Chromium/Chrome executable.',
    );
  }
  const distDir = resolve(repoRoot, 'dist');
  if (!existsSync(resolve(distDir, 'index.html'))) {
    throw new Error(`No production build at ${distDir}: run \`npx vite build\` (npm run test:browser does it).`);
  }

  const server: PreviewServer = await preview({
    root: repoRoot,
    logLevel: 'error',
    preview: { host: '127.0.0.1', port: 0, strictPort: true, open: false },
  });
  const address = server.httpServer.address() as AddressInfo | null;
  if (!address || typeof address === 'string') {
    await closeServer(server);
    throw new Error('vite preview did not report a TCP address');
  }
  const baseUrl = `http://127.0.0.1:${address.port}`;

  let browser: Browser;
  try {
    browser = await chromium.launch({
      executablePath: exe,
      headless: true,
      args: [...CHROMIUM_FLAGS, ...(options.extraArgs ?? [])],
    });
  } catch (e) {
    await closeServer(server);
    throw new Error(
      `Could not launch Chromium at ${exe} (set CHROMIUM_PATH to another build?): ${(e as Error).message}`,
    );
  }
  const viewport = options.viewport ?? { width: 800, height: 600 };
  const pages: Page[] = [];
  const slowest = { ms: 0, script: '' };

  return {
    baseUrl,
    browser,
    async openPage(path: string): Promise<TestPage> {
      const page = await browser.newPage({ viewport });
      boundEvaluate(page, slowest);
      pages.push(page);
      const errors: string[] = [];
      page.on('console', (msg) => {
        if (msg.type() === 'error') errors.push(`console: ${msg.text()}`);
      });
      page.on('pageerror', (err) => errors.push(`pageerror: ${err.message}`));
      page.on('requestfailed', (req) => errors.push(`requestfailed: ${req.url()} ${req.failure()?.errorText ?? ''}`));
      const url = baseUrl + (path.startsWith('/') ? path : `/${path}`);
      const response = await page.goto(url, { waitUntil: 'load' });
      if (!response || !response.ok()) {
        throw new Error(`GET ${url} answered ${response ? response.status() : 'nothing'}`);
      }
      return { page, errors };
    },
    async screenshot(page: Page, name: string): Promise<Buffer> {
      mkdirSync(artifactsDir, { recursive: true });
      return page.screenshot({ path: resolve(artifactsDir, `${name}.png`) });
    },
    async close(): Promise<void> {
      // How near the bound the file came: what to look at before raising EVALUATE_LIMIT_MS.
      if (slowest.ms > 0) console.log(`[harness] slowest page.evaluate ${(slowest.ms / 1000).toFixed(1)} s: ${slowest.script.slice(0, 100)}`);
      for (const p of pages) await p.close().catch(() => undefined);
      await browser.close().catch(() => undefined);
      await closeServer(server);
    },
  };
}

async function closeServer(server: PreviewServer): Promise<void> {
  await server.close().catch(() => undefined);
}

/** Decoded 8-bit RGBA image, row-major from the top-left. */
export interface RgbaImage {
  width: number;
  height: number;
  data: Uint8Array;
}

/**
 * Decodes the PNGs Chromium writes (8-bit RGB or RGBA, non-interlaced) so tests can judge pixels in node
 * without an image package. Anything else throws: tests should know they cannot read it.
 */
export function decodePng(png: Uint8Array): RgbaImage {
  const sig = [137, 80, 78, 71, 13, 10, 26, 10];
  for (let i = 0; i < 8; i++) if (png[i] !== sig[i]) throw new Error('decodePng: not a PNG');
  const view = new DataView(png.buffer, png.byteOffset, png.byteLength);
  let width = 0;
  let height = 0;
  let channels = 0;
  const idat: Uint8Array[] = [];
  for (let off = 8; off + 8 <= png.length; ) {
    const len = view.getUint32(off);
    const type = String.fromCharCode(png[off + 4], png[off + 5], png[off + 6], png[off + 7]);
    const body = png.subarray(off + 8, off + 8 + len);
    if (type === 'IHDR') {
      width = view.getUint32(off + 8);
      height = view.getUint32(off + 12);
      const depth = body[8];
      const colorType = body[9];
      const interlace = body[12];
      if (depth !== 8 || (colorType !== 2 && colorType !== 6) || interlace !== 0) {
        throw new Error(`decodePng: unsupported PNG (bit depth ${depth}, colour type ${colorType}, interlace ${interlace})`);
      }
      channels = colorType === 6 ? 4 : 3;
    } else if (type === 'IDAT') idat.push(body);
    else if (type === 'IEND') break;
    off += 12 + len;
  }
  if (!channels) throw new Error('decodePng: no IHDR');
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const rows = new Uint8Array(stride * height);
  // Undo the per-row filters (PNG spec §9): None, Sub, Up, Average, Paeth.
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = y * (stride + 1) + 1;
    const dst = y * stride;
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? rows[dst + x - channels] : 0;
      const b = y > 0 ? rows[dst + x - stride] : 0;
      const c = x >= channels && y > 0 ? rows[dst + x - stride - channels] : 0;
      let pred = 0;
      if (filter === 1) pred = a;
      else if (filter === 2) pred = b;
      else if (filter === 3) pred = (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a);
        const pb = Math.abs(p - b);
        const pc = Math.abs(p - c);
        pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      } else if (filter !== 0) throw new Error(`decodePng: bad filter ${filter} on row ${y}`);
      rows[dst + x] = (raw[src + x] + pred) & 255;
    }
  }
  if (channels === 4) return { width, height, data: rows };
  const data = new Uint8Array(width * height * 4);
  for (let i = 0, j = 0; i < rows.length; i += 3, j += 4) {
    data[j] = rows[i];
    data[j + 1] = rows[i + 1];
    data[j + 2] = rows[i + 2];
    data[j + 3] = 255;
  }
  return { width, height, data };
}
