// The other parts the app is built from, in one place: the CPU solver (app/model), the GPU solver (app/gpgpu) and
// the example library (patterns/: the catalogue, and the files bundled as text, loaded on demand). The built-in
// fixture stands in for an empty library. (Imports run through app/worker/importProtocol.ts.)
import type { WebGLRenderer } from 'three';
import { GpuFireSolver } from '../gpgpu/GpuFireSolver';
import { GpuHeavyBallSolver } from '../gpgpu/GpuHeavyBallSolver';
import { GpuSolver } from '../gpgpu/GpuSolver';
import { CpuSolver } from '../model/cpuSolver';
import type { WorkerKind } from '../worker/protocol';
import { WorkerSolver, type WorkerSolverHooks } from '../worker/workerSolver';
import type { Solver } from '../model/types';
import type { SolverChoice } from '../store';
import { DEFAULT_EXAMPLE_ID as DEFAULT_ID, EXAMPLES as CATALOGUE, type Example } from '../../patterns/index';
import { FIXTURE_FOLD } from './fixture';

export type GpuSolverLike = GpuSolver;

export type ExampleEntry = Example;

/**
 * Library files, loaded on demand as text: the generated FOLD files and the original Origami Simulator's SVG and
 * FOLD files below origamisimulator/. Keys are like '../../patterns/library/miura-ori.fold'.
 */
const libraryFiles = import.meta.glob<string>(['../../patterns/library/*.fold', '../../patterns/library/origamisimulator/**/*.{svg,fold}'], {
  query: '?raw',
  import: 'default',
});

export const hasGpuSolver = true;

export function createCpuSolver(): Solver {
  return new CpuSolver();
}

/** Where module workers exist (every WebGL2 browser); false in node. */
export const hasWorker = typeof Worker !== 'undefined';

/** A float64 CPU solver (explicit or FIRE) in a Web Worker (app/worker); throws where a worker cannot be made. */
export function createCpuWorkerSolver(hooks: WorkerSolverHooks, kind: WorkerKind): WorkerSolver {
  return new WorkerSolver(hooks, undefined, kind);
}

export function createGpuSolver(renderer: WebGLRenderer): GpuSolverLike {
  return new GpuSolver(renderer);
}

export interface SolverEntry {
  id: SolverChoice;
  /** What the panel's menu shows. */
  label: string;
  /** GPU solvers draw from their own position texture and need float render targets; the CPU one is the fallback. */
  create: ((renderer: WebGLRenderer) => GpuSolverLike) | null;
  /** A CPU solver run in a Web Worker (create is null), of this kind: the main thread only uploads its positions. */
  worker?: WorkerKind;
  /** The solver has no self-contact term: with contact on, the app runs this one (same method, on the CPU) instead. */
  withContact?: SolverChoice;
}

/** Every solver the app can run, in menu order; the first is the default. Adding one is one line here. */
export const SOLVERS: readonly SolverEntry[] = [
  { id: 'gpu', label: 'GPU explicit (paper)', create: (r) => new GpuSolver(r), withContact: 'cpu-worker' },
  { id: 'gpu-fire', label: 'GPU FIRE (static, fast)', create: (r) => new GpuFireSolver(r), withContact: 'cpu-fire-worker' },
  { id: 'gpu-heavy-ball', label: 'GPU heavy ball (static)', create: (r) => new GpuHeavyBallSolver(r), withContact: 'cpu-fire-worker' },
  { id: 'cpu', label: 'CPU explicit (float64)', create: null },
  { id: 'cpu-worker', label: 'CPU explicit, worker (float64)', create: null, worker: 'explicit' },
  { id: 'cpu-fire-worker', label: 'CPU FIRE, worker (static, fast)', create: null, worker: 'fire' },
];

/** The solver to run for `id` when self-contact is on: itself, or its CPU counterpart (the GPU has no contact yet). */
export function contactSolverFor(id: SolverChoice): SolverChoice {
  return SOLVERS.find((e) => e.id === id)?.withContact ?? id;
}

export const EXAMPLES: readonly ExampleEntry[] = CATALOGUE;
export const DEFAULT_EXAMPLE_ID: string | undefined = CATALOGUE.length > 0 ? DEFAULT_ID : undefined;

/** The text of an example, by id; the built-in fixture when the library is empty. */
export async function loadExampleText(id: string | undefined): Promise<{ id: string; name: string; text: string }> {
  if (id === undefined || EXAMPLES.length === 0) {
    return { id: 'fixture', name: 'fixture.fold', text: FIXTURE_FOLD };
  }
  const entry = EXAMPLES.find((e) => e.id === id);
  if (!entry) {
    throw new Error(`unknown example "${id}"; known: ${EXAMPLES.map((e) => e.id).join(', ')}`);
  }
  const loader = libraryFiles[`../../patterns/library/${entry.file}`];
  if (!loader) throw new Error(`example "${id}" names patterns/library/${entry.file}, which is not in the build`);
  // The file's own name (not its folder) is what the stats and import warnings show.
  return { id: entry.id, name: entry.file.slice(entry.file.lastIndexOf('/') + 1), text: await loader() };
}
