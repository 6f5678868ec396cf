// FIRE's restart rule, for the CPU host (cpuIntegrator.ts) and the GPU relaxations' (app/gpgpu/methods/relaxation.ts): any change of
// fold percent, pins or params (a changed value, not a repeated one) restarts the relaxation; params and pulls also
// recompute the masses. The old momentum belongs to the old energy landscape; keeping it overshoots the new minimum.
import type { SolverParams } from './types.ts';

export { samePins } from './samePins.ts';

/** Whether any param differs (a repeated value is no change; NaN always is one). */
export function paramsChanged(before: Readonly<SolverParams>, after: Readonly<SolverParams>): boolean {
  return (Object.keys(after) as (keyof SolverParams)[]).some((k) => after[k] !== before[k]);
}

/** Whether setting `percent` changes the fold fraction `current`: finite and different (NaN is ignored). */
export function foldChanged(current: number, percent: number): boolean {
  const ff = percent / 100;
  return Number.isFinite(ff) && ff !== current;
}
