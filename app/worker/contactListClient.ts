// The main thread's side of the GPU contact list worker (contactList.worker.ts): GpuContact (app/gpgpu) hands it
// read-back positions and gets the list back, so the broad phase (about 0.5 s a list on the 50 × 50 Miura under
// SwiftShader) does not block the page. One worker per client; the term goes once, before the first build.
import type { ContactOptions } from '../model/contact.ts';
import type { OrigamiModel } from '../model/types.ts';
import type { PairList } from '../gpgpu/contactCull.ts';
import type { FromContactListWorker, ToContactListWorker } from './contactListProtocol.ts';
import { RequestWorker } from './requestWorker.ts';

export interface BuiltList extends PairList {
  /** Pairs the broad phase listed, before the cut. */
  listed: number;
}

type ListReply = Extract<FromContactListWorker, { type: 'list' }>;

export class ContactListClient {
  private readonly worker: RequestWorker<ToContactListWorker, FromContactListWorker, BuiltList>;

  constructor(
    model: OrigamiModel, EA: number, options: ContactOptions,
    make: () => Worker = () => new Worker(new URL('./contactList.worker.ts', import.meta.url), { type: 'module' }),
  ) {
    this.worker = new RequestWorker(
      'contact list worker', make,
      (m) => {
        const l = m as ListReply;
        return { pt: l.pt, nPt: l.nPt, ee: l.ee, nEe: l.nEe, dist: l.dist, listed: l.listed };
      },
      (w) => w.postMessage({ type: 'term', model, EA, options } satisfies ToContactListWorker),
    );
  }

  /** Set once the worker failed or was disposed: later builds reject at once (the caller builds on the main thread). */
  get failure(): Error | null {
    return this.worker.failure;
  }

  /** The list at x (xyz per node; the array is transferred); reach > 0 keeps the pairs nearer than it, with distances. */
  build(x: Float64Array, reach: number): Promise<BuiltList> {
    return this.worker.request((id) => ({ type: 'build', id, x, reach }), [x.buffer]);
  }

  /** Starts the worker and sends the term now (it builds its rest neighbours once, before the first list). */
  warm(): void {
    if (!this.worker.failure) this.worker.start();
  }

  dispose(): void {
    this.worker.dispose(true);
  }
}
