// CPU convergence curves: each solver folds the same Miura-ori from flat, and every `sampleEvery` steps the state is
// measured against the Newton reference (staticSolver.ts). Only the stepping is timed (wall: performance.now;
// CPU: process.cpuUsage, which a loaded shared machine disturbs far less); measuring is not.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { importPattern } from '../app/fold/import.ts';
import { compileModel } from '../app/model/compile.ts';
import { CpuSolver } from '../app/model/cpuSolver.ts';
import { FireSolver } from '../app/model/fireSolver.ts';
import { HeavyBallSolver } from '../app/model/heavyBall.ts';
import { solveStatic } from '../app/model/staticSolver.ts';
import { LbfgsSolver } from '../app/model/lbfgs.ts';
import { alignedError, beamStrain, creaseAngles, maxMean, residual } from '../app/model/metrics.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type Solver, type SolverParams } from '../app/model/types.ts';
import { miuraOri } from '../patterns/generators/miura.ts';
import type { BenchPoint, BenchSeries, Threshold } from './run.ts';

export const THRESHOLDS = [1e-2, 1e-3, 1e-4, 1e-6] as const;

export const STIFF_PARAMS: SolverParams = { ...DEFAULT_PARAMS, EA: 1e5, kFold: 0.1, kFacet: 1e4 };

export interface CpuCase {
  name: string;
  description: string;
  /** Miura-ori cells per side (γ 60°, a = b = 1); ignored when `file` is given. */
  cells: number;
  /** A pattern file, relative to the repository root, instead of the Miura generator. */
  file?: string;
  params: SolverParams;
  percent: number;
  /**
   * Per solver: stop after this many steps (or at error 1e-6). A step budget, never a time one, so that a run
   * repeats whatever the machine's load; a SolverSpec's own maxSteps overrides it.
   */
  maxSteps: number;
  /** The GPU rows' step budgets (bench/gpu.ts gpuSpecs): the paper scheme, each FIRE row, heavy ball. */
  gpuSteps: { paper: number; fire: number; heavyBall: number; /** FIRE without its axial dashpot; default `fire`. */ fireAxial0?: number };
  solvers: readonly SolverSpec[];
  /**
   * Start Newton from CPU FIRE's state after this many steps from flat instead of from flat: for a multistable
   * pattern whose Newton solve from flat lands on another equilibrium than the one every solver folds into.
   */
  referenceFromFireSteps?: number;
  /**
   * Start Newton from the app's explicit scheme (ζ 0.1) after the settle bench's input instead: the fold ramped
   * 0 → percent over `rampFrames` frames of `stepsPerFrame` steps, then `steps` more, where the polished states of
   * later checkpoints agree: the equilibrium the dynamics follows (docs/decisions/settle-branch.md).
   */
  referenceFromExplicit?: { rampFrames: number; stepsPerFrame: number; steps: number };
  /**
   * 'lbfgs': the reference is L-BFGS from flat (app/model/lbfgs.ts) to LBFGS_REFERENCE_TOL instead of Newton, for a
   * case where Newton from flat stalls on another shape (the crane at 100 %: bench/experiments/crane100Reference.ts).
   */
  referenceMethod?: 'newton' | 'lbfgs';
}

/** The L-BFGS reference's relative residual: the Newton reference's (solveStatic's default). */
export const LBFGS_REFERENCE_TOL = 1e-9;
/** Iterations before an L-BFGS reference is refused (the crane at 100 % needs about 400). */
const LBFGS_REFERENCE_MAX_ITERATIONS = 100_000;

/** A CPU solver as the bench sees it: the shared interface plus synchronous state. */
type CpuSteppable = Solver & { readonly positions: Float64Array; readonly creaseAngles: Float64Array };

export interface SolverSpec {
  id: string;
  label: string;
  settings: Record<string, number>;
  make: () => CpuSteppable;
  /** This row's step budget where it differs from the case's (rows that never converge on a large case). */
  maxSteps?: number;
}

export const paper = (zeta: number): SolverSpec => ({
  id: `paper-zeta${zeta}`,
  label: `paper explicit, ζ ${zeta}`,
  settings: { damping: zeta, dtFactor: 1 },
  make: () => new CpuSolver(), // ζ and dtFactor reach it through setParams (runSolver)
});

export const fire = (dtMax = 1): SolverSpec => ({
  id: dtMax === 1 ? 'fire' : `fire-dtmax${dtMax}`,
  label: `FIRE, Gershgorin masses, dt_max ${dtMax}`,
  settings: { dtStart: 1, dtMax },
  make: () => new FireSolver({ dtMax }),
});

export const heavyBall = (beta: number): SolverSpec => ({
  id: `heavy-ball-beta${beta}`,
  label: `heavy ball β ${beta}, Gershgorin masses, dt 1`,
  settings: { beta, dt: 1 },
  make: () => new HeavyBallSolver(beta),
});

export interface Reference {
  model: OrigamiModel;
  positions: Float64Array;
  creaseAngles: Float64Array;
  iterations: number;
  residual: number;
  ms: number;
  /** How it was solved; energy at the solution (J in model units; 0 is the global minimum of a flat-foldable state). */
  method?: 'newton' | 'lbfgs';
  energy?: number;
}

export function miuraModel(cells: number): OrigamiModel {
  return compileModel(miuraOri({ cellsX: cells, cellsY: cells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
}

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');

/** The case's pattern as a model: its file through the import pipeline, else the Miura generator. */
export function caseModel(c: Pick<CpuCase, 'cells' | 'file'>): OrigamiModel {
  if (!c.file) return miuraModel(c.cells);
  return compileModel(importPattern(readFileSync(join(ROOT, c.file), 'utf8'), { filename: c.file }).fold);
}

export function newtonReference(c: CpuCase): Reference {
  const model = caseModel(c);
  const t0 = performance.now();
  if (c.referenceMethod === 'lbfgs') {
    const l = new LbfgsSolver(model, c.params, c.percent, { tol: LBFGS_REFERENCE_TOL });
    const p = l.iterate({ iterations: LBFGS_REFERENCE_MAX_ITERATIONS });
    if (!p.converged) throw new Error(`${c.name}: L-BFGS reference did not converge (residual ${p.residual}, ${p.iterations} iterations${p.stalled ? ', stalled' : ''})`);
    return { model, positions: Float64Array.from(l.positions), creaseAngles: Float64Array.from(l.creaseAngles), iterations: p.iterations, residual: p.residual, ms: performance.now() - t0, method: 'lbfgs', energy: p.energy };
  }
  let start: { initial: Float64Array; initialAngles: Float64Array } | undefined;
  if (c.referenceFromFireSteps) {
    const f = new FireSolver({ dtMax: 1 });
    f.load(model);
    f.setParams(c.params);
    f.setFoldPercent(c.percent);
    f.step(c.referenceFromFireSteps);
    start = { initial: Float64Array.from(f.positions), initialAngles: Float64Array.from(f.creaseAngles) };
  }
  const dyn = c.referenceFromExplicit;
  if (dyn) {
    const e = new CpuSolver();
    e.load(model);
    e.setParams({ ...c.params, damping: 0.1 });
    for (let f = 0; f < dyn.rampFrames; f++) { e.setFoldPercent((c.percent * (f + 1)) / dyn.rampFrames); e.step(dyn.stepsPerFrame); }
    e.step(dyn.steps);
    start = { initial: Float64Array.from(e.positions), initialAngles: Float64Array.from(e.creaseAngles) };
  }
  const r = solveStatic(model, c.params, c.percent, start ?? {});
  const ms = performance.now() - t0;
  if (!r.converged) throw new Error(`${c.name}: Newton reference did not converge (residual ${r.residual})`);
  return { model, positions: r.positions, creaseAngles: r.creaseAngles, iterations: r.iterations, residual: r.residual, ms, method: 'newton', energy: r.energy };
}

/**
 * Runs one solver from flat until its error is below the last threshold or the budget is spent. Error: largest
 * node distance after rigid alignment, in panel lengths (model units × model.scale; the Miura has a = b = 1).
 * A threshold counts as reached at the first sample from which the error stays below it to the end of the run.
 */
export function runSolver(c: CpuCase, ref: Reference, spec: SolverSpec, sampleEvery = 50): BenchSeries {
  const { model } = ref;
  const start = () => {
    const s = spec.make();
    s.load(model);
    s.setParams({ ...c.params, ...pick(spec.settings, ['damping', 'dtFactor']) });
    s.setFoldPercent(c.percent);
    return s;
  };
  // Warm-up on a throwaway copy, so that JIT compilation is not charged to the first solver measured.
  start().step(300);
  const solver = start();
  const stop = THRESHOLDS[THRESHOLDS.length - 1];
  const samples: { steps: number; ms: number; cpuMs: number; error: number }[] = [];
  const points: BenchPoint[] = [];
  let steps = 0, ms = 0, cpuMs = 0, nextPoint = 0;
  let diverged = false;
  const maxSteps = spec.maxSteps ?? c.maxSteps;
  for (;;) {
    const w0 = performance.now(), c0 = process.cpuUsage();
    solver.step(sampleEvery);
    const cu = process.cpuUsage(c0);
    ms += performance.now() - w0;
    cpuMs += (cu.user + cu.system) / 1000;
    steps += sampleEvery;
    const error = alignedError(solver.positions, ref.positions).max * model.scale;
    if (!Number.isFinite(error)) { diverged = true; break; }
    samples.push({ steps, ms, cpuMs, error });
    const done = error <= stop || steps >= maxSteps;
    // Detailed points on a log scale of steps (5 % apart), and the last one.
    if (steps >= nextPoint || done) {
      points.push(measure(c, ref, solver, steps, ms, cpuMs, error));
      nextPoint = Math.max(steps + sampleEvery, Math.ceil(steps * 1.05));
    }
    if (done) break;
  }
  const thresholds = thresholdsOf(samples);
  const last = points[points.length - 1];
  return {
    solver: spec.id,
    label: spec.label,
    source: 'cpu-f64',
    settings: spec.settings,
    sampleEvery,
    diverged,
    budget: { steps: maxSteps },
    thresholds,
    final: last ?? null,
    points,
  };
}

function measure(c: CpuCase, ref: Reference, solver: CpuSteppable, steps: number, ms: number, cpuMs: number, error: number): BenchPoint {
  return pointFromPositions(c, ref, solver.positions, steps, ms, cpuMs, solver.creaseAngles, error);
}

/**
 * One bench point from positions alone (xyz per node, internal frame): the hook for solvers that are not in this
 * process (the GPU page's readback). Fold angles: the solver's own unwrapped ones when given, else unwrapped
 * against the reference's (right unless a crease is a full turn off).
 */
export function pointFromPositions(
  c: Pick<CpuCase, 'params' | 'percent'>,
  ref: Reference,
  positions: ArrayLike<number>,
  steps: number,
  ms: number,
  cpuMs: number | null,
  angles?: Float64Array,
  error = alignedError(positions, ref.positions).max * ref.model.scale,
): BenchPoint {
  const { model } = ref;
  const x = Float64Array.from(positions);
  const th = angles ?? creaseAngles(model, x, ref.creaseAngles);
  let angle = 0;
  for (let k = 0; k < model.creaseCount; k++) angle = Math.max(angle, Math.abs(th[k] - ref.creaseAngles[k]));
  const strain = maxMean(beamStrain(model, x)).max;
  const res = residual(model, c.params, c.percent / 100, x, { state: { creaseAngle: th } }).relative;
  return {
    steps,
    ms: round(ms),
    cpuMs: cpuMs === null ? null : round(cpuMs),
    error,
    angleErrorDeg: (angle * 180) / Math.PI,
    maxStrain: strain,
    residual: res,
  };
}

/** Threshold crossings (first sample from which the error stays ≤ tol) from samples in step order. */
export function thresholdsOf(samples: readonly Pick<BenchPoint, 'steps' | 'ms' | 'cpuMs' | 'error'>[]): Threshold[] {
  return THRESHOLDS.map((tol) => {
    let k = samples.length;
    while (k > 0 && samples[k - 1].error <= tol) k--;
    if (k === samples.length) return { tol, steps: null, ms: null, cpuMs: null };
    const s = samples[k];
    return { tol, steps: s.steps, ms: round(s.ms), cpuMs: s.cpuMs === null ? null : round(s.cpuMs) };
  });
}

function pick(o: Record<string, number>, keys: string[]): Partial<SolverParams> {
  const out: Record<string, number> = {};
  for (const k of keys) if (k in o) out[k] = o[k];
  return out as Partial<SolverParams>;
}

function round(x: number): number {
  return Math.round(x * 10) / 10;
}
