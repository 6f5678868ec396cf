// `npx tsx bench/experiments/passCost.ts [--step-cost] [cells | pattern file …]`: where a small model's GPU step goes (issue #4). Builds bench/experiments/passCost.html
// into a temporary folder (not dist/, which other runs share), opens it in Chromium with the browser tests' flags
// and prints, per Miura size, ms per solver step and per node pass for each way of issuing a pass
// (bench/experiments/passCostPage.ts), interleaved and best of the repeats, and the gl calls each way makes.
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import type { AddressInfo } from 'node:net';
import { tmpdir, loadavg } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { build, preview } from 'vite';
import { CHROMIUM_FLAGS, chromiumPath } from '../../tests/browser/harness.ts';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const REPEATS = 3;

async function main(args: string[]): Promise<void> {
  // --step-cost: only the solver step as the app issues it (FullScreenPass.run as it is): µs per step and gl calls.
  const stepCost = args.includes('--step-cost');
  const argv = args.filter((a) => a !== '--step-cost');
  const specs = (argv.length ? argv : ['5']).map((a) => (/^\d+$/.test(a) ? { cells: Number(a), name: `Miura ${a}×${a}` } : { text: readFileSync(a, 'utf8'), filename: a, name: a }));
  const outDir = mkdtempSync(join(tmpdir(), 'origami-passcost-'));
  const load0 = loadavg()[0].toFixed(2);
  try {
    await build({
      root: ROOT, configFile: false, base: './', logLevel: 'warn',
      build: { outDir, emptyOutDir: true, rollupOptions: { input: join(ROOT, 'bench/experiments/passCost.html') } },
    });
    const server = await preview({
      root: ROOT, configFile: false, logLevel: 'error', build: { outDir },
      preview: { host: '127.0.0.1', port: 0, strictPort: true, open: false },
    });
    const port = (server.httpServer.address() as AddressInfo).port;
    const browser = await chromium.launch({ executablePath: chromiumPath(), args: [...CHROMIUM_FLAGS] });
    try {
      const page = await browser.newPage();
      const errors: string[] = [];
      page.on('pageerror', (e) => errors.push(e.message));
      page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
      await page.goto(`http://127.0.0.1:${port}/bench/experiments/passCost.html`);
      await page.waitForFunction(() => !!window.passCost, undefined, { timeout: 60_000 });
      console.log(`${await page.evaluate(() => window.passCost.renderer)}; load average ${load0} at start`);
      for (const spec of specs) {
        const { name, ...load } = spec;
        const nodes = await page.evaluate((l) => window.passCost.load(l), load);
        const steps = nodes > 5000 ? 200 : 2000;
        const best: Record<string, { ms: number; issue: number }> = {};
        const keep = (k: string, ms: number, issue: number) => {
          if (!best[k] || ms < best[k].ms) best[k] = { ms, issue };
        };
        const runs = stepCost ? (['current'] as const) : (['legacy', 'current', 'direct'] as const);
        for (let r = 0; r < REPEATS; r++) {
          for (const run of runs) {
            const x = await page.evaluate(({ run, steps }) => window.passCost.solverSteps(run, steps), { run, steps });
            keep(`step: ${run}`, x.msPerStep, x.issueMsPerStep);
          }
          if (stepCost) continue;
          for (const run of ['legacy', 'current'] as const) {
            const x = await page.evaluate(({ run, steps }) => window.passCost.legacyFrames(run, steps), { run, steps: Math.max(200, Math.round(steps / 200) * 100) });
            keep(`original app's pattern (100 steps + sync readback a frame): ${run}`, x.msPerStep, x.msPerStep);
          }
          for (const which of ['node', 'copy'] as const) {
            for (const kind of ['legacy', 'current', 'direct', 'raw', 'raw-draw-only'] as const) {
              const x = await page.evaluate((a) => window.passCost.nodePasses(a.kind, a.n, a.which), { kind, n: steps, which });
              keep(`${which} pass: ${kind}`, x.msPerPass, x.issueMsPerPass);
            }
          }
        }
        const issue: Record<string, number> = {};
        for (let r = 0; r < 5 * REPEATS; r++) {
          for (const run of runs) {
            const x = await page.evaluate(({ run, bursts }) => window.passCost.issueSteps(run, 25, bursts), { run, bursts: stepCost ? 40 : 1 });
            issue[run] = Math.min(issue[run] ?? Infinity, x);
          }
        }
        console.log(`\n${name} (${nodes} nodes), ${steps} steps / passes per timed run, best of ${REPEATS}:`);
        console.log('| what | µs (to the GPU being done) | µs issuing (JS returns) |\n|---|---|---|');
        for (const [k, v] of Object.entries(best)) console.log(`| ${k} | ${(1000 * v.ms).toFixed(1)} | ${(1000 * v.issue).toFixed(1)} |`);
        console.log(`JS µs per step issuing bursts of 25 steps (${stepCost ? 'mean of 40 bursts, ' : ''}best of ${5 * REPEATS}): ` +
          Object.entries(issue).map(([k, v]) => `${k} ${(1000 * v).toFixed(1)}`).join(', '));
        for (const run of runs) {
          const c = await page.evaluate((run) => window.passCost.callsPerStep(run, 64), run);
          const total = Object.values(c).reduce((a, b) => a + b, 0);
          console.log(`gl calls per step, ${run}: ${total.toFixed(1)} — ${fmtCalls(c)}`);
        }
        for (const kind of stepCost ? [] : (['legacy', 'current', 'direct'] as const)) {
          const c = await page.evaluate((kind) => window.passCost.callsPerNodePass(kind, 64), kind);
          const total = Object.values(c).reduce((a, b) => a + b, 0);
          console.log(`gl calls per node pass, ${kind}: ${total.toFixed(1)} — ${fmtCalls(c)}`);
        }
      }
      if (errors.length) console.log(`page errors:\n  ${errors.join('\n  ')}`);
    } finally {
      await browser.close();
      await new Promise<void>((res) => server.httpServer.close(() => res()));
    }
  } finally {
    rmSync(outDir, { recursive: true, force: true });
    console.log(`load average ${loadavg()[0].toFixed(2)} at end`);
  }
}

function fmtCalls(c: Record<string, number>): string {
  return Object.entries(c).sort((a, b) => b[1] - a[1]).map(([k, v]) => `${k} ${+v.toFixed(2)}`).join(', ');
}

main(process.argv.slice(2)).catch((e) => {
  console.error(e);
  process.exitCode = 1;
});
