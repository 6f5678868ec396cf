// Records converged equilibria of the original Origami Simulator (amandaghassaei/OrigamiSimulator) on some of its
// own example files, as facts for tests/unit/model/originalAgreement.test.ts: serves a checkout of it (a work tree,
// given as the argument), drives its page in headless Chromium, sets the material, folds to each percent and steps
// its GPU solver until the nodes stop moving, then writes rest and folded positions (its internal frame) and its
// triangles to tests/fixtures/original-equilibria.json.
//
//   npx tsx bench/experiments/originalEquilibria.ts /path/to/OrigamiSimulator [--out FILE]
import { existsSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM_FLAGS, chromiumPath } from '../../tests/browser/harness.ts';
import { serveDir } from './serveDir.ts';

/** The settings (the original's own defaults but for the fold percent). */
export const ORIGINAL_MATERIAL = { axialStiffness: 20, creaseStiffness: 0.7, panelStiffness: 0.7, faceStiffness: 0.2 };
export const ORIGINAL_CASES: readonly { file: string; percents: number[] }[] = [
  { file: 'Tessellations/miura-ori.svg', percents: [50, 90] },
  { file: 'Origami/traditionalCrane.svg', percents: [50, 90] },
  { file: 'Tessellations/huffmanWaterbomb.svg', percents: [50, 90] },
];
/** At rest: no node moved more than this (its internal frame, sheet radius 1) over one chunk of steps. */
const REST_MOVE = 2e-6;
const CHUNK = 2000;
const MAX_STEPS = 400_000;

async function main(): Promise<void> {
  const args = process.argv.slice(2);
  const root = args[0];
  if (!root || !existsSync(join(root, 'index.html')) || !existsSync(join(root, 'js/pattern.js'))) {
    throw new Error(`give a work tree of amandaghassaei/OrigamiSimulator (index.html, js/pattern.js), got ${root ?? 'nothing'}`);
  }
  const oi = args.indexOf('--out');
  const out = oi >= 0 ? args[oi + 1] : resolve('tests/fixtures/original-equilibria.json');
  const { server, url } = await serveDir(root);
  const browser = await chromium.launch({ executablePath: chromiumPath(), args: [...CHROMIUM_FLAGS] });
  const cases = [];
  try {
    for (const c of ORIGINAL_CASES) {
      const page = await browser.newPage({ viewport: { width: 640, height: 480 } });
      const errors: string[] = [];
      page.on('pageerror', (e) => errors.push(e.message));
      await page.goto(`${url}index.html?model=${c.file}`);
      await page.waitForFunction(() => {
        const g = (globalThis as { globals?: { model?: { getNodes(): unknown[] } } }).globals;
        return !!g?.model && g.model.getNodes().length > 0;
      }, undefined, { timeout: 60_000 });
      const frames = [];
      for (const percent of c.percents) {
        const r = await page.evaluate(
          ({ material, percent, chunk, maxSteps, restMove }) => {
            // The original's page script: its `globals` object and model (js/globals.js, js/model.js).
            const g = (globalThis as unknown as { globals: Record<string, any> }).globals;
            g.model.pause();
            Object.assign(g, material);
            g.materialHasChanged = true;
            g.creaseMaterialHasChanged = true;
            g.creasePercent = percent / 100;
            g.shouldChangeCreasePercent = true;
            let steps = 0, move = Infinity;
            let last = Float64Array.from(g.model.getPositionsArray() as Float32Array);
            while (steps < maxSteps && move > restMove) {
              g.model.step(chunk);
              steps += chunk;
              const now = Float64Array.from(g.model.getPositionsArray() as Float32Array);
              move = 0;
              for (let i = 0; i < now.length; i++) move = Math.max(move, Math.abs(now[i] - last[i]));
              last = now;
            }
            const nodes = g.model.getNodes() as { _originalPosition: { x: number; y: number; z: number } }[];
            const faces = (g.model.getFaces() as unknown[]).map((f: any) => (Array.isArray(f) ? f.slice(0, 3) : [f.a, f.b, f.c]));
            return {
              steps, lastMove: move,
              rest: nodes.map((n) => [n._originalPosition.x, n._originalPosition.y, n._originalPosition.z]),
              positions: Array.from({ length: nodes.length }, (_, i) => [last[3 * i], last[3 * i + 1], last[3 * i + 2]]),
              faces,
            };
          },
          { material: ORIGINAL_MATERIAL, percent, chunk: CHUNK, maxSteps: MAX_STEPS, restMove: REST_MOVE },
        );
        process.stderr.write(`${c.file} ${percent} %: ${r.steps} steps, last move ${r.lastMove.toExponential(2)}\n`);
        // Kept either way (the test refuses a frame not at rest), so one slow case does not lose the others.
        if (r.lastMove > REST_MOVE) process.stderr.write(`${c.file} ${percent} %: NOT at rest after ${r.steps} steps\n`);
        frames.push({ foldPercent: percent, steps: r.steps, lastMove: r.lastMove, positions: round(r.positions), rest: r.rest, faces: r.faces });
      }
      if (errors.length) throw new Error(`${c.file}: page errors: ${errors.join('; ')}`);
      const first = frames[0];
      cases.push({
        file: c.file,
        rest: round(first.rest),
        faces: first.faces,
        frames: frames.map((f) => ({ foldPercent: f.foldPercent, steps: f.steps, lastMove: f.lastMove, positions: f.positions })),
      });
      await page.close();
      // Written after every case, so a long run keeps what it has.
      const doc = {
        source: 'amandaghassaei/OrigamiSimulator, its own page driven by bench/experiments/originalEquilibria.ts',
        frame: "the original's internal frame: the mesh centred on its bounding box, divided by its bounding-sphere radius; y up",
        material: ORIGINAL_MATERIAL,
        restMove: REST_MOVE,
        cases,
      };
      writeFileSync(out, JSON.stringify(doc) + '\n');
      process.stderr.write(`wrote ${out} (${cases.length} of ${ORIGINAL_CASES.length} files)\n`);
    }
  } finally {
    await browser.close();
    server.close();
  }
}

/** 7 significant digits: the original's positions are float32. */
function round(a: number[][]): number[][] {
  return a.map((p) => p.map((x) => Number(x.toPrecision(7))));
}

main().catch((e) => {
  process.stderr.write(`${(e as Error).stack ?? String(e)}\n`);
  process.exit(1);
});
