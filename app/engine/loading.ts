// Loading rules: the size limit, the import settings' checks, the names in messages, and the queue of imports
// running off the main thread (progress into the settings' `importing`). Installing a model is the engine's.
import type { ImportSettings } from '../fold/import.ts';
import { triangulationProblem } from '../fold/triangulate.ts';
import type { PatternFormat } from '../fold/types.ts';
import type { ImportClient, ImportJob } from '../worker/importClient.ts';
import type { ImportedPattern } from '../worker/importProtocol.ts';
import type { SettingsStore } from './settings.ts';

/** Options of Engine.load: the name in messages, the format (detected when absent), the example id. */
export interface LoadOptions {
  filename?: string;
  format?: PatternFormat;
  id?: string | null;
}

/** Text above this many characters is refused by loadAsync unless asked for (about 32 MB of ASCII). */
export const MAX_IMPORT_CHARS = 32 * 1024 * 1024;

export function loadName(opts: LoadOptions): string | undefined {
  return opts.filename ?? (opts.format ? `pattern.${opts.format}` : undefined);
}

export function checkText(text: unknown, filename: string | undefined, allowLarge: boolean): asserts text is string {
  if (typeof text !== 'string' || text.length === 0) throw new Error('load: expected the file contents as a non-empty string');
  if (!allowLarge && text.length > MAX_IMPORT_CHARS) {
    const mb = (n: number) => `${(n / (1024 * 1024)).toFixed(1)} MB`;
    throw new Error(
      `${filename ?? 'pattern'}: ${mb(text.length)} is over the ${mb(MAX_IMPORT_CHARS)} import limit (so large a pattern ` +
        'may take minutes); choose "Import anyway" to load it (API: load(text, format, { allowLarge: true }))',
    );
  }
}

/** The import settings checked (each named), or a throw. */
export function checkImportSettings(settings: ImportSettings): ImportSettings {
  const { epsilon, curveTolerance, triangulation } = settings;
  if (epsilon !== undefined && !(Number.isFinite(epsilon) && epsilon >= 0)) {
    throw new Error(`merge tolerance must be a finite number ≥ 0 (file units), got ${String(epsilon)}`);
  }
  if (curveTolerance !== undefined && !(Number.isFinite(curveTolerance) && curveTolerance > 0)) {
    throw new Error(`curve tolerance must be a positive number (fraction of the drawing's size), got ${String(curveTolerance)}`);
  }
  const ruleProblem = triangulation === undefined ? null : triangulationProblem(triangulation);
  if (ruleProblem) throw new Error(ruleProblem);
  return { epsilon, curveTolerance, triangulation };
}

/** The message of a failed load, naming the file. */
export function describeError(e: unknown, filename: string | undefined): string {
  const msg = e instanceof Error ? e.message : String(e);
  // FoldError messages already name the file/field; add the file name when a plain Error lacks it.
  if (filename && !msg.includes(filename) && !(e instanceof Error && e.name === 'FoldError')) {
    return `${filename}: ${msg}`;
  }
  return msg;
}

/** Imports asked for and not yet ended (the running one and those queued behind it), with their progress shown. */
export class ImportQueue {
  private readonly jobs = new Set<ImportJob>();

  constructor(
    private readonly importer: ImportClient,
    private readonly settings: SettingsStore,
  ) {}

  /** Imports and compiles `text` (in the order asked); the settings' `importing` shows it while any runs. */
  async run(text: string, filename: string | undefined, format: PatternFormat | undefined, settings: ImportSettings): Promise<ImportedPattern> {
    const name = filename ?? 'pattern';
    const job = this.importer.run(text, { filename, format, settings }, (p) => {
      if (this.jobs.has(job)) this.settings.getState().setImporting({ name, ...p });
    });
    this.jobs.add(job);
    this.settings.getState().setImporting({ name, stage: 'parse', percent: 0 });
    try {
      return await job.promise;
    } finally {
      this.jobs.delete(job);
      if (this.jobs.size === 0) this.settings.getState().setImporting(null);
    }
  }

  /** Ends every import in progress or queued (their promises reject with ImportCancelled). */
  cancel(): void {
    for (const job of this.jobs) job.cancel();
  }
}
