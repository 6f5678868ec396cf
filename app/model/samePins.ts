import type { Pin } from './types.ts';

/** Same pins, in the same order, with the same targets and stiffness (absent counts as Infinity, fixed). */
export function samePins(a: readonly Pin[], b: readonly Pin[]): boolean {
  if (a.length !== b.length) return false;
  for (let t = 0; t < a.length; t++) {
    const p = a[t], q = b[t];
    if (p.node !== q.node || p.x !== q.x || p.y !== q.y || p.z !== q.z || (p.stiffness ?? Infinity) !== (q.stiffness ?? Infinity)) {
      return false;
    }
  }
  return true;
}
