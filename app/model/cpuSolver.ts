// The paper's explicit dynamics in float64: semi-implicit Euler (velocity, then position), dt from eqs. 7–8,
// beam damping c = 2ζ√(k m) on the relative velocity of the beam's two nodes. The reference the GPU solver
// is held to.
import type { Solver } from './types.ts';
import { evaluate, type ForceEvaluator } from './forces.ts';
import { dtRule, pullTimeStep, type DtRule } from './dt.ts';
import { CpuIntegrator, type CpuMethod } from './cpuIntegrator.ts';

/**
 * The explicit method over the CPU host's arrays: the model's lumped masses, the dt rule with the pulls, damping per
 * beam; input taken as given, v kept across changes. `evaluator`: the energy/force evaluation (the fast kernel;
 * bench/experiments/cpuKernel.ts passes the reference for an A/B).
 */
export function explicitMethod(evaluator: ForceEvaluator = evaluate): CpuMethod {
  /** The dt rule's model/params part (params); the pulls join it on pins. */
  let rule: DtRule | null = null;
  let damping = new Float64Array(0);
  return {
    id: 'explicit',
    checksInput: false,
    configure(h, what) {
      const m = h.model;
      if (!m) return;
      if (what === 'pins') {
        if (rule) h.dt = pullTimeStep(rule, m, h.pinsInForce);
        return;
      }
      rule = dtRule(m, h.params);
      h.dt = pullTimeStep(rule, m, h.pinsInForce);
      h.mass.set(m.nodeMass);
      if (damping.length !== m.beamCount) damping = new Float64Array(m.beamCount);
      for (let b = 0; b < m.beamCount; b++) {
        const k = h.params.EA / m.beamRestLength[b];
        const mass = Math.min(m.nodeMass[m.beams[2 * b]], m.nodeMass[m.beams[2 * b + 1]]);
        damping[b] = 2 * h.params.damping * Math.sqrt(k * mass);
      }
    },
    restart() {},
    step(h) {
      const m = h.model!;
      const { x, v, f, dt, mass } = h;
      const { beams, beamCount, nodeCount } = m;
      h.evaluateForces(m, evaluator);
      // Beam damping c (v_q − v_p), written out per axis (same arithmetic as a loop over the axes).
      for (let b = 0; b < beamCount; b++) {
        const c = damping[b];
        if (c === 0) continue;
        const p = 3 * beams[2 * b], q = 3 * beams[2 * b + 1];
        const dx = c * (v[q] - v[p]), dy = c * (v[q + 1] - v[p + 1]), dz = c * (v[q + 2] - v[p + 2]);
        f[p] += dx; f[p + 1] += dy; f[p + 2] += dz;
        f[q] -= dx; f[q + 1] -= dy; f[q + 2] -= dz;
      }
      h.addPullForces();
      const contact = h.contact;
      if (contact) {
        // The same kick, then the drift through the contact bound (with contact on there are no fixed pins: pulls).
        const delta = h.delta;
        for (let node = 0; node < nodeCount; node++) {
          const w = dt / mass[node];
          const o = 3 * node;
          v[o] += w * f[o]; v[o + 1] += w * f[o + 1]; v[o + 2] += w * f[o + 2];
          delta[o] = dt * v[o]; delta[o + 1] = dt * v[o + 1]; delta[o + 2] = dt * v[o + 2];
        }
        h.advanceWithContact(contact);
        h.plasticStep();
        return;
      }
      for (let node = 0; node < nodeCount; node++) {
        const w = dt / mass[node];
        const o = 3 * node;
        v[o] += w * f[o]; v[o + 1] += w * f[o + 1]; v[o + 2] += w * f[o + 2];
        x[o] += dt * v[o]; x[o + 1] += dt * v[o + 1]; x[o + 2] += dt * v[o + 2];
      }
      h.applyFixedPins();
      h.plasticStep();
    },
  };
}

/** The CPU host running the explicit method: `new CpuSolver(evaluator)` with a setState that takes velocities. */
export class CpuSolver extends CpuIntegrator implements Solver {
  constructor(evaluator: ForceEvaluator = evaluate) {
    super(explicitMethod(evaluator));
  }

  /** Starts from the given positions (xyz per node, internal frame) with the given velocities or zero. */
  setState(positions: Float64Array, velocities?: Float64Array): void {
    this.startFrom(positions, velocities ?? null, 'keep');
  }
}
