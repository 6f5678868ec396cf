// Messages between the GPU contact list's client (contactListClient.ts) and its worker (contactList.worker.ts). Pure
// types. The worker holds one ContactTerm (the model and options it was sent) and builds lists at given positions.
import type { ContactOptions } from '../model/contact.ts';
import type { OrigamiModel } from '../model/types.ts';

export type ToContactListWorker =
  | { type: 'term'; model: OrigamiModel; EA: number; options: ContactOptions }
  /** Build at x (xyz per node); `reach` > 0: keep only pairs nearer than it, with their distances. */
  | { type: 'build'; id: number; x: Float64Array; reach: number };

export type FromContactListWorker =
  | { type: 'list'; id: number; listed: number; pt: Int32Array; nPt: number; ee: Int32Array; nEe: number; dist: Float64Array | null }
  | { type: 'error'; id: number; message: string };
