// The solver lab: a bare page (no React, no render loop) exposing `window.lab` so browser tests and the
// benchmark can load a pattern, run either solver on the same compiled model, and read positions back.
import { WebGLRenderer } from 'three';
import type { CreasePattern } from '../../../app/fold/types.ts';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { FireSolver } from '../../../app/model/fireSolver.ts';
import { HeavyBallSolver } from '../../../app/model/heavyBall.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { alignedError } from '../../../app/model/kabsch.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type Pin, type SolverParams } from '../../../app/model/types.ts';
import { GpuSolver } from '../../../app/gpgpu/GpuSolver.ts';
import { FireMethod, type GpuFireState } from '../../../app/gpgpu/methods/fire.ts';
import { DEFAULT_HEAVY_BALL_BETA, HeavyBallMethod } from '../../../app/gpgpu/methods/heavyBall.ts';
import type { SolverHealth } from '../../../app/gpgpu/HealthMonitor.ts';
import type { LabSolverId } from '../../../app/engine/solvers.ts';
import { miuraOri, type MiuraOptions } from '../../../patterns/generators/miura.ts';
import { LegacyReadbackSolver } from './legacy.ts';

export interface RunOptions {
  /** gpu / cpu: the paper's explicit scheme; gpu-fire / cpu-fire: FIRE; *-heavy-ball: heavy ball (both Gershgorin masses). */
  solver: LabSolverId;
  /** Heavy ball's β (default DEFAULT_HEAVY_BALL_BETA); set before the run, it restarts the iteration. */
  beta?: number;
  steps: number;
  params?: Partial<SolverParams>;
  foldPercent?: number;
  pins?: Pin[];
  /**
   * Start from the rest state with DEFAULT_PARAMS overridden by `params` (default true); false continues from
   * where the last run stopped, changing only what is given.
   */
  reset?: boolean;
  /** Also return per-node strain (GPU: the strain pass). */
  strain?: boolean;
}

export interface RunResult {
  solver: string;
  nodeCount: number;
  steps: number;
  /** Wall time of the steps alone (GPU: up to a 1×1 readback, whose own cost is subtracted). */
  seconds: number;
  stepsPerSecond: number;
  timeStep: number;
  /** xyz per node, internal frame. */
  positions: number[];
  strain?: number[];
  health?: SolverHealth;
}

const canvas = document.createElement('canvas');
canvas.width = 16;
canvas.height = 16;
const renderer = new WebGLRenderer({ canvas, antialias: false, alpha: false, powerPreference: 'high-performance' });
const gl = renderer.getContext() as WebGL2RenderingContext;
const info = gl.getExtension('WEBGL_debug_renderer_info');
const rendererString = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
const vendorString = String(gl.getParameter(info ? info.UNMASKED_VENDOR_WEBGL : gl.VENDOR));

const gpu = new GpuSolver(renderer);
const cpu = new CpuSolver();
const gpuFire = new GpuSolver(renderer, {}, new FireMethod());
const cpuFire = new FireSolver();
const gpuHeavyBall = new GpuSolver(renderer, {}, new HeavyBallMethod());
// HeavyBallSolver's β is fixed at construction: one instance per β asked for, loaded on first use.
const cpuHeavyBalls = new Map<number, { solver: HeavyBallSolver; model: OrigamiModel | null }>();
function cpuHeavyBall(beta: number): HeavyBallSolver {
  let e = cpuHeavyBalls.get(beta);
  if (!e) cpuHeavyBalls.set(beta, (e = { solver: new HeavyBallSolver(beta), model: null }));
  if (model && e.model !== model) { e.solver.load(model); e.model = model; }
  return e.solver;
}
const solvers = { gpu, cpu, 'gpu-fire': gpuFire, 'cpu-fire': cpuFire, 'gpu-heavy-ball': gpuHeavyBall } as const;
/** The solver a run asks for; heavy ball gets its β here (GPU: set, restarting only when it changed). */
function solverFor(name: RunOptions['solver'], beta: number | undefined) {
  if (name === 'cpu-heavy-ball') return cpuHeavyBall(beta ?? DEFAULT_HEAVY_BALL_BETA);
  if (name === 'gpu-heavy-ball') gpuHeavyBall.method.beta = beta ?? DEFAULT_HEAVY_BALL_BETA;
  return solvers[name];
}
let model: OrigamiModel | null = null;
// Loaded only when lab.legacy runs (the benchmark), so tests do not pay for a fifth copy of every model.
const legacySolver = new LegacyReadbackSolver(renderer);
let legacyModel: OrigamiModel | null = null;

function setModel(m: OrigamiModel): { nodeCount: number; beamCount: number; creaseCount: number; faceCount: number } {
  model = m;
  gpu.load(m);
  cpu.load(m);
  gpuFire.load(m);
  cpuFire.load(m);
  gpuHeavyBall.load(m);
  references.clear();
  return { nodeCount: m.nodeCount, beamCount: m.beamCount, creaseCount: m.creaseCount, faceCount: m.faceCount };
}


async function run(opts: RunOptions): Promise<RunResult> {
  if (!model) throw new Error('lab.run: load a pattern first');
  const solver = solverFor(opts.solver, opts.beta);
  if (!solver) throw new Error(`lab.run: unknown solver "${opts.solver}"`);
  const isGpu = solver instanceof GpuSolver;
  if (opts.reset !== false) {
    solver.reset();
    solver.setParams({ ...DEFAULT_PARAMS, ...opts.params });
    solver.setPins(opts.pins ?? []);
    solver.setFoldPercent(opts.foldPercent ?? 0);
  } else if (opts.params) solver.setParams(opts.params);
  if (opts.foldPercent !== undefined) solver.setFoldPercent(opts.foldPercent);
  if (opts.pins) solver.setPins(opts.pins);
  if (opts.strain !== undefined && isGpu) solver.setStrainEnabled(opts.strain);
  const seconds = await timedSteps(solver, opts.steps);
  const positions = Array.from(await solver.readPositions());
  const result: RunResult = {
    solver: opts.solver,
    nodeCount: model.nodeCount,
    steps: opts.steps,
    seconds,
    stepsPerSecond: opts.steps / seconds,
    timeStep: solver.timeStep,
    positions,
  };
  if (isGpu) {
    await solver.settleHealth();
    result.health = { ...solver.health };
    if (opts.strain) {
      const strain = await solver.readStrain();
      if (strain) result.strain = Array.from(strain);
    }
  }
  return result;
}

/** Seconds spent by `n` steps (GPU: up to a 1×1 readback, whose own cost is subtracted). */
async function timedSteps(solver: (typeof solvers)[keyof typeof solvers] | HeavyBallSolver, n: number): Promise<number> {
  if (solver instanceof GpuSolver) {
    await solver.fence();
    const t0 = performance.now();
    solver.step(n);
    await solver.fence();
    const t1 = performance.now();
    await solver.fence();
    const t2 = performance.now();
    return Math.max(1e-6, (t1 - t0 - (t2 - t1)) / 1000);
  }
  const t0 = performance.now();
  solver.step(n);
  return Math.max(1e-6, (performance.now() - t0) / 1000);
}

/** Newton references (staticSolver.ts) of the loaded model, per params and fold percent. */
const references = new Map<string, Float64Array>();
function reference(params: SolverParams, percent: number): Float64Array {
  const key = JSON.stringify([params, percent]);
  let ref = references.get(key);
  if (!ref) {
    const r = solveStatic(model!, params, percent);
    if (!r.converged) throw new Error(`lab.convergence: Newton reference did not converge (residual ${r.residual})`);
    ref = r.positions;
    references.set(key, ref);
  }
  return ref;
}

export interface ConvergenceOptions {
  solver: RunOptions['solver'];
  /** Heavy ball's β (default DEFAULT_HEAVY_BALL_BETA). */
  beta?: number;
  params?: Partial<SolverParams>;
  foldPercent: number;
  maxSteps: number;
  /** Steps between error samples (each sample is an async readback, not timed). */
  sampleEvery: number;
  /** Error thresholds, panel lengths (model units × model.scale). */
  tols: number[];
  /** Stop once the error is below the smallest tol (default true). */
  stopAtLast?: boolean;
  /** gpu-fire only: ζ of its axial dashpot (FireMethod.axialDamping; default: as it is). */
  axialDamping?: number;
  /** Also stop once this much (timed) stepping wall time is spent, ms. */
  maxMs?: number;
  /**
   * Also stop once the best error has not dropped by 10 % for this many steps (float32 reaches a rounding floor
   * that a smaller tol would wait on forever).
   */
  stallSteps?: number;
  /** Also return a per-sample trace of the health monitor (and, gpu-fire, FIRE's GPU state): for diagnosis. */
  trace?: boolean;
}

/** One sample of ConvergenceOptions.trace: what the health monitor and FIRE had done by then. */
export interface TracePoint {
  steps: number;
  error: number;
  recoveries: number;
  checks: number;
  lastBadStep: number;
  dtScale: number;
  /** gpu-fire: dt, α, P > 0 run length, restarts (P ≤ 0) from its 1×1 state texel. */
  fire?: { dt: number; alpha: number; positiveSteps: number; restarts: number };
}

/**
 * One convergence series from the rest state against the Newton reference, in the shape of bench/run.ts's
 * BenchSeries (thresholds: the first sample from which the error stays ≤ tol to the end of the run), so the
 * GPU rows can go through H's `addResult` / `--import` hook. Only stepping is timed.
 */
async function convergence(opts: ConvergenceOptions) {
  if (!model) throw new Error('lab.convergence: load a pattern first');
  const params = { ...DEFAULT_PARAMS, ...opts.params };
  const ref = reference(params, opts.foldPercent);
  const solver = solverFor(opts.solver, opts.beta);
  if (opts.axialDamping !== undefined) {
    if (solver === gpuFire) gpuFire.method.axialDamping = opts.axialDamping;
    if (solver === gpuHeavyBall) gpuHeavyBall.method.axialDamping = opts.axialDamping;
  }
  solver.reset();
  solver.setPins([]);
  solver.setParams(params);
  solver.setFoldPercent(opts.foldPercent);
  const stop = Math.min(...opts.tols);
  const samples: { steps: number; ms: number; error: number }[] = [];
  const trace: TracePoint[] = [];
  const gpuSolver = solver instanceof GpuSolver ? solver : null;
  let steps = 0, ms = 0, diverged = false;
  let best = Infinity, bestAt = 0;
  let positions: Float64Array | null = null;
  let stopped: 'tol' | 'steps' | 'time' | 'stall' | 'diverged' = 'steps';
  while (steps < opts.maxSteps) {
    const n = Math.min(opts.sampleEvery, opts.maxSteps - steps);
    ms += 1000 * (await timedSteps(solver, n));
    steps += n;
    positions = await solver.readPositions();
    const error = alignedError(positions, ref).max * model.scale;
    if (!Number.isFinite(error)) { diverged = true; stopped = 'diverged'; break; }
    samples.push({ steps, ms, error });
    if (opts.trace && gpuSolver) trace.push(await tracePoint(gpuSolver, steps, error));
    if (error < 0.9 * best) { best = error; bestAt = steps; }
    if (opts.stopAtLast !== false && error <= stop) { stopped = 'tol'; break; }
    if (opts.maxMs !== undefined && ms >= opts.maxMs) { stopped = 'time'; break; }
    if (opts.stallSteps !== undefined && steps - bestAt >= opts.stallSteps) { stopped = 'stall'; break; }
  }
  const thresholds = opts.tols.map((tol) => {
    let k = samples.length;
    while (k > 0 && samples[k - 1].error <= tol) k--;
    if (k === samples.length) return { tol, steps: null, ms: null, cpuMs: null };
    return { tol, steps: samples[k].steps, ms: Math.round(samples[k].ms * 10) / 10, cpuMs: null };
  });
  const point = (p: { steps: number; ms: number; error: number }) => ({
    steps: p.steps, ms: Math.round(p.ms * 10) / 10, cpuMs: null, error: p.error,
    angleErrorDeg: null, maxStrain: null, residual: null,
  });
  const last = samples[samples.length - 1];
  if (gpuSolver) await gpuSolver.settleHealth();
  return {
    solver: opts.solver === 'gpu' ? `gpu-paper-zeta${params.damping}` : opts.solver,
    label: opts.solver === 'gpu' || opts.solver === 'cpu' ? `paper explicit, ζ ${params.damping}`
      : solver instanceof HeavyBallSolver ? `heavy ball β ${solver.beta}, Gershgorin masses, dt 1`
      : solver === gpuHeavyBall ? `heavy ball β ${gpuHeavyBall.method.beta}, Gershgorin masses, dt 1`
      : `FIRE, Gershgorin masses, dt_max 1${solver === gpuFire ? `, axial ζ ${gpuFire.method.axialDamping}` : ''}`,
    source: solver instanceof GpuSolver ? `gpu-f32 (${rendererString})` : 'cpu-f64 (browser)',
    settings: solver === gpuHeavyBall ? { beta: gpuHeavyBall.method.beta, dt: 1, axialDamping: gpuHeavyBall.method.axialDamping }
      : solver instanceof HeavyBallSolver ? { beta: solver.beta, dt: 1 }
      : solver === gpuFire ? { dtStart: 1, dtMax: 1, axialDamping: gpuFire.method.axialDamping }
      : opts.solver === 'cpu-fire' ? { dtStart: 1, dtMax: 1 } : { damping: params.damping, dtFactor: params.dtFactor },
    sampleEvery: opts.sampleEvery,
    diverged,
    budget: opts.maxMs === undefined ? { steps: opts.maxSteps } : { steps: opts.maxSteps, ms: opts.maxMs },
    stopped,
    thresholds,
    final: last ? point(last) : null,
    // Log-spaced points (5 % apart in steps) and the last one, as bench/cpu.ts keeps them.
    points: samples.filter((p, i) => i === samples.length - 1 || i === 0 ||
      Math.floor(Math.log(p.steps) / Math.log(1.05)) !== Math.floor(Math.log(samples[i - 1].steps) / Math.log(1.05))).map(point),
    /** xyz per node of the last sample (internal frame), so the caller can measure strain, angles, residual. */
    finalPositions: positions && !diverged ? Array.from(positions) : null,
    /** GPU: the health monitor at the end (checks read, recoveries, dt scale); FIRE: its state at the end. */
    health: gpuSolver ? { ...gpuSolver.health } : null,
    fireState: solver === gpuFire ? fireSummary(await gpuFire.method.readFireState()) : null,
    trace: opts.trace ? trace : null,
  };
}

function fireSummary(s: GpuFireState): NonNullable<TracePoint['fire']> {
  return { dt: s.dt, alpha: s.alpha, positiveSteps: s.positiveSteps, restarts: s.restarts };
}

async function tracePoint(solver: GpuSolver, steps: number, error: number): Promise<TracePoint> {
  const h = solver.health;
  const p: TracePoint = {
    steps, error, recoveries: h.recoveries, checks: h.checks, lastBadStep: h.lastBadStep, dtScale: h.dtScale,
  };
  // Heavy ball has no FIRE state (its mixing texel is a constant).
  if (solver === gpuFire) p.fire = fireSummary(await gpuFire.method.readFireState());
  return p;
}

export interface LegacyOptions {
  steps: number;
  /** Steps per frame, each frame ending in a synchronous full readback (the original app: 100). */
  stepsPerFrame: number;
  params?: Partial<SolverParams>;
  foldPercent?: number;
}

/**
 * Our GPU explicit solver with the original app's per-frame synchronous full readback (tests/browser/lab/legacy.ts), from the
 * rest state. Wall time covers the steps and every readback; the last readback blocks, so nothing is subtracted.
 */
async function legacy(opts: LegacyOptions) {
  if (!model) throw new Error('lab.legacy: load a pattern first');
  if (legacyModel !== model) {
    legacySolver.load(model);
    legacyModel = model;
  }
  legacySolver.reset();
  legacySolver.setPins([]);
  legacySolver.setParams({ ...DEFAULT_PARAMS, ...opts.params });
  legacySolver.setFoldPercent(opts.foldPercent ?? 0);
  await legacySolver.fence();
  const t0 = performance.now();
  const readbacks = legacySolver.stepFrames(opts.steps, opts.stepsPerFrame);
  const seconds = Math.max(1e-6, (performance.now() - t0) / 1000);
  const finite = legacySolver.lastPositions.every(Number.isFinite);
  await legacySolver.settleHealth();
  return {
    solver: 'gpu-legacy-readback',
    nodeCount: model.nodeCount,
    steps: opts.steps,
    readbacks,
    seconds,
    stepsPerSecond: opts.steps / seconds,
    finite,
    health: { ...legacySolver.health },
  };
}

/** What the benchmark records about the browser's WebGL (UNMASKED_* where the extension is there). */
function glInfo() {
  return {
    renderer: rendererString,
    vendor: vendorString,
    version: String(gl.getParameter(gl.VERSION)),
    unmasked: info !== null,
    maxTextureSize: Number(gl.getParameter(gl.MAX_TEXTURE_SIZE)),
  };
}

const lab = {
  renderer: rendererString,
  gpu,
  cpu,
  gpuFire,
  cpuFire,
  gpuHeavyBall,
  get model(): OrigamiModel | null {
    return model;
  },
  /** A triangulated FOLD crease pattern (JSON text). */
  load(foldText: string) {
    return setModel(compileModel(JSON.parse(foldText) as CreasePattern));
  },
  /** Any supported file (FOLD, SVG, .cp, .opx) through the import pipeline (planarize, triangulate). */
  importText(text: string, filename: string) {
    return setModel(compileModel(importPattern(text, { filename }).fold));
  },
  loadPattern(pattern: CreasePattern) {
    return setModel(compileModel(pattern));
  },
  /** A Miura-ori sheet from patterns/generators/miura.ts (γ 60°, a = b = 1 unless given). */
  loadMiura(opts: Partial<MiuraOptions> & { cellsX: number; cellsY: number }) {
    const { pattern } = miuraOri({ a: 1, b: 1, gamma: Math.PI / 3, ...opts });
    return setModel(compileModel(pattern));
  },
  run,
  convergence,
  legacy,
  glInfo,
};

declare global {
  interface Window {
    lab: typeof lab;
  }
}
window.lab = lab;
document.getElementById('status')!.textContent = `ready: ${rendererString}`;
