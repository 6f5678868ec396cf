// The blow-up bound shared by every solver path: |coordinate| beyond 1e3 × the sheet's extent (internal frame, at
// least 1) is far outside anything folding or pulling reaches, so a state there has diverged even while finite.
// The GPU's node pass and health check use it (GpuSolver), the engine's CPU and worker paths too (app/engine/cpuDrawing.ts).

export const BLOW_UP_FACTOR = 1e3;

/** The bound for a sheet whose rest coordinates reach `extent` in absolute value. */
export function blowUpBound(extent: number): number {
  return BLOW_UP_FACTOR * Math.max(1, extent);
}

/** Largest |coordinate| of a position array. */
export function extentOf(positions: ArrayLike<number>): number {
  let e = 0;
  for (let i = 0; i < positions.length; i++) e = Math.max(e, Math.abs(positions[i]));
  return e;
}

/** Index of the first coordinate that is non-finite or beyond `bound`; −1 when all are inside. */
export function firstOutOfBound(positions: ArrayLike<number>, bound: number): number {
  for (let i = 0; i < positions.length; i++) if (!(Math.abs(positions[i]) <= bound)) return i;
  return -1;
}
