// The canvas's MSAA follows app/display/antialias.ts: off on a software rasterizer (CI's SwiftShader is one), on when
// `?aa=1` asks for it. Read from the live context's attributes, which are what the browser actually granted.
import { afterAll, beforeAll, expect, test } from 'vitest';
import { startHarness, type Harness } from './harness.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

async function canvasAttributes(path: string) {
  const t = await h.openPage(path);
  try {
    await t.page.evaluate(() => window.origami!.ready());
    const r = await t.page.evaluate(() => {
      const gl = document.querySelector('canvas')!.getContext('webgl2')!; // the existing context, not a new one
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      return {
        antialias: gl.getContextAttributes()!.antialias,
        renderer: String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER)),
      };
    });
    expect(t.errors).toEqual([]);
    return r;
  } finally {
    await t.page.close();
  }
}

test('software rasterizer: no MSAA by default, MSAA with ?aa=1', async () => {
  const plain = await canvasAttributes('/index.html');
  expect(plain.renderer).toMatch(/swiftshader/i); // the premise: CI renders with SwiftShader
  expect(plain.antialias).toBe(false);
  const forced = await canvasAttributes('/index.html?aa=1');
  expect(forced.antialias).toBe(true);
});
