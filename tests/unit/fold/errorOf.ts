import { FoldError } from '../../../app/fold/types.ts';

/** The FoldError that fn throws; any other error passes through, and no error at all fails the test. */
export function errorOf(fn: () => unknown): FoldError {
  try {
    fn();
  } catch (e) {
    if (e instanceof FoldError) return e;
    throw e;
  }
  throw new Error('expected a FoldError, nothing was thrown');
}
