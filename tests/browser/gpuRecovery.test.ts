// Solver recovery on the GPU solvers (issue 15), in the lab page: a pull no dt can resolve (k 1e9 toward a target
// 1e6 away, far past the blow-up bound) halves the dt scale down to 1/1024 and then halts the solver at rest instead
// of looping; once the pull is gone the scale climbs back to 1 after clean runs. Each chunk is one health interval
// (64 steps) followed by settleHealth(), so exactly one check is read per chunk: the counts are exact.
import { expect, test } from 'vitest';
import { useLabPage } from './labPage.ts';
import { DT_SCALE_FLOOR, RESTORE_AFTER } from '../../app/gpgpu/dtAdaptation.ts';

const t = useLabPage();

for (const which of ['gpu', 'gpuFire', 'gpuHeavyBall'] as const) {
  test(`${which}: the stiff far pull ends in a halt at rest after 10 recoveries; released, dt climbs back to 1`, async () => {
    const r = await t.page.evaluate(async (which) => {
      const lab = window.lab;
      lab.loadMiura({ cellsX: 2, cellsY: 2 });
      const s = lab[which];
      s.reset();
      s.setPins([{ node: 0, x: 1e6, y: 1e6, z: 1e6, stiffness: 1e9 }]);
      const scales: number[] = [];
      let chunks = 0;
      for (; chunks < 100 && s.health.halts === 0; chunks++) {
        s.step(64);
        await s.settleHealth();
        scales.push(s.health.dtScale);
      }
      const halted = { ...s.health };
      const atHalt = Array.from(await s.readPositions());
      // Halted: steps do nothing (no checks either) until reset().
      s.step(64);
      await s.settleHealth();
      const afterStep = { checks: s.health.checks, same: (await s.readPositions()).every((x, i) => x === atHalt[i]) };
      // Released (as the app does on a halt: reset), clean checks bring the scale back.
      s.setPins([]);
      s.reset();
      const checks0 = s.health.checks;
      let back = 0;
      for (; back < 100 && s.health.dtScale < 1; back++) {
        s.step(64);
        await s.settleHealth();
      }
      const rest = Array.from(lab.model!.restPositions);
      return {
        chunks, halted, scales, afterStep, checksAtHalt: halted.checks,
        restErr: Math.max(...atHalt.map((x, i) => Math.abs(x - rest[i]))),
        back, climbChecks: s.health.checks - checks0, final: { ...s.health },
      };
    }, which);
    expect(r.halted.halts).toBe(1);
    expect(r.halted.recoveries).toBe(10);
    expect(r.halted.dtScale).toBe(DT_SCALE_FLOOR);
    // The scale went 1/2, 1/4, … to the floor (never back up: no 4 clean checks in a row while pulled), and the
    // next failure there halted instead of looping.
    expect(r.scales.filter((x, i) => i === 0 || x !== r.scales[i - 1])).toEqual(Array.from({ length: 10 }, (_, i) => 2 ** -(i + 1)));
    expect(r.scales.at(-1)).toBe(DT_SCALE_FLOOR);
    expect(r.restErr).toBeLessThan(1e-6); // back at rest (float32 copy of the rest positions)
    expect(r.afterStep).toEqual({ checks: r.checksAtHalt, same: true });
    expect(r.climbChecks).toBe(10 * RESTORE_AFTER); // 10 doublings, RESTORE_AFTER clean checks each
    expect(r.final.dtScale).toBe(1);
    expect(r.final.recoveries).toBe(10);
    expect(r.final.halts).toBe(1);
  });
}

test('gpu: a stiff pull enters the dt rule as on the CPU (ω = √(k/m)); a fixed pin does not', async () => {
  const r = await t.page.evaluate(() => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 2, cellsY: 2 });
    const { gpu, cpu } = lab;
    gpu.setParams({ dtFactor: 1 });
    cpu.setParams({ dtFactor: 1 });
    const base = gpu.timeStep;
    const p = lab.model!.restPositions;
    const at = { node: 3, x: p[9], y: p[10], z: p[11] };
    gpu.setPins([{ ...at }]);
    const fixed = gpu.timeStep;
    gpu.setPins([{ ...at, stiffness: 1e7 }]);
    cpu.setPins([{ ...at, stiffness: 1e7 }]);
    const out = { base, fixed, pulled: gpu.timeStep, cpuPulled: cpu.timeStep, mass: lab.model!.nodeMass[3] };
    gpu.setPins([]);
    cpu.setPins([]);
    return { ...out, released: gpu.timeStep };
  });
  expect(r.fixed).toBe(r.base);
  expect(r.pulled).toBe(r.cpuPulled);
  expect(r.pulled).toBe(1 / (2 * Math.PI * Math.sqrt(1e7 / r.mass)));
  expect(r.pulled).toBeLessThan(r.base);
  expect(r.released).toBe(r.base);
});

test('gpu: a NaN crease angle alone (node state finite) fails the health check and is rolled back', async () => {
  const r = await t.page.evaluate(async () => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 2, cellsY: 2 });
    const gpu = lab.gpu;
    gpu.reset();
    gpu.setParams({ dtFactor: 1 });
    gpu.setFoldPercent(50);
    gpu.step(64);
    await gpu.settleHealth();
    const before = { ...gpu.health };
    // White box: clear the crease angle attachment to NaN, then run one check on that state (no step between).
    const g = gpu as unknown as {
      renderer: { getContext(): WebGL2RenderingContext; setRenderTarget(t: unknown): void };
      loaded: { crease: { read: unknown }; state: unknown; health: { check(s: unknown, c: unknown, n: number, f: () => void): void } };
    };
    const gl = g.renderer.getContext();
    g.renderer.setRenderTarget(g.loaded.crease.read);
    gl.clearBufferfv(gl.COLOR, 0, new Float32Array([NaN, NaN, 0, 0]));
    g.renderer.setRenderTarget(null);
    let bad = 0;
    g.loaded.health.check(g.loaded.state, g.loaded.crease, 64, () => bad++);
    await gpu.settleHealth();
    const angles = Array.from(await gpu.readCreaseAngles());
    return { before, after: { ...gpu.health }, bad, anglesFinite: angles.every(Number.isFinite) };
  });
  expect(r.before.recoveries).toBe(0);
  expect(r.bad).toBe(1);
  expect(r.after.recoveries).toBe(1);
  expect(r.anglesFinite).toBe(false); // the test's own callback did not restore; the flag alone is what is checked
});

test('no page errors', () => {
  expect(t.errors).toEqual([]);
});
