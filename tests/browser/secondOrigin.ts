// A second origin for embedding tests: a tiny server on another port of 127.0.0.1 that serves given pages, and the
// app's frame inside a page served from it.
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Frame, Page } from 'playwright-core';

export interface SecondOrigin {
  /** e.g. http://127.0.0.1:45678 */
  origin: string;
  close(): Promise<void>;
}

/** Serves `pages` (path → HTML) on a free port; every other path is 404. */
export async function startSecondOrigin(pages: Record<string, string>): Promise<SecondOrigin> {
  const server = createServer((req, res) => {
    const path = (req.url ?? '/').split('?')[0];
    if (Object.hasOwn(pages, path)) res.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8' }).end(pages[path]);
    else res.writeHead(404).end();
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  return {
    origin: `http://127.0.0.1:${(server.address() as AddressInfo).port}`,
    close: () => new Promise<void>((resolve) => server.close(() => resolve())),
  };
}

/** The app's frame (its index.html at `appBase`) inside an embedding page. */
export function appFrame(page: Page, appBase: string): Frame {
  const f = page.frames().find((fr) => fr.url().startsWith(`${appBase}/index.html`));
  if (!f) throw new Error(`no app frame; frames: ${page.frames().map((fr) => fr.url()).join(', ')}`);
  return f;
}
