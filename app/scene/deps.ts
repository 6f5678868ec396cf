// The modules other engineers are still writing (importer, GPU solver, example library), bound late through
// import.meta.glob so the app builds before they land: a missing file gives an empty glob and a stand-in
// from fallbacks.ts. Replace with static imports once they are committed.
import type { WebGLRenderer } from 'three';
import type { CreasePattern, ImportResult, PatternFormat } from '../fold/types';
import type { PositionSource } from '../gpgpu/types';
import type { OrigamiModel, Solver } from '../model/types';
import { compileModel as compile } from '../model/compile';
import { CpuSolver } from '../model/cpuSolver';
import { FIXTURE_FOLD, fallbackImport } from './fallbacks';

export type ImportPatternFn = (
  text: string,
  opts?: { filename?: string; format?: PatternFormat },
) => ImportResult<CreasePattern>;
export type CompileModelFn = (cp: CreasePattern) => OrigamiModel;
export type GpuSolverLike = Solver & PositionSource & { setStrainEnabled?(on: boolean): void };

export interface ExampleEntry {
  id: string;
  title: string;
  file: string;
  category?: string;
  credit?: string;
  defaultFoldPercent?: number;
}

function firstExport<T>(mods: Record<string, unknown>, name: string): T | undefined {
  for (const m of Object.values(mods)) {
    const v = (m as Record<string, unknown>)[name];
    if (v !== undefined) return v as T;
  }
  return undefined;
}

// import.ts is committed but needs clean.ts and oripa.ts: globbing it now would break the build.
const importMods: Record<string, unknown> = {};
// Not globbed until committed: a half-written GpuSolver.ts in the shared tree would break this build.
const gpuMods: Record<string, unknown> = {};
const catalogueMods = import.meta.glob('../../patterns/index.ts', { eager: true });
/** Library files, loaded on demand as text. Keys are like '../../patterns/library/miura-ori.fold'. */
const libraryFiles = import.meta.glob<string>('../../patterns/library/*.fold', { query: '?raw', import: 'default' });

export const importPattern: ImportPatternFn = firstExport<ImportPatternFn>(importMods, 'importPattern') ?? fallbackImport;
export const compileModel: CompileModelFn = (cp) => compile(cp);

const GpuSolverClass = firstExport<new (renderer: WebGLRenderer) => GpuSolverLike>(gpuMods, 'GpuSolver');

export const hasGpuSolver = GpuSolverClass !== undefined;

export function createCpuSolver(): Solver {
  return new CpuSolver();
}

export function createGpuSolver(renderer: WebGLRenderer): GpuSolverLike | null {
  return GpuSolverClass ? new GpuSolverClass(renderer) : null;
}

export const EXAMPLES: readonly ExampleEntry[] =
  firstExport<readonly ExampleEntry[]>(catalogueMods, 'EXAMPLES') ??
  Object.keys(libraryFiles).map((k) => {
    const file = k.slice(k.lastIndexOf('/') + 1);
    return { id: file.replace(/\.fold$/, ''), title: file, file };
  });

export const DEFAULT_EXAMPLE_ID: string | undefined =
  firstExport<string>(catalogueMods, 'DEFAULT_EXAMPLE_ID') ?? EXAMPLES[0]?.id;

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
  return { id: entry.id, name: entry.file, text: await loader() };
}
