// A/B of the canvas's MSAA in the app as it runs (index.html?aa=0 vs ?aa=1, alternated, 3 rounds): frames/s and
// steps/s of GPU explicit at 1 and 100 steps a frame on the original app's box pleat and Miura-ori. One-off
// measurement behind app/display/antialias.ts; rows marked SLEPT reached rest inside the window (not comparable).
//   npx tsx bench/experiments/antialiasAb.ts
import { readFileSync } from 'node:fs';
import { startHarness } from '../../tests/browser/harness.ts';
const files = ['tests/fixtures/reference/origamisimulator/Pleating/BoxPleatPyramid.fold', 'tests/fixtures/reference/origamisimulator/Tessellations/miura-ori.svg'];
const h = await startHarness();
for (const file of files) {
  const text = readFileSync(file, 'utf8');
  for (const perFrame of [1, 100]) {
    for (let round = 0; round < 3; round++) {
      for (const aa of ['0', '1']) {
        const t = await h.openPage(`/index.html?aa=${aa}&solver=gpu`);
        await t.page.bringToFront();
        const r = await t.page.evaluate(async ({ text, fmt, perFrame }) => {
          const api = window.origami!;
          await api.ready();
          await api.load(text, fmt);
          await api.setSolver('gpu');
          await api.setStepsPerFrame(perFrame);
          await api.setFoldPercent(1); await api.setFoldPercent(50);
          await api.resume();
          await new Promise((res) => setTimeout(res, 1000));
          const a = await api.stats(); const t0 = performance.now();
          await new Promise((res) => setTimeout(res, 4000));
          const b = await api.stats(); const ms = performance.now() - t0;
          return { fps: (1000 * (b.frames - a.frames)) / ms, sps: (1000 * (b.stepsTotal - a.stepsTotal)) / ms, slept: b.asleep };
        }, { text, fmt: (file.endsWith('.svg') ? 'svg' : 'fold') as 'svg' | 'fold', perFrame });
        console.log(file.split('/').pop(), `perFrame ${perFrame}`, `aa=${aa}`, `round ${round}`, `fps ${r.fps.toFixed(1)}`, `steps/s ${r.sps.toFixed(0)}`, r.slept ? 'SLEPT' : '');
        await t.page.close();
      }
    }
  }
}
await h.close();
