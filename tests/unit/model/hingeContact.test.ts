// The hinge barrier of the contact term (app/model/hingeContact.ts): its forces against finite differences of its
// energy, and a flap driven past 180° about its own hinge stopping short of passing through its neighbour.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { ContactTerm } from '../../../app/model/contact.ts';
import { foldAngle } from '../../../app/model/creaseForces.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { FireSolver } from '../../../app/model/fireSolver.ts';
import { HingeBarrier } from '../../../app/model/hingeContact.ts';
import { DEFAULT_PARAMS, type Pin } from '../../../app/model/types.ts';
import { APP_DEFAULT_PARAMS } from '../../../app/store.ts';
import { singleCrease } from './patterns.ts';
import { rng } from './rng.ts';

// Hinge 0–1 (x from 0 to 1), flap node 2 at H = t above it, the other face's node 3 at 1 below. The flap is lower
// than 1.5 t: node 2 is a rest neighbour of the other face, left out of the pair lists, and folded flat it lands
// inside that face, so no other pair meets (3 outside the flap, no edges crossing): only the hinge barrier holds it.
const H = 0.02;
const model = compileModel(singleCrease('V', 180, H), { scale: 1 });
const t = 0.02;
const rest = model.restPositions;
const at = (x: Float64Array, i: number) => [x[3 * i], x[3 * i + 1], x[3 * i + 2]];

/** Rest positions with node 2 turned by φ about the hinge (φ > 0: toward +z, a valley). */
function turned(phi: number): Float64Array {
  const x = Float64Array.from(rest);
  const y0 = rest[3 * 0 + 1], z0 = rest[3 * 0 + 2];
  const r = rest[3 * 2 + 1] - y0; // H: node 2's height over the hinge
  x[3 * 2 + 1] = y0 + r * Math.cos(phi);
  x[3 * 2 + 2] = z0 + r * Math.sin(phi);
  return x;
}

/** Signed distance of node 2 from the plane of the other face (1, 0, 3), normal +z at rest. */
function side(x: Float64Array): number {
  const [a, b, c, p] = [at(x, 1), at(x, 0), at(x, 3), at(x, 2)];
  const u = [0, 1, 2].map((k) => b[k] - a[k]), v = [0, 1, 2].map((k) => c[k] - a[k]);
  const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
  const len = Math.hypot(n[0], n[1], n[2]);
  return (n[0] * (p[0] - a[0]) + n[1] * (p[1] - a[1]) + n[2] * (p[2] - a[2])) / len;
}

describe('hinge barrier', () => {
  it('is off at rest and its forces are the negative gradient of its energy near ±180° (central differences)', () => {
    const h = new HingeBarrier(model, t, 50);
    expect(h.addForces(Float64Array.from(rest), new Float64Array(rest.length))).toBe(0);
    // The far-edge height is the smaller flap height H floored at 1.5 t: g = 1.5 t (π − |ρ|) = 0.5 t at π − |ρ| = 1/3.
    for (const sign of [1, -1]) {
      const x = turned(sign * (Math.PI - 1 / 3));
      const r = rng(sign > 0 ? 7 : 8);
      for (let k = 0; k < x.length; k++) x[k] += 1e-4 * t * (2 * r() - 1);
      const f = new Float64Array(x.length);
      expect(h.addForces(x, f)).toBeGreaterThan(0);
      expect(h.active).toBe(1);
      const energyAt = (y: Float64Array) => h.addForces(y, new Float64Array(y.length));
      let worst = 0, scale = 0;
      const d = 1e-7;
      for (let k = 0; k < x.length; k++) {
        const y = Float64Array.from(x);
        y[k] = x[k] + d;
        const ep = energyAt(y);
        y[k] = x[k] - d;
        worst = Math.max(worst, Math.abs(-(ep - energyAt(y)) / (2 * d) - f[k]));
        scale = Math.max(scale, Math.abs(f[k]));
      }
      expect(worst).toBeLessThan(1e-6 * scale);
      // It opens the fold: the flap node is pushed back toward the side it came from.
      expect(Math.sign(f[3 * 2 + 2])).toBe(sign);
    }
  });

  it('the contact term includes it: a turned flap inside the thickness is a contact, the rest state is not', () => {
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    term.addForces(Float64Array.from(rest), new Float64Array(rest.length));
    expect(term.stats.contacts).toBe(0);
    term.invalidate();
    term.addForces(turned(Math.PI - 1 / 3), new Float64Array(rest.length));
    expect(term.hinges.active).toBe(1);
    expect(term.stats.contacts).toBeGreaterThanOrEqual(1);
  });
});

describe('a flap driven past 180° about its own hinge', () => {
  // The other face held (pins), the flap's node pulled toward where a 200° turn would put it, H·sin 20° below that
  // face's plane; the crease itself asks for 180°.
  const target = at(turned((200 * Math.PI) / 180), 2);
  const held: Pin[] = [0, 1, 3].map((v) => ({ node: v, x: rest[3 * v], y: rest[3 * v + 1], z: rest[3 * v + 2] }));
  const pull: Pin = { node: 2, x: target[0], y: target[1], z: target[2], stiffness: DEFAULT_PARAMS.EA };
  for (const [name, make] of [['cpu', () => new CpuSolver()], ['cpu-fire', () => new FireSolver()]] as const) {
    const run = (contact: boolean) => {
      const s = make();
      s.load(model);
      s.setParams({ ...DEFAULT_PARAMS });
      if (contact) s.setContact({ thickness: t });
      s.setPins(held);
      s.setFoldPercent(50);
      s.step(3000);
      const start = side(s.positions);
      s.setFoldPercent(100);
      s.setPins([...held, pull]);
      let worst = Infinity;
      for (let k = 0; k < 20; k++) {
        s.step(1000);
        worst = Math.min(worst, side(s.positions));
      }
      return { start, worst, end: side(s.positions) };
    };
    it(`${name}: with contact it stops short, on its side, within the thickness; without, it passes through`, () => {
      const on = run(true);
      expect(on.start).toBeGreaterThan(0.9 * H); // folded to 90°: about H above the other face
      expect(on.worst).toBeGreaterThan(0); // never on the far side
      // Pulled past flat and held by the barrier, it got there: inside g < t, H·sin(π − |ρ|) < H·sin(2/3) = 0.62 H.
      expect(on.end).toBeLessThan(0.62 * H);
      const off = run(false);
      // Through flat to the far side (the crease's own 180° spring holds it near there, against the pull).
      expect(off.end).toBeLessThan(0);
    });
  }
});

describe('the hinge step bound skips only creases it may skip', () => {
  it('a step far longer than the last one is still bounded at every crease (exact gradients judge)', () => {
    const bird = compileModel(importPattern(readFileSync(new URL('../../../patterns/library/bird-base.fold', import.meta.url), 'utf8'), { format: 'fold' }).fold);
    const s = new CpuSolver();
    s.load(bird);
    s.setParams({ ...APP_DEFAULT_PARAMS });
    s.setFoldPercent(95);
    s.step(2000);
    const x = Float64Array.from(s.positions);
    const h = new HingeBarrier(bird, 0.005, 1);
    const r = rng(21);
    const step = (size: number) => Float64Array.from(x, () => size * (2 * r() - 1));
    const grad = new Float64Array(12);
    /** The largest share of its remaining angle any crease's first-order change takes under α·δ. */
    const worst = (delta: Float64Array, alpha: Float64Array) => {
      let most = 0;
      for (let c = 0; c < bird.creaseCount; c++) {
        const v = [0, 1, 2, 3].map((q) => bird.creases[4 * c + q]);
        const rho = foldAngle(x, v[0], v[1], v[2], v[3], grad);
        let reach = 0;
        v.forEach((n, q) => (reach += Math.hypot(grad[3 * q], grad[3 * q + 1], grad[3 * q + 2]) * alpha[n] * Math.hypot(delta[3 * n], delta[3 * n + 1], delta[3 * n + 2])));
        most = Math.max(most, reach / (Math.PI - Math.abs(rho)));
      }
      return most;
    };
    // A tiny step first: the next evaluation's watch list covers only steps up to twice its length.
    h.addForces(x, new Float64Array(x.length));
    h.limit(x, step(1e-9), new Float64Array(bird.nodeCount).fill(1));
    h.addForces(x, new Float64Array(x.length));
    for (const size of [1e-2, 1e-9, 3e-2]) {
      const delta = step(size), alpha = new Float64Array(bird.nodeCount).fill(1);
      const unbounded = worst(delta, alpha);
      h.limit(x, delta, alpha);
      // 0.9 of the remaining angle, plus rounding; the large steps would take more than that unbounded.
      expect(worst(delta, alpha)).toBeLessThanOrEqual(0.9 * (1 + 1e-12));
      if (size > 1e-3) expect(unbounded).toBeGreaterThan(1);
      h.addForces(x, new Float64Array(x.length));
    }
  });
});


describe('creases skipped between full passes', () => {
  /** Energy, forces, active count and step caps of `h` at x, next step delta: what the skip must never change. */
  function evaluate(h: HingeBarrier, m: typeof model, x: Float64Array, delta: Float64Array) {
    const f = new Float64Array(x.length), alpha = new Float64Array(m.nodeCount).fill(1);
    const energy = h.addForces(x, f);
    const active = h.active, evaluated = h.evaluated;
    h.limit(x, delta, alpha);
    return { energy, f, active, alpha, evaluated };
  }

  it('a flap driven fast toward 180° is never skipped while its barrier is non-zero (fresh pass: exact equality)', () => {
    // Flap height 0.5 = 25 t: far from ±180° it may be skipped; the barrier starts at π − |ρ| = t/h = 0.04.
    const tall = compileModel(singleCrease('V', 180, 0.5), { scale: 1 });
    const r0 = tall.restPositions, y0 = r0[1], z0 = r0[2], rad = r0[3 * 2 + 1] - y0;
    const r = rng(31);
    const at = (phi: number) => {
      const x = Float64Array.from(r0);
      x[3 * 2 + 1] = y0 + rad * Math.cos(phi);
      x[3 * 2 + 2] = z0 + rad * Math.sin(phi);
      for (let k = 0; k < x.length; k++) x[k] += 1e-3 * t * (2 * r() - 1);
      return x;
    };
    // 0.3 t of flap-tip motion a step (far from 180° several fit in its budget), from flat to 0.01 rad short of 180°.
    const dphi = (0.3 * t) / rad, end = Math.PI - 0.01;
    const skipping = new HingeBarrier(tall, t, 50);
    let skipped = 0, activeSteps = 0, x = at(0);
    for (let phi = 0; phi < end; phi += dphi) {
      const next = at(Math.min(phi + dphi, end));
      const delta = Float64Array.from(next, (v, k) => v - x[k]);
      const got = evaluate(skipping, tall, x, delta);
      const want = evaluate(new HingeBarrier(tall, t, 50), tall, x, delta);
      expect(got.energy).toBe(want.energy);
      expect(got.f).toEqual(want.f);
      expect(got.active).toBe(want.active);
      expect(got.alpha).toEqual(want.alpha);
      if (want.active > 0) expect(got.evaluated).toBe(1);
      if (got.evaluated === 0) skipped++;
      if (want.active > 0) activeSteps++;
      x = next;
    }
    // The test means something only if both happened: skipped steps, and steps inside the barrier.
    expect(skipped).toBeGreaterThan(50);
    expect(activeSteps).toBeGreaterThan(0);
  });

  it('a random walk on the bird base gives the unskipped results at every step, step caps included', () => {
    const bird = compileModel(importPattern(readFileSync(new URL('../../../patterns/library/bird-base.fold', import.meta.url), 'utf8'), { format: 'fold' }).fold);
    const s = new CpuSolver();
    s.load(bird);
    s.setParams({ ...APP_DEFAULT_PARAMS });
    s.setFoldPercent(60);
    s.step(1500);
    let x = Float64Array.from(s.positions);
    const tb = 0.005, r = rng(32);
    const skipping = new HingeBarrier(bird, tb, 1);
    let skipped = 0;
    for (let n = 0; n < 200; n++) {
      // Mostly short steps (a fifth of t), now and then a long one that must measure the skipped creases.
      const size = n % 17 === 16 ? 0.05 : 0.2 * tb;
      const delta = Float64Array.from(x, () => size * (2 * r() - 1));
      const got = evaluate(skipping, bird, x, delta);
      const want = evaluate(new HingeBarrier(bird, tb, 1), bird, x, delta);
      expect(got.energy).toBe(want.energy);
      expect(got.f).toEqual(want.f);
      expect(got.alpha).toEqual(want.alpha);
      skipped += bird.creaseCount - got.evaluated;
      x = Float64Array.from(x, (v, k) => v + got.alpha[Math.floor(k / 3)] * delta[k]);
    }
    expect(skipped).toBeGreaterThan(0);
  });
});
