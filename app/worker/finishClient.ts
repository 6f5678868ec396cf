// The main thread's side of the finish worker (finish.worker.ts): a Finisher (app/gpgpu/methods/finishHandOver.ts)
// for the GPU settle. The worker starts on the first solve; the model goes once per load, before that solve.
import type { FinishInput, FinishOutcome } from '../model/staticFinish.ts';
import type { OrigamiModel } from '../model/types.ts';
import type { FromFinishWorker, ToFinishWorker } from './finishProtocol.ts';
import { RequestWorker } from './requestWorker.ts';

type ResultReply = Extract<FromFinishWorker, { type: 'result' }>;

export class WorkerFinisher {
  private readonly worker: RequestWorker<ToFinishWorker, FromFinishWorker, FinishOutcome>;
  private model: OrigamiModel | null = null;
  private key = 0;
  private sentKey = -1;

  constructor(make: () => Worker = () => new Worker(new URL('./finish.worker.ts', import.meta.url), { type: 'module' })) {
    this.worker = new RequestWorker('finish worker', make, (m) => (m as ResultReply).outcome);
  }

  load(model: OrigamiModel): void {
    this.model = model;
    this.key++;
  }

  solve(input: FinishInput): Promise<FinishOutcome> {
    if (this.worker.failure) return Promise.reject(this.worker.failure);
    if (!this.model) return Promise.reject(new Error('finish worker: no model loaded'));
    if (this.sentKey !== this.key) {
      this.worker.post({ type: 'model', key: this.key, model: this.model });
      this.sentKey = this.key;
    }
    const key = this.key;
    return this.worker.request((id) => ({ type: 'solve', id, key, input }));
  }

  dispose(): void {
    this.worker.dispose(false);
    // A later solve starts a new worker, which needs the model again.
    this.sentKey = -1;
  }
}
