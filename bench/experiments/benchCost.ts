// What each unit of the full `npm run bench` costs, to predict its time on an idle 2-core machine from a run on a
// loaded one (issue 19): per unit the wall time, this process's CPU time and the CPU time of its child processes
// (Chromium: browser, GPU/SwiftShader, renderer; /proc), with the load average. On an idle machine a unit that works
// on a step budget takes about its CPU time (at most node + children, run one after the other); a loaded machine
// stretches only the wall time. Writes nothing under bench/results.
//   npx tsx bench/experiments/benchCost.ts cpu|gpu|scaling|savings [--case <name>]... [--refs <file.json>]
// `--refs` caches the Newton references (cpu writes it, gpu reads it) so that the GPU part does not recompute them.
import { existsSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { cases, machineInfo, reference, runCpuCase } from '../run.ts';
import { caseModel, type CpuCase, type Reference } from '../cpu.ts';
import { load1 } from '../progress.ts';

const TICK = 100; // USER_HZ of /proc/<pid>/stat on Linux

/** CPU seconds (user + system) of every live descendant of this process. */
function childCpuSeconds(): number {
  const parent = new Map<number, number>();
  const ticks = new Map<number, number>();
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      const s = readFileSync(`/proc/${d}/stat`, 'utf8');
      const f = s.slice(s.lastIndexOf(')') + 2).split(' ');
      parent.set(Number(d), Number(f[1]));
      ticks.set(Number(d), Number(f[11]) + Number(f[12]));
    } catch {
      // gone meanwhile
    }
  }
  let total = 0;
  for (const [pid, t] of ticks) {
    for (let p = parent.get(pid); p !== undefined && p > 1; p = parent.get(p)) {
      if (p === process.pid) { total += t; break; }
    }
  }
  return total / TICK;
}

interface Mark { wall: number; cpu: number; child: number }
const mark = (): Mark => {
  const u = process.cpuUsage();
  return { wall: performance.now() / 1000, cpu: (u.user + u.system) / 1e6, child: childCpuSeconds() };
};
const rows: { unit: string; wall: number; cpu: number; child: number; load: number }[] = [];
let last = mark();
function unit(what: string): void {
  const m = mark();
  const r = { unit: what, wall: m.wall - last.wall, cpu: m.cpu - last.cpu, child: Math.max(0, m.child - last.child), load: load1() };
  rows.push(r);
  console.error(`COST ${what}: wall ${r.wall.toFixed(1)} s, node CPU ${r.cpu.toFixed(1)} s, children CPU ${r.child.toFixed(1)} s, load ${r.load}`);
  last = m;
}

function saveRefs(file: string, refs: Map<string, Reference>): void {
  const out: Record<string, unknown> = {};
  for (const [k, r] of refs) out[k] = { positions: Array.from(r.positions), creaseAngles: Array.from(r.creaseAngles), iterations: r.iterations, residual: r.residual, ms: r.ms };
  writeFileSync(file, JSON.stringify(out));
}
function loadRef(file: string, c: CpuCase): Reference | null {
  if (!existsSync(file)) return null;
  const r = (JSON.parse(readFileSync(file, 'utf8')) as Record<string, { positions: number[]; creaseAngles: number[]; iterations: number; residual: number; ms: number }>)[c.name];
  return r ? { model: caseModel(c), positions: Float64Array.from(r.positions), creaseAngles: Float64Array.from(r.creaseAngles), iterations: r.iterations, residual: r.residual, ms: r.ms } : null;
}

async function main(argv: string[]): Promise<void> {
  const part = argv[0];
  const only = argv.flatMap((a, i) => (argv[i - 1] === '--case' ? [a] : []));
  const refsAt = argv.indexOf('--refs');
  const refsFile = refsAt >= 0 ? argv[refsAt + 1] : null;
  const list = cases(false).filter((c) => only.length === 0 || only.includes(c.name));
  const quiet = () => undefined;
  console.error(`benchCost ${part}: load ${load1()}`);
  const refs = new Map<string, Reference>();
  if (part === 'cpu') {
    for (const c of list) {
      last = mark();
      refs.set(c.name, reference(c, quiet));
      unit(`${c.name} reference`);
      runCpuCase(c, false, quiet, refs.get(c.name)!, unit);
    }
    if (refsFile) saveRefs(refsFile, refs);
  } else if (part === 'gpu' || part === 'scaling') {
    const { labMachine, openLab, runGpuCase, ensureBuild } = await import('../gpu.ts');
    await ensureBuild(false, console.error);
    const lab = await openLab();
    try {
      last = mark();
      if (part === 'gpu') {
        for (const c of list) {
          const r = (refsFile && loadRef(refsFile, c)) || reference(c, quiet);
          last = mark();
          await runGpuCase(lab, c, r, false, labMachine(machineInfo(), lab), quiet, unit);
        }
      } else {
        const { runScaling } = await import('../scaling.ts');
        await runScaling({ page: lab.page, gpuSource: 'gpu', log: quiet, onUnit: unit }, false, labMachine(machineInfo(), lab));
      }
    } finally {
      await lab.harness.close();
    }
  } else if (part === 'savings') {
    const { runSavings } = await import('../savings.ts');
    last = mark();
    await runSavings({ quick: false, machine: machineInfo(), log: quiet });
    unit('savings');
  } else {
    throw new Error(`benchCost: part must be cpu, gpu, scaling or savings (got "${part ?? ''}")`);
  }
  const sum = (k: 'wall' | 'cpu' | 'child') => rows.reduce((t, r) => t + r[k], 0);
  console.log(JSON.stringify({ part, rows, total: { wall: sum('wall'), cpu: sum('cpu'), child: sum('child') } }, null, 1));
}

main(process.argv.slice(2)).catch((e) => {
  console.error(e);
  process.exitCode = 1;
});
