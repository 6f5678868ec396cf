// The GPU contact list's distance order and adaptive leash (app/gpgpu/contactLeash.ts), against brute force.
import { describe, expect, test } from 'vitest';
import { AdaptiveLeash, DISTANCE_BINS, DistanceOrder, growthRate } from '../../../app/gpgpu/contactLeash.ts';

/** Seeded uniform numbers in [0, 1). */
function rng(seed: number): () => number {
  return () => (seed = (seed * 16807) % 2147483647) / 2147483647;
}

describe('DistanceOrder', () => {
  const t = 0.01, reach = 0.0095, n = 5000;
  const r = rng(11);
  // Distances over [0, t + reach), a third of them below t, some exactly on bin edges.
  const dist = new Float64Array(n);
  for (let k = 0; k < n; k++) dist[k] = k % 3 === 0 ? t * r() : k % 7 === 0 ? t + (reach * (k % DISTANCE_BINS)) / DISTANCE_BINS : t + reach * r();
  const slot = new Int32Array(n);
  const order = new DistanceOrder();
  order.order(dist, n, t, reach, slot);

  test('gives every pair its own place', () => {
    expect(new Set(slot).size).toBe(n);
    expect(Math.min(...slot)).toBe(0);
    expect(Math.max(...slot)).toBe(n - 1);
  });

  test('every pair nearer than a bound lies in the prefix drawn for it, and the prefix is not much longer', () => {
    for (let j = 0; j <= 200; j++) {
      const within = t + ((reach * 1.2) * j) / 200 - 0.1 * reach;
      const drawn = order.drawnFor(within);
      let need = 0, inBin = 0, lost = 0;
      for (let k = 0; k < n; k++) {
        if (dist[k] < within) {
          need++;
          // The oracle: brute force over the pairs; a place past the prefix would lose the pair's force.
          if (slot[k] >= drawn) lost++;
        }
        if (dist[k] < within + reach / DISTANCE_BINS) inBin++;
      }
      expect(lost).toBe(0);
      expect(drawn).toBeGreaterThanOrEqual(need);
      // Over-drawn by at most the bin holding the bound (bins are reach / DISTANCE_BINS wide; below t, one bin).
      if (within >= t) expect(drawn).toBeLessThanOrEqual(inBin);
    }
  });

  test('an empty list draws nothing', () => {
    const o = new DistanceOrder();
    o.order(new Float64Array(0), 0, t, reach, new Int32Array(0));
    expect(o.drawnFor(t + reach)).toBe(0);
  });
});

describe('AdaptiveLeash and growthRate', () => {
  test('the radius starts at the minimum, grows by the rate, never past the maximum, never shrinks', () => {
    const l = new AdaptiveLeash(0.05, 0.45);
    expect(l.radius).toBe(0.05);
    l.grow(0.1);
    expect(l.radius).toBeCloseTo(0.15, 15);
    for (let k = 0; k < 10; k++) l.grow(0.1);
    expect(l.radius).toBe(0.45);
    l.start(1);
    expect(l.radius).toBe(0.45);
    l.start(0);
    expect(l.radius).toBe(0.05);
  });

  test('a free sheet gets GROWTH times its speed; one held at its leash at least the radius per check interval', () => {
    // Moved 0.1 in 50 steps with the leash at 0.4: not held, twice the mean speed.
    expect(growthRate(0.1, 50, 0.4, 16)).toBeCloseTo(0.004, 15);
    // Held (0.39 of 0.4): at least 0.4 / 16 a step, so the leash outgrows a sheet held by it within a check or two.
    expect(growthRate(0.39, 500, 0.4, 16)).toBeCloseTo(0.025, 15);
    // Still: no growth.
    expect(growthRate(0, 100, 0.05, 16)).toBe(0);
  });

  test('a sheet moving at a steady speed is never held once the rate is measured', () => {
    // Speed v per step; the leash at the minimum when the list starts and growing at the measured rate: the node's
    // distance from the build (v·s) stays below the radius at every step.
    const v = 0.003, l = new AdaptiveLeash(0.05, 0.45);
    const rate = growthRate(v * 16, 16, 0.05 + 0, 16);
    for (let s = 1; s <= 200 && l.radius < 0.45; s++) {
      l.grow(rate);
      expect(v * s).toBeLessThan(l.radius);
    }
  });
});
