// The solver lab: a bare page (no React, no render loop) exposing `window.lab` so browser tests and the
// benchmark can load a pattern, run either solver on the same compiled model, and read positions back.
import { WebGLRenderer } from 'three';
import type { CreasePattern } from '../app/fold/types.ts';
import { importPattern } from '../app/fold/import.ts';
import { compileModel } from '../app/model/compile.ts';
import { CpuSolver } from '../app/model/cpuSolver.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type Pin, type SolverParams } from '../app/model/types.ts';
import { GpuSolver } from '../app/gpgpu/GpuSolver.ts';
import type { SolverHealth } from '../app/gpgpu/HealthMonitor.ts';
import { miuraOri, type MiuraOptions } from '../patterns/generators/miura.ts';

export interface RunOptions {
  solver: 'gpu' | 'cpu';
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

const gpu = new GpuSolver(renderer);
const cpu = new CpuSolver();
let model: OrigamiModel | null = null;

function setModel(m: OrigamiModel): { nodeCount: number; beamCount: number; creaseCount: number; faceCount: number } {
  model = m;
  gpu.load(m);
  cpu.load(m);
  return { nodeCount: m.nodeCount, beamCount: m.beamCount, creaseCount: m.creaseCount, faceCount: m.faceCount };
}

const gpuFence = () => gpu.fence();

async function run(opts: RunOptions): Promise<RunResult> {
  if (!model) throw new Error('lab.run: load a pattern first');
  const solver = opts.solver === 'gpu' ? gpu : cpu;
  if (opts.reset !== false) {
    solver.reset();
    solver.setParams({ ...DEFAULT_PARAMS, ...opts.params });
    solver.setPins(opts.pins ?? []);
    solver.setFoldPercent(opts.foldPercent ?? 0);
  } else if (opts.params) solver.setParams(opts.params);
  if (opts.foldPercent !== undefined) solver.setFoldPercent(opts.foldPercent);
  if (opts.pins) solver.setPins(opts.pins);
  if (opts.strain !== undefined) gpu.setStrainEnabled(opts.strain);
  let seconds: number;
  if (solver === gpu) {
    await gpuFence();
    const t0 = performance.now();
    gpu.step(opts.steps);
    await gpuFence();
    const t1 = performance.now();
    await gpuFence();
    const t2 = performance.now();
    seconds = Math.max(1e-6, (t1 - t0 - (t2 - t1)) / 1000);
  } else {
    const t0 = performance.now();
    cpu.step(opts.steps);
    seconds = Math.max(1e-6, (performance.now() - t0) / 1000);
  }
  const positions = Array.from(await solver.readPositions());
  const result: RunResult = {
    solver: solver.name,
    nodeCount: model.nodeCount,
    steps: opts.steps,
    seconds,
    stepsPerSecond: opts.steps / seconds,
    timeStep: solver.timeStep,
    positions,
  };
  if (solver === gpu) {
    await gpu.settleHealth();
    result.health = { ...gpu.health };
    if (opts.strain) {
      const strain = await gpu.readStrain();
      if (strain) result.strain = Array.from(strain);
    }
  }
  return result;
}

const lab = {
  renderer: rendererString,
  gpu,
  cpu,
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
};

declare global {
  interface Window {
    lab: typeof lab;
  }
}
window.lab = lab;
document.getElementById('status')!.textContent = `ready: ${rendererString}`;
