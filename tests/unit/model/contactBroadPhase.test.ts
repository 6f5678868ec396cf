// The contact broad phase (app/model/contact.ts) against a brute-force oracle: every node–triangle and edge–edge pair
// within reach (t + skin) that shares no node and was not a rest neighbour is listed, and nothing else, on a randomly
// crumpled sheet folded onto itself and on bases folded through themselves.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { ContactTerm } from '../../../app/model/contact.ts';
import { REST_NEIGHBOUR_THICKNESSES } from '../../../app/model/contactBarrier.ts';
import { pointTriangle, segmentSegment } from '../../../app/model/contactGeometry.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../../../app/model/types.ts';
import { APP_DEFAULT_PARAMS } from '../../../app/store.ts';
import { fromTriangles } from './patterns.ts';
import { rng } from './rng.ts';

const LIBRARY = join(dirname(fileURLToPath(import.meta.url)), '../../../patterns/library');

/** All pairs within `reach` at x, by testing every node against every triangle and every beam against every beam. */
function bruteForce(model: OrigamiModel, x: Float64Array, t: number, reach: number): { pt: string[]; ee: string[] } {
  const w = new Float64Array(3);
  const { faces, beams, restPositions: rest } = model;
  const near = (d2: number) => d2 <= reach * reach;
  const restNeighbour = (d2: number) => d2 < (REST_NEIGHBOUR_THICKNESSES * t) ** 2;
  const pt: string[] = [], ee: string[] = [];
  for (let tri = 0; tri < model.faceCount; tri++) {
    const [a, b, c] = [faces[3 * tri], faces[3 * tri + 1], faces[3 * tri + 2]];
    for (let p = 0; p < model.nodeCount; p++) {
      if (p === a || p === b || p === c) continue;
      if (near(pointTriangle(x, p, a, b, c, w)) && !restNeighbour(pointTriangle(rest, p, a, b, c, w))) pt.push(`${p}:${tri}`);
    }
  }
  for (let e1 = 0; e1 < model.beamCount; e1++) {
    for (let e2 = e1 + 1; e2 < model.beamCount; e2++) {
      const [p0, p1, q0, q1] = [beams[2 * e1], beams[2 * e1 + 1], beams[2 * e2], beams[2 * e2 + 1]];
      if (p0 === q0 || p0 === q1 || p1 === q0 || p1 === q1) continue;
      if (near(segmentSegment(x, p0, p1, q0, q1, w)) && !restNeighbour(segmentSegment(rest, p0, p1, q0, q1, w))) ee.push(`${e1}:${e2}`);
    }
  }
  return { pt: pt.sort(), ee: ee.sort() };
}

/**
 * The term's list at x (built by its first evaluation), from dense grids over the occupied cells and from hashed
 * buckets alone: both must equal the brute-force list, so it is returned only when they agree.
 */
function listed(model: OrigamiModel, x: Float64Array, t: number, skin: number) {
  const lists = [true, false].map((denseGrids) => {
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t, skin, denseGrids });
    term.addForces(x, new Float64Array(x.length));
    const kind = denseGrids ? 'dense' : 'hashed';
    expect(term.gridsUsed()).toEqual({ nodes: kind, beams: kind });
    return term.listedPairs();
  });
  expect(lists[1]).toEqual(lists[0]);
  return lists[0];
}

/** An n × n grid on [0,1]², one diagonal per cell, no creases. */
function grid(n: number): OrigamiModel {
  const coords: number[][] = [];
  for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) coords.push([i / n, j / n]);
  const id = (i: number, j: number) => j * (n + 1) + i;
  const faces: number[][] = [];
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) faces.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)], [id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
  return compileModel(fromTriangles(coords, faces));
}

describe('broad phase against brute force', () => {
  it('a crumpled sheet folded onto itself: the same pairs, and many of them', () => {
    const model = grid(12);
    const r = rng(7);
    const t = 0.02;
    for (const skin of [0.5 * t, 2 * t]) {
      // The upper half folded down onto the lower one a little above it, everything jittered by about t.
      const x = Float64Array.from(model.restPositions);
      for (let i = 0; i < model.nodeCount; i++) {
        const y = x[3 * i + 1];
        if (y > 0) {
          x[3 * i + 1] = -y;
          x[3 * i + 2] = 1.5 * t;
        }
        for (let k = 0; k < 3; k++) x[3 * i + k] += 2 * t * (r() - 0.5);
      }
      const want = bruteForce(model, x, t, t + skin);
      expect(want.pt.length).toBeGreaterThan(100);
      expect(want.ee.length).toBeGreaterThan(100);
      expect(listed(model, x, t, skin)).toEqual(want);
    }
  });

  it('thick paper on a coarse mesh (many pairs within 1.5 t at rest): the same pairs, no rest neighbour among them', () => {
    // t = 0.05 on bars of 1/12: a node is 0.059 from the far side of its own star, so the next ring of triangles and
    // of beams lies within 1.5 t at rest. A broad phase that kept any of them would differ from the brute force.
    const model = grid(12);
    const r = rng(5);
    const t = 0.05, skin = 0.5 * t;
    const x = Float64Array.from(model.restPositions);
    for (let i = 0; i < model.nodeCount; i++) for (let k = 0; k < 3; k++) x[3 * i + k] += 0.3 * t * (r() - 0.5);
    const want = bruteForce(model, x, t, t + skin);
    // The same reach with no rest-neighbour exclusion (a vanishing t in the oracle's rule).
    const all = bruteForce(model, x, 1e-12, t + skin);
    expect(all.pt.length - want.pt.length).toBeGreaterThan(100);
    expect(all.ee.length - want.ee.length).toBeGreaterThan(100);
    expect(listed(model, x, t, skin)).toEqual(want);
  });

  it('fine and long beams together (a fine grid under a coarse fan folded onto it): the same pairs', () => {
    // Fine cells (1/12) on y ≤ 0.5, fans to three nodes at y = 1 above them: the fans' beams are several cells long,
    // so the broad phase meets both of its beam kinds (box within two cells, and longer).
    const n = 12, coords: number[][] = [], faces: number[][] = [];
    for (let j = 0; j <= n / 2; j++) for (let i = 0; i <= n; i++) coords.push([i / n, j / n]);
    const id = (i: number, j: number) => j * (n + 1) + i, top = coords.length;
    coords.push([0, 1], [0.5, 1], [1, 1]);
    for (let j = 0; j < n / 2; j++) for (let i = 0; i < n; i++) faces.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)], [id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
    for (let i = 0; i < n; i++) faces.push([id(i, n / 2), id(i + 1, n / 2), top + Math.floor((3 * i) / n)]);
    faces.push([id(n / 3, n / 2), top + 1, top], [id((2 * n) / 3, n / 2), top + 2, top + 1]);
    const model = compileModel(fromTriangles(coords, faces));
    const long = new Set<number>();
    for (let e = 0; e < model.beamCount; e++) if (model.beamRestLength[e] > 0.4) long.add(e);
    expect(long.size).toBeGreaterThan(5);
    const r = rng(11);
    const t = 0.02;
    for (const skin of [0.5 * t, 2 * t]) {
      const x = Float64Array.from(model.restPositions);
      for (let i = 0; i < model.nodeCount; i++) {
        // The model is centred: the fans are y > 0.
        if (x[3 * i + 1] > 0) {
          x[3 * i + 1] = -x[3 * i + 1];
          x[3 * i + 2] = 1.5 * t;
        }
        for (let k = 0; k < 3; k++) x[3 * i + k] += 2 * t * (r() - 0.5);
      }
      const want = bruteForce(model, x, t, t + skin);
      // Pairs of a long beam with a short one: each kind is found from the other's side.
      const mixed = want.ee.filter((k) => k.split(':').filter((e) => long.has(Number(e))).length === 1);
      expect(mixed.length).toBeGreaterThan(20);
      expect(listed(model, x, t, skin)).toEqual(want);
    }
  });

  for (const id of ['bird-base', 'frog-base']) {
    it(`${id} folded to 100 % without contact (layers through each other): the same pairs`, () => {
      const model = compileModel(importPattern(readFileSync(join(LIBRARY, `${id}.fold`), 'utf8'), { format: 'fold' }).fold);
      const s = new CpuSolver();
      s.load(model);
      s.setParams({ ...APP_DEFAULT_PARAMS });
      s.setFoldPercent(100);
      s.step(3000);
      const x = Float64Array.from(s.positions);
      const t = 0.005;
      for (const skin of [0.5 * t, 4 * t]) {
        const want = bruteForce(model, x, t, t + skin);
        expect(want.pt.length + want.ee.length).toBeGreaterThan(20);
        expect(listed(model, x, t, skin)).toEqual(want);
      }
    });
  }
});

describe('between builds', () => {
  const model = grid(12);
  const t = 0.02;
  /** The sheet folded onto itself `height` above (0.8 t: pairs in contact), jittered by `jitter`. */
  const folded = (seed: number, jitter: number, height = 0.8 * t) => {
    const r = rng(seed);
    const x = Float64Array.from(model.restPositions);
    for (let i = 0; i < model.nodeCount; i++) {
      if (x[3 * i + 1] > 0) {
        x[3 * i + 1] = -x[3 * i + 1];
        x[3 * i + 2] = height;
      }
      for (let k = 0; k < 3; k++) x[3 * i + k] += jitter * (r() - 0.5);
    }
    return x;
  };

  /** Distance of listed pair `key` ('p:tri' or 'e1:e2') at x. */
  const dist = (x: Float64Array, key: string, kind: 'pt' | 'ee') => {
    const [i, j] = key.split(':').map(Number), w = new Float64Array(3);
    if (kind === 'pt') return Math.sqrt(pointTriangle(x, i, model.faces[3 * j], model.faces[3 * j + 1], model.faces[3 * j + 2], w));
    return Math.sqrt(segmentSegment(x, model.beams[2 * i], model.beams[2 * i + 1], model.beams[2 * j], model.beams[2 * j + 1], w));
  };

  /** The term's energy, forces and contacts at x equal a list's built afresh there, without a rebuild; returns that one. */
  const expectAsFresh = (term: ContactTerm, x: Float64Array) => {
    const f = new Float64Array(x.length), fFresh = new Float64Array(x.length);
    const e = term.addForces(x, f);
    const fresh = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    const eFresh = fresh.addForces(x, fFresh);
    expect(term.stats.rebuilds).toBe(1);
    expect(term.stats.contacts).toBe(fresh.stats.contacts);
    expect(e).toBeCloseTo(eFresh, 9);
    const scale = Math.max(...fFresh.map(Math.abs));
    for (let i = 0; i < f.length; i++) expect(Math.abs(f[i] - fFresh[i])).toBeLessThanOrEqual(1e-12 * scale);
    return fresh;
  };

  it('forces and energy equal those of a list built afresh, while nodes move within the skin', () => {
    const x0 = folded(3, 0.2 * t);
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    term.addForces(x0, new Float64Array(x0.length));
    const r = rng(11);
    for (let trial = 0; trial < 5; trial++) {
      // Each node moves at most 0.2 t (≤ skin/2 with skin = t): the old list is kept.
      const x = Float64Array.from(x0, (v) => v + 0.2 * t * (r() - 0.5));
      expect(expectAsFresh(term, x).stats.contacts).toBeGreaterThan(10);
    }
  });

  it('pairs beyond t at the build and within it now are found (the far pairs are skipped only while they cannot reach t)', () => {
    // 1.15 t apart: most pairs across the fold are listed beyond t, and some come within it.
    const x0 = folded(5, 0.2 * t, 1.15 * t);
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    term.addForces(x0, new Float64Array(x0.length));
    const r = rng(13);
    let crossed = 0;
    for (let trial = 0; trial < 5; trial++) {
      // ±0.15 t per axis: each node's motion less the common one is at most 0.26 t (< skin/2), so no rebuild.
      const x = Float64Array.from(x0, (v) => v + 0.3 * t * (r() - 0.5));
      const now = expectAsFresh(term, x).listedPairs();
      for (const kind of ['pt', 'ee'] as const) for (const k of now[kind]) if (dist(x, k, kind) < t && dist(x0, k, kind) >= t) crossed++;
    }
    expect(crossed).toBeGreaterThan(10);
  });

  it('the step bound holds for pairs listed beyond t: none closes more than 90 % of its distance', () => {
    const x0 = folded(5, 0.2 * t, 1.15 * t);
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    term.addForces(x0, new Float64Array(x0.length));
    // The two layers driven at each other by t each: the skin alone would let each node move skin/2 = t/2, and
    // close the pairs listed at about t.
    const delta = Float64Array.from({ length: x0.length }, (_, o) => (o % 3 === 2 ? (x0[o] > 0.5 * t ? -t : t) : 0));
    const alpha = term.limit(x0, delta);
    const moved = (a: (i: number) => number) => Float64Array.from(x0, (v, o) => v + a(Math.floor(o / 3)) * delta[o]);
    const x1 = moved((i) => alpha[i]), xSkin = moved(() => 0.5);
    const pairs = bruteForce(model, x0, t, 2 * t);
    let skinOnly = 0, beyond = 0;
    for (const kind of ['pt', 'ee'] as const) {
      for (const k of pairs[kind]) {
        const d0 = dist(x0, k, kind);
        if (d0 >= t) beyond++;
        // 0.1 d0 less a rounding margin (distances of order t, float64).
        expect(dist(x1, k, kind)).toBeGreaterThanOrEqual(0.1 * d0 - 1e-12);
        if (d0 >= t && dist(xSkin, k, kind) < 0.1 * d0) skinOnly++;
      }
    }
    expect(beyond).toBeGreaterThan(50);
    expect(skinOnly).toBeGreaterThan(5);
  });

  it('rebuilds when a node is set beyond skin/2 from outside, and lists nothing on a flat sheet', () => {
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    const rest = Float64Array.from(model.restPositions);
    term.addForces(rest, new Float64Array(rest.length));
    expect(term.stats.candidates).toBe(0);
    const x = folded(5, 0);
    term.addForces(x, new Float64Array(x.length));
    expect(term.stats.rebuilds).toBe(2);
    expect(term.stats.candidates).toBeGreaterThan(0);
  });

  it('a rigid translation of the whole sheet never rebuilds: the list stays, forces as a fresh list', () => {
    const x0 = folded(3, 0.2 * t);
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    term.addForces(x0, new Float64Array(x0.length));
    const r = rng(13);
    // Several skins away (a rule on absolute motion rebuilds at once), plus a jitter of at most 0.1 t per node: at
    // most 0.2 t from the common motion per node (< skin/2 = 0.5 t).
    const x = Float64Array.from(x0, (v, k) => v + [3, -2, 5][k % 3] * t + 0.2 * t * (r() - 0.5));
    const f = new Float64Array(x.length), fFresh = new Float64Array(x.length);
    const e = term.addForces(x, f);
    const fresh = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    const eFresh = fresh.addForces(x, fFresh);
    expect(term.stats.rebuilds).toBe(1);
    expect(fresh.stats.contacts).toBeGreaterThan(10);
    expect(term.stats.contacts).toBe(fresh.stats.contacts);
    expect(e).toBeCloseTo(eFresh, 9);
    const scale = Math.max(...fFresh.map(Math.abs));
    for (let i = 0; i < f.length; i++) expect(Math.abs(f[i] - fFresh[i])).toBeLessThanOrEqual(1e-12 * scale);
  });

  /** x0 mapped by y ↦ c + M (y − c) about its centroid c (M row-major 3 × 3). */
  const mapped = (x0: Float64Array, M: number[]) => {
    const n = x0.length / 3, c = [0, 1, 2].map((k) => x0.reduce((s, v, o) => (o % 3 === k ? s + v / n : s), 0));
    const x = new Float64Array(x0.length);
    for (let o = 0; o < x0.length; o += 3) {
      const y = [x0[o] - c[0], x0[o + 1] - c[1], x0[o + 2] - c[2]];
      for (let k = 0; k < 3; k++) x[o + k] = c[k] + M[3 * k] * y[0] + M[3 * k + 1] * y[1] + M[3 * k + 2] * y[2];
    }
    return x;
  };
  const rotationZ = (a: number) => [Math.cos(a), -Math.sin(a), 0, Math.sin(a), Math.cos(a), 0, 0, 0, 1];

  it('a small rotation of the whole sheet, which moves its far nodes more than skin/2, keeps the list', () => {
    const x0 = folded(3, 0.2 * t);
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    term.addForces(x0, new Float64Array(x0.length));
    // 0.04 rad about the centroid: the far corners move about 1.2 t, far past what a translation takes out
    // (skin/2 = 0.5 t); the rotation's ‖R − I‖_F = 0.057 costs 0.057 (t + skin) = 0.11 t of the room, and a jitter
    // of at most 0.1 t per axis stays within the 0.44 t left.
    const r = rng(17), x = mapped(x0, rotationZ(0.04)).map((v) => v + 0.2 * t * (r() - 0.5));
    let far = 0;
    for (let i = 0; i < model.nodeCount; i++) far = Math.max(far, Math.hypot(x[3 * i] - x0[3 * i], x[3 * i + 1] - x0[3 * i + 1]));
    expect(far).toBeGreaterThan(t);
    expect(expectAsFresh(term, x).stats.contacts).toBeGreaterThan(10);
  });

  it('two layers drawn apart by 60 % of their gap keep the list (a translation fits it better than an affine map)', () => {
    const x0 = folded(3, 0.2 * t);
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    term.addForces(x0, new Float64Array(x0.length));
    // z scaled by 1.6 about the centroid: each node moves at most 0.6 · 0.5 t = 0.3 t (the layers 0.8 t apart, jitter
    // 0.1 t), within skin/2 of the common translation; the affine fit's ‖A‖_F ≥ 0.6 would leave no room
    // (sigma·2 t − t < 0) and rebuild.
    const x = mapped(x0, [1, 0, 0, 0, 1, 0, 0, 0, 1.6]);
    expect(expectAsFresh(term, x).stats.candidates).toBeGreaterThan(100);
  });

  it('a shrinking of the whole sheet (no residual from the affine motion) rebuilds before a pair left out comes within t', () => {
    // The halves (t + skin)·1.02 apart, then scaled about the centroid by 0.45: 0.92 t apart, with every node exactly
    // on the affine motion. Only the shrinking's own bound (sigma) can call for the rebuild.
    const skin = t, x0 = Float64Array.from(model.restPositions);
    for (let i = 0; i < model.nodeCount; i++) {
      if (x0[3 * i + 1] > 0) {
        x0[3 * i + 1] = -x0[3 * i + 1];
        x0[3 * i + 2] = 1.02 * (t + skin);
      }
    }
    const x = mapped(x0, [0.45, 0, 0, 0, 0.45, 0, 0, 0, 0.45]);
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t, skin });
    term.addForces(x0, new Float64Array(x0.length));
    term.addForces(x, new Float64Array(x.length));
    expect(term.stats.rebuilds).toBe(2);
    const want = bruteForce(model, x, t, t + skin);
    expect(want.pt.length).toBeGreaterThan(100);
    expect(term.listedPairs()).toEqual(want);
  });

  it('random affine motions of two layers just out of reach: energy and forces as a list built afresh', () => {
    // The layers 1.02 (t + skin) apart: nothing listed between them. Each trial maps them by a rotation of up to
    // 0.05 rad about a random axis times a stretch (in-plane 0.95–1.05, normal 0.4–1.2: about half the trials bring
    // the layers within t), plus a jitter of at most 0.05 t per axis.
    const x0 = folded(7, 0, 1.02 * 2 * t);
    const r = rng(19);
    let kept = 0, touching = 0;
    for (let trial = 0; trial < 24; trial++) {
      const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
      term.addForces(x0, new Float64Array(x0.length));
      const axis = [r() - 0.5, r() - 0.5, r() - 0.5], len = Math.hypot(...axis), [ux, uy, uz] = axis.map((v) => v / len);
      const a = 0.1 * (r() - 0.5), c = Math.cos(a), s = Math.sin(a), k = 1 - c;
      const R = [c + ux * ux * k, ux * uy * k - uz * s, ux * uz * k + uy * s, uy * ux * k + uz * s, c + uy * uy * k, uy * uz * k - ux * s, uz * ux * k - uy * s, uz * uy * k + ux * s, c + uz * uz * k];
      const d = [0.95 + 0.1 * r(), 0.95 + 0.1 * r(), 0.4 + 0.8 * r()];
      const M = R.map((v, o) => v * d[o % 3]);
      const x = mapped(x0, M).map((v) => v + 0.1 * t * (r() - 0.5));
      const f = new Float64Array(x.length), fFresh = new Float64Array(x.length);
      const e = term.addForces(x, f);
      const fresh = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
      const eFresh = fresh.addForces(x, fFresh);
      if (term.stats.rebuilds === 1) kept++;
      if (fresh.stats.contacts > 0) touching++;
      expect(term.stats.contacts).toBe(fresh.stats.contacts);
      expect(e).toBeCloseTo(eFresh, 9);
      const scale = Math.max(1e-300, ...fFresh.map(Math.abs));
      for (let i = 0; i < f.length; i++) expect(Math.abs(f[i] - fFresh[i])).toBeLessThanOrEqual(1e-12 * scale);
    }
    // Both kinds of trial occurred: lists kept across an affine motion, and layers brought within t.
    expect(kept).toBeGreaterThan(3);
    expect(touching).toBeGreaterThan(3);
  });

  /** The halves `gap` apart (the lower one flat at z = 0, the upper one mirrored onto it). */
  const layers = (gap: number) => {
    const x = Float64Array.from(model.restPositions);
    for (let i = 0; i < model.nodeCount; i++) {
      if (x[3 * i + 1] > 0) {
        x[3 * i + 1] = -x[3 * i + 1];
        x[3 * i + 2] = gap;
      }
    }
    return x;
  };

  it('a step that turns and carries the whole sheet many skins is not capped by the skin, and the list stays', () => {
    // A flat sheet with nothing listed (no pair cap), so any cap would be the skin's.
    const x0 = Float64Array.from(model.restPositions);
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    term.addForces(x0, new Float64Array(x0.length));
    expect(term.stats.candidates).toBe(0);
    // 0.03 rad about the centroid plus (3, −2, 5) t: every node moves more than 3 t (skin/2 = 0.5 t), all of it a
    // common affine step (‖B‖_F = 0.042 takes 0.085 t of the room).
    const x1 = mapped(x0, rotationZ(0.03)).map((v, o) => v + [3, -2, 5][o % 3] * t);
    const delta = Float64Array.from(x1, (v, o) => v - x0[o]);
    const alpha = term.limit(x0, delta);
    expect(Math.min(...alpha)).toBe(1);
    expectAsFresh(term, x1);
  });

  it('a step that closes the layers as one affine map is capped before a pair left out comes within t', () => {
    // The layers 1.02 (t + skin) apart; the step scales z by 0.45, which would leave them 0.92 t apart with no
    // residual at all: only the step's own ‖B‖_F (0.55) shows it, and then the whole steps cap it.
    const x0 = layers(1.02 * 2 * t), target = mapped(x0, [1, 0, 0, 0, 1, 0, 0, 0, 0.45]);
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t });
    term.addForces(x0, new Float64Array(x0.length));
    const listedAt0 = term.listedPairs();
    const delta = Float64Array.from(target, (v, o) => v - x0[o]);
    const alpha = term.limit(x0, delta);
    const x1 = Float64Array.from(x0, (v, o) => v + alpha[Math.floor(o / 3)] * delta[o]);
    const within = (x: Float64Array) => bruteForce(model, x, t, t * (1 - 1e-9));
    // Uncapped, many pairs that were not listed would come within t; capped, none does (listed ones close at most 90 %).
    const unlisted = (w: { pt: string[]; ee: string[] }) => w.pt.filter((k) => !listedAt0.pt.includes(k)).length + w.ee.filter((k) => !listedAt0.ee.includes(k)).length;
    expect(unlisted(within(target))).toBeGreaterThan(100);
    expect(unlisted(within(x1))).toBe(0);
  });

  it('the halves closing on each other by just over a skin rebuild, and the new contacts are there', () => {
    // The upper half lies (t + skin)·1.02 above the lower one: nothing listed between them. It then comes down by
    // 1.05 skin: each half moves 0.525 skin from the common motion (> skin/2), and the halves are 0.97 t apart.
    const skin = t;
    const lift = (z: number) => {
      const x = Float64Array.from(model.restPositions);
      for (let i = 0; i < model.nodeCount; i++) {
        if (x[3 * i + 1] > 0) {
          x[3 * i + 1] = -x[3 * i + 1];
          x[3 * i + 2] = z;
        }
      }
      return x;
    };
    const x0 = lift(1.02 * (t + skin)), x = lift(1.02 * (t + skin) - 1.05 * skin);
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t, skin });
    term.addForces(x0, new Float64Array(x0.length));
    const before = term.stats.contacts; // only along the fold line, where the halves meet
    term.addForces(x, new Float64Array(x.length));
    const fresh = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: t, skin });
    fresh.addForces(x, new Float64Array(x.length));
    expect(term.stats.rebuilds).toBe(2);
    expect(fresh.stats.contacts).toBeGreaterThan(before + 100);
    expect(term.stats.contacts).toBe(fresh.stats.contacts);
    expect(term.listedPairs()).toEqual(bruteForce(model, x, t, t + skin));
  });
});

