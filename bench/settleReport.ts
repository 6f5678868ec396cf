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
  /** Settle with the L-BFGS polish: converged or not, its iterations, ms and largest move over the diagonal. */
  lbfgs?: { converged: boolean; iterations: number; ms: number; move: number };
  /** The CPU budget this row stopped at when it did not reach rest (default: the result's). */
  budgetMs?: number;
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
  const L: string[] = ['## Settle: time to rest of the default path', ''];
  L.push(
    `\`npx tsx bench/settle.ts [--case a,b] [--budget-ms N]\` (bench/settle.ts, CPU float64 in node, one process, cases ` +
      'run one after another; a run of some cases replaces those in bench/results/settle.json, one with --rows only those ' +
      'rows: the others keep their earlier run and load average, as the box pleat\'s non-default rows here). The app\'s input as a ' +
      `user gives it: the fold slider ramps from 0 to the case's percent over ${r.rampFrames} frames of ${r.stepsPerFrame} ` +
      'steps, then stops. Time to rest counts from that stop to the app\'s rest rule (app/engine/sleep.ts: max ½m|v|² and ' +
      'max |F| under the model\'s thresholds at two frame checks in a row), in CPU ms of the stepping (a Newton finish ' +
      'included); frames to rest bound the app\'s wall time from below at 60 Hz. Rows: the default path (the worker\'s ' +
      `settle solver, app/model/settleSolver.ts: explicit ζ 0.1 while the input moves, FIRE after ${r.quietFrames} still ` +
      'frames with its ramp-in and a per-frame move cap; from 1,000 nodes L-BFGS instead of FIRE, a frame\'s steps as ' +
      'iterations, the shown state chasing its iterate under the cap, then FIRE from its result), the same with FIRE and ' +
      'the blocking Newton finish once FIRE\'s residual is under 1e-4 (before L-BFGS; box pleat only), the hand-over options alone (ramp-in only, as before; cap only), the original\'s explicit scheme (ζ 0.45, the same ' +
      'model and material, app/model/cpuSolver.ts: the original app\'s own time is longer still, issue 19\'s table), the ' +
      "app's explicit (ζ 0.1) and FIRE alone. Error: largest node distance from the Newton reference " +
      '(app/model/staticSolver.ts) after rigid alignment, over the sheet diagonal. Hand-over: the largest per-frame node ' +
      'move of any polish frame (ramp-in, capped frames, the finish\'s or the chase\'s frames) and of the 3 explicit frames before it, over ' +
      'the diagonal. Steps: frames × steps a frame, as asked. "—": not at rest within the row\'s CPU budget.',
    '',
  );
  L.push(`- ${r.date.slice(0, 10)}: ${machineLine}`, '');
  L.push('| pattern | original\'s explicit, CPU ms to rest | default path, CPU ms to rest | default path, frames to rest | ratio | error at rest / diagonal | largest polish frame move / diagonal | load avg |');
  L.push('|---|---|---|---|---|---|---|---|');
  for (const c of r.cases) {
    const d = c.rows.find((x) => x.solver === 'settle');
    const o = c.rows.find((x) => x.solver === 'paper-zeta0.45');
    if (!d || !o) continue;
    const budget = o.budgetMs ?? r.budget.cpuMs;
    const orig = o.cpuMs === null ? `> ${int(budget)}` : int(o.cpuMs);
    const ratio = d.cpuMs ? `${o.cpuMs === null ? '> ' : ''}${((o.cpuMs ?? budget) / d.cpuMs).toFixed(0)}×` : '—';
    L.push(`| ${c.name} (${c.nodes} nodes, ${c.percent ?? r.percent} %) | ${orig} | ${int(d.cpuMs)} | ${int(d.frames ?? null)} | ${ratio} | ${exp(d.errorAtRest)} | ${d.handOver ? exp(d.handOver.frame) : ''} | ${Math.max(d.loadAverage, o.loadAverage).toFixed(2)} |`);
  }
  L.push('');
  L.push('Every row:', '');
  L.push('| pattern | solver | steps to rest | frames | CPU ms | wall ms | error at rest / diagonal | hand-over move / diagonal (before) | finish | load avg |');
  L.push('|---|---|---|---|---|---|---|---|---|---|');
  for (const c of r.cases) {
    for (const row of c.rows) {
      const h = row.handOver ? `${exp(row.handOver.frame)} (${exp(row.handOver.before)})` : '';
      const f = row.finish ? `Newton ${row.finish.accepted ? 'kept' : 'refused'}, ${int(row.finish.ms)} ms, move ${exp(row.finish.move)}`
        : row.lbfgs ? `L-BFGS ${int(row.lbfgs.iterations)} it${row.lbfgs.converged ? '' : ' (not converged)'}, ${int(row.lbfgs.ms)} ms, move ${exp(row.lbfgs.move)}` : '';
      L.push(`| ${c.name} (${c.nodes} nodes) | ${row.label} | ${int(row.steps)} | ${int(row.frames ?? null)} | ${int(row.cpuMs)} | ${int(row.ms)} | ${exp(row.errorAtRest)} | ${h} | ${f} | ${row.loadAverage.toFixed(2)} |`);
    }
  }
  L.push('');
  return L;
}
