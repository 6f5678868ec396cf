// The main thread's side of the import worker: imports run there one at a time, in the order asked, each with
// progress and a cancel. A cancel terminates the worker (an importer cannot be interrupted from outside); the next
// import starts a fresh one. Without a Worker (node, or one that fails to start) the import runs on this thread.
import { importAndCompile, type FromImportWorker, type ImportAsk, type ImportedPattern, type ImportProgressStage } from './importProtocol.ts';

export interface ImportProgress {
  stage: ImportProgressStage;
  /** 0 … 100, the share of the work done when the stage started. */
  percent: number;
}

export interface ImportJob {
  readonly promise: Promise<ImportedPattern>;
  /** Ends the import (if not already done): its promise rejects with an ImportCancelled. */
  cancel(): void;
}

/** The rejection of a cancelled import. */
export class ImportCancelled extends Error {
  constructor(what: string) {
    super(`${what}: import cancelled`);
    this.name = 'ImportCancelled';
  }
}

interface WorkerLike {
  onmessage: ((ev: MessageEvent<FromImportWorker>) => void) | null;
  onerror: ((ev: ErrorEvent) => void) | null;
  postMessage(m: unknown): void;
  terminate(): void;
}

export class ImportClient {
  private worker: WorkerLike | null = null;
  private nextId = 1;
  /** Settles when the last import asked for has ended: the next one waits for it. */
  private tail: Promise<unknown> = Promise.resolve();

  /** `makeWorker`: a new import worker, or null to import on this thread. */
  constructor(private readonly makeWorker: (() => WorkerLike) | null) {}

  run(text: string, opts: ImportAsk, onProgress?: (p: ImportProgress) => void): ImportJob {
    const what = opts.filename ?? 'pattern';
    let cancelled = false;
    let stop: (() => void) | null = null;
    const start = async (): Promise<ImportedPattern> => {
      if (cancelled) throw new ImportCancelled(what);
      const worker = this.ensureWorker();
      if (!worker) return importAndCompile(text, opts, (stage) => onProgress?.({ stage, percent: 0 }));
      const id = this.nextId++;
      return new Promise<ImportedPattern>((resolve, reject) => {
        stop = () => {
          this.dropWorker(worker);
          reject(new ImportCancelled(what));
        };
        worker.onerror = (ev) => {
          ev.preventDefault?.();
          this.dropWorker(worker);
          reject(new Error(`${what}: the import worker failed (${ev.message || 'no message'})`));
        };
        worker.onmessage = (ev) => {
          const m = ev.data;
          if (m.id !== id) return;
          if (m.type === 'progress') onProgress?.({ stage: m.stage, percent: m.percent });
          else if (m.type === 'result') resolve({ fold: m.fold, model: m.model, warnings: m.warnings });
          else reject(Object.assign(new Error(m.message), { name: m.name }));
        };
        worker.postMessage({ type: 'import', id, text, filename: opts.filename, format: opts.format, settings: opts.settings });
      }).finally(() => {
        stop = null;
      });
    };
    const promise = this.tail.then(start, start);
    this.tail = promise.catch(() => undefined);
    return {
      promise,
      cancel: () => {
        cancelled = true;
        stop?.();
      },
    };
  }

  private ensureWorker(): WorkerLike | null {
    if (this.worker || !this.makeWorker) return this.worker;
    try {
      this.worker = this.makeWorker();
    } catch {
      this.worker = null; // no Worker here: import on this thread
    }
    return this.worker;
  }

  private dropWorker(w: WorkerLike): void {
    w.terminate();
    if (this.worker === w) this.worker = null;
  }
}

/** The app's import client: a module worker where the page has Worker, this thread otherwise. */
export function createImportClient(): ImportClient {
  if (typeof Worker === 'undefined') return new ImportClient(null);
  return new ImportClient(() => new Worker(new URL('./import.worker.ts', import.meta.url), { type: 'module' }) as unknown as WorkerLike);
}
