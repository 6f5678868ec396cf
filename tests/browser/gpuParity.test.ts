// GPU (float32, WebGL2 under SwiftShader) against the CPU reference (float64, app/model/cpuSolver.ts) on the same
// compiled model, both run inside the solver lab page (bench.html) of the production build.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test } from 'vitest';
import { useLabPage } from './labPage.ts';
import { ORIGAMI_SIMULATOR_DIR } from '../fixtures/reference.ts';
import { DIAGONAL_CREASE } from './squareFold.ts';

const t = useLabPage();

/** float32 unit roundoff: |fl(x) − x| ≤ ε|x|. */
const EPS32 = 2 ** -24;

interface Case {
  name: string;
  load: string; // page-side expression that loads the pattern
  steps: number;
  foldPercent: number;
  params?: Record<string, number>;
}

/** Runs the same case on both solvers in the page; returns the max node distance and the CPU's motion. */
async function compare(c: Case) {
  return t.page.evaluate(async ({ c }) => {
    const lab = window.lab;
    const info = (0, eval)(`(lab) => ${c.load}`)(lab) as { nodeCount: number };
    const run = { steps: c.steps, foldPercent: c.foldPercent, params: c.params };
    const g = await lab.run({ solver: 'gpu', ...run });
    const p = await lab.run({ solver: 'cpu', ...run });
    const rest = lab.model!.restPositions;
    let diff = 0, moved = 0, extent = 0;
    for (let v = 0; v < info.nodeCount; v++) {
      let d2 = 0, m2 = 0;
      for (let k = 0; k < 3; k++) {
        d2 += (g.positions[3 * v + k] - p.positions[3 * v + k]) ** 2;
        m2 += (p.positions[3 * v + k] - rest[3 * v + k]) ** 2;
        extent = Math.max(extent, Math.abs(p.positions[3 * v + k]));
      }
      diff = Math.max(diff, Math.sqrt(d2));
      moved = Math.max(moved, Math.sqrt(m2));
    }
    let vmax = 0;
    for (const x of lab.cpu.velocities) vmax = Math.max(vmax, Math.abs(x));
    return { diff, moved, extent, vmax, nodeCount: info.nodeCount, health: g.health, allFinite: g.positions.every(Number.isFinite) };
  }, { c });
}

/** A single crease: the diagonal of a unit square, valley 90°. */
const SQUARE = DIAGONAL_CREASE;

const transient: Case[] = [
  { name: 'single crease, valley 90°', load: `lab.load(${JSON.stringify(SQUARE)})`, steps: 300, foldPercent: 100 },
  { name: 'Miura 3×3, fold 50 %', load: 'lab.loadMiura({ cellsX: 3, cellsY: 3 })', steps: 300, foldPercent: 50 },
  { name: 'Miura 4×2, fold −70 %, no face springs', load: 'lab.loadMiura({ cellsX: 4, cellsY: 2 })', steps: 300, foldPercent: -70, params: { kFace: 0 } },
  { name: 'Miura 2×2, γ 45°, stiff facets, low damping', load: 'lab.loadMiura({ cellsX: 2, cellsY: 2, gamma: Math.PI / 4 })', steps: 300, foldPercent: 80, params: { kFacet: 5, damping: 0.1 } },
];

// Real patterns by other people (tests/fixtures/reference), through the import pipeline.
const reference = ORIGAMI_SIMULATOR_DIR;
for (const file of ['Bases/birdBase.svg', 'Bases/waterbombBase.svg', 'SimpleFolds/simpleVertex.svg']) {
  const text = readFileSync(resolve(reference, file), 'utf8');
  transient.push({
    name: file,
    load: `lab.importText(${JSON.stringify(text)}, ${JSON.stringify(file)})`,
    steps: 300,
    foldPercent: 60,
  });
}

for (const c of transient) {
  test(`GPU matches CPU after ${c.steps} steps: ${c.name}`, async () => {
    const r = await compare(c);
    // Tolerance: each step rounds x and v once in float32 (≤ ε·|x| each) and the damped dynamics does not
    // amplify the error, so the worst case is linear accumulation: 2·N·ε·extent (no cancellation assumed).
    const tol = 2 * c.steps * EPS32 * Math.max(r.extent, 1);
    expect(r.allFinite).toBe(true);
    expect(r.moved).toBeGreaterThan(1e3 * tol); // the test must be able to fail: the sheet really moved
    expect(r.diff).toBeLessThan(tol);
    expect(r.health?.recoveries).toBe(0);
  });
}

test('GPU matches CPU near equilibrium: Miura 2×2 on its rigid-folding path (stress-free target)', async () => {
  // theta gives file angles on Schenk & Guest's rigid path: the target state is stress-free.
  const c: Case = {
    name: 'rigid path',
    load: 'lab.loadMiura({ cellsX: 2, cellsY: 2, theta: Math.PI / 6 })',
    steps: 6000,
    foldPercent: 100,
    params: { damping: 0.1 },
  };
  const res = await compare(c);
  expect(res.vmax).toBeLessThan(1e-4); // near converged (CPU velocities)
  // At equilibrium the float32 force has a rounding error of ~ε·EA per beam (l − l0 carries ε·l), balanced
  // in the softest (folding) mode of stiffness ~kFold: δx ≈ ε·EA / kFold; 20× that covers the node sum.
  const tol = 20 * EPS32 * 20 / 0.7;
  expect(res.moved).toBeGreaterThan(1e3 * tol);
  expect(res.diff).toBeLessThan(tol);
});

test('layouts past 65,536 nodes: GPU matches CPU on a 130×130-cell Miura (68,121 nodes)', async () => {
  const r = await compare({ name: 'big', load: 'lab.loadMiura({ cellsX: 130, cellsY: 130 })', steps: 4, foldPercent: 100 });
  expect(r.nodeCount).toBe(261 * 261);
  expect(r.moved).toBeGreaterThan(0);
  // 4 steps from flat: a few float32 roundings of coordinates of size ≤ 0.5 (internal frame).
  expect(r.diff).toBeLessThan(2 * 4 * EPS32 * Math.max(r.extent, 1));
  expect(r.diff).toBeLessThan(r.moved * 1e-2);
});

test('strain texture: null while off; per-node mean |l − l0|/l0 when on', async () => {
  const r = await t.page.evaluate(async () => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 3, cellsY: 3 });
    lab.gpu.setStrainEnabled(false);
    const offNull = lab.gpu.strainTexture === null;
    const g = await lab.run({ solver: 'gpu', steps: 200, foldPercent: 100, strain: true });
    const m = lab.model!;
    // Oracle: the same definition evaluated in float64 on the GPU's own positions.
    let err = 0, max = 0;
    for (let v = 0; v < m.nodeCount; v++) {
      let s = 0;
      const a = m.nodeBeamStart[v], b = m.nodeBeamStart[v + 1];
      for (let e = a; e < b; e++) {
        const beam = m.nodeBeams[e] >> 1;
        const p = m.beams[2 * beam], q = m.beams[2 * beam + 1];
        const l = Math.hypot(...[0, 1, 2].map((k) => g.positions[3 * p + k] - g.positions[3 * q + k]));
        s += Math.abs(l - m.beamRestLength[beam]) / m.beamRestLength[beam];
      }
      const want = b > a ? s / (b - a) : 0;
      err = Math.max(err, Math.abs(want - g.strain![v]));
      max = Math.max(max, want);
    }
    const onTexture = lab.gpu.strainTexture !== null;
    lab.gpu.setStrainEnabled(false);
    return { offNull, onTexture, err, max, offAgain: lab.gpu.strainTexture === null };
  });
  expect(r.offNull).toBe(true);
  expect(r.onTexture).toBe(true);
  expect(r.offAgain).toBe(true);
  expect(r.max).toBeGreaterThan(1e-4); // folding strains the sheet
  // l is computed in float32 from coordinates ≤ 1: |δl| ≲ 4ε, |δ strain| ≲ 4ε / l0 (l0 ≥ 0.1 here).
  expect(r.err).toBeLessThan(4 * EPS32 / 0.1);
});

test('readMaxStrain: the max beam strain |l − l0|/l0 from a reduction, one texel read, strain shown or not', async () => {
  const r = await t.page.evaluate(async () => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 3, cellsY: 3 });
    const g = await lab.run({ solver: 'gpu', steps: 200, foldPercent: 100, strain: false });
    const m = lab.model!;
    // Oracle: the max over beams in float64 on the GPU's own positions.
    let want = 0;
    for (let b = 0; b < m.beamCount; b++) {
      const p = m.beams[2 * b], q = m.beams[2 * b + 1];
      const l = Math.hypot(...[0, 1, 2].map((k) => g.positions[3 * p + k] - g.positions[3 * q + k]));
      want = Math.max(want, Math.abs(l - m.beamRestLength[b]) / m.beamRestLength[b]);
    }
    const before = lab.gpu.readback.snapshot();
    const off = await lab.gpu.readMaxStrain();
    const after = lab.gpu.readback.snapshot();
    lab.gpu.setStrainEnabled(true);
    const on = await lab.gpu.readMaxStrain();
    lab.gpu.setStrainEnabled(false);
    return { want, off, on, texels: after.texels - before.texels, figures: after.byPurpose.figures - before.byPurpose.figures };
  });
  expect(r.want).toBeGreaterThan(1e-4);
  expect(Math.abs(r.off - r.want)).toBeLessThan(4 * EPS32 / 0.1);
  expect(r.on).toBe(r.off);
  expect({ texels: r.texels, figures: r.figures }).toEqual({ texels: 1, figures: 1 });
});

test('no page errors', () => {
  expect(t.errors).toEqual([]);
});
