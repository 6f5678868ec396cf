// ImportClient (app/worker/importClient.ts) against fake import workers that answer like import.worker.ts: imports
// end in the order asked, a cancel ends the running one by terminating its worker (the next import gets a new one)
// or a queued one before it starts, errors keep their class name, and with no worker the import runs inline.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { ImportCancelled, ImportClient } from '../../../app/worker/importClient.ts';
import { importAndCompile, type FromImportWorker, type ImportRequest } from '../../../app/worker/importProtocol.ts';

const MIURA = readFileSync(new URL('../../../patterns/library/miura-ori.fold', import.meta.url), 'utf8');

/** Fake workers that answer each request after `delayMs`, running the same importAndCompile as the real one. */
function fakeWorkers(delayMs = 5) {
  const made: { terminated: boolean; requests: ImportRequest[] }[] = [];
  const make = () => {
    const rec = { terminated: false, requests: [] as ImportRequest[] };
    made.push(rec);
    const w = {
      onmessage: null as ((ev: MessageEvent<FromImportWorker>) => void) | null,
      onerror: null,
      postMessage(m: ImportRequest) {
        rec.requests.push(m);
        const answer = (d: FromImportWorker) => !rec.terminated && w.onmessage?.({ data: d } as MessageEvent<FromImportWorker>);
        setTimeout(() => {
          try {
            const r = importAndCompile(m.text, m, (stage) => answer({ type: 'progress', id: m.id, stage, percent: 0 }));
            answer({ type: 'result', id: m.id, ...r });
          } catch (e) {
            answer({ type: 'error', id: m.id, name: (e as Error).name, message: (e as Error).message });
          }
        }, delayMs);
      },
      terminate() {
        rec.terminated = true;
      },
    };
    return w;
  };
  return { made, make };
}

describe('ImportClient', () => {
  it('ends imports in the order asked, with the stages in order, all in one worker', async () => {
    const { made, make } = fakeWorkers();
    const client = new ImportClient(make);
    const order: string[] = [];
    const stages: string[] = [];
    const a = client.run(MIURA, { filename: 'a.fold' }, (p) => stages.push(p.stage)).promise.then((r) => order.push(`a ${r.model.nodeCount}`));
    const b = client.run('{', { filename: 'b.fold' }).promise.catch((e: Error) => order.push(`b ${e.name}`));
    const c = client.run(MIURA, { filename: 'c.fold' }).promise.then(() => order.push('c'));
    await Promise.all([a, b, c]);
    const nodes = importAndCompile(MIURA, { filename: 'a.fold' }).model.nodeCount;
    expect(order).toEqual([`a ${nodes}`, 'b FoldError', 'c']);
    expect(stages).toEqual(['parse', 'clean', 'compile']);
    expect(made.length).toBe(1);
  });

  it('a cancel ends the running import at once; the next import starts a fresh worker', async () => {
    const { made, make } = fakeWorkers(50);
    const client = new ImportClient(make);
    const first = client.run(MIURA, { filename: 'first.fold' });
    await new Promise((r) => setTimeout(r, 0)); // it has been sent
    first.cancel();
    await expect(first.promise).rejects.toBeInstanceOf(ImportCancelled);
    await expect(first.promise).rejects.toThrow('first.fold: import cancelled');
    expect(made[0].terminated).toBe(true);
    const second = await client.run(MIURA, { filename: 'second.fold' }).promise;
    expect(second.model.nodeCount).toBeGreaterThan(0);
    expect(made.length).toBe(2);
    expect(made[1].terminated).toBe(false);
  });

  it('a queued import cancelled before its turn never reaches a worker', async () => {
    const { made, make } = fakeWorkers();
    const client = new ImportClient(make);
    const running = client.run(MIURA, { filename: 'running.fold' });
    const queued = client.run(MIURA, { filename: 'queued.fold' });
    queued.cancel();
    await expect(queued.promise).rejects.toThrow('queued.fold: import cancelled');
    expect((await running.promise).model.nodeCount).toBeGreaterThan(0);
    expect(made.flatMap((w) => w.requests.map((r) => r.filename))).toEqual(['running.fold']);
  });

  it('without a worker the import runs inline, and so when the worker cannot start', async () => {
    const inline = await new ImportClient(null).run(MIURA, { filename: 'x.fold' }).promise;
    const failing = await new ImportClient(() => {
      throw new Error('no workers here');
    }).run(MIURA, { filename: 'x.fold' }).promise;
    const direct = importAndCompile(MIURA, { filename: 'x.fold' });
    expect(inline.model.restPositions).toEqual(direct.model.restPositions);
    expect(failing.fold).toEqual(direct.fold);
  });
});
