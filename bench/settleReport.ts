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
  lbfgs?: { converged: boolean; iterations: number; ms: number; move: number; factorizations?: number; factorMs?: number };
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
  /** How the reference was solved (older results: Newton), its relative residual, energy and wall ms. */
  reference?: { method: 'newton' | 'lbfgs'; residual: number; energy: number | null; ms: number; /** Where it started, when not from flat. */ from?: string };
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

/** Issue 19's goals for the default path: ≥ 20× sooner at rest than the original's explicit, ≤ 2 s up to 6,000 nodes, error ≤ 1e-3. */
export const SETTLE_GOALS = { ratio: 20, seconds: 2, maxNodes: 6000, error: 1e-3 } as const;
/** The app steps one frame at a time at 60 Hz at most: its time to rest is at least this many ms a frame. */
const FRAME_MS = 1000 / 60;

export interface SettleGoalRow {
  name: string;
  /** Original's CPU ms over the default path's; a lower bound (`atLeast`) when the original was not at rest in its budget. */
  ratio: number | null;
  /** The same by steps to rest, and by time to rest (the larger of CPU ms and frames at 60 Hz, both rows). */
  stepRatio: number | null;
  timeRatio: number | null;
  atLeast: boolean;
  /** The app's time to rest, bounded from below: the larger of the CPU ms and frames at 60 Hz; null: not at rest. */
  ms: number | null;
  error: number | null;
  meetsRatio: boolean;
  /** Null: above SETTLE_GOALS.maxNodes, the 2 s goal does not apply. */
  meetsTime: boolean | null;
  meetsError: boolean;
  /** The default row's CPU budget (shown when it was not at rest). */
  budgetMs: number;
}

/** Each case's default row against issue 19's goals (cases without both rows are left out). */
export function settleGoals(r: SettleResult): SettleGoalRow[] {
  const out: SettleGoalRow[] = [];
  for (const c of r.cases) {
    const d = c.rows.find((x) => x.solver === 'settle');
    const o = c.rows.find((x) => x.solver === 'paper-zeta0.45');
    if (!d || !o) continue;
    const atRest = d.cpuMs !== null;
    const atLeast = o.cpuMs === null;
    const ratio = atRest && d.cpuMs! > 0 ? (o.cpuMs ?? o.budgetMs ?? r.budget.cpuMs) / d.cpuMs! : null;
    const ms = atRest ? Math.max(d.cpuMs!, (d.frames ?? 0) * FRAME_MS) : null;
    const stepRatio = atRest && d.steps && o.steps !== null ? o.steps / d.steps : null;
    const oMs = o.cpuMs === null ? null : Math.max(o.cpuMs, (o.frames ?? 0) * FRAME_MS);
    const timeRatio = ms && oMs !== null ? oMs / ms : null;
    out.push({
      name: `${c.name} (${c.nodes} nodes, ${c.percent ?? r.percent} %)`, ratio, stepRatio, timeRatio, atLeast, ms, error: d.errorAtRest,
      meetsRatio: ratio !== null && ratio >= SETTLE_GOALS.ratio,
      meetsTime: c.nodes > SETTLE_GOALS.maxNodes ? null : ms !== null && ms <= SETTLE_GOALS.seconds * 1000,
      meetsError: d.errorAtRest !== null && d.errorAtRest <= SETTLE_GOALS.error,
      budgetMs: d.budgetMs ?? r.budget.cpuMs,
    });
  }
  return out;
}

/** The goals as prose: which rows meet each and which do not, with the figures. */
export function settleGoalLines(goals: SettleGoalRow[]): string[] {
  const notAtRest = (g: SettleGoalRow) => `not at rest within ${(g.budgetMs / 1000).toFixed(0)} s CPU`;
  const ratio = (g: SettleGoalRow) => (g.ratio === null ? notAtRest(g) : `${g.atLeast ? '≥ ' : ''}${g.ratio.toFixed(0)}×${g.atLeast ? ', the original not at rest within its budget' : ''}`);
  const time = (g: SettleGoalRow) => (g.ms === null ? notAtRest(g) : `${(g.ms / 1000).toFixed(2)} s`);
  const list = (xs: SettleGoalRow[], f: (g: SettleGoalRow) => string) => (xs.length ? xs.map((g) => `${g.name} ${f(g)}`).join('; ') : 'none');
  const timed = goals.filter((g) => g.meetsTime !== null);
  return [
    `Issue 19's goals for the default path, row by row (this table):`,
    '',
    `- At rest ${SETTLE_GOALS.ratio}× sooner than the original's explicit (CPU ms over CPU ms). Met: ${list(goals.filter((g) => g.meetsRatio), ratio)}. ` +
      `Not met: ${list(goals.filter((g) => !g.meetsRatio), ratio)}.`,
    `- The same by steps to rest and by time to rest (the larger of CPU ms and frames at 60 Hz, on both paths), steps / time: ` +
      `${goals.map((g) => `${g.name} ${g.stepRatio === null ? '—' : `${g.stepRatio.toFixed(0)}×`} / ${g.timeRatio === null ? '—' : `${g.timeRatio.toFixed(0)}×`}`).join('; ') || 'none'}.`,
    `- At rest within ${SETTLE_GOALS.seconds} s up to ${SETTLE_GOALS.maxNodes.toLocaleString('en-US')} nodes (the larger of the CPU time and the frames at 60 Hz, a lower bound on the app's time). ` +
      `Met: ${list(timed.filter((g) => g.meetsTime), time)}. Not met: ${list(timed.filter((g) => !g.meetsTime), time)}.`,
    `- Within ${SETTLE_GOALS.error.toExponential(0)} of the reference at rest (over the diagonal). Met: ${list(goals.filter((g) => g.meetsError), (g) => exp(g.error))}. ` +
      `Not met: ${list(goals.filter((g) => !g.meetsError), (g) => (g.error === null ? notAtRest(g) : exp(g.error)))}.`,
    '',
  ];
}

export function settleMarkdown(r: SettleResult, machineLine: string): string[] {
  const L: string[] = ['## Settle: time to rest of the default path', ''];
  L.push(
    `\`npx tsx bench/settle.ts [--case a,b] [--budget-ms N]\` (bench/settle.ts, CPU float64 in node, one process, cases ` +
      'run one after another; a run of some cases replaces those in bench/results/settle.json, one with --rows only those ' +
      'rows: the others keep their earlier run and load average; a case with fewer rows had only those run, within its CPU budget). The app\'s input as a ' +
      `user gives it: the fold slider ramps from 0 to the case's percent over ${r.rampFrames} frames of ${r.stepsPerFrame} ` +
      'steps, then stops. Time to rest counts from that stop to the app\'s rest rule (app/engine/sleep.ts: max ½m|v|² and ' +
      'max |F| under the model\'s thresholds at two frame checks in a row), in CPU ms of the stepping (a Newton finish ' +
      'included); frames to rest bound the app\'s wall time from below at 60 Hz. Rows: the default path (the worker\'s ' +
      `settle solver, app/model/settleSolver.ts: explicit ζ 0.1 while the input moves; below 1,000 nodes FIRE after 3 still ` +
      'frames, no ramp-in, its per-frame move cap raised to the last explicit frame\'s move when that was larger, and the ' +
      `Newton finish once FIRE's residual is under 1e-4; from 1,000 nodes after ${r.quietFrames} still frames with the ramp-in and the cap, ` +
      'L-BFGS instead of FIRE, a frame\'s steps as ' +
      'iterations, the shown state chasing its iterate under the cap, then FIRE from its result), the same with FIRE and ' +
      'the blocking Newton finish once FIRE\'s residual is under 1e-4 (before L-BFGS; the default itself under 1,000 nodes), the default before the small-pattern rule (FIRE alone under 1,000 nodes), the hand-over options alone (ramp-in only, as before; cap only), the original\'s explicit scheme (ζ 0.45, the same ' +
      'model and material, app/model/cpuSolver.ts: the original app\'s own time is longer still, issue 19\'s table), the ' +
      "app's explicit (ζ 0.1) and FIRE alone. Contact is off in every row, as in the original's comparison: folded flat, " +
      'the crane\'s layers pass through each other. Error: largest node distance from the reference after rigid ' +
      'alignment, over the sheet diagonal. The reference is Newton (app/model/staticSolver.ts; on the multistable box ' +
      'pleats from FIRE\'s state (the box pleat) or from the app\'s explicit dynamics after the same input, where its ' +
      'polished checkpoints agree (the tessellation, docs/decisions/settle-branch.md)), except for the crane folded flat (100 %): there Newton from flat stalls near a relative ' +
      'residual of 1e-4 on another shape, about half the diagonal away, so the reference is L-BFGS from flat ' +
      '(app/model/lbfgs.ts) to 1e-9, at an energy of about zero: every bar, crease and face at rest, the global minimum ' +
      '(bench/experiments/crane100Reference.ts compares the candidates). Hand-over: the largest per-frame node ' +
      'move of any polish frame (ramp-in, capped frames, the finish\'s or the chase\'s frames) and of the 3 explicit frames before it, over ' +
      'the diagonal. Steps: frames × steps a frame, as asked. "—": not at rest within the row\'s CPU budget.',
    '',
  );
  L.push(`- ${r.date.slice(0, 10)}: ${machineLine}`, '');
  L.push('| pattern | original\'s explicit, CPU ms to rest | default path, CPU ms to rest | default path, frames to rest | ratio (CPU ms) | error at rest / diagonal | largest polish frame move / diagonal | load avg |');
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
  L.push(...settleGoalLines(settleGoals(r)));
  const refs = r.cases.filter((c) => c.reference).map((c) => {
    const f = c.reference!;
    const how = f.method === 'lbfgs' ? 'L-BFGS from flat (app/model/lbfgs.ts)' : 'Newton (app/model/staticSolver.ts)';
    return `${c.name}: ${how}${f.from ? `, started ${f.from}` : ''}, ${int(c.referenceIterations)} it, relative residual ${exp(f.residual)}${f.energy === null ? '' : `, energy ${exp(f.energy)}`}, ${int(f.ms)} ms wall`;
  });
  if (refs.length) L.push(`References: ${refs.join('; ')}.`, '');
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
