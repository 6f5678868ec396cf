// The GPU contact list's broad phase off the page's main thread: ContactTerm.buildAt (app/model/contact.ts) and the
// upload cut (app/gpgpu/contactCull.ts) at positions the GPU read back. Answers builds in order.
/// <reference lib="webworker" />
import { ContactTerm } from '../model/contact.ts';
import type { OrigamiModel } from '../model/types.ts';
import { cullBuffers, cullList } from '../gpgpu/contactCull.ts';
import type { FromContactListWorker, ToContactListWorker } from './contactListProtocol.ts';

const scope = self as unknown as DedicatedWorkerGlobalScope;
let term: ContactTerm | null = null;
let model: OrigamiModel | null = null;
const buffers = cullBuffers();

scope.onmessage = (ev: MessageEvent<ToContactListWorker>) => {
  const m = ev.data;
  if (m.type === 'term') {
    model = m.model;
    term = new ContactTerm(m.model, m.EA, m.options);
    return;
  }
  let reply: FromContactListWorker;
  try {
    if (!term || !model) throw new Error('contact list worker: build before the term was sent');
    const built = term.buildAt(m.x);
    const l = m.reach > 0 ? cullList(model, m.x, built, m.reach, buffers) : { ...built, dist: null };
    // Copies the size of the list: the term's and the buffers' arrays stay here for the next build.
    reply = {
      type: 'list', id: m.id, listed: built.nPt + built.nEe, nPt: l.nPt, nEe: l.nEe,
      pt: l.pt.slice(0, 2 * l.nPt), ee: l.ee.slice(0, 2 * l.nEe), dist: l.dist ? l.dist.slice(0, l.nPt + l.nEe) : null,
    };
  } catch (e) {
    reply = { type: 'error', id: m.id, message: e instanceof Error ? e.message : String(e) };
  }
  const transfer = reply.type === 'list' ? [reply.pt.buffer, reply.ee.buffer, ...(reply.dist ? [reply.dist.buffer] : [])] : [];
  scope.postMessage(reply, transfer);
};
