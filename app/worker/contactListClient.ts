// The main thread's side of the GPU contact list worker (contactList.worker.ts): GpuContact (app/gpgpu) hands it
// read-back positions and gets the list back, so the broad phase (about 0.5 s a list on the 50 × 50 Miura under
// SwiftShader) does not block the page. One worker per client; the term goes once, before the first build.
import type { ContactOptions } from '../model/contact.ts';
import type { OrigamiModel } from '../model/types.ts';
import type { PairList } from '../gpgpu/contactCull.ts';
import type { FromContactListWorker, ToContactListWorker } from './contactListProtocol.ts';

export interface BuiltList extends PairList {
  /** Pairs the broad phase listed, before the cut. */
  listed: number;
}

export class ContactListClient {
  private worker: Worker | null = null;
  private nextId = 1;
  private readonly pending = new Map<number, { resolve(l: BuiltList): void; reject(e: Error): void }>();
  /** Set once the worker failed: later builds reject at once (the caller builds on the main thread instead). */
  failure: Error | null = null;

  constructor(
    private readonly model: OrigamiModel, private readonly EA: number, private readonly options: ContactOptions,
    private readonly make: () => Worker = () => new Worker(new URL('./contactList.worker.ts', import.meta.url), { type: 'module' }),
  ) {}

  /** The list at x (xyz per node; the array is transferred); reach > 0 keeps the pairs nearer than it, with distances. */
  build(x: Float64Array, reach: number): Promise<BuiltList> {
    if (this.failure) return Promise.reject(this.failure);
    const w = this.start();
    const id = this.nextId++;
    return new Promise<BuiltList>((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.post(w, { type: 'build', id, x, reach }, [x.buffer]);
    });
  }

  /** Starts the worker and sends the term now (it builds its rest neighbours once, before the first list). */
  warm(): void {
    if (!this.failure) this.start();
  }

  dispose(): void {
    this.worker?.terminate();
    this.worker = null;
    this.fail(new Error('contact list worker: disposed'));
  }

  private start(): Worker {
    if (this.worker) return this.worker;
    const w = this.make();
    w.onmessage = (ev: MessageEvent<FromContactListWorker>) => {
      const m = ev.data;
      const p = this.pending.get(m.id);
      if (!p) return;
      this.pending.delete(m.id);
      if (m.type === 'list') p.resolve({ pt: m.pt, nPt: m.nPt, ee: m.ee, nEe: m.nEe, dist: m.dist, listed: m.listed });
      else p.reject(new Error(m.message));
    };
    w.onerror = (ev: ErrorEvent) => {
      ev.preventDefault();
      this.fail(new Error(`contact list worker failed: ${ev.message || 'the script did not load'}`));
      this.worker?.terminate();
      this.worker = null;
    };
    this.worker = w;
    this.post(w, { type: 'term', model: this.model, EA: this.EA, options: this.options }, []);
    return w;
  }

  private post(w: Worker, m: ToContactListWorker, transfer: Transferable[]): void {
    w.postMessage(m, transfer);
  }

  private fail(e: Error): void {
    this.failure = e;
    for (const p of this.pending.values()) p.reject(e);
    this.pending.clear();
  }
}
