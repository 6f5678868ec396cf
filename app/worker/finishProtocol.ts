// Messages between the GPU settle's finish client (finishClient.ts) and its worker (finish.worker.ts). Pure types:
// no three.js, React or DOM. One model at a time, named by `key`; a solve names the model it is for.
import type { FinishInput, FinishOutcome } from '../model/staticFinish.ts';
import type { OrigamiModel } from '../model/types.ts';

export type ToFinishWorker =
  | { type: 'model'; key: number; model: OrigamiModel }
  | { type: 'solve'; id: number; key: number; input: FinishInput };

export type FromFinishWorker =
  | { type: 'result'; id: number; outcome: FinishOutcome }
  | { type: 'error'; id: number; message: string };
