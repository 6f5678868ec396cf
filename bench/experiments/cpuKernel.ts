// A/B of the CPU float64 force evaluation in one process: forces.ts's evaluateReference (per element through the
// helpers) against evaluate (forceKernel.ts), as ms per evaluate() with forces and as CpuSolver.step steps/s with
// either evaluator, on Miura sheets and the original app's two patterns, default params, 50 % fold.
// Run: npx tsx bench/experiments/cpuKernel.ts [--quick]. CPU time (process.cpuUsage), best of interleaved repeats: the least
// disturbed figure on a shared machine.
import { loadavg } from 'node:os';
import { CpuSolver } from '../../app/model/cpuSolver.ts';
import { evaluate, evaluateReference, createEvalState, type ForceEvaluator } from '../../app/model/forces.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../../app/model/types.ts';
import { caseModel } from '../cpu.ts';
import { LEGACY_PATTERNS } from '../scaling.ts';

const PERCENT = 50;
const quick = process.argv.includes('--quick');
const REPEATS = quick ? 3 : 5;
/** Wall time one timed repeat aims at: long enough to swamp timer noise, short on a shared 2-core machine. */
const TARGET_MS = quick ? 60 : 150;

interface Case { name: string; model: OrigamiModel }

function cases(): Case[] {
  const out: Case[] = [5, 10, 20, 50].map((n) => ({ name: `Miura ${n}×${n}`, model: caseModel({ cells: n }) }));
  for (const p of LEGACY_PATTERNS) out.push({ name: p.name, model: caseModel({ cells: 0, file: p.file }) });
  return out;
}

/** A folded-ish state to evaluate at: the explicit solver's positions after `steps` steps toward 50 %. */
function foldedState(model: OrigamiModel, steps: number) {
  const s = new CpuSolver();
  s.load(model);
  s.setFoldPercent(PERCENT);
  s.step(steps);
  return { x: Float64Array.from(s.positions), angles: Float64Array.from(s.creaseAngles) };
}

/** CPU ms (user + system) of `run(n)`: a loaded shared machine disturbs it far less than wall time. */
function cpuMs(run: (n: number) => void, n: number): number {
  const t0 = process.cpuUsage();
  run(n);
  const d = process.cpuUsage(t0);
  return (d.user + d.system) / 1000;
}

/** Calls per timed repeat so that `run` takes about TARGET_MS (after a warm-up that lets the JIT settle). */
function calibrate(run: (n: number) => void): number {
  run(20);
  for (let n = 1; ; n *= 4) {
    const ms = cpuMs(run, n);
    if (ms > TARGET_MS / 4 || n > 1e7) return Math.max(1, Math.round((n * TARGET_MS) / Math.max(ms, 1e-3)));
  }
}

/** Best CPU ms per call of each runner, the runners' repeats interleaved (A B A B …) so that load hits all alike. */
function bestMsPerCall(runs: readonly ((n: number) => void)[]): number[] {
  const ns = runs.map(calibrate);
  const best = runs.map(() => Infinity);
  for (let r = 0; r < REPEATS; r++) {
    runs.forEach((run, i) => { best[i] = Math.min(best[i], cpuMs(run, ns[i]) / ns[i]); });
  }
  return best;
}

function evaluateRunner(model: OrigamiModel, ev: ForceEvaluator, x: Float64Array, angles: Float64Array) {
  const f = new Float64Array(3 * model.nodeCount);
  const state = createEvalState(model);
  return (n: number) => {
    for (let i = 0; i < n; i++) {
      state.creaseAngle.set(angles);
      ev(model, DEFAULT_PARAMS, PERCENT / 100, x, f, state);
    }
  };
}

/** Steps from the same folded state each repeat (the work per step does not depend on where it is, but keep it so). */
function stepRunner(model: OrigamiModel, ev: ForceEvaluator, x: Float64Array) {
  const s = new CpuSolver(ev);
  s.load(model);
  s.setFoldPercent(PERCENT);
  return (n: number) => {
    s.setState(x);
    s.step(n);
  };
}

const fmt = (v: number, d = 3) => v.toFixed(d);
console.log(`cpuKernel: load average ${loadavg().map((l) => l.toFixed(2)).join(' ')}, node ${process.version}${quick ? ', quick' : ''}`);
console.log('| pattern | nodes | evaluate CPU ms: reference | fast | × | CpuSolver steps per CPU s: reference | fast | × |');
console.log('|---|---:|---:|---:|---:|---:|---:|---:|');
for (const c of cases()) {
  const { x, angles } = foldedState(c.model, 200);
  const [evRef, evFast] = bestMsPerCall([
    evaluateRunner(c.model, evaluateReference, x, angles),
    evaluateRunner(c.model, evaluate, x, angles),
  ]);
  const [stepRef, stepFast] = bestMsPerCall([stepRunner(c.model, evaluateReference, x), stepRunner(c.model, evaluate, x)]);
  const spsRef = 1000 / stepRef, spsFast = 1000 / stepFast;
  console.log(
    `| ${c.name} | ${c.model.nodeCount} | ${fmt(evRef, 4)} | ${fmt(evFast, 4)} | ${fmt(evRef / evFast, 2)} | ` +
      `${spsRef.toFixed(0)} | ${spsFast.toFixed(0)} | ${fmt(spsFast / spsRef, 2)} |`,
  );
}
console.log(`load average at the end ${loadavg().map((l) => l.toFixed(2)).join(' ')}`);
