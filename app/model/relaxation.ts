// What the relaxations (FIRE, heavy ball) share around their update rule: Gershgorin masses (nodeMasses.ts), so that
// dt = 1 is stable for every node; forces with the fixed nodes' dropped and ‖F‖ measured; and the fallback to the
// last finite state when an evaluation is not finite. Functions over the CPU host's arrays (cpuIntegrator.ts).
import type { OrigamiModel } from './types.ts';
import type { CpuIntegrator } from './cpuIntegrator.ts';
import { gershgorinMasses } from './nodeMasses.ts';

/** The masses for the current params and pulls (pins and params changes alike). */
export function configureGershgorin(h: CpuIntegrator): void {
  const m = h.model;
  if (!m) return;
  gershgorinMasses(m, h.params, m.restPositions, h.appliedPins(), h.mass);
}

/**
 * One relaxation step: forces (elastic + contact + pulls, fixed nodes zeroed), then `advance` (v and x from f) and
 * the plastic return map; on non-finite forces, back to the last finite state at rest and `recover` instead.
 */
export function relaxationStep(
  h: CpuIntegrator,
  advance: (h: CpuIntegrator, m: OrigamiModel) => void,
  recover: (h: CpuIntegrator) => void,
  forces: (h: CpuIntegrator, m: OrigamiModel) => boolean = finiteForces,
): void {
  const m = h.model as OrigamiModel;
  if (!forces(h, m)) {
    h.contact?.invalidate();
    h.x.set(h.xSafe);
    h.state.creaseAngle.set(h.angleSafe);
    h.v.fill(0);
    recover(h);
    return;
  }
  h.xSafe.set(h.x);
  h.angleSafe.set(h.state.creaseAngle);
  advance(h, m);
  h.plasticStep();
}

/** Forces at x into f (elastic + contact + pulls, fixed nodes zeroed) and lastForceNorm; false when not finite. */
export function finiteForces(h: CpuIntegrator, m: OrigamiModel): boolean {
  const energy = h.evaluateForces(m);
  h.addPullForces();
  const { f, fixed } = h;
  let f2 = 0;
  for (let v = 0; v < m.nodeCount; v++) {
    const o = 3 * v;
    if (fixed[v]) { f[o] = f[o + 1] = f[o + 2] = 0; continue; }
    f2 += f[o] * f[o] + f[o + 1] * f[o + 1] + f[o + 2] * f[o + 2];
  }
  h.lastForceNorm = Math.sqrt(f2);
  return Number.isFinite(f2) && Number.isFinite(energy);
}
