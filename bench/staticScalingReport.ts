// docs/BENCHMARKS.md §Static solvers at scale, from bench/results/static-scaling.json (bench/staticScaling.ts).
import { existsSync, readFileSync } from 'node:fs';
import type { Machine } from './run.ts';
import { machineLine } from './scaling.ts';

export interface StaticScalingRow {
  case: string;
  nodes: number;
  solver: 'cholesky' | 'cg' | 'fire';
  ms: number;
  iterations: number;
  linearIterations?: number;
  residual: number | null;
  converged: boolean;
  distance: number | null;
  distanceToFire: number | null;
  reference: string;
  loadAverage: number;
}

export interface StaticScalingResult {
  kind: 'origami-xr-static-scaling';
  date: string;
  tol: number;
  fireBudgetMs: number;
  machine: Machine;
  rows: StaticScalingRow[];
}

const SOLVER = { cholesky: 'Newton, envelope Cholesky', cg: 'Newton–Krylov (CG)', fire: 'CPU FIRE' } as const;
const exp = (x: number | null) => (x === null ? '—' : x.toExponential(1));

/** The section's lines; none when there is no result file. */
export function staticScalingMarkdown(file: string): string[] {
  if (!existsSync(file)) return [];
  const r = JSON.parse(readFileSync(file, 'utf8')) as StaticScalingResult;
  const L: string[] = ['## Static solvers at scale', ''];
  L.push(`${r.date.slice(0, 10)}: ${machineLine(r.machine)} The machine is shared with other work: wall times carry the load`);
  L.push('average beside them and compare only within a row group. `npx tsx bench/staticScaling.ts` (one run, cases in turn).', '');
  L.push(`Default material, every M/V crease driven from flat, no pins; each solver stops at a relative residual ≤ ${r.tol.toExponential(0)} (FIRE: or after`);
  L.push(`${Math.round(r.fireBudgetMs / 1000)} s). Distances: largest node distance after rigid alignment, over the sheet's diagonal, to the Cholesky`);
  L.push('result (to CG\'s where Cholesky was not run) and to FIRE\'s end state (the branch the dynamics takes). Iterations:');
  L.push('Newton steps (CG steps in all, in brackets), or FIRE steps. A pattern without a Cholesky row: not run there');
  L.push('(`--skip-cholesky-above`, for time: the envelope factor costs about nodes × bandwidth² per Newton step).', '');
  L.push('| pattern | nodes | solver | wall s | iterations | residual | converged | distance to reference | distance to FIRE | load |');
  L.push('|---|---|---|---|---|---|---|---|---|---|');
  for (const row of r.rows) {
    const its = row.linearIterations !== undefined ? `${row.iterations} (${row.linearIterations})` : `${row.iterations}`;
    const dist = row.distance === null ? `(reference: ${row.reference})` : exp(row.distance);
    L.push(`| ${row.case} | ${row.nodes.toLocaleString('en-US')} | ${SOLVER[row.solver]} | ${(row.ms / 1000).toFixed(1)} | ${its} | ${exp(row.residual)} | ${row.converged ? 'yes' : 'no'} | ${dist} | ${exp(row.distanceToFire)} | ${row.loadAverage} |`);
  }
  L.push('');
  return L;
}
