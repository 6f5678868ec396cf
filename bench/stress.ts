// `npm run stress` (tsx bench/stress.ts): the stability stress sweep of bench/stressCases.ts.
//   --quick    the CI-sized sweep (under a minute on 2 cores)
//   --gpu      also run the sweep on the GPU solver in the lab page (needs a production build: npx vite build)
//   --report   run nothing: the results section of docs/STRESS.md and its chart again from bench/results/stress.json
//   --force    let a --quick result replace a full run's file (bench/resultGuard.ts; --quick writes stress-quick.json)
//   --contact  self-contact on in every CPU run (STRESS_CONTACT's thickness); writes stress-contact[-quick].json
//              only, never the doc (the GPU solvers have no contact term: not with --gpu)
// Progress (cases done / total, elapsed, ETA) goes to stderr; every case row records the load average at its end.
// Output: a table on stdout, bench/results/stress.json, the results section of docs/STRESS.md (between the
// <!-- results --> markers; the rest of that file is written by hand and kept) and its chart, bench/results/stress-dt.svg. --quick writes only
// bench/results/stress-quick.json, so a quick look never replaces the full results.
import { cpus, loadavg } from 'node:os';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  BLOWUP_BOUND,
  PATTERNS,
  buildSweep,
  isKnownLimit,
  largestStableDtFactor,
  paramLabel,
  runCpu,
  STRESS_CONTACT,
  type RunStats,
  type StressCase,
} from './stressCases.ts';
import { DEFAULT_PARAMS } from '../app/model/types.ts';
import { stressDtChart } from './docCharts.ts';
import { load1, Progress } from './progress.ts';
import { ResultOverwriteError, writeResultFile } from './resultGuard.ts';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');

interface Row {
  case: StressCase;
  explicit: RunStats;
  fire: RunStats | null;
  gpu: RunStats | null;
  gpuFire: RunStats | null;
  limit: string | null;
  /** 1-minute load average when the case's CPU runs finished. */
  loadAverage?: number;
}

/** bench/results/stress.json as main writes it. */
interface SavedStress {
  command: string;
  machine: { cpus: number; cpu?: string; loadavg: number[]; node: string };
  cases: (StressCase & { verdict: string; limit: string | null; explicit: RunStats; fire: RunStats | null; gpu: RunStats | null; gpuFire: RunStats | null; loadAverage?: number })[];
  materials: { material: string; stable: number; unstable: number }[];
}

function verdict(c: StressCase, r: RunStats): string {
  if (!r.diverged) return 'ok';
  const inside = (c.params.dtFactor ?? 1) <= 1;
  if (inside) return 'BUG (inside the rule)';
  return isKnownLimit(c) ? 'limit' : 'UNDOCUMENTED';
}

function fmtRun(r: RunStats | null): string {
  if (!r) return '—';
  const div = r.diverged ? `div@${r.divergedAt}` : 'ok';
  const rec = r.recoveries !== undefined ? ` rec ${r.recoveries}` : '';
  return `${div} nan ${r.nanSolverSteps}/${r.nanRenderedSteps}${rec} |x| ${r.maxAbs.toPrecision(3)}`;
}

async function main(argv: string[]): Promise<number> {
  const quick = argv.includes('--quick');
  const withGpu = argv.includes('--gpu');
  const force = argv.includes('--force');
  const contact = argv.includes('--contact') ? STRESS_CONTACT : null;
  const unknown = argv.filter((a) => !['--quick', '--gpu', '--force', '--report', '--contact'].includes(a));
  if (unknown.length) {
    console.error(`stress: unknown argument(s) ${unknown.join(' ')} (use --quick, --gpu, --force, --report, --contact)`);
    return 2;
  }
  if (contact && (withGpu || argv.includes('--report'))) {
    console.error('stress: --contact runs the CPU solvers only (no --gpu), and has no --report of its own');
    return 2;
  }
  if (argv.includes('--report')) {
    const saved = JSON.parse(readFileSync(join(root, 'bench/results/stress.json'), 'utf8')) as SavedStress;
    const rows: Row[] = saved.cases.map(({ verdict: _v, limit, explicit, fire, gpu, gpuFire, loadAverage, ...c }) => ({ case: c, explicit, fire, gpu, gpuFire, limit, loadAverage }));
    writeDoc(rows, saved.materials, saved.command, saved.machine, rows.some((r) => r.gpu !== null));
    console.log('docs/STRESS.md (results section) and bench/results/stress-dt.svg rebuilt from bench/results/stress.json');
    return 0;
  }
  const t0 = performance.now();
  const sweep = buildSweep(quick);
  console.log(`stress: ${sweep.cases.length} cases, ${sweep.materials.length} materials${quick ? ' (quick)' : ''}${contact ? `, contact t ${contact.thickness}` : ''}`);
  const at1Count = sweep.cases.filter((c) => (c.params.dtFactor ?? 1) === 1).length;
  const progress = new Progress(sweep.cases.length + (withGpu ? sweep.cases.length + at1Count : 0) + sweep.materials.length);

  const rows: Row[] = sweep.cases.map((c) => {
    // Run to the end even after a blow-up, so that NaN reaching the positions is counted (the CPU has no guard).
    const explicit = runCpu(c, 'explicit', false, contact);
    const fire = (c.params.dtFactor ?? 1) === 1 ? runCpu(c, 'fire', false, contact) : null;
    progress.tick(`CPU ${c.id}`);
    return { case: c, explicit, fire, gpu: null, gpuFire: null, limit: isKnownLimit(c), loadAverage: load1() };
  });

  if (withGpu) {
    const { startHarness } = await import('../tests/browser/harness.ts');
    const { runGpuCases } = await import('./stressGpu.ts');
    const h = await startHarness();
    try {
      const { page, errors } = await h.openPage('/bench.html');
      await page.waitForFunction(() => !!window.lab);
      const onDone = (n: number, what: string) => progress.tick(what, n);
      const gpu = await runGpuCases(page, sweep.cases, 'explicit', onDone);
      gpu.forEach((r, i) => (rows[i].gpu = r));
      // GPU FIRE has its own step (dtFactor does not apply): once per case at dt×1.
      const at1 = rows.filter((r) => (r.case.params.dtFactor ?? 1) === 1);
      const fire = await runGpuCases(page, at1.map((r) => r.case), 'fire', onDone);
      fire.forEach((r, i) => (at1[i].gpuFire = r));
      if (errors.length) console.error(`stress: page errors:\n  ${errors.join('\n  ')}`);
    } finally {
      await h.close();
    }
  }

  const materials = sweep.materials.map((m) => {
    const b = largestStableDtFactor(m, undefined, undefined, undefined, contact);
    progress.tick(`dtFactor bisection ${paramLabel(m.params)}`);
    return { material: paramLabel(m.params), params: { ...DEFAULT_PARAMS, ...m.params }, stable: b.stable, unstable: b.unstable, loadAverage: load1() };
  });
  const seconds = (performance.now() - t0) / 1000;

  // stdout table
  const w = Math.max(...rows.map((r) => r.case.id.length));
  console.log(`\n${'case'.padEnd(w)}  ${'explicit f64'.padEnd(40)}  ${'FIRE f64'.padEnd(40)}  ${withGpu ? `${'GPU f32'.padEnd(40)}  GPU FIRE f32` : ''}`);
  for (const r of rows) {
    const v = verdict(r.case, r.explicit);
    console.log(`${r.case.id.padEnd(w)}  ${(fmtRun(r.explicit) + ' ' + v).padEnd(40)}  ${fmtRun(r.fire).padEnd(40)}  ${withGpu ? `${fmtRun(r.gpu).padEnd(40)}  ${fmtRun(r.gpuFire)}` : ''}`);
  }
  console.log(`\n${'material'.padEnd(24)} largest stable dtFactor (rule = 1)`);
  for (const m of materials) console.log(`${m.material.padEnd(24)} ${m.stable.toFixed(3)} (unstable at ${m.unstable.toFixed(3)})`);
  const bugs = rows.filter((r) => verdict(r.case, r.explicit).startsWith('BUG'));
  const undocumented = rows.filter((r) => verdict(r.case, r.explicit) === 'UNDOCUMENTED');
  const gpuNaN = rows.filter((r) => (r.gpu?.nanRenderedSteps ?? 0) > 0 || (r.gpuFire?.nanRenderedSteps ?? 0) > 0);
  // NaN inside the rule is a bug (counted above); this counts every CPU run with NaN, beyond the rule too.
  const cpuNaN = rows.filter((r) => [r.explicit, r.fire].some((x) => x !== null && x.nanSolverSteps + x.nanRenderedSteps > 0));
  console.log(`\n${bugs.length} divergences inside the rule, ${undocumented.length} undocumented beyond it` +
    (withGpu ? `, ${gpuNaN.length} GPU runs with NaN in the rendered positions` : '') +
    `; ${cpuNaN.length} of ${rows.length} cases with NaN on the CPU; ${seconds.toFixed(1)} s`);

  // JSON
  const out = {
    generated: new Date().toISOString(),
    command: `npm run stress --${quick ? ' --quick' : ''}${withGpu ? ' --gpu' : ''}${contact ? ' --contact' : ''}`,
    machine: { cpus: cpus().length, cpu: cpus()[0]?.model, loadavg: loadavg().map((x) => +x.toFixed(2)), node: process.version },
    quick,
    contact,
    blowupBound: BLOWUP_BOUND,
    seconds: +seconds.toFixed(1),
    patterns: Object.fromEntries(Object.entries(PATTERNS).map(([k, p]) => [k, p.what])),
    cases: rows.map((r) => ({ ...r.case, verdict: verdict(r.case, r.explicit), limit: r.limit, explicit: r.explicit, fire: r.fire, gpu: r.gpu, gpuFire: r.gpuFire, loadAverage: r.loadAverage })),
    materials,
  };
  mkdirSync(join(root, 'bench/results'), { recursive: true });
  // The quick sweep is for CI and quick looks: it never replaces the full results or the doc.
  const json = `bench/results/stress${contact ? '-contact' : ''}${quick ? '-quick' : ''}.json`;
  writeResultFile(join(root, json), JSON.stringify(out, null, 1) + '\n', quick, force, root);
  const doc = !quick && !contact;
  if (doc) writeDoc(rows, materials, out.command, out.machine, withGpu);
  console.log(`wrote ${json}${doc ? ', docs/STRESS.md (results section)' : ''}`);
  return bugs.length || undocumented.length || gpuNaN.length ? 1 : 0;
}

function writeDoc(
  rows: Row[],
  materials: { material: string; stable: number; unstable: number }[],
  command: string,
  machine: { cpus: number; cpu?: string; loadavg: number[]; node: string },
  withGpu: boolean,
): void {
  const path = join(root, 'docs/STRESS.md');
  const begin = '<!-- results -->', end = '<!-- /results -->';
  const doc = existsSync(path) ? readFileSync(path, 'utf8') : `# Stability stress test\n\n${begin}\n${end}\n`;
  const cell = (r: RunStats | null) => (r ? fmtRun(r).replace(/\|x\|/, '\\|x\\|') : '—');
  const lines = [
    begin,
    `<!-- Generated by \`${command}\` (bench/stress.ts); edit the generator, not this section. -->`,
    '',
    `Run: \`${command}\` on ${machine.cpus} × ${machine.cpu ?? 'CPU'}, node ${machine.node}, load average ${machine.loadavg[0]} at the end.`,
    '',
    '### Largest stable dtFactor per material (explicit f64, bisection to 2 %)',
    '',
    '2×2-cell Miura, fold target jumping ±100 % every 500 steps, from rest; diverged = non-finite or |x| > ' +
      `${BLOWUP_BOUND} (internal frame, sheet ~1) within the run. The paper's rule is dtFactor 1.`,
    '',
    '| material | stable | unstable at |',
    '|---|---|---|',
    ...materials.map((m) => `| ${m.material} | ${m.stable.toFixed(2)} | ${Number.isFinite(m.unstable) ? m.unstable.toFixed(2) : '—'} |`),
    '',
    '![largest stable dtFactor per material](../bench/results/stress-dt.svg)',
    '',
    '### Every run',
    '',
    '`div@N`: diverged at step N; `nan a/b`: steps with a non-finite force/velocity seen by the solver / steps with a ' +
      'non-finite value in the positions a renderer draws (GPU: recoveries / readbacks with NaN); `rec`: GPU ' +
      'health-monitor recoveries; `|x|`: largest finite coordinate. FIRE (CPU and GPU) runs only at dt×1: it has its own step rule.',
    '',
    `| case | explicit f64 | verdict | FIRE f64 |${withGpu ? ' GPU f32 (lab page) | GPU FIRE f32 |' : ''}`,
    `|---|---|---|---|${withGpu ? '---|---|' : ''}`,
    ...rows.map((r) => `| ${r.case.id} | ${cell(r.explicit)} | ${verdict(r.case, r.explicit)} | ${cell(r.fire)} |` +
      (withGpu ? ` ${cell(r.gpu)} | ${cell(r.gpuFire)} |` : '')),
    end,
  ];
  const a = doc.indexOf(begin), b = doc.indexOf(end);
  const next = a >= 0 && b > a ? doc.slice(0, a) + lines.join('\n') + doc.slice(b + end.length) : `${doc}\n${lines.join('\n')}\n`;
  mkdirSync(dirname(path), { recursive: true });
  writeFileSync(path, next);
  writeFileSync(join(root, 'bench/results/stress-dt.svg'), stressDtChart(materials));
}

main(process.argv.slice(2)).then(
  (code) => process.exit(code),
  (e) => {
    console.error(e instanceof ResultOverwriteError ? `stress: ${e.message}` : e);
    process.exit(1);
  },
);
