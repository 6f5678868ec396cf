// The example library (patterns/: the catalogue, and the files bundled as text, loaded on demand). The built-in
// fixture stands in for an empty library. (The solvers by backend are app/engine/cpuBackend.ts,
// app/gpgpu/gpuBackend.ts and app/worker/workerBackend.ts.)
import { DEFAULT_EXAMPLE_ID as DEFAULT_ID, EXAMPLES as CATALOGUE, type Example } from './index.ts';
import { FIXTURE_FOLD } from './fixture.ts';

export type ExampleEntry = Example;

/**
 * Library files, loaded on demand as text: the generated FOLD files and the original Origami Simulator's SVG and
 * FOLD files below origamisimulator/. Keys are like './library/miura-ori.fold'.
 */
const libraryFiles = import.meta.glob<string>(['./library/*.fold', './library/origamisimulator/**/*.{svg,fold}'], {
  query: '?raw',
  import: 'default',
});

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
  const loader = libraryFiles[`./library/${entry.file}`];
  if (!loader) throw new Error(`example "${id}" names patterns/library/${entry.file}, which is not in the build`);
  // The file's own name (not its folder) is what the stats and import warnings show.
  return { id: entry.id, name: entry.file.slice(entry.file.lastIndexOf('/') + 1), text: await loader() };
}
