// The passes the host draws for every method (GpuSolver.ts runs them): the crease pass and self-contact's forces.
import type { Binding } from '../passTable.ts';
import type { HostPass } from './method.ts';

/** The crease pass's table-bound inputs (every variant; PRECISE adds uLo and the two-float switches). */
export const CREASE_INPUTS: readonly Binding[] = [
  ['uPos', 'pos'], ['uCreaseNodes', 'creaseNodes'], ['uCreaseInfo', 'creaseInfo'], ['uAnglePrev', 'creaseAngle'],
  ['uCount', 'creaseCount'], ['uKFold', 'kFold'], ['uKFacet', 'kFacet'], ['uFoldFraction', 'foldFraction'],
];

/** Every method's first pass: fold angles (unwrapped), torques and flap gradients per crease. */
export const CREASE_PASS: HostPass = {
  name: 'crease', inputs: CREASE_INPUTS, alsoReads: ['lo'], writes: ['crease'], when: 'creases',
  run: (h, l) => h.runCreasePass(l),
};

/** Self-contact's pair forces at this step's positions (GpuContact.runForces), for the integrating pass to read. */
export const CONTACT_PASS: HostPass = {
  name: 'contact', inputs: [], alsoReads: ['pos'], writes: ['contactForces'], when: 'contact',
  run: (h, l) => h.runContactForces(l),
};
