// window.origami.setPlasticity end to end (store → Engine.sync → the worker solver): a diagonal valley crease
// bent 60° by a pin and released keeps 60° − 10° (half the 20° yield, its assigned direction) in hand mode, and
// springs back flat with plasticity off. The angle is measured from positions() (the two triangles' normals).
import { expect, test } from 'vitest';
import { useAppPage } from './appPage.ts';
import type { TestPage } from './harness.ts';
import { DIAGONAL_CREASE } from './squareFold.ts';

let t: TestPage;
useAppPage((page) => {
  t = page;
}, { path: '/index.html?solver=cpu-worker' });

/** A single crease: the diagonal of a unit square, valley 90°. */
const DIAGONAL = DIAGONAL_CREASE;

/** Loads the square, bends vertex 1 up by 60° about the diagonal (toward +z: a valley), lets go; the fold angle after. */
async function bendAndRelease(mode: 'off' | 'hand'): Promise<{ bent: number; after: number }> {
  return t.page.evaluate(async ({ text, mode }) => {
    const o = window.origami!;
    await o.load(text);
    await o.setFoldPercent(0); // the app may start part-folded: the elastic target is then not flat
    await o.setPlasticity({ mode, yieldDeg: 20 });
    for (const v of [0, 2, 3]) await o.pin(v, [[0, 0], [1, 0], [1, 1], [0, 1]][v].concat(0) as [number, number, number]);
    // Vertex 1 at (1, 0) sits 1/√2 from the diagonal, along (1, −1)/√2: turned by φ it is at the diagonal's
    // midpoint + (1/√2)(cos φ (1, −1)/√2 + sin φ ẑ).
    for (let n = 1; n <= 20; n++) {
      const phi = (60 * Math.PI) / 180 * (n / 20);
      const c = Math.cos(phi) / 2, s = Math.sin(phi) / Math.SQRT2;
      await o.pin(1, [0.5 + c, 0.5 - c, s]);
      await o.step(100);
    }
    const angleNow = async () => {
      const p = await o.positions();
      const sub = (a: number[], b: number[]) => a.map((x, k) => x - b[k]);
      const cross = (a: number[], b: number[]) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
      const n1 = cross(sub(p[1], p[0]), sub(p[2], p[0]));
      const n2 = cross(sub(p[2], p[0]), sub(p[3], p[0]));
      const cos = (n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2]) / (Math.hypot(...n1) * Math.hypot(...n2));
      return (Math.acos(Math.min(1, Math.max(-1, cos))) * 180) / Math.PI;
    };
    const bent = await angleNow();
    await o.unpin(1);
    await o.step(10000);
    const after = await angleNow();
    await o.setPlasticity({ mode: 'off', yieldDeg: 20 });
    return { bent, after };
  }, { text: DIAGONAL, mode });
}

test('hand mode keeps θ_max − θ_yield/2 = 50° after the pin lets go (within 2°)', async () => {
  const r = await bendAndRelease('hand');
  expect(Math.abs(r.bent - 60)).toBeLessThan(1e-6); // the pins did bend it to 60°
  expect(Math.abs(r.after - 50)).toBeLessThan(2);
});

test('plasticity off: the same bend springs back flat', async () => {
  const r = await bendAndRelease('off');
  expect(Math.abs(r.bent - 60)).toBeLessThan(1e-6);
  expect(r.after).toBeLessThan(2);
});
