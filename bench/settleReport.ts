// The settle bench's result (bench/settle.ts) and its section of docs/BENCHMARKS.md, as pure data and formatting.
import type { Machine } from './run.ts';

export interface SettleRow {
  solver: string;
  label: string;
  /** Steps and CPU / wall ms from the input's end (the last fold change) to rest (the app's rule); null: never. */
  steps: number | null;
  /** Frames from the input's end to rest (≥ frames / 60 s in the app at 60 Hz). */
  frames?: number | null;
  cpuMs: number | null;
  ms: number | null;
  /** Largest node distance from the Newton reference after rigid alignment, over the sheet's diagonal, at rest. */
  errorAtRest: number | null;
  /** Settle only: the largest per-frame node move over the diagonal in the polish's first 8 frames, and in the 3 before. */
  handOver?: { frame: number; before: number };
  /** Settle with the Newton finish: whether it was kept, its ms and its largest move over the diagonal. */
  finish?: { accepted: boolean; ms: number; move: number };
  loadAverage: number;
}

export interface SettleCase {
  name: string;
  nodes: number;
  /** Fold percent of this case (older results: the result's). */
  percent?: number;
  referenceIterations: number;
  rows: SettleRow[];
}

export interface SettleResult {
  kind: 'origami-xr-settle';
  date: string;
  machine: Machine;
  stepsPerFrame: number;
  rampFrames: number;
  quietFrames: number;
  percent: number;
  /** Per row: stop after this many steps or this much CPU time from the input's end (the row then reads —). */
  budget: { steps: number; cpuMs: number };
  cases: SettleCase[];
}

const int = (x: number | null) => (x === null ? '—' : Math.round(x).toLocaleString('en-US'));
const exp = (x: number | null) => (x === null ? '—' : x.toExponential(1));

export function settleMarkdown(r: SettleResult, machineLine: string): string[] {
  const L: string[] = ['## Settle: time to rest (settle solvers, not the default)', ''];
  L.push(
    `\`npx tsx bench/settle.ts\` (bench/settle.ts, CPU float64 in node). The app's input as a user gives it: the fold ` +
      `slider ramps from 0 to ${r.percent} % over ${r.rampFrames} frames of ${r.stepsPerFrame} steps, then stops. ` +
      'Time to rest counts from that stop to the app\'s rest rule (app/engine/sleep.ts: max ½m|v|² and max |F| under ' +
      'the model\'s thresholds at two frame checks in a row). Rows: the settle solver (app/model/settleSolver.ts: explicit ' +
      `ζ 0.1 while the input moves, FIRE after ${r.quietFrames} still frames), the original's explicit scheme (ζ 0.45), ` +
      "the app's explicit (ζ 0.1) and FIRE alone, in one run. Error: largest node distance from the Newton reference " +
      '(app/model/staticSolver.ts) after rigid alignment, over the sheet diagonal. Hand-over: the largest per-frame node ' +
      'move in the polish\'s first 8 frames (its ramp-in of 1/16, 1/8, … of the steps, then full frames), and in the 3 ' +
      'explicit frames before it, over the diagonal. Steps: frames × steps a frame, as asked.',
    '',
  );
  L.push(`- ${r.date.slice(0, 10)}: ${machineLine}`, '');
  L.push('| pattern | solver | steps to rest | CPU ms | wall ms | error at rest / diagonal | hand-over move / diagonal (before) | load avg |');
  L.push('|---|---|---|---|---|---|---|---|');
  for (const c of r.cases) {
    for (const row of c.rows) {
      const h = row.handOver ? `${exp(row.handOver.frame)} (${exp(row.handOver.before)})` : '';
      L.push(`| ${c.name} (${c.nodes} nodes) | ${row.label} | ${int(row.steps)} | ${int(row.cpuMs)} | ${int(row.ms)} | ${exp(row.errorAtRest)} | ${h} | ${row.loadAverage.toFixed(2)} |`);
    }
  }
  L.push('');
  for (const c of r.cases) {
    const settle = c.rows.find((x) => x.solver === 'settle');
    const original = c.rows.find((x) => x.solver === 'paper-zeta0.45');
    if (!settle?.cpuMs || !original) continue;
    const ratio = (original.cpuMs ?? r.budget.cpuMs) / settle.cpuMs;
    const never = original.cpuMs === null ? ` (the original did not reach rest within ${r.budget.steps.toLocaleString('en-US')} steps / ${r.budget.cpuMs / 1000} s CPU)` : '';
    L.push(`- ${c.name}: settle reaches rest ${never ? '≥ ' : ''}${ratio.toFixed(0)}× sooner than the original's explicit scheme (CPU ms)${never}.`);
  }
  L.push('');
  return L;
}
