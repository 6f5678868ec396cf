// Pins and pulls on the GPU solver: a fixed pin sits exactly at its target; moving the target each frame drags
// the sheet, the same way the float64 CPU solver does.
import { expect, test } from 'vitest';
import { useLabPage } from './labPage.ts';

const t = useLabPage();

const EPS32 = 2 ** -24;

test('a fixed pin sits exactly at its target (float32 of it), before and after stepping', async () => {
  const r = await t.page.evaluate(async () => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 3, cellsY: 3 });
    const m = lab.model!;
    const node = 10;
    const target = { x: m.restPositions[3 * node] + 0.1, y: m.restPositions[3 * node + 1] - 0.05, z: 0.123456789 };
    const pins = [{ node, ...target }, { node: 0, x: m.restPositions[0], y: m.restPositions[1], z: m.restPositions[2] }];
    lab.gpu.reset();
    lab.gpu.setParams({});
    lab.gpu.setFoldPercent(60);
    lab.gpu.setPins(pins);
    lab.gpu.step(1);
    const after1 = await lab.gpu.readPositions();
    lab.gpu.step(500);
    const after500 = await lab.gpu.readPositions();
    const want = [Math.fround(target.x), Math.fround(target.y), Math.fround(target.z)];
    const got1 = Array.from(after1.slice(3 * node, 3 * node + 3));
    const got500 = Array.from(after500.slice(3 * node, 3 * node + 3));
    // a free node far from the pin moved (the sheet folds)
    const far = 40;
    const moved = Math.hypot(...[0, 1, 2].map((k) => after500[3 * far + k] - m.restPositions[3 * far + k]));
    lab.gpu.setPins([]);
    return { want, got1, got500, moved };
  });
  expect(r.got1).toEqual(r.want);
  expect(r.got500).toEqual(r.want);
  expect(r.moved).toBeGreaterThan(1e-3);
});

test('moving a pin each frame drags the sheet, as on the CPU; a pull (finite stiffness) too', async () => {
  const r = await t.page.evaluate(async () => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 3, cellsY: 3 });
    const m = lab.model!;
    const corner = 0;
    const pulled = m.nodeCount - 1; // the opposite corner, pulled by a spring
    const frames = 40, perFrame = 10;
    const results: Float64Array[] = [];
    for (const s of [lab.gpu, lab.cpu]) {
      s.reset();
      s.setParams({ EA: 20, kFold: 0.7, kFacet: 0.7, kFace: 0.2, damping: 0.45, dtFactor: 1 });
      s.setFoldPercent(0);
      for (let f = 1; f <= frames; f++) {
        const lift = (0.3 * f) / frames;
        s.setPins([
          { node: corner, x: m.restPositions[0], y: m.restPositions[1], z: m.restPositions[2] + lift },
          { node: pulled, x: m.restPositions[3 * pulled], y: m.restPositions[3 * pulled + 1], z: -lift, stiffness: 5 },
        ]);
        s.step(perFrame);
      }
      results.push(await s.readPositions());
      s.setPins([]);
    }
    const [g, c] = results;
    let diff = 0, extent = 0;
    for (let i = 0; i < g.length; i++) {
      diff = Math.max(diff, Math.abs(g[i] - c[i]));
      extent = Math.max(extent, Math.abs(c[i]));
    }
    const centre = (m.nodeCount - 1) / 2;
    return {
      diff, extent, steps: frames * perFrame,
      cornerZ: g[3 * corner + 2], wantCornerZ: m.restPositions[2] + 0.3,
      centreZ: g[3 * centre + 2], pulledZ: g[3 * pulled + 2],
    };
  });
  expect(r.cornerZ).toBe(Math.fround(r.wantCornerZ));
  expect(r.centreZ).toBeGreaterThan(1e-3); // the centre followed the lifted corner…
  expect(r.pulledZ).toBeLessThan(-1e-2); // …and the far corner followed its spring down
  // Same linear-accumulation bound as the parity tests: 2·N·ε·extent.
  expect(r.diff).toBeLessThan(2 * r.steps * EPS32 * Math.max(r.extent, 1));
});

test('bad pins are refused with the node named', async () => {
  const msg = await t.page.evaluate(() => {
    const lab = window.lab;
    lab.loadMiura({ cellsX: 1, cellsY: 1 });
    try {
      lab.gpu.setPins([{ node: 99, x: 0, y: 0, z: 0 }]);
      return 'accepted';
    } catch (e) {
      return (e as Error).message;
    }
  });
  expect(msg).toMatch(/node 99/);
});

test('no page errors', () => {
  expect(t.errors).toEqual([]);
});
