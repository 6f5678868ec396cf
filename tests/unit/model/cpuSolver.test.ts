// CpuSolver's boundary conditions and interface: pins hold exactly, pulls add k·(target − x), setPins([])
// releases, negative fold percent swaps M and V, reset returns to rest, dt follows the paper's rule.
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { timeStep } from '../../../app/model/dt.ts';
import { foldAngle } from '../../../app/model/creaseForces.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { DEFAULT_PARAMS } from '../../../app/model/types.ts';
import { singleCrease } from './patterns.ts';

const model = compileModel(singleCrease('V', 90), { scale: 1 });
const rest = model.restPositions;
const at = (node: number, dx = 0, dy = 0, dz = 0) => ({ node, x: rest[3 * node] + dx, y: rest[3 * node + 1] + dy, z: rest[3 * node + 2] + dz });

describe('CpuSolver', () => {
  it('uses dt = dtFactor / (2π √(k_max / m_min)) with k_max = EA / L0_min here', () => {
    const s = new CpuSolver();
    s.load(model);
    // Shortest bar is the hinge (L0 = 1); crease k/h² = 0.7 is far below EA/L0 = 20.
    expect(s.timeStep).toBeCloseTo(1 / (2 * Math.PI * Math.sqrt(20)), 15);
    s.setParams({ dtFactor: 0.5, EA: 80 });
    expect(s.timeStep).toBeCloseTo(0.5 / (2 * Math.PI * Math.sqrt(80)), 15);
    expect(timeStep(model, { ...DEFAULT_PARAMS, EA: 80, dtFactor: 0.5 })).toBe(s.timeStep);
  });

  it('pinned nodes sit exactly at their targets; an empty set releases them', async () => {
    const s = new CpuSolver();
    s.load(model);
    s.setFoldPercent(100);
    const pins = [at(0, 0, 0, 0.3), at(1)];
    s.setPins(pins);
    s.step(200);
    const x = await s.readPositions();
    for (const p of pins) expect([x[3 * p.node], x[3 * p.node + 1], x[3 * p.node + 2]]).toEqual([p.x, p.y, p.z]);
    expect(Array.from(s.velocities.subarray(0, 6))).toEqual([0, 0, 0, 0, 0, 0]);
    s.setPins([]);
    s.step(50);
    expect(s.positions[2]).not.toBe(pins[0].z);
  });

  it('a pull adds stiffness·(target − x): first-step velocity oracle', () => {
    const s = new CpuSolver();
    s.load(model);
    s.setPins([{ ...at(2, 0.2, -0.1, 0.5), stiffness: 3 }]);
    s.step(1); // from rest: elastic forces vanish (flat, percent 0), damping sees zero velocity
    const dt = s.timeStep;
    expect(s.velocities[6]).toBeCloseTo(dt * 3 * 0.2, 15);
    expect(s.velocities[7]).toBeCloseTo(dt * 3 * -0.1, 15);
    expect(s.velocities[8]).toBeCloseTo(dt * 3 * 0.5, 15);
    expect(s.velocities[0]).toBe(0);
  });

  it('static solver with a pull on a free sheet moves it rigidly until the pull is slack', () => {
    const target = at(2, 0.3, 0.2, -0.4);
    const r = solveStatic(model, DEFAULT_PARAMS, 0, { pins: [{ ...target, stiffness: 2 }] });
    expect(r.converged).toBe(true);
    // Residual 1e-9 of the pull scale (2·|offset| ≈ 1): node within ~1e-9 of the target.
    expect(Math.hypot(r.positions[6] - target.x, r.positions[7] - target.y, r.positions[8] - target.z)).toBeLessThan(1e-8);
  });

  it('negative fold percent swaps mountain and valley; reset returns to rest', () => {
    const s = new CpuSolver();
    s.load(model);
    s.setFoldPercent(-100);
    s.setPins([at(0), at(1), at(3)]);
    s.step(20000);
    const c = model.creases;
    expect(foldAngle(s.positions, c[0], c[1], c[2], c[3])).toBeCloseTo(-Math.PI / 2, 9);
    s.reset();
    expect(Array.from(s.positions)).toEqual(Array.from(rest));
    expect(s.steps).toBe(0);
  });
});
