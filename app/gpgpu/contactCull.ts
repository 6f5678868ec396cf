// The GPU contact list's cut at upload (GpuContact.ts), pure: the listed pairs nearer than `reach` at x, with their
// distances (for the distance order, contactLeash.ts). Shared by the main thread's build and the list worker's
// (app/worker/contactList.worker.ts), so both upload the same pairs.
import { pointTriangle, segmentSegment } from '../model/contactGeometry.ts';
import type { OrigamiModel } from '../model/types.ts';

/** A pair list: pt (node, face) per pair, ee (beam, beam) per pair; with `dist`, each pair's distance (pt first). */
export interface PairList {
  pt: Int32Array;
  nPt: number;
  ee: Int32Array;
  nEe: number;
  dist: Float64Array | null;
}

/** Arrays a cut writes into, grown by doubling (never per step). */
export interface CullBuffers {
  pt: Int32Array;
  ee: Int32Array;
  dist: Float64Array;
}

export function cullBuffers(): CullBuffers {
  return { pt: new Int32Array(0), ee: new Int32Array(0), dist: new Float64Array(0) };
}

/** The pairs of `l` nearer than `reach` at x, into `into`'s arrays (grown as needed), with their distances. */
export function cullList(
  model: OrigamiModel, x: Float64Array, l: { pt: Int32Array; nPt: number; ee: Int32Array; nEe: number }, reach: number,
  into: CullBuffers,
): PairList {
  const { faces, beams } = model;
  const r2 = reach * reach, w = new Float64Array(3);
  if (into.pt.length < 2 * l.nPt) into.pt = new Int32Array(2 * grown(l.nPt));
  if (into.ee.length < 2 * l.nEe) into.ee = new Int32Array(2 * grown(l.nEe));
  if (into.dist.length < l.nPt + l.nEe) into.dist = new Float64Array(grown(l.nPt + l.nEe));
  const { pt, ee, dist } = into;
  let nPt = 0, nEe = 0;
  for (let k = 0; k < l.nPt; k++) {
    const p = l.pt[2 * k], tri = l.pt[2 * k + 1];
    const d2 = pointTriangle(x, p, faces[3 * tri], faces[3 * tri + 1], faces[3 * tri + 2], w);
    if (d2 >= r2) continue;
    dist[nPt] = Math.sqrt(d2);
    pt[2 * nPt] = p;
    pt[2 * nPt++ + 1] = tri;
  }
  for (let k = 0; k < l.nEe; k++) {
    const e1 = l.ee[2 * k], e2 = l.ee[2 * k + 1];
    const d2 = segmentSegment(x, beams[2 * e1], beams[2 * e1 + 1], beams[2 * e2], beams[2 * e2 + 1], w);
    if (d2 >= r2) continue;
    dist[nPt + nEe] = Math.sqrt(d2);
    ee[2 * nEe] = e1;
    ee[2 * nEe++ + 1] = e2;
  }
  return { pt, nPt, ee, nEe, dist };
}

/** The next power of two at or above n (at least 256). */
function grown(n: number): number {
  let c = 256;
  while (c < n) c *= 2;
  return c;
}
