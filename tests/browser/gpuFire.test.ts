// GPU FIRE (app/gpgpu/methods/fire.ts, float32, WebGL2 under SwiftShader) against H's CPU FIRE (float64,
// app/model/fireSolver.ts) and D's Newton reference (app/model/staticSolver.ts), in the solver lab page.
import { expect, test } from 'vitest';
import { useLabPage } from './labPage.ts';

const t = useLabPage();

/** float32 unit roundoff. */
const EPS32 = 2 ** -24;
const DEFAULT = { EA: 20, kFold: 0.7, kFacet: 0.7, kFace: 0.2, damping: 0.45, dtFactor: 1 };
const STIFF = { ...DEFAULT, EA: 1e5, kFold: 0.1, kFacet: 1e4 };

test('masses: the GPU uses nodeMasses.ts Gershgorin masses (float32 of the CPU FIRE ones), pulls included', async () => {
  const r = await t.page.evaluate(async () => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 3, cellsY: 3 });
    const diff = () => {
      const g = lab.gpuFire.method.masses, c = lab.cpuFire.masses;
      let d = 0;
      for (let v = 0; v < c.length; v++) d = Math.max(d, Math.abs(g[v] - Math.fround(c[v])));
      return d;
    };
    const before = lab.gpuFire.method.masses[5];
    const pins = [{ node: 5, x: 0, y: 1, z: 0, stiffness: 1e3 }];
    lab.gpuFire.setPins(pins);
    lab.cpuFire.setPins(pins);
    const pulled = lab.gpuFire.method.masses[5];
    const d1 = diff();
    lab.gpuFire.setParams({ EA: 1e5 });
    lab.cpuFire.setParams({ EA: 1e5 });
    return { d1, d2: diff(), before, pulled };
  });
  expect(r.d1).toBe(0);
  expect(r.d2).toBe(0);
  // Oracle for the pull term: Gershgorin adds the spring constant to its node.
  expect(r.pulled - r.before).toBeCloseTo(1e3, 2);
});

/**
 * Steps both solvers in chunks until their FIRE decisions (restart count, P > 0 run length) first differ
 * (FIRE's restarts are discontinuous: one sign of P decided differently in float32 and float64 and the
 * trajectories part), and returns the comparison at the last chunk where they still agreed.
 */
async function lockstep(opts: {
  cells: number; percent: number; params: object; chunk: number; maxSteps: number;
  /** Pins as offsets from the node's rest position. */
  pins?: { node: number; dx: number; dy: number; dz: number; stiffness?: number }[];
}) {
  return t.page.evaluate(async (o) => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: o.cells, cellsY: o.cells });
    const g = lab.gpuFire, c = lab.cpuFire;
    g.method.axialDamping = 0; // exactly the CPU rule
    const rest = lab.model!.restPositions;
    const pins = (o.pins ?? []).map((p) => ({
      node: p.node, x: rest[3 * p.node] + p.dx, y: rest[3 * p.node + 1] + p.dy, z: rest[3 * p.node + 2] + p.dz, stiffness: p.stiffness,
    }));
    for (const s of [g, c]) {
      s.reset();
      s.setParams(o.params);
      s.setPins(pins);
      s.setFoldPercent(o.percent);
    }
    let last: { steps: number; diff: number; moved: number; extent: number; restarts: number; alphaRel: number; dt: number; pinErr: number } | null = null;
    for (let steps = o.chunk; steps <= o.maxSteps; steps += o.chunk) {
      g.step(o.chunk);
      c.step(o.chunk);
      const st = await g.method.readFireState();
      const cp = (c as unknown as { positiveSteps: number }).positiveSteps;
      // Same decisions: same restart count and P > 0 run, and the same dt (float32 of the same products).
      if (st.restarts !== c.restarts || st.positiveSteps !== cp || Math.abs(st.dt - c.timeStep) > 1e-5) break;
      const xg = await g.readPositions();
      const xc = c.positions;
      let diff = 0, moved = 0, extent = 0;
      for (let v = 0; v < xc.length / 3; v++) {
        let d2 = 0, m2 = 0;
        for (let k = 0; k < 3; k++) {
          d2 += (xg[3 * v + k] - xc[3 * v + k]) ** 2;
          m2 += (xc[3 * v + k] - rest[3 * v + k]) ** 2;
          extent = Math.max(extent, Math.abs(xc[3 * v + k]));
        }
        diff = Math.max(diff, Math.sqrt(d2));
        moved = Math.max(moved, Math.sqrt(m2));
      }
      // Fixed pins: exactly on the float32 of their targets.
      let pinErr = 0;
      for (const p of pins) {
        if (p.stiffness !== undefined) continue;
        pinErr = Math.max(pinErr, ...[p.x, p.y, p.z].map((t, k) => Math.abs(xg[3 * p.node + k] - Math.fround(t))));
      }
      last = { steps, diff, moved, extent, restarts: c.restarts, alphaRel: Math.abs(st.alpha - c.mixing) / c.mixing, dt: Math.abs(st.dt - c.timeStep), pinErr };
    }
    return last;
  }, opts);
}

test('GPU FIRE follows the CPU FIRE step for step until their first differing P decision (Miura 3×3, 50 %)', async () => {
  const r = await lockstep({ cells: 3, percent: 50, params: DEFAULT, chunk: 10, maxSteps: 400 });
  expect(r).not.toBeNull();
  // The comparison must cover real FIRE behaviour: restarts (P ≤ 0) and dt/α adaptation, over 100+ steps.
  expect(r!.steps).toBeGreaterThanOrEqual(100);
  expect(r!.restarts).toBeGreaterThanOrEqual(2);
  // With the same decisions, each step rounds x and v once in float32 (≤ ε·|x|), forces carry a few ε of the
  // coordinates, and the Gershgorin masses keep every mode's step stable (ω dt ≤ 1): errors add, not grow,
  // so 2·N·ε·extent bounds them (as tests/browser/gpuParity.test.ts for the explicit scheme).
  const tol = 2 * r!.steps * EPS32 * Math.max(r!.extent, 1);
  expect(r!.moved).toBeGreaterThan(1e3 * tol); // the sheet really moved: a wrong rule would show
  expect(r!.diff).toBeLessThan(tol);
  // α is a product of ≤ N float32 roundings of ×0.99; dt is min/max-clamped products of the same.
  expect(r!.alphaRel).toBeLessThan(r!.steps * EPS32 * 4);
  expect(r!.dt).toBeLessThan(r!.steps * EPS32 * 4);
});

test('…with a fixed pin and a pull (boundary conditions, restart on setPins)', async () => {
  const pins = [{ node: 0, dx: 0.02, dy: 0.05, dz: 0 }, { node: 24, dx: 0, dy: 0.2, dz: 0.05, stiffness: 5 }];
  const r = await lockstep({ cells: 3, percent: 40, params: DEFAULT, pins, chunk: 5, maxSteps: 120 });
  expect(r).not.toBeNull();
  // 120 steps: past ~150 this pinned sheet passes an unstable (snap-through) stretch where float32 and float64
  // part exponentially with the same decisions (measured: 9e-8 at 120 steps, 3e-4 at 255), so the linear bound
  // below only holds before it.
  expect(r!.steps).toBeGreaterThanOrEqual(100);
  const tol = 2 * r!.steps * EPS32 * Math.max(r!.extent, 1);
  expect(r!.moved).toBeGreaterThan(1e3 * tol);
  expect(r!.diff).toBeLessThan(tol);
  expect(r!.pinErr).toBe(0);
});

test('restart rule: a changed fold percent restarts FIRE (dt, α back to their start values), a repeated one does not', async () => {
  const r = await t.page.evaluate(async () => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 3, cellsY: 3 });
    const g = lab.gpuFire;
    g.reset();
    g.setParams({ EA: 20, kFold: 0.7, kFacet: 0.7, kFace: 0.2 });
    g.setPins([]);
    g.setFoldPercent(50);
    g.step(400);
    const a = await g.method.readFireState();
    g.setFoldPercent(50); // same value: no restart
    g.step(1);
    const b = await g.method.readFireState();
    g.setFoldPercent(60);
    g.step(1);
    const c = await g.method.readFireState();
    return { a, b, c };
  });
  // On a restart step v = 0: P = 0 and |v| = 0, so neither branch fires: dt = dtStart, α = α_start, run 0.
  expect(r.c.positiveSteps).toBe(0);
  expect(r.c.dt).toBe(1);
  expect(r.c.alpha).toBeCloseTo(0.1, 7);
  // Without the restart the state carried on (either one more P > 0 step or a P ≤ 0 restart of its own).
  expect(r.b.positiveSteps === r.a.positiveSteps + 1 || r.b.restarts === r.a.restarts + 1).toBe(true);
});

/** GPU FIRE from flat; the step count at the first sample from which the error stays below each tol. */
async function converge(o: { cells: number; solver: 'gpu-fire' | 'gpu'; params: object; maxSteps: number; sampleEvery: number; tols: number[]; axialDamping?: number; stopAtLast?: boolean }) {
  return t.page.evaluate(async (o) => {
    window.lab.loadMiura({ cellsX: o.cells, cellsY: o.cells });
    return window.lab.convergence({ ...o, foldPercent: 50 } as never);
  }, o);
}

test('converged state matches the Newton reference within float32 conditioning (Miura 3×3, default material)', async () => {
  const s = await converge({ cells: 3, solver: 'gpu-fire', params: DEFAULT, maxSteps: 3000, sampleEvery: 500, tols: [1e-3], stopAtLast: false });
  // At equilibrium float32 bar forces carry ~ε·EA of rounding (l − l0 holds ε·l); balanced in the softest,
  // folding mode (stiffness ~ kFold) that moves nodes by ~ε·EA/kFold; 20× covers the sum over a node's elements.
  const tol = 20 * EPS32 * DEFAULT.EA / DEFAULT.kFold;
  expect(s.diverged).toBe(false);
  expect(s.final!.error).toBeLessThan(tol);
});

test('stiff 4×4, ζ 0: the precise state (compensated x, two-float stretch and hinge) reaches 1e-3 as the float64 CPU FIRE does; float32 state and geometry stall', async () => {
  const run = (solver: 'gpu-fire' | 'cpu-fire', compensated: boolean, maxSteps: number) => t.page.evaluate(async (o) => {
    const lab = window.lab;
    lab.gpuFire.compensatedPositions = o.compensated; // takes effect at the load below
    lab.loadMiura({ cellsX: 4, cellsY: 4 });
    const s = await lab.convergence({
      solver: o.solver, params: o.params, foldPercent: 50, maxSteps: o.maxSteps, sampleEvery: 250, tols: [1e-3],
      axialDamping: 0, // exactly the CPU rule: nothing but precision differs
    });
    lab.gpuFire.compensatedPositions = true;
    lab.gpuFire.method.axialDamping = 0.3;
    return { steps: s.thresholds[0].steps, error: s.final!.error, restarts: s.fireState?.restarts ?? null };
  }, { solver, compensated, maxSteps, params: STIFF });
  const cpu = await run('cpu-fire', true, 12000);
  expect(cpu.steps).not.toBeNull(); // float64: 4,500 steps
  const precise = await run('gpu-fire', true, 12000);
  const plain = await run('gpu-fire', false, 1.5 * cpu.steps!);
  // Same rule, same masses: with forces accurate to ~1e-7 of themselves (not of EA·ulp) the float32 run takes the
  // float64 run's path up to where one restart decision differs; 1.5× its steps leaves room for one such parting.
  expect(precise.steps).not.toBeNull();
  expect(precise.steps!).toBeLessThanOrEqual(1.5 * cpu.steps!);
  // The float32 path (measured: 1.6e-2, 179 restarts by 8,000 steps) is nowhere near in 1.5× the steps: its bar
  // stretch carries ulp(|d|)·EA/L0 of force noise, which turns P's sign to noise (restarts) near equilibrium.
  expect(plain.error).toBeGreaterThan(5e-3);
  expect(plain.restarts!).toBeGreaterThan(5 * precise.restarts!);
});

test('10×10 Miura, default material: FIRE reaches 1e-3 of the reference in far fewer steps than the explicit scheme', async () => {
  const f = await converge({ cells: 10, solver: 'gpu-fire', params: DEFAULT, maxSteps: 3000, sampleEvery: 25, tols: [1e-2, 1e-3] });
  const n = f.thresholds[1].steps;
  expect(n).not.toBeNull();
  expect(n!).toBeLessThan(2000); // CPU float64 FIRE: 850 (docs/NUMERICS.md §Settling speed)
  // The paper's scheme (ζ 0.45) given 8× those steps is not even at 1e-2 (it takes 25,200: docs/NUMERICS.md
  // §Settling speed).
  const e = await converge({ cells: 10, solver: 'gpu', params: DEFAULT, maxSteps: 8 * n!, sampleEvery: 8 * n!, tols: [1e-2] });
  expect(e.final!.error).toBeGreaterThan(1e-2);
});

test('stiff material (EA 1e5, kFold 0.1, kFacet 1e4), Miura 4×4: reaches the reference', async () => {
  const s = await converge({ cells: 4, solver: 'gpu-fire', params: STIFF, maxSteps: 12000, sampleEvery: 250, tols: [1e-2, 1e-3] });
  // 1e-3 panel lengths, with the default axial damping (0.3). The float32 state stalled near here (P's sign became
  // rounding noise); the precise state goes on like float64 (the ζ 0 test above). The paper scheme is still at 0.51
  // after 3e6 steps on a 3×3 sheet (docs/NUMERICS.md §Settling speed).
  expect(s.thresholds[1].steps).not.toBeNull();
  expect(s.final!.error).toBeLessThan(1e-3);
});

test('absurd parameters and fold ±100 % jumps: never a NaN in the positions texture', async () => {
  const r = await t.page.evaluate(async () => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 4, cellsY: 4 });
    const g = lab.gpuFire;
    let bad = 0, maxAbs = 0;
    const sets = [{ EA: 1e30 }, { EA: 20, kFold: 1e25, kFacet: -3 }, { kFace: 1e20, kFold: -1e6 }, { EA: 1e-30, kFacet: 1e-30, kFold: 0, kFace: 0 }];
    for (let i = 0; i < 8; i++) {
      g.setParams(sets[i % sets.length]);
      g.setFoldPercent(i % 2 ? -100 : 100);
      g.step(100);
      for (const v of await g.readPositions()) {
        if (!Number.isFinite(v)) bad++;
        else maxAbs = Math.max(maxAbs, Math.abs(v));
      }
    }
    await g.settleHealth();
    return { bad, maxAbs };
  });
  expect(r.bad).toBe(0);
  expect(r.maxAbs).toBeLessThanOrEqual(1e3); // the blow-up bound (1e3 × the sheet's extent ≤ 1)
});

test('no page errors', () => {
  expect(t.errors).toEqual([]);
});
