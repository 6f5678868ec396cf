// Issue 15's solver-recovery row in the app: `pull(0, [1e6,1e6,1e6], 1e9)` on each solver, then API step(n) in
// chunks (paused, so no frame loop timing enters), reading stats() after each chunk: recoveries, dtScale, whether the
// app paused (the probe pauses first, so `paused` is always true: the banner says whether the solver gave up), the
// banner, the largest |coordinate|. Then the pull is removed and the solver runs on: does dtScale come back to 1?
// Needs dist/ (npx vite build). Usage: npx tsx bench/experiments/recoveryProbe.ts [solver=gpu] [chunks=40] [chunkSteps=256] [waitMs=200]
import { startHarness } from '../../tests/browser/harness.ts';

const solver = process.argv[2] ?? 'gpu';
const chunks = Number(process.argv[3] ?? 40);
const chunkSteps = Number(process.argv[4] ?? 256);
const waitMs = Number(process.argv[5] ?? 200);
const h = await startHarness();
try {
  const { page, errors } = await h.openPage(`/index.html?solver=${solver}`);
  await page.evaluate(() => window.origami!.ready());
  const r = await page.evaluate(async ({ chunks, chunkSteps, waitMs }) => {
    const o = window.origami!;
    await o.pause();
    await o.pull(0, [1e6, 1e6, 1e6], 1e9);
    // One loop, no inner functions (tsx names them with a helper the page does not have).
    const rows: { recoveries: number | null; halts: number | null; dtScale: number | null; paused: boolean; error: string | null; maxAbs: number }[] = [];
    for (let i = 0; i < 2 * chunks; i++) {
      if (i === chunks) await o.unpin(0);
      await o.step(chunkSteps);
      await new Promise((res) => setTimeout(res, waitMs)); // let the async health reads land
      const s = await o.stats();
      const hl = s.health as { recoveries: number; dtScale: number; halts?: number } | undefined;
      let maxAbs = 0;
      for (const q of await o.positions()) for (const x of q) maxAbs = Math.max(maxAbs, Math.abs(x));
      rows.push({ recoveries: hl?.recoveries ?? null, halts: hl?.halts ?? null, dtScale: hl?.dtScale ?? null, paused: s.paused, error: s.lastError, maxAbs });
    }
    return { pulled: rows.slice(0, chunks), released: rows.slice(chunks) };
  }, { chunks, chunkSteps, waitMs });
  const fmt = (x: { recoveries: number | null; halts: number | null; dtScale: number | null; maxAbs: number; error: string | null }) =>
    `rec ${x.recoveries} halts ${x.halts ?? '-'} dtScale ${x.dtScale === null ? '-' : `1/${Math.round(1 / x.dtScale)}`} max|x| ${x.maxAbs.toPrecision(3)}` +
    ` banner: ${x.error ? x.error.slice(0, 60) : '-'}`;
  console.log(`solver ${solver}, ${chunks} × ${chunkSteps} steps pulled, then as many released`);
  r.pulled.forEach((x, i) => console.log(`pulled   ${String((i + 1) * chunkSteps).padStart(6)}: ${fmt(x)}`));
  r.released.forEach((x, i) => console.log(`released ${String((i + 1) * chunkSteps).padStart(6)}: ${fmt(x)}`));
  console.log(`last banner: ${r.released.at(-1)?.error ?? r.pulled.at(-1)?.error}`);
  if (errors.length) console.log(`page errors: ${errors.join('; ')}`);
} finally {
  await h.close();
}
