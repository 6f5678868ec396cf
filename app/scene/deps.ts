// The other parts the app is built from, in one place: the GPU solvers by method (app/gpgpu; which choices exist is
// app/engine/solvers.ts) and the example library (patterns/: the catalogue, and the files bundled as text, loaded on
// demand). The built-in fixture stands in for an empty library. (Imports run through app/worker/importProtocol.ts.)
import type { WebGLRenderer } from 'three';
import type { CpuMethod, GpuMethod } from '../engine/solvers';
import { GpuFireSolver } from '../gpgpu/GpuFireSolver';
import { GpuHeavyBallSolver } from '../gpgpu/GpuHeavyBallSolver';
import { GpuSettleSolver } from '../gpgpu/GpuSettleSolver';
import { GpuSolver } from '../gpgpu/GpuSolver';
import { CpuSolver } from '../model/cpuSolver';
import { SettleSolver } from '../model/settleSolver';
import type { Solver } from '../model/types';
import { DEFAULT_EXAMPLE_ID as DEFAULT_ID, EXAMPLES as CATALOGUE, type Example } from '../../patterns/index';
import { FIXTURE_FOLD } from './fixture';

export type ExampleEntry = Example;

/**
 * Library files, loaded on demand as text: the generated FOLD files and the original Origami Simulator's SVG and
 * FOLD files below origamisimulator/. Keys are like '../../patterns/library/miura-ori.fold'.
 */
const libraryFiles = import.meta.glob<string>(['../../patterns/library/*.fold', '../../patterns/library/origamisimulator/**/*.{svg,fold}'], {
  query: '?raw',
  import: 'default',
});

/** Where module workers exist (every WebGL2 browser); false in node. */
export const hasWorker = typeof Worker !== 'undefined';

/** The GPU implementation of each method the registry runs on the GPU (app/engine/solvers.ts SOLVERS). */
const GPU_SOLVERS: Record<GpuMethod, new (renderer: WebGLRenderer) => GpuSolver> = {
  explicit: GpuSolver,
  fire: GpuFireSolver,
  heavyBall: GpuHeavyBallSolver,
  settle: GpuSettleSolver,
};

/** The main-thread float64 implementation of each method the registry runs on the CPU. */
const CPU_SOLVERS: Record<CpuMethod, () => Solver> = {
  explicit: () => new CpuSolver(),
  settle: () => new SettleSolver(),
};

export function createCpuSolver(method: CpuMethod): Solver {
  return CPU_SOLVERS[method]();
}

/** A GPU solver of `method`; throws where the GPU lacks what it needs (float render targets). */
export function createGpuSolver(method: GpuMethod, renderer: WebGLRenderer): GpuSolver {
  return new GPU_SOLVERS[method](renderer);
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
