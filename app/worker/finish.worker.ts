// The GPU settle's float64 finish off the main thread (app/model/staticFinish.ts): holds the model it was sent and
// answers each solve in order. A solve blocks this worker only; the page and the GPU go on meanwhile.
/// <reference lib="webworker" />
import { staticFinish } from '../model/staticFinish.ts';
import type { OrigamiModel } from '../model/types.ts';
import type { FromFinishWorker, ToFinishWorker } from './finishProtocol.ts';

const scope = self as unknown as DedicatedWorkerGlobalScope;
let model: OrigamiModel | null = null;
let key = -1;

scope.onmessage = (ev: MessageEvent<ToFinishWorker>) => {
  const m = ev.data;
  if (m.type === 'model') {
    model = m.model;
    key = m.key;
    return;
  }
  if (m.type !== 'solve') return;
  let reply: FromFinishWorker;
  try {
    if (!model || m.key !== key) throw new Error(`finish worker: solve for model ${m.key}, but it holds ${key}`);
    reply = { type: 'result', id: m.id, outcome: staticFinish(model, m.input) };
  } catch (e) {
    reply = { type: 'error', id: m.id, message: e instanceof Error ? e.message : String(e) };
  }
  const transfer = reply.type === 'result' ? [reply.outcome.positions.buffer] : [];
  scope.postMessage(reply, transfer);
};
