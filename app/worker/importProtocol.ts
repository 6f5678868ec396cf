// Messages between the main thread (importClient.ts) and the import worker (import.worker.ts), and the one place that
// turns pattern text into a model, so the worker and the main-thread fallback run the same code. Pure: node tests it.
import { importPattern, type ImportSettings, type ImportStage } from '../fold/import.ts';
import type { CreasePattern, PatternFormat } from '../fold/types.ts';
import { compileModel } from '../model/compile.ts';
import type { OrigamiModel } from '../model/types.ts';

/** What an import is asked with: the name in messages, the format (detected when absent), the user's settings. */
export interface ImportAsk {
  filename?: string;
  format?: PatternFormat;
  settings?: ImportSettings;
}

export interface ImportRequest extends ImportAsk {
  type: 'import';
  id: number;
  text: string;
}

/** What an import makes: the clean pattern, its compiled model and the importer's warnings. */
export interface ImportedPattern {
  fold: CreasePattern;
  model: OrigamiModel;
  warnings: string[];
}

/** Every stage the user sees, in order: the importer's, then compiling the model. */
export type ImportProgressStage = ImportStage | 'compile';

export type FromImportWorker =
  | { type: 'progress'; id: number; stage: ImportProgressStage; percent: number }
  | ({ type: 'result'; id: number } & ImportedPattern)
  /** `name` is the error's class name ('FoldError' for a named problem in the file). */
  | { type: 'error'; id: number; name: string; message: string };

/** Share of the work done when each stage starts (cleaning is most of a large import). */
export const STAGE_PERCENT: Record<ImportProgressStage, number> = { parse: 0, clean: 30, compile: 85 };

/** Text → clean pattern → model; `onStage` is told each stage as it starts. Throws what the importer throws. */
export function importAndCompile(
  text: string,
  opts: ImportAsk,
  onStage?: (stage: ImportProgressStage) => void,
): ImportedPattern {
  const { fold, warnings } = importPattern(text, { filename: opts.filename, format: opts.format, ...opts.settings, onStage });
  onStage?.('compile');
  const model = compileModel(fold);
  return { fold, model, warnings };
}
