// The main thread's side of the finish worker (finish.worker.ts): a Finisher (app/gpgpu/methods/finishHandOver.ts)
// for the GPU settle. The worker starts on the first solve; the model goes once per load, before that solve.
import type { FinishInput, FinishOutcome } from '../model/staticFinish.ts';
import type { OrigamiModel } from '../model/types.ts';
import type { FromFinishWorker, ToFinishWorker } from './finishProtocol.ts';

interface Pending {
  resolve(o: FinishOutcome): void;
  reject(e: Error): void;
}

export class WorkerFinisher {
  private worker: Worker | null = null;
  private model: OrigamiModel | null = null;
  private key = 0;
  private sentKey = -1;
  private nextId = 1;
  private readonly pending = new Map<number, Pending>();
  /** Set once the worker failed: later solves reject at once with it. */
  private failure: Error | null = null;

  constructor(private readonly make: () => Worker = () => new Worker(new URL('./finish.worker.ts', import.meta.url), { type: 'module' })) {}

  load(model: OrigamiModel): void {
    this.model = model;
    this.key++;
  }

  solve(input: FinishInput): Promise<FinishOutcome> {
    if (this.failure) return Promise.reject(this.failure);
    if (!this.model) return Promise.reject(new Error('finish worker: no model loaded'));
    const w = this.start();
    if (this.sentKey !== this.key) {
      this.post(w, { type: 'model', key: this.key, model: this.model });
      this.sentKey = this.key;
    }
    const id = this.nextId++;
    return new Promise<FinishOutcome>((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.post(w, { type: 'solve', id, key: this.key, input });
    });
  }

  dispose(): void {
    this.worker?.terminate();
    this.worker = null;
    this.fail(new Error('finish worker: disposed'), false);
  }

  private start(): Worker {
    if (this.worker) return this.worker;
    const w = this.make();
    w.onmessage = (ev: MessageEvent<FromFinishWorker>) => {
      const m = ev.data;
      const p = this.pending.get(m.id);
      if (!p) return;
      this.pending.delete(m.id);
      if (m.type === 'result') p.resolve(m.outcome);
      else p.reject(new Error(m.message));
    };
    w.onerror = (ev: ErrorEvent) => {
      ev.preventDefault();
      this.fail(new Error(`finish worker failed: ${ev.message || 'the script did not load'}`), true);
    };
    w.onmessageerror = () => this.fail(new Error('finish worker: a message could not be read'), true);
    this.worker = w;
    return w;
  }

  private post(w: Worker, m: ToFinishWorker): void {
    w.postMessage(m);
  }

  /** Every pending solve rejects with `e`; `sticky`: later ones too (a broken worker is not restarted). */
  private fail(e: Error, sticky: boolean): void {
    if (sticky) {
      this.failure = e;
      this.worker?.terminate();
      this.worker = null;
    }
    for (const p of this.pending.values()) p.reject(e);
    this.pending.clear();
  }
}
