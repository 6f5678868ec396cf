// `npx tsx bench/contact.ts [--quick]`: what self-contact costs and what it buys, on the float64 CPU solver in node.
// Cost: ms per explicit step with contact off and on, interleaved in one run, on the original app's box pleat
// (2,704 nodes) and a 50 × 50 Miura, each folded to 50 % first. Effect: intersecting triangle pairs (the exact test)
// against fold percent, folded from flat to 100 %, with and without contact. Writes bench/results/contact.json,
// bench/results/contact-pairs.svg and docs/CONTACT.md.
// `--before DIR` (a checkout of an earlier commit, e.g. a git worktree) also times that tree's CpuSolver with contact
// on, from the same state as this tree's, in the same interleaved rounds: a before/after in one run.
import { readFileSync, writeFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { resolve } from 'node:path';
import { importPattern } from '../app/fold/import.ts';
import { compileModel } from '../app/model/compile.ts';
import { CpuSolver } from '../app/model/cpuSolver.ts';
import { defaultThickness } from '../app/model/contact.ts';
import { intersectingPairs } from '../app/model/selfIntersection.ts';
import type { OrigamiModel } from '../app/model/types.ts';
import { APP_DEFAULT_PARAMS } from '../app/store.ts';
import { miuraOri } from '../patterns/generators/miura.ts';
import { lineChart } from './chart.ts';

const quick = process.argv.includes('--quick');
const beforeAt = process.argv.indexOf('--before');
const beforeDir = beforeAt >= 0 ? process.argv[beforeAt + 1] : null;
if (beforeAt >= 0 && !beforeDir) throw new Error('--before needs a directory (a checkout of the earlier commit)');
type SolverCtor = new () => CpuSolver;
const BeforeSolver: SolverCtor | null = beforeDir ? ((await import(`${resolve(beforeDir)}/app/model/cpuSolver.ts`)) as { CpuSolver: SolverCtor }).CpuSolver : null;

function fromFile(path: string): OrigamiModel {
  return compileModel(importPattern(readFileSync(path, 'utf8'), { filename: path }).fold);
}

interface CostRow {
  pattern: string;
  nodes: number;
  thickness: number;
  msOff: number;
  msOn: number;
  ratio: number;
  contacts: number;
  candidates: number;
  rebuilds: number;
  loadAverage: number;
  /** With --before: the earlier tree's ms/step with contact on, and its rebuilds in the timed steps. */
  msBefore?: number;
  rebuildsBefore?: number;
}

/** Best of `rounds` interleaved timings of `steps` steps, contact off and on, each solver folded to 50 % first. */
function cost(pattern: string, model: OrigamiModel, warm: number, steps: number, rounds: number): CostRow {
  const thickness = defaultThickness(model);
  const make = (contact: boolean, Solver: SolverCtor = CpuSolver) => {
    const s = new Solver();
    s.load(model);
    s.setParams({ ...APP_DEFAULT_PARAMS });
    if (contact) s.setContact({ thickness });
    s.setFoldPercent(50);
    s.step(warm);
    return s;
  };
  const off = make(false), on = make(true);
  // The earlier tree continues from this tree's warmed state (setState rebuilds its list).
  let before: CpuSolver | null = null;
  if (BeforeSolver) {
    const b = new BeforeSolver();
    b.load(model);
    b.setParams({ ...APP_DEFAULT_PARAMS });
    b.setContact({ thickness });
    b.setFoldPercent(50);
    b.setState(on.positions.slice(), on.velocities.slice());
    on.setState(on.positions.slice(), on.velocities.slice());
    before = b;
  }
  const rebuilds0 = on.contactStats!.rebuilds, rebuildsBefore0 = before?.contactStats?.rebuilds ?? 0;
  const best = { off: Infinity, on: Infinity, before: Infinity };
  const runs: [CpuSolver, keyof typeof best][] = [[off, 'off'], [on, 'on']];
  if (before) runs.push([before, 'before']);
  for (let r = 0; r < rounds; r++) {
    for (const [s, which] of runs) {
      const t0 = performance.now();
      s.step(steps);
      best[which] = Math.min(best[which], (performance.now() - t0) / steps);
    }
  }
  const bestOff = best.off, bestOn = best.on;
  const c = on.contactStats!;
  const row = {
    pattern, nodes: model.nodeCount, thickness, msOff: bestOff, msOn: bestOn, ratio: bestOn / bestOff,
    contacts: c.contacts, candidates: c.candidates, rebuilds: c.rebuilds - rebuilds0, loadAverage: loadavg()[0],
    ...(before ? { msBefore: best.before, rebuildsBefore: before.contactStats!.rebuilds - rebuildsBefore0 } : {}),
  };
  const was = before ? ` (before: ${best.before.toFixed(3)}, ${(best.before / bestOff).toFixed(2)}×)` : '';
  console.error(`contact cost: ${pattern}: ${bestOff.toFixed(3)} → ${bestOn.toFixed(3)} ms/step (${row.ratio.toFixed(2)}×)${was}`);
  return row;
}

interface PairsSeries {
  pattern: string;
  contact: boolean;
  /** [fold percent, intersecting pairs] after each 5 %. */
  points: [number, number][];
}

function pairs(pattern: string, model: OrigamiModel, contact: boolean): PairsSeries {
  const s = new CpuSolver();
  s.load(model);
  s.setParams({ ...APP_DEFAULT_PARAMS });
  if (contact) s.setContact({ thickness: defaultThickness(model) });
  const points: [number, number][] = [];
  for (let k = 1; k <= 20; k++) {
    s.setFoldPercent(5 * k);
    s.step(1000);
    points.push([5 * k, intersectingPairs(s.positions, model.faces).length]);
  }
  console.error(`contact pairs: ${pattern}, contact ${contact ? 'on' : 'off'}: ${points.map((p) => p[1]).join(' ')}`);
  return { pattern, contact, points };
}

const REF = 'tests/fixtures/reference/origamisimulator';
const miuraCells = quick ? 20 : 50;
const miura = compileModel(miuraOri({ cellsX: miuraCells, cellsY: miuraCells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
const costRows = [
  cost('BoxPleatPyramid.fold', fromFile(`${REF}/Pleating/BoxPleatPyramid.fold`), quick ? 500 : 3000, quick ? 50 : 200, 3),
  cost(`Miura ${miuraCells}×${miuraCells}`, miura, quick ? 200 : 1000, quick ? 20 : 50, 3),
  // The same jump to 50 %, timed once the sheet has settled (bench/experiments/miuraState.ts: by 8,000 steps the
  // largest node step is under 0.01 t): the state a user looks at, where the row above is a transient.
  cost(`Miura ${miuraCells}×${miuraCells}, settled`, miura, quick ? 2000 : 8000, quick ? 20 : 50, 3),
];
const pairSeries: PairsSeries[] = [];
for (const id of ['bird-base', 'frog-base', 'crane']) {
  const model = fromFile(`patterns/library/${id}.fold`);
  for (const contact of [false, true]) pairSeries.push(pairs(id, model, contact));
}

const machine = `${cpus()[0]?.model ?? 'unknown CPU'}, ${cpus().length} cores, node ${process.version}`;
const date = new Date().toISOString();
writeFileSync('bench/results/contact.json', JSON.stringify({ date, machine, quick, cost: costRows, pairs: pairSeries }, null, 1) + '\n');
// Log axes: pairs + 1, so that zero (the contact runs) sits on the bottom line.
const svg = lineChart({
  title: 'Intersecting triangle pairs while folding from flat (explicit, 1,000 steps per 5 %)',
  xLabel: 'fold percent',
  yLabel: 'intersecting pairs + 1',
  series: pairSeries.map((p) => ({ label: `${p.pattern}, contact ${p.contact ? 'on' : 'off'}`, points: p.points.map(([x, y]) => [x, y + 1] as const), dashed: p.contact })),
});
writeFileSync('bench/results/contact-pairs.svg', svg);

const L: string[] = [];
L.push('# Self-contact: cost and effect', '');
L.push(`Generated by \`npx tsx bench/contact.ts${quick ? ' --quick' : ''}\` on ${date.slice(0, 10)} (${machine}); the float64 CPU`);
L.push('explicit solver in node, app material (ζ 0.1), each pattern at its default thickness (below). The method is');
L.push('in [NUMERICS.md](NUMERICS.md) §Contact. The GPU solvers have the same term in float32: §On the GPU below.');
L.push('Contact on includes the crease hinges\' barrier (hingeContact.ts).', '');
L.push('## Default thickness', '');
L.push('`defaultThickness(model)` in app/model/contact.ts: a quarter of the mean bar length, at most 0.5 % of the');
L.push("sheet's largest side. The pair list holds pairs within t + skin (skin = t) that were at least 1.5 t apart at");
L.push('rest, so on a flat or gently folded sheet its length per node grows with ((t + skin) / bar)². With t = 0.005 and');
L.push('the former skin of half a bar, a 50 × 50 Miura (mean bar 0.01) listed 780k pairs for 326 in contact. A quarter bar keeps the');
L.push('barrier well inside a panel (a node meets the paper, not its neighbours), and coarse patterns (the bases, the');
L.push('crane, the box pleat: mean bar ≥ 0.02) keep the 0.5 % of the sheet they had. A thickness set in the panel,');
L.push('the API or `simulate --thickness` is used as given.', '');
L.push('## Cost per step', '');
L.push('Each solver was folded to 50 % first (the slider jumped there in one frame, then 3,000 explicit steps for the box');
L.push('pleat and 1,000 for the Miura). Timings are the best of 3 interleaved rounds in one run, so use the ratio.');
L.push('The plain Miura row is a transient: 1,000 steps after the jump its creases overshoot to about 145 % of their');
L.push('target and the sheet lies collapsed 7.5 t thick, held apart by the barrier; by 1,500 steps it has sprung open');
L.push('with no pair in contact (bench/experiments/miuraState.ts). The settled row is the same jump timed after');
L.push('8,000 steps, at rest: what a user sees at 50 %.');
L.push("The list is rebuilt once a node could pass half the skin (t), less what the sheet's shrinking takes, within two");
L.push("more steps, counting its motion relative to the sheet's common affine motion (NUMERICS.md §Contact). Earlier");
L.push('runs of this bench: [BENCHMARKS.md](BENCHMARKS.md) §Self-contact.', '');
L.push('| pattern | nodes | thickness | ms/step, contact off | ms/step, on | on / off | pairs in contact | listed pairs | list rebuilds in the timed steps | load |');
L.push('|---|---|---|---|---|---|---|---|---|---|');
for (const r of costRows) {
  L.push(`| ${r.pattern} | ${r.nodes} | ${r.thickness.toPrecision(2)} | ${r.msOff.toFixed(3)} | ${r.msOn.toFixed(3)} | ${r.ratio.toFixed(2)}× | ${r.contacts} | ${r.candidates} | ${r.rebuilds} | ${r.loadAverage.toFixed(1)} |`);
}
L.push('', '## Intersecting triangle pairs against fold percent', '');
L.push('Each pattern is folded from flat to 100 % in steps of 5 %, with 1,000 explicit steps each. After each step the');
L.push('exact test counts the intersecting triangle pairs.', '');
L.push('![intersecting pairs against fold percent](../bench/results/contact-pairs.svg)', '');
L.push(`| pattern | contact | ${pairSeries[0].points.map(([x]) => `${x} %`).join(' | ')} |`);
L.push(`|---|---|${pairSeries[0].points.map(() => '---').join('|')}|`);
for (const p of pairSeries) L.push(`| ${p.pattern} | ${p.contact ? 'on' : 'off'} | ${p.points.map(([, y]) => y).join(' | ')} |`);
// The hand-written GPU section (from '## On the GPU' on) is kept.
const prior = readFileSync('docs/CONTACT.md', 'utf8');
const gpu = prior.indexOf('\n## On the GPU');
writeFileSync('docs/CONTACT.md', L.join('\n') + '\n' + (gpu >= 0 ? prior.slice(gpu) : ''));
console.error('wrote bench/results/contact.json, bench/results/contact-pairs.svg, docs/CONTACT.md');
