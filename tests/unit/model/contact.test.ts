// Self-contact (app/model/contact.ts): closest points against their optimality conditions, the barrier's force
// against finite differences of its energy, the step bound against tunnelling, and folds judged by the exact
// triangle–triangle test (app/model/selfIntersection.ts).
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { ContactTerm } from '../../../app/model/contact.ts';
import { barrier, REST_NEIGHBOUR_THICKNESSES } from '../../../app/model/contactBarrier.ts';
import { pointTriangle, segmentSegment } from '../../../app/model/contactGeometry.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { FireSolver } from '../../../app/model/fireSolver.ts';
import { intersectingPairs, orient3d } from '../../../app/model/selfIntersection.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../../../app/model/types.ts';
import { creasedSheet, halvesGap as sheetHalvesGap, valleyAngleDeg } from './creasedSheet.ts';
import { fromTriangles } from './patterns.ts';
import { rng } from './rng.ts';

const DEG = Math.PI / 180;

const randomPoints = (n: number, seed: number) => {
  const r = rng(seed);
  return Float64Array.from({ length: 3 * n }, () => 2 * r() - 1);
};
const dot = (x: Float64Array, a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const at = (x: Float64Array, i: number) => [x[3 * i], x[3 * i + 1], x[3 * i + 2]];
const sub = (a: number[], b: number[]) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const mix = (pts: number[][], w: number[]) => [0, 1, 2].map((k) => pts.reduce((s, p, i) => s + w[i] * p[k], 0));

describe('closest points', () => {
  it('point–triangle: q is in the triangle and (p − q)·(y − q) ≤ 0 at every corner y (projection onto a convex set)', () => {
    const w = new Float64Array(3);
    for (let trial = 0; trial < 2000; trial++) {
      const x = randomPoints(4, trial + 1);
      const d2 = pointTriangle(x, 0, 1, 2, 3, w);
      const corners = [at(x, 1), at(x, 2), at(x, 3)];
      expect(Math.min(...w)).toBeGreaterThanOrEqual(-1e-12);
      expect(Math.abs(w[0] + w[1] + w[2] - 1)).toBeLessThan(1e-12);
      const q = mix(corners, [...w]);
      const pq = sub(at(x, 0), q);
      expect(Math.abs(dot(x, pq, pq) - d2)).toBeLessThan(1e-12);
      // Coordinates are O(1): the condition holds to rounding, ~1e-15 per product.
      for (const y of corners) expect(dot(x, pq, sub(y, q))).toBeLessThanOrEqual(1e-12);
    }
  });

  it('segment–segment: each closest point is the projection of the other onto its segment', () => {
    const w = new Float64Array(2);
    for (let trial = 0; trial < 2000; trial++) {
      const x = randomPoints(4, 7000 + trial);
      const d2 = segmentSegment(x, 0, 1, 2, 3, w);
      const c1 = mix([at(x, 0), at(x, 1)], [1 - w[0], w[0]]);
      const c2 = mix([at(x, 2), at(x, 3)], [1 - w[1], w[1]]);
      const g = sub(c1, c2);
      expect(Math.abs(dot(x, g, g) - d2)).toBeLessThan(1e-12);
      for (const y of [at(x, 0), at(x, 1)]) expect(dot(x, g, sub(y, c1))).toBeGreaterThanOrEqual(-1e-12);
      for (const y of [at(x, 2), at(x, 3)]) expect(dot(x, g, sub(y, c2))).toBeLessThanOrEqual(1e-12);
    }
  });
});

describe('barrier', () => {
  it('is zero with zero slope at d = t, grows without bound as d → 0, and its repulsion is −db/dd', () => {
    const out = new Float64Array(1);
    const t = 0.01, kappa = 3;
    expect(barrier(t, t, kappa, out)).toBe(0);
    expect(out[0]).toBe(0);
    expect(barrier(1e-9 * t, t, kappa, out)).toBeGreaterThan(barrier(1e-3 * t, t, kappa, new Float64Array(1)));
    for (const u of [0.05, 0.3, 0.7, 0.99]) {
      const d = u * t, h = 1e-6 * t;
      barrier(d, t, kappa, out);
      const fd = -(barrier(d + h, t, kappa, new Float64Array(1)) - barrier(d - h, t, kappa, new Float64Array(1))) / (2 * h);
      // Central difference: O(h²·b''') relative error, far below 1e-6 here.
      expect(Math.abs(out[0] - fd)).toBeLessThan(1e-6 * Math.abs(fd) + 1e-12);
    }
  });
});

/** The sheet folded flat by hand: the upper half mirrored onto the lower at height `gap`, plus noise. */
function foldedFlat(model: OrigamiModel, gap: number, noise: number, seed: number): Float64Array {
  const x = Float64Array.from(model.restPositions);
  const r = rng(seed);
  // Internal frame: the sheet is centred, so the crease line y = 0.5 of the pattern is y = 0 here.
  for (let i = 0; i < model.nodeCount; i++) {
    const y = x[3 * i + 1];
    if (y > 1e-9) {
      x[3 * i + 1] = -y;
      x[3 * i + 2] = gap;
    }
    for (let k = 0; k < 3; k++) x[3 * i + k] += noise * (2 * r() - 1);
  }
  return x;
}

describe('contact energy', () => {
  it('its forces are the negative gradient of its energy (central differences)', () => {
    const model = compileModel(creasedSheet(4, 4, 180));
    const t = 0.05;
    const x = foldedFlat(model, 0.5 * t, 0.1 * t, 3);
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    const f = new Float64Array(x.length);
    const e0 = term.addForces(x, f);
    expect(term.stats.contacts).toBeGreaterThan(10);
    expect(e0).toBeGreaterThan(0);
    const energyAt = (y: Float64Array) => term.addForces(y, new Float64Array(y.length));
    let worst = 0, scale = 0;
    const h = 1e-7;
    for (let k = 0; k < x.length; k++) {
      const y = Float64Array.from(x);
      y[k] = x[k] + h;
      const ep = energyAt(y);
      y[k] = x[k] - h;
      const em = energyAt(y);
      worst = Math.max(worst, Math.abs(-(ep - em) / (2 * h) - f[k]));
      scale = Math.max(scale, Math.abs(f[k]));
    }
    // The pair list does not change within ±h (it was built at x). Central differences of a smooth energy:
    // error ~h²·|E'''| plus rounding ~ε|E|/h; 1e-6 of the largest force covers both.
    expect(worst).toBeLessThan(1e-6 * scale);
  });

  it('leaves out pairs that share a node and pairs within 1.5 t of each other at rest', () => {
    const model = compileModel(creasedSheet(4, 4, 180));
    const t = 0.05;
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    // At rest the sheet is flat: every listed pair is at least 1.5 t apart, so none is in contact and the rest state
    // carries no contact force.
    const f = new Float64Array(3 * model.nodeCount);
    expect(term.addForces(Float64Array.from(model.restPositions), f)).toBe(0);
    expect(REST_NEIGHBOUR_THICKNESSES).toBe(1.5);
    expect(term.stats.contacts).toBe(0);
    expect(term.stats.minGap).toBeGreaterThanOrEqual(1.5 * t);
    expect(f.every((v) => v === 0)).toBe(true);
  });
});

describe('no tunnelling', () => {
  it('a node flung at a triangle at any speed stays on its side', () => {
    // Two separate triangles, far apart at rest: node 3 of the second one, moved just above the first one's interior,
    // hurtles through it.
    const pattern = fromTriangles(
      [[0, 0], [1, 0], [0, 1], [2.2, 0.2], [3, 0], [3, 1]],
      [[0, 1, 2], [3, 4, 5]],
    );
    const model = compileModel(pattern, { scale: 1 });
    const t = 0.01;
    for (const speed of [1, 1e3, 1e9]) {
      const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
      const x = Float64Array.from(model.restPositions);
      // Internal frame (compile centres the pattern): a point inside the first triangle, then lifted.
      for (let k = 0; k < 3; k++) x[9 + k] = x[k] + 0.2 * (x[3 + k] - x[k]) + 0.2 * (x[6 + k] - x[k]);
      x[3 * 3 + 2] = 0.5 * t; // just above the first triangle, inside the thickness: listed
      const f = new Float64Array(x.length);
      term.addForces(x, f);
      const side = orient3d(x, 0, 1, 2, 3);
      expect(side).not.toBe(0);
      const delta = new Float64Array(x.length);
      delta[3 * 3 + 2] = -speed; // straight down through the triangle
      const alpha = term.limit(x, delta);
      x[3 * 3 + 2] += alpha[3] * delta[3 * 3 + 2];
      expect(orient3d(x, 0, 1, 2, 3)).toBe(side);
      // It may close at most 90 % of the gap.
      expect(x[3 * 3 + 2]).toBeGreaterThanOrEqual(0.1 * 0.5 * t * (1 - 1e-12));
    }
  });
});

describe('a single crease folded to 180°', () => {
  const t = 0.02;
  const model = compileModel(creasedSheet(4, 4, 180));
  const halvesGap = (x: Float64Array) => sheetHalvesGap(model, x, t);
  const creaseAngleDeg = (x: Float64Array) => valleyAngleDeg(model, x);
  for (const [name, make] of [['cpu', () => new CpuSolver()], ['cpu-fire', () => new FireSolver()]] as const) {
    it(`${name}: with contact the halves stay ≥ 0.9 t apart with no triangles intersecting; without, they close`, () => {
      const foldedState = (contact: boolean) => {
        const s = make();
        s.load(model);
        s.setParams({ ...DEFAULT_PARAMS });
        if (contact) s.setContact({ thickness: t });
        s.setFoldPercent(100);
        s.step(30_000);
        return Float64Array.from(s.positions);
      };
      const x = foldedState(true);
      expect(intersectingPairs(x, model.faces)).toEqual([]);
      expect(halvesGap(x)).toBeGreaterThanOrEqual(0.9 * t);
      // It did fold: rigid flaps whose nearest free nodes sit 0.25 from the hinge, t apart, are 2·asin(t / 0.5) ≈ 4.6°
      // short of flat; the contact stops the fold there, not before.
      expect(creaseAngleDeg(x)).toBeGreaterThan(170);
      const free = foldedState(false);
      expect(halvesGap(free)).toBeLessThan(0.1 * t);
    });
  }
});

describe('exact triangle–triangle judge', () => {
  it('orient3d is exact where the float64 determinant rounds to the wrong sign or to zero', () => {
    // d on the plane through a, b, c up to one ulp: the float64 determinant is pure rounding noise here.
    const base = [0.1, 0.2, 0.3, 1.1, 0.7, 0.3, 0.4, 1.9, 0.3];
    for (const dz of [0, 2 ** -54, -(2 ** -54)]) {
      const x = Float64Array.from([...base, 0.5, 0.6, 0.3 + dz]);
      // Exact sign: the plane is z = 0.3 and abc is counter-clockwise seen from +z, so the sign is that of −dz
      // (det[a − d, b − d, c − d] is positive when d is below the CCW triangle).
      expect(orient3d(x, 0, 1, 2, 3)).toBe(-Math.sign(dz) || 0);
    }
  });

  it('triangles sharing a vertex: the edge opposite it crossing the other counts; sharing an edge never does', () => {
    const x = Float64Array.from([
      0, 0, 0, 1, 0, 0, 0, 1, 0, // 0 1 2: in z = 0
      0.3, 0.3, -1, 0.3, 0.3, 1, // 3 4: with 0, a triangle whose edge 3-4 pierces 0-1-2
      1, 1, 1, 1, 1, 2, // 5 6: with 0, a triangle well clear of 0-1-2
      0.5, 0.5, 0, // 7: with 1, 2 the flat neighbour across edge 1-2, folded onto 0-1-2 below
    ]);
    x[3 * 7] = 0.2; x[3 * 7 + 1] = 0.2; // folded through 180° onto the first triangle: coplanar, sharing an edge
    const faces = Uint32Array.from([0, 1, 2, 0, 3, 4, 0, 5, 6, 1, 2, 7]);
    // 1-2-3 pierces 0-1-2 through its edge 3-4, and also 1-2-7: (0.3, 0.3) lies inside (1, 0), (0, 1), (0.2, 0.2).
    expect(intersectingPairs(x, faces)).toEqual([[0, 1], [1, 3]]);
  });

  it('finds a crossing pair and a coplanar overlapping pair, and ignores separated ones', () => {
    const tri = (pts: number[][]) => pts.flat();
    const x = Float64Array.from([
      ...tri([[0, 0, 0], [1, 0, 0], [0, 1, 0]]), // 0: in z = 0
      ...tri([[0.2, 0.2, -1], [0.3, 0.2, 1], [0.2, 0.3, 1]]), // 1: pierces 0
      ...tri([[0, 0, 2], [1, 0, 2], [0, 1, 2]]), // 2: above everything
      ...tri([[0.3, 0.3, 0], [1.3, 0.3, 0], [0.3, 1.3, 0]]), // 3: coplanar with 0, overlapping it
      ...tri([[0.5, 0.5, 0], [1.5, 0.5, 0], [0.5, 1.5, 0]].map(([u, v, w]) => [u + 3, v, w])), // 4: far off in the plane
      ...tri([[0.5, 0.5, 0], [1.5, 0.5, 0], [0.5, 1.5, 0]].map(([u, v, w]) => [u - 0.5, v + 0.5, w])), // 5: touches 0 along its hypotenuse's end
    ]);
    const faces = Uint32Array.from({ length: 18 }, (_, i) => i);
    // 3 and 5 overlap too: corner (0.3, 1.3) of 3 lies inside 5 (x ≥ 0, y ≥ 1, x + y ≤ 2); 0 and 5 share one point.
    expect(intersectingPairs(x, faces)).toEqual([[0, 1], [0, 3], [3, 5]]);
  });
});

describe('contact off', () => {
  it('gives the same trajectory, bit for bit, as a solver that never had it', () => {
    const model = compileModel(creasedSheet(4, 4, 120));
    for (const make of [() => new CpuSolver(), () => new FireSolver()]) {
      const plain = make(), toggled = make();
      for (const s of [plain, toggled]) {
        s.load(model);
        s.setFoldPercent(80);
      }
      toggled.setContact({ thickness: 0.02 });
      toggled.setContact(null);
      plain.step(500);
      toggled.step(500);
      expect(Array.from(toggled.positions)).toEqual(Array.from(plain.positions));
    }
  });
});

describe('a pinned node pressed into the paper', () => {
  // The 4 × 4 sheet: its lower half (y ≤ 0) held by pins, the upper half stood up at 50 % (90°); a hand then presses
  // the upper half's middle edge node down through the lower half, 0.3 from the crease, and lifts it off again.
  const t = 0.02;
  const model = compileModel(creasedSheet(4, 4, 180));
  const rest = model.restPositions;
  const pinAt = (node: number, p: number[]) => ({ node, x: p[0], y: p[1], z: p[2] });
  const lower = Array.from({ length: model.nodeCount }, (_, v) => v)
    .filter((v) => rest[3 * v + 1] <= 1e-9)
    .map((v) => pinAt(v, [rest[3 * v], rest[3 * v + 1], rest[3 * v + 2]]));
  // The node in the middle of the far edge (internal frame: the sheet is centred, its far edge at y = 0.5).
  const node = Array.from({ length: model.nodeCount }, (_, v) => v).find((v) => Math.abs(rest[3 * v]) < 1e-9 && Math.abs(rest[3 * v + 1] - 0.5) < 1e-9)!;
  const lowerFaces = Array.from({ length: model.faceCount }, (_, f) => f).filter((f) => [0, 1, 2].every((k) => rest[3 * model.faces[3 * f + k] + 1] <= 1e-9));
  const below = [0, -0.3, -0.1], above = [0, -0.3, 0.2];
  const run = (contact: boolean) => {
    const s = new CpuSolver();
    s.load(model);
    if (contact) s.setContact({ thickness: t });
    s.setPins(lower);
    s.setFoldPercent(50);
    s.step(5000);
    s.setPins([...lower, pinAt(node, below)]);
    s.step(3000);
    const pressed = Float64Array.from(s.positions);
    s.setPins([...lower, pinAt(node, above)]);
    s.step(3000);
    return { pressed, lifted: Float64Array.from(s.positions) };
  };
  /** Distance from the pressed node to the lower half as it is (held by pulls, it gives a little under the press). */
  const gapToLower = (x: Float64Array) => {
    const w = new Float64Array(3);
    return Math.min(...lowerFaces.map((f) => Math.sqrt(pointTriangle(x, node, model.faces[3 * f], model.faces[3 * f + 1], model.faces[3 * f + 2], w))));
  };

  it('with contact stops at the surface and lifts off again', () => {
    const r = run(true);
    expect(intersectingPairs(r.pressed, model.faces)).toEqual([]);
    // Still on the upper side of the lower half, within the thickness of it (the barrier holds it there).
    expect(gapToLower(r.pressed)).toBeGreaterThan(0);
    expect(gapToLower(r.pressed)).toBeLessThan(t);
    expect(Math.hypot(...[0, 1, 2].map((k) => r.pressed[3 * node + k] - below[k]))).toBeGreaterThan(0.05);
    // Lifted, it follows the hand up again: most of the 0.3 rise.
    expect(r.lifted[3 * node + 2] - r.pressed[3 * node + 2]).toBeGreaterThan(0.2);
  });

  it('without contact goes straight through', () => {
    const r = run(false);
    for (let k = 0; k < 3; k++) expect(Math.abs(r.pressed[3 * node + k] - below[k])).toBeLessThan(1e-12);
    expect(intersectingPairs(r.pressed, model.faces).length).toBeGreaterThan(0);
  });
});
