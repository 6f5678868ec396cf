// The record panel writes frame-exact GIF and WebM files of the fold (one solver state per frame), read back here by
// independent parsers (tests/unit/export/mediaParse.ts); Cancel downloads nothing and restores the fold and pause.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { parseGif, parseWebm } from '../unit/export/mediaParse.ts';
import { artifactsDir, startHarness, type Harness, type TestPage } from './harness.ts';

let h: Harness;
let t: TestPage;
const downloads: string[] = [];

beforeAll(async () => {
  h = await startHarness();
  t = await h.openPage('/index.html?pattern=waterbomb-base&solver=gpu');
  await t.page.evaluate(() => window.origami!.ready());
  await t.page.evaluate(async () => {
    await window.origami!.pause();
    await window.origami!.setFoldPercent(40);
  });
  t.page.on('download', (d) => downloads.push(d.suggestedFilename()));
  await t.page.locator('#leva__root').getByText('record', { exact: true }).click();
});
afterAll(async () => {
  await h?.close();
});

const panel = () => t.page.locator('#leva__root');

async function setNumber(key: string, value: number): Promise<void> {
  const input = panel().locator(`input[id="record.${key}"]`);
  await input.fill(String(value));
  await input.press('Enter');
}

async function configure(format: 'gif' | 'webm', frames: number, size: [number, number], steps: number): Promise<void> {
  await panel().locator('select[id="record.format"]').selectOption({ label: format === 'gif' ? 'GIF' : 'WebM' });
  await panel().locator('select[id="record.length in"]').selectOption({ label: 'frames' });
  await setNumber('fps', 10);
  await setNumber('length', frames);
  await setNumber('width', size[0]);
  await setNumber('height', size[1]);
  await setNumber('fold % from', 0);
  await setNumber('fold % to', 100);
  await setNumber('steps / frame', steps);
}

async function record(): Promise<{ name: string; bytes: Buffer }> {
  const [dl] = await Promise.all([
    t.page.waitForEvent('download', { timeout: 120_000 }),
    panel().getByRole('button', { name: 'record fold', exact: true }).click(),
  ]);
  return { name: dl.suggestedFilename(), bytes: readFileSync(await dl.path()) };
}

const canvasSize = () => t.page.evaluate(() => [document.querySelector('canvas')!.width, document.querySelector('canvas')!.height]);

async function expectRestored(paused: boolean, size: number[]): Promise<void> {
  await expect.poll(() => t.page.getByTestId('record-indicator').count()).toBe(0);
  const st = await t.page.evaluate(() => window.origami!.stats());
  expect(st.foldPercent).toBe(40);
  expect(st.paused).toBe(paused);
  expect(await canvasSize()).toEqual(size);
  expect(st.lastError).toBeNull();
}

describe('record', () => {
  test('GIF: the asked size, one image (and graphic control block) per frame, the fold changing frame to frame', async () => {
    const size = await canvasSize();
    await configure('gif', 6, [96, 64], 150);
    const { name, bytes } = await record();
    expect(name).toBe('waterbomb-base-fold.gif');
    mkdirSync(artifactsDir, { recursive: true });
    writeFileSync(resolve(artifactsDir, 'record-fold.gif'), bytes);
    const gif = parseGif(bytes);
    expect(gif.version).toBe('GIF89a');
    expect([gif.width, gif.height]).toEqual([96, 64]);
    expect(gif.frames.length).toBe(6);
    expect(gif.graphicControlCount).toBe(6);
    expect(gif.trailer).toBe(true);
    for (const f of gif.frames) {
      expect([f.width, f.height]).toEqual([96, 64]);
      expect(f.delayCs).toBe(10); // 10 fps
    }
    // Fold 0 → 100 %: every frame shows a new solver state, so no two consecutive frames are the same picture.
    for (let i = 1; i < 6; i++) expect(Buffer.from(gif.frames[i].rgb).equals(Buffer.from(gif.frames[i - 1].rgb)), `frame ${i}`).toBe(false);
    // And the sheet is in it: more than the background's colour in the first frame.
    const colours = new Set<number>();
    const rgb = gif.frames[0].rgb;
    for (let p = 0; p < rgb.length; p += 3) colours.add((rgb[p] << 16) | (rgb[p + 1] << 8) | rgb[p + 2]);
    expect(colours.size).toBeGreaterThan(1);
    await expectRestored(true, size);
    expect(t.errors).toEqual([]);
  });

  test('WebM: EBML header, the asked size in the video track, one block per frame starting on a keyframe, decoding to 6 pictures', async () => {
    const size = await canvasSize();
    await configure('webm', 6, [96, 64], 150);
    const { name, bytes } = await record();
    expect(name).toBe('waterbomb-base-fold.webm');
    const w = parseWebm(bytes);
    expect(w.docType).toBe('webm');
    expect(w.codecId).toMatch(/^V_VP[89]$/);
    expect([w.pixelWidth, w.pixelHeight]).toEqual([96, 64]);
    // One block per frame: SimpleBlocks, plus a BlockGroup's Block where the muxer writes one (its last frame).
    expect(w.simpleBlocks + w.groupBlocks).toBe(6);
    expect(w.firstBlockKeyframe).toBe(true);
    // The browser's own VP8/VP9 decoder turns the blocks back into 6 pictures of 96×64.
    const decoded = await t.page.evaluate(
      async ({ codec, frames }) => {
        const sizes: number[][] = [];
        const errors: string[] = [];
        const dec = new VideoDecoder({
          output: (f) => {
            sizes.push([f.displayWidth, f.displayHeight]); // coded size may be padded
            f.close();
          },
          error: (e) => errors.push(e.message),
        });
        dec.configure({ codec: codec === 'V_VP9' ? 'vp09.00.10.08' : 'vp8' });
        frames.forEach((f, i) => dec.decode(new EncodedVideoChunk({ type: f.key ? 'key' : 'delta', timestamp: i * 100_000, data: new Uint8Array(f.data) })));
        await dec.flush();
        return { sizes, errors };
      },
      { codec: w.codecId, frames: w.frames.map((f) => ({ key: f.key, data: Array.from(f.data) })) },
    );
    expect(decoded.errors).toEqual([]);
    expect(decoded.sizes).toEqual(Array.from({ length: 6 }, () => [96, 64]));
    await expectRestored(true, size);
    expect(t.errors).toEqual([]);
  });

  test('frame-exact on the CPU worker too: the same settings give the same GIF twice, each frame a new state', async () => {
    await t.page.evaluate(() => window.origami!.setSolver('cpu-worker'));
    await configure('gif', 5, [64, 48], 100);
    const a = await record();
    const b = await record();
    await t.page.evaluate(() => window.origami!.setSolver('gpu'));
    // A worker frame picked up late (the state before the last steps) would make the two files differ.
    expect(a.bytes.equals(b.bytes)).toBe(true);
    const gif = parseGif(a.bytes);
    expect(gif.frames.length).toBe(5);
    for (let i = 1; i < 5; i++) expect(Buffer.from(gif.frames[i].rgb).equals(Buffer.from(gif.frames[i - 1].rgb)), `frame ${i}`).toBe(false);
    expect(t.errors).toEqual([]);
  });

  test('Cancel mid-way: no download, the fold percent and the running state as they were', async () => {
    const size = await canvasSize();
    await t.page.evaluate(() => window.origami!.resume());
    await configure('gif', 400, [64, 48], 150);
    const before = downloads.length;
    await panel().getByRole('button', { name: 'record fold', exact: true }).click();
    const indicator = t.page.getByTestId('record-indicator');
    await expect.poll(async () => Number((/frame (\d+)\//.exec((await indicator.textContent()) ?? '') ?? [])[1] ?? 0)).toBeGreaterThanOrEqual(2);
    expect(await indicator.textContent()).toMatch(/Recording GIF: frame \d+\/400/);
    // While it records, the panel's range is what the sheet is folded to, not the 40 % from before.
    expect((await t.page.evaluate(() => window.origami!.stats())).foldPercent).not.toBe(40);
    await indicator.getByRole('button', { name: 'Cancel' }).click();
    // The recorder has returned once the indicator is gone: a download would have been started by then.
    await expectRestored(false, size);
    expect(downloads.length).toBe(before);
    await t.page.evaluate(() => window.origami!.pause());
    expect(t.errors).toEqual([]);
  });
});
