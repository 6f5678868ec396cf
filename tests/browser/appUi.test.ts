// The desktop UI around the canvas: broken input shows a readable error and keeps the model (paste dialog and
// file picker), good input from both loads, the strain view with its legend and clip, crease-type toggles,
// shift-drag moving the camera instead of the paper, re-centre, and the live figures. One page for the file.
import { describe, expect, test } from 'vitest';
import { useAppPage } from './appPage.ts';
import { decodePng, type Harness, type TestPage } from './harness.ts';

let h: Harness;
let t: TestPage;

const GOOD_SVG = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <rect x="0" y="0" width="100" height="100" stroke="#000" fill="none"/>
  <line x1="50" y1="0" x2="50" y2="100" stroke="#00f"/>
</svg>`;

useAppPage(
  (page, harness) => {
    t = page;
    h = harness;
  },
  { pause: false },
);

const stats = () => t.page.evaluate(() => window.origami!.stats());

async function paste(text: string, format = 'auto') {
  await t.page.locator('#leva__root').getByRole('button', { name: 'paste pattern…', exact: true }).click();
  const dialog = t.page.getByTestId('paste-dialog');
  await dialog.getByLabel('pattern text').fill(text);
  await dialog.getByLabel('format').selectOption(format);
  await dialog.getByRole('button', { name: 'Load' }).click();
}

describe('pattern input', () => {
  test('a broken FOLD pasted shows a readable error naming the problem, and the previous model stays', async () => {
    const before = await stats();
    await paste('{"file_spec": 1.1, "vertices_coords": [[0,0],[1,0]], "edges_vertices": [[0, 7]]}', 'fold');
    const banner = t.page.getByTestId('error-banner');
    await expect.poll(() => banner.isVisible()).toBe(true);
    const text = await banner.innerText();
    // The message names the field and the index of the bad element.
    expect(text).toMatch(/edges_vertices/);
    expect(text).toMatch(/7|\[0\]/);
    const after = await stats();
    expect(after.pattern).toBe(before.pattern);
    expect(after.nodes).toBe(before.nodes);
    // The dialog stays open with the text, so it can be fixed.
    expect(await t.page.getByTestId('paste-dialog').isVisible()).toBe(true);
    await t.page.getByTestId('paste-dialog').getByRole('button', { name: 'Cancel' }).click();
    await banner.getByRole('button', { name: 'Dismiss' }).click();
  });

  test('pasting a good SVG loads it (a one-valley square: 6 vertices) and clears the error', async () => {
    await paste(GOOD_SVG);
    await expect.poll(async () => (await stats()).nodes).toBe(6);
    expect((await stats()).lastError).toBeNull();
    expect(await t.page.getByTestId('paste-dialog').count()).toBe(0);
  });

  test('non-fatal import problems are shown in plain words (an SVG line in an unknown colour is skipped and named)', async () => {
    await paste(GOOD_SVG.replace('</svg>', '  <line x1="0" y1="30" x2="100" y2="30" stroke="#808080"/>\n</svg>'));
    const box = t.page.getByTestId('import-warnings');
    // The import runs in a worker: the box may still show the previous paste's warnings for a moment.
    await expect
      .poll(() => box.innerText(), { message: 'waiting for the warnings of this paste' })
      .toMatch(/skipped 1 element.*#808080/s);
    // The skipped line did not become a crease: still the one-valley square.
    expect((await stats()).nodes).toBe(6);
    await box.getByRole('button', { name: 'Dismiss warnings' }).click();
    expect(await box.count()).toBe(0);
  });

  test('the open-file picker loads a good .svg and reports a broken .cp in the page, keeping the model', async () => {
    const pick = async (name: string, body: string) => {
      const [chooser] = await Promise.all([
        t.page.waitForEvent('filechooser'),
        t.page.locator('#leva__root').getByRole('button', { name: 'open file…', exact: true }).click(),
      ]);
      await chooser.setFiles({ name, mimeType: 'text/plain', buffer: Buffer.from(body) });
    };
    await t.page.evaluate(() => window.origami!.loadExample('bird-base'));
    await pick('half.svg', GOOD_SVG);
    await expect.poll(async () => (await stats()).pattern).toBe('half.svg');
    const good = await stats();
    await pick('broken.cp', '1 0 0 10 banana\n');
    const banner = t.page.getByTestId('error-banner');
    await expect.poll(() => banner.isVisible()).toBe(true);
    expect(await banner.innerText()).toMatch(/broken\.cp/);
    const after = await stats();
    expect(after.pattern).toBe('half.svg');
    expect(after.nodes).toBe(good.nodes);
    await banner.getByRole('button', { name: 'Dismiss' }).click();
    expect(t.errors).toEqual([]);
  });
});

describe('views', () => {
  test('default and strain views: screenshots, a legend with the clip as its top tick', async () => {
    // What a user sees: the example folds and comes to rest, and the camera frames the folded shape then
    // (CameraFraming). 1000 steps per frame only to settle sooner under SwiftShader.
    await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.setStepsPerFrame(1000);
      await o.loadExample('miura-ori');
      await o.setFoldPercent(80);
      await o.resume();
    });
    await expect.poll(async () => (await stats()).asleep, { timeout: 60_000 }).toBe(true);
    await t.page.evaluate(async () => {
      await window.origami!.pause();
      await window.origami!.setStepsPerFrame(200);
    });
    await t.page.waitForTimeout(500);
    await h.screenshot(t.page, 'default-view');
    expect(await t.page.getByTestId('strain-legend').count()).toBe(0);
    await t.page.evaluate(() => window.origami!.setStrain(true));
    const legend = t.page.getByTestId('strain-legend');
    await expect.poll(() => legend.isVisible()).toBe(true);
    // Default clip 1 %: the ticks run 0 … 1 %.
    expect(await legend.innerText()).toMatch(/0\b[\s\S]*0\.5[\s\S]*1%\+/);
    // A clip of 5 % set in the panel shows as the top tick.
    const clip = t.page.locator('#leva__root input#strainClip');
    await clip.fill('5');
    await clip.press('Enter');
    await expect.poll(() => legend.innerText()).toMatch(/5%\+/);
    await clip.fill('1');
    await clip.press('Enter');
    await t.page.waitForTimeout(300);
    await h.screenshot(t.page, 'strain-view');
    await t.page.evaluate(() => window.origami!.setStrain(false));
    expect(t.errors).toEqual([]);
  });

  test('crease types can be hidden one by one from the panel', async () => {
    await t.page.locator('#leva__root').getByText('lines', { exact: true }).click();
    const before = await t.page.screenshot();
    const toggle = t.page.locator('#leva__root input[id="lines.line_M"]');
    // The long panel may put the checkbox below the fold of an 800×600 page; a click on the input is what a user's does.
    await toggle.evaluate((el) => (el as HTMLInputElement).click());
    expect(await toggle.isChecked()).toBe(false);
    await t.page.waitForTimeout(300);
    const after = await t.page.screenshot();
    await toggle.evaluate((el) => (el as HTMLInputElement).click());
    const red = (png: Buffer) => {
      const img = decodePng(png);
      let n = 0;
      for (let i = 0; i < img.data.length; i += 4) {
        const [r, g, b] = [img.data[i], img.data[i + 1], img.data[i + 2]];
        // Mountain red #d62828 (shaded or not): strongly red, little green and blue.
        if (r > 120 && g < 0.45 * r && b < 0.45 * r) n++;
      }
      return n;
    };
    // Miura-ori has many mountain creases at 80 %: hundreds of red pixels; hidden, (almost) none remain.
    expect(red(before)).toBeGreaterThan(200);
    expect(red(after)).toBeLessThan(0.1 * red(before));
  });
});

describe('camera and figures', () => {
  test('shift-drag on a vertex moves the camera instead of pulling; re-centre frames the model again', async () => {
    const page = t.page;
    await page.evaluate(async () => {
      const o = window.origami!;
      await o.pause();
      await o.setFoldPercent(0);
      await o.reset();
    });
    // Frame the flat sheet first (the camera last framed the folded Miura when it came to rest).
    const recentre = page.locator('#leva__root').getByRole('button', { name: 're-centre view', exact: true });
    await recentre.click();
    await page.waitForTimeout(300);
    await page.mouse.move(300, 300);
    await page.waitForTimeout(200);
    await page.mouse.move(310, 310);
    await page.waitForTimeout(300);
    const start = await page.evaluate(() => window.origami!.screenPoint(0));
    await page.keyboard.down('Shift');
    await page.mouse.move(start[0], start[1]);
    await page.mouse.down();
    const pins = (await stats()).pins;
    for (let k = 1; k <= 6; k++) await page.mouse.move(start[0] + 15 * k, start[1]);
    await page.mouse.up();
    await page.keyboard.up('Shift');
    const moved = await page.evaluate(() => window.origami!.screenPoint(0));
    expect(pins).toBe(0);
    // The camera moved, so the same vertex (positions unchanged: paused) is elsewhere on screen.
    expect(Math.hypot(moved[0] - start[0], moved[1] - start[1])).toBeGreaterThan(10);
    await recentre.click();
    await page.waitForTimeout(300);
    const back = await page.evaluate(() => window.origami!.screenPoint(0));
    // Framing is a pure function of the shape's bounds and placement: the same screen point as before, to a pixel.
    expect(Math.hypot(back[0] - start[0], back[1] - start[1])).toBeLessThan(1);
  });

  test('the live figures show the node count, steps/s, frame time, max strain and the convergence state', async () => {
    await t.page.evaluate(async () => {
      const o = window.origami!;
      await o.setFoldPercent(70);
      await o.resume();
    });
    const box = t.page.getByTestId('stats');
    const nodes = (await stats()).nodes;
    await expect.poll(() => box.innerText(), { timeout: 5000 }).toMatch(new RegExp(`nodes\\s+${nodes}\\b`));
    await expect.poll(() => box.innerText(), { timeout: 5000 }).toMatch(/steps\/s\s+[1-9]/);
    const text = await box.innerText();
    expect(text).toMatch(/frame\s+\d+\.\d ms/);
    expect(text).toMatch(/max strain\s+\d+\.\d{3} %/);
    expect(await t.page.getByTestId('convergence').innerText()).toMatch(/moving|settled/);
    await t.page.evaluate(() => window.origami!.pause());
    await expect.poll(() => t.page.getByTestId('convergence').innerText(), { timeout: 5000 }).toBe('paused');
    expect(t.errors).toEqual([]);
  });
});
