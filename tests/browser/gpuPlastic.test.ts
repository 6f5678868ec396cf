// Plastic creases on the GPU (crease.frag.glsl: θ_p in the crease state's .z) against the CPU reference
// (app/model/plasticity.ts), the same pin-bend-release sequences on the same compiled model in the solver lab page.
import { expect, test } from 'vitest';
import { useLabPage } from './labPage.ts';
import { DIAGONAL_CREASE } from './squareFold.ts';

const t = useLabPage();

/** float32 unit roundoff. */
const EPS32 = 2 ** -24;
const DEG = Math.PI / 180;

/** A single crease: the diagonal of a unit square, valley 90°. */
const SQUARE = DIAGONAL_CREASE;

/**
 * On both explicit solvers: hinge nodes j, k and flap l held; flap node i pinned on its rigid rotation about the
 * hinge, ramped to `bendDeg` (20 moves × 50 steps), then released for 6000 steps. Returns θ_p and θ of each.
 */
async function hingeBend(bendDeg: number) {
  return t.page.evaluate(async ({ square, bendDeg }) => {
    const lab = window.lab;
    lab.load(square);
    const m = lab.model!;
    const r = m.restPositions;
    const [i, j, k, l] = Array.from(m.creases.subarray(0, 4));
    const at = (n: number) => [r[3 * n], r[3 * n + 1], r[3 * n + 2]];
    const hold = [j, k, l].map((n) => ({ node: n, x: r[3 * n], y: r[3 * n + 1], z: r[3 * n + 2] }));
    const xj = at(j), xk = at(k), xi = at(i);
    const e = [0, 1, 2].map((d) => xk[d] - xj[d]);
    const el = Math.hypot(...e);
    const u = e.map((c) => c / el);
    const v = [0, 1, 2].map((d) => xi[d] - xj[d]);
    const uv = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    const uxv = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    // Rodrigues: the flap node turned by φ about the hinge.
    const tip = (phi: number) => {
      const c = Math.cos(phi), s = Math.sin(phi);
      const p = [0, 1, 2].map((d) => xj[d] + v[d] * c + uxv[d] * s + u[d] * uv * (1 - c));
      return { node: i, x: p[0], y: p[1], z: p[2] };
    };
    const out: Record<string, { plastic: number; angle: number }> = {};
    for (const s of [lab.gpu, lab.cpu]) {
      s.reset();
      s.setParams({});
      s.setFoldPercent(0);
      s.setPlasticity({ mode: 'hand', yieldDeg: 20 });
      for (let n = 1; n <= 20; n++) {
        s.setPins([...hold, tip((bendDeg * Math.PI) / 180 * (n / 20))]);
        s.step(50);
      }
      s.setPins(hold);
      s.step(6000);
      const plastic = s === lab.gpu ? (await lab.gpu.readPlasticAngles())![0] : lab.cpu.plasticAngles![0];
      const angle = s === lab.gpu ? (await lab.gpu.readCreaseAngles())[0] : lab.cpu.creaseAngles[0];
      out[s === lab.gpu ? 'gpu' : 'cpu'] = { plastic, angle };
      s.setPlasticity(null);
    }
    return out as { gpu: { plastic: number; angle: number }; cpu: { plastic: number; angle: number } };
  }, { square: SQUARE, bendDeg });
}

test('a hinge bent ±60° by a pin and released keeps the same plastic angle on GPU and CPU', async () => {
  const up = await hingeBend(60);
  const down = await hingeBend(-60);
  // Return map oracle: θ_p = ±(60° − yield), the yield 10° (half of 20°) in the valley direction, 20° against it.
  const kept = [up.cpu.plastic, down.cpu.plastic];
  expect(Math.sign(kept[0])).toBe(-Math.sign(kept[1]));
  const valley = kept.find((x) => x > 0)!, mountain = kept.find((x) => x < 0)!;
  expect(Math.abs(valley - 50 * DEG)).toBeLessThan(1e-9);
  expect(Math.abs(mountain + 40 * DEG)).toBeLessThan(1e-9);
  // GPU vs CPU. During the bend every node is pinned: θ comes from float32 pin targets (≤ ε|x| each, |x| ≤ 1) through
  // the atan2 of float32 cross products, a few ε in all; each yield recomputes θ_p from θ (θ_p + (θ − θ_p) − θ_y:
  // three roundings of ~1 rad), so the errors do not accumulate over the steps. 100 ε bounds it with margin.
  for (const r of [up, down]) {
    expect(Math.abs(r.gpu.plastic - r.cpu.plastic)).toBeLessThan(100 * EPS32);
    // Released, the crease settles on θ_p: the float32 equilibrium error is ~ε·EA/kFold in the node positions
    // (gpuParity.test.ts), over a flap height of ~0.35 (internal frame): 20 × that, as there.
    expect(Math.abs(r.gpu.angle - r.cpu.angle)).toBeLessThan((20 * EPS32 * 20) / 0.7 / 0.35);
    expect(Math.abs(r.cpu.angle - r.cpu.plastic)).toBeLessThan(1e-6);
  }
});

test('Miura 3×3 in hand mode: a corner pinned, lifted and released keeps the same plastic angles on GPU and CPU', async () => {
  const r = await t.page.evaluate(async () => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 3, cellsY: 3 });
    const m = lab.model!;
    const rp = m.restPositions;
    // The corner node lifted by 0.5 (internal units, the sheet spans ±0.5) in 10 moves of 30 steps, then let go.
    const lift = (n: number) => ({ node: 0, x: rp[0], y: rp[1], z: rp[2] + 0.05 * n });
    const steps = 600;
    const res: Float64Array[] = [];
    for (const s of [lab.gpu, lab.cpu]) {
      s.reset();
      s.setParams({});
      s.setFoldPercent(0);
      s.setPlasticity({ mode: 'hand', yieldDeg: 5 });
      for (let n = 1; n <= 10; n++) {
        s.setPins([lift(n)]);
        s.step(30);
      }
      s.setPins([]);
      s.step(steps / 2);
      res.push(s === lab.gpu ? (await lab.gpu.readPlasticAngles())! : Float64Array.from(lab.cpu.plasticAngles!));
      s.setPlasticity(null);
    }
    // Smallest flap height over the creases (2·area / hinge length of each flap triangle) and the sheet's extent.
    let hMin = Infinity, extent = 0;
    for (let c = 0; c < m.creaseCount; c++) {
      const [i, j, k, l] = Array.from(m.creases.subarray(4 * c, 4 * c + 4));
      const p = (n: number) => [rp[3 * n], rp[3 * n + 1], rp[3 * n + 2]];
      const e = [0, 1, 2].map((d) => p(k)[d] - p(j)[d]);
      const el = Math.hypot(...e);
      for (const f of [i, l]) {
        const a = [0, 1, 2].map((d) => p(f)[d] - p(j)[d]);
        const cr = [a[1] * e[2] - a[2] * e[1], a[2] * e[0] - a[0] * e[2], a[0] * e[1] - a[1] * e[0]];
        hMin = Math.min(hMin, Math.hypot(...cr) / el);
      }
    }
    for (const x of rp) extent = Math.max(extent, Math.abs(x));
    let diff = 0, yielded = 0;
    for (let c = 0; c < m.creaseCount; c++) {
      diff = Math.max(diff, Math.abs(res[0][c] - res[1][c]));
      yielded = Math.max(yielded, Math.abs(res[1][c] - m.creaseRestAngle[c]));
    }
    return { diff, yielded, hMin, extent, steps, creases: m.creaseCount };
  });
  // Positions differ by at most 2·N·ε·extent (gpuParity.test.ts: linear accumulation, damped dynamics); a crease's θ
  // moves with its four nodes over the flap height: ≤ 4·that / h_min. θ_p is a 1-Lipschitz function of the θ history
  // (each yield sets θ_p = θ ∓ θ_y), so the same bound holds for it.
  const tol = (4 * 2 * r.steps * EPS32 * Math.max(r.extent, 1)) / r.hMin;
  console.log(`Miura plastic: max |Δθ_p| ${r.diff.toExponential(2)} rad, bound ${tol.toExponential(2)}, max set ${r.yielded.toFixed(3)} rad`);
  expect(r.diff).toBeLessThan(tol);
  expect(r.yielded).toBeGreaterThan(20 * tol); // the lift did bend creases past the yield: the test can fail
});

test('GPU: plasticity off, and on with a yield never reached, step exactly as the elastic solver', async () => {
  const r = await t.page.evaluate(async () => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 3, cellsY: 3 });
    const runOnce = async (plastic: { mode: 'off' | 'pattern' | 'hand'; yieldDeg: number } | null) => {
      lab.gpu.reset();
      lab.gpu.setParams({});
      lab.gpu.setPins([]);
      lab.gpu.setFoldPercent(70);
      lab.gpu.setPlasticity(plastic);
      lab.gpu.step(300);
      const p = Array.from(await lab.gpu.readPositions());
      lab.gpu.setPlasticity(null);
      return p;
    };
    const elastic = await runOnce(null);
    const same = (a: number[]) => a.every((x, n) => Object.is(x, elastic[n]));
    return {
      off: same(await runOnce({ mode: 'off', yieldDeg: 5 })),
      neverYields: same(await runOnce({ mode: 'pattern', yieldDeg: 180 })),
      hand: same(await runOnce({ mode: 'hand', yieldDeg: 1 })),
      moved: elastic.some((x, n) => Math.abs(x - lab.model!.restPositions[n]) > 1e-3),
    };
  });
  expect(r.moved).toBe(true);
  expect(r.off).toBe(true);
  expect(r.neverYields).toBe(true); // θ_p = θ_rest exactly: the target is the drive + 0
  expect(r.hand).toBe(false); // the comparison can fail: hand mode drops the drive
});

test('no page errors', () => {
  expect(t.errors).toEqual([]);
});
