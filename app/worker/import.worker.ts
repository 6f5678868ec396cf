// The import worker: pattern text in, clean pattern and compiled model out, so a huge or hostile file never blocks
// the page. One request at a time; the main thread cancels by terminating the worker (importClient.ts).
/// <reference lib="webworker" />
import { importAndCompile, STAGE_PERCENT, type FromImportWorker, type ImportRequest } from './importProtocol.ts';

const scope = self as unknown as DedicatedWorkerGlobalScope;
const post = (m: FromImportWorker): void => scope.postMessage(m);

scope.onmessage = (ev: MessageEvent<ImportRequest>) => {
  const { id, text, filename, format, settings } = ev.data;
  try {
    const r = importAndCompile(text, { filename, format, settings }, (stage) => post({ type: 'progress', id, stage, percent: STAGE_PERCENT[stage] }));
    post({ type: 'result', id, ...r });
  } catch (e) {
    const err = e instanceof Error ? e : new Error(String(e));
    post({ type: 'error', id, name: err.name, message: err.message });
  }
};
