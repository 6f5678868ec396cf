// The traditional crane (patterns/library/crane.fold): locally flat-foldable at every interior vertex, folds to one
// flat state whose flaps sit where the design puts them (closed form, folded here from the file alone), agrees in
// M/V with the two crane patterns by other people wherever the crease lines coincide, and the generator's tear
// check rejects a physically wrong choice of layers.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import type { CreasePattern, FoldFile } from '../../../app/fold/types.ts';
import { HEAD_LENGTH, craneSteps, foldCrane } from '../../../patterns/generators/crane.ts';
import { flatFoldProblems } from '../../../patterns/generators/flatFoldable.ts';
import { ORIGAMI_SIMULATOR_DIR } from '../../fixtures/reference.ts';

const HERE = dirname(fileURLToPath(import.meta.url));
const text = readFileSync(join(HERE, '../../../patterns/library/crane.fold'), 'utf8');
const cp = importPattern(text, { filename: 'crane.fold' }).fold;
const REF = join(ORIGAMI_SIMULATOR_DIR, 'Origami');

type P = [number, number];
const sub = (a: P, b: P): P => [a[0] - b[0], a[1] - b[1]];
const norm = (a: P) => Math.hypot(a[0], a[1]);
const dot = (a: P, b: P) => a[0] * b[0] + a[1] * b[1];
const crs = (a: P, b: P) => a[0] * b[1] - a[1] * b[0];

/** Maekawa and Kawasaki at interior vertices, from scratch. */
function localProblems(f: FoldFile): string[] {
  const xy = f.vertices_coords!, ev = f.edges_vertices!, ea = f.edges_assignment!;
  const rays: { ang: number; a: string }[][] = xy.map(() => []);
  const edge = new Set<number>();
  ev.forEach(([p, q], e) => {
    if (ea[e] === 'B' || ea[e] === 'C') edge.add(p).add(q);
    if (ea[e] !== 'M' && ea[e] !== 'V') return;
    rays[p].push({ ang: Math.atan2(xy[q][1] - xy[p][1], xy[q][0] - xy[p][0]), a: ea[e] });
    rays[q].push({ ang: Math.atan2(xy[p][1] - xy[q][1], xy[p][0] - xy[q][0]), a: ea[e] });
  });
  const out: string[] = [];
  rays.forEach((r, v) => {
    if (edge.has(v) || r.length === 0) return;
    const m = r.filter((x) => x.a === 'M').length;
    if (Math.abs(2 * m - r.length) !== 2) out.push(`${v}: Maekawa ${m} M of ${r.length}`);
    const a = r.map((x) => x.ang).sort((x, y) => x - y);
    let alt = 0;
    a.forEach((x, i) => (alt += (i % 2 ? -1 : 1) * ((i + 1 < a.length ? a[i + 1] : a[0] + 2 * Math.PI) - x)));
    // 12-decimal coordinates on the unit square: sector angles good to ~1e-11 rad.
    if (Math.abs(alt) > 1e-8) out.push(`${v}: Kawasaki ${alt}`);
  });
  return out;
}

/**
 * Folds the triangulated pattern flat from the file alone: each face's isometry, spread from face 0 by
 * reflecting across M/V edges and carrying over F/J edges. Returns the placement of every vertex, after checking
 * that every face places its own vertices the same way as every neighbour (one flat state, no tear).
 */
function foldFlat(f: CreasePattern): P[] {
  const xy = f.vertices_coords as P[];
  const edgeOf = new Map<string, number>();
  f.edges_vertices.forEach(([p, q], e) => edgeOf.set(p < q ? `${p},${q}` : `${q},${p}`, e));
  type M = [number, number, number, number, number, number];
  const ap = (m: M, p: P): P => [m[0] * p[0] + m[1] * p[1] + m[4], m[2] * p[0] + m[3] * p[1] + m[5]];
  const maps: (M | null)[] = f.faces_vertices.map(() => null);
  maps[0] = [1, 0, 0, 1, 0, 0];
  const faceOfEdge = new Map<number, number[]>();
  f.faces_vertices.forEach((fv, i) =>
    fv.forEach((v, k) => {
      const w = fv[(k + 1) % fv.length];
      const e = edgeOf.get(v < w ? `${v},${w}` : `${w},${v}`)!;
      faceOfEdge.set(e, [...(faceOfEdge.get(e) ?? []), i]);
    }),
  );
  const queue = [0];
  while (queue.length) {
    const i = queue.shift()!;
    const fv = f.faces_vertices[i];
    fv.forEach((v, k) => {
      const w = fv[(k + 1) % fv.length];
      const e = edgeOf.get(v < w ? `${v},${w}` : `${w},${v}`)!;
      for (const j of faceOfEdge.get(e)!) {
        if (maps[j]) continue;
        const m = maps[i]!;
        const asg = f.edges_assignment[e];
        if (asg === 'M' || asg === 'V') {
          // Reflect in CP across the edge's line, then place by face i's map.
          const [a, b] = [xy[v], xy[w]];
          const d = sub(b, a), L = norm(d), u: P = [d[0] / L, d[1] / L];
          const r: M = [2 * u[0] * u[0] - 1, 2 * u[0] * u[1], 2 * u[0] * u[1], 2 * u[1] * u[1] - 1, 0, 0];
          r[4] = a[0] - (r[0] * a[0] + r[1] * a[1]);
          r[5] = a[1] - (r[2] * a[0] + r[3] * a[1]);
          maps[j] = [
            m[0] * r[0] + m[1] * r[2], m[0] * r[1] + m[1] * r[3], m[2] * r[0] + m[3] * r[2], m[2] * r[1] + m[3] * r[3],
            m[0] * r[4] + m[1] * r[5] + m[4], m[2] * r[4] + m[3] * r[5] + m[5],
          ];
        } else maps[j] = m;
        queue.push(j);
      }
    });
  }
  const placed: (P | null)[] = xy.map(() => null);
  f.faces_vertices.forEach((fv, i) => {
    expect(maps[i], `face ${i} reached`).not.toBeNull();
    for (const v of fv) {
      const p = ap(maps[i]!, xy[v]);
      if (!placed[v]) placed[v] = p;
      // Errors compound along the reflection chain (~20 deep) from 1e-12 coordinates: 1e-9 is ample.
      else expect(norm(sub(placed[v]!, p)), `vertex ${v} placed alike by every face`).toBeLessThan(1e-9);
    }
  });
  return placed as P[];
}

const vertexAt = (x: number, y: number) => {
  const v = cp.vertices_coords.findIndex((p) => Math.hypot(p[0] - x, p[1] - y) < 1e-9);
  expect(v, `a vertex at (${x}, ${y})`).toBeGreaterThanOrEqual(0);
  return v;
};

describe('crane.fold', () => {
  it('every interior vertex is flat-foldable on its own (Maekawa, Kawasaki, big-little-big)', () => {
    expect(localProblems(cp)).toEqual([]);
    expect(flatFoldProblems(cp)).toEqual([]);
    const interior = cp.vertices_coords.filter((_, v) =>
      cp.edges_vertices.every(([p, q], e) => (p !== v && q !== v) || cp.edges_assignment[e] !== 'B'),
    );
    expect(interior.length).toBeGreaterThan(30);
    // The checks have teeth: one crease flipped breaks them.
    const broken = JSON.parse(text) as FoldFile;
    const e = broken.edges_assignment!.findIndex((a, i) => a === 'M' && broken.edges_vertices![i].every((v) => {
      const [x, y] = broken.vertices_coords![v];
      return x > 0 && x < 1 && y > 0 && y < 1;
    }));
    broken.edges_assignment![e] = 'V';
    expect(localProblems(broken).length).toBeGreaterThan(0);
  });

  it('folds to one flat state with neck, tail, head and wings where the design puts them (closed form)', () => {
    const at = foldFlat(cp);
    const s = Math.SQRT2 / 4; // the spine point where both legs meet the petal hinges: √2/4 (1, 1), and its mirror
    const [A, B, C, D, O] = [[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5]].map(([x, y]) => at[vertexAt(x, y)]);
    const H = at[vertexAt(s, s)];
    expect(norm(sub(at[vertexAt(1 - s, 1 - s)], H))).toBeLessThan(1e-9); // both legs turn about the same point
    const h = HEAD_LENGTH / Math.SQRT2;
    const S = at[vertexAt(h, h)]; // where the head fold crosses the neck's spine
    const axis = sub(O, H);
    // O and H lie on the body's spine, one face apart: their distance is the CP distance ½ − √2/4·√2.
    expect(norm(axis)).toBeCloseTo(Math.SQRT2 * (0.5 - s), 9);
    const u: P = [axis[0] / norm(axis), axis[1] / norm(axis)];
    // Tail: the whole half-diagonal beyond H (length ½), 45° off the body axis.
    const tail = sub(C, H);
    expect(norm(tail)).toBeCloseTo(0.5, 9);
    expect(dot(tail, u) / 0.5).toBeCloseTo(Math.SQRT1_2, 9);
    // Neck (up to the head fold): 45° off the axis on the other side.
    const neck = sub(S, H);
    expect(norm(neck)).toBeCloseTo(0.5 - HEAD_LENGTH, 9);
    expect(dot(neck, u) / norm(neck)).toBeCloseTo(Math.SQRT1_2, 9);
    expect(Math.sign(crs(u, neck))).toBe(-Math.sign(crs(u, tail)));
    // Head: turned 67.5° from the neck, away from the tail.
    const head = sub(A, S);
    expect(norm(head)).toBeCloseTo(HEAD_LENGTH, 9);
    expect(dot(head, neck) / (norm(head) * norm(neck))).toBeCloseTo(Math.cos((67.5 * Math.PI) / 180), 9);
    expect(Math.sign(crs(neck, head))).toBe(-Math.sign(crs(neck, tail)));
    // Wings: both tips folded down onto the axis, the petal's length beyond O (1 − √½) back toward the legs.
    expect(norm(sub(B, D))).toBeLessThan(1e-9);
    const wing = sub(B, O);
    expect(norm(wing)).toBeCloseTo(1 - Math.SQRT1_2, 9);
    expect(dot(wing, u) / norm(wing)).toBeCloseTo(-1, 9);
  });

  it('each step cuts the layers the folding sequence says (closed-form counts)', () => {
    const count = (step: string) => foldCrane().creases.filter((c) => c.step === step).length;
    // Narrowing one leg on one side: edge flap, kite face, and the petal's tip and inner face joined to them.
    for (const s of ['narrow neck front', 'narrow neck back', 'narrow tail front', 'narrow tail back']) expect(count(s), s).toBe(4);
    // A reverse fold cuts all four layers of a leg, each already split by the two narrowing folds.
    for (const s of ['reverse neck', 'reverse tail', 'reverse head']) expect(count(s), s).toBe(8);
    // A wing: petal tip and the two edge triangles under it.
    for (const s of ['wing front', 'wing back']) expect(count(s), s).toBe(3);
  });

  it('a wrong choice of layers tears the sheet and is refused', () => {
    // Narrowing the front of the neck leg without the petal it is joined to.
    const steps = craneSteps();
    const petal = (poly: readonly (readonly number[])[]) =>
      poly.some(([x, y]) => Math.abs(x - (1 - (Math.SQRT2 - 1) / 2)) < 1e-9 && y === 0.5) &&
      poly.some(([x, y]) => x === 0.5 && Math.abs(y - (Math.SQRT2 - 1) / 2) < 1e-9);
    steps[0] = { ...steps[0], select: (l) => l.front && !petal(l.poly) };
    expect(() => foldCrane(steps)).toThrow(/tears/);
  });
});

describe('against the crane patterns by other people (reference data, compared only)', () => {
  type Seg = { a: P; b: P; asg: string };
  const segs = (f: CreasePattern, flipY: boolean): Seg[] => {
    const xy = f.vertices_coords;
    const x0 = Math.min(...xy.map((p) => p[0])), y0 = Math.min(...xy.map((p) => p[1]));
    const size = Math.max(...xy.map((p) => p[0] - x0), ...xy.map((p) => p[1] - y0));
    const n = (p: number[]): P => [(p[0] - x0) / size, flipY ? 1 - (p[1] - y0) / size : (p[1] - y0) / size];
    return f.edges_vertices
      .map(([p, q], e) => ({ a: n(xy[p]), b: n(xy[q]), asg: f.edges_assignment[e] }))
      .filter((s) => s.asg === 'M' || s.asg === 'V');
  };
  /** The assignment of a segment of `set` passing within tol of p along the unit direction u, or null. */
  const at = (p: P, u: P, set: Seg[], tol: number) => {
    for (const t of set) {
      const d = sub(t.b, t.a), L = norm(d), w = dot(sub(p, t.a), d) / L;
      // Parallel to within ~0.6° (the SVGs' angles are off by ~0.1°), so crossing creases near a vertex don't count.
      if (Math.abs(crs(u, d)) / L > 0.01) continue;
      if (w > -tol && w < L + tol && Math.abs(crs(sub(p, t.a), d)) / L < tol) return t.asg;
    }
    return null;
  };
  const ours = segs(cp, false);
  const steps = foldCrane().creases.map((c) => ({ a: c.a as P, b: c.b as P, asg: c.assignment, step: c.step }));
  const T = Math.SQRT2 - 1;
  const kitePts: P[] = [[0.5, 1 - T / 2], [T / 2, 0.5], [0.5, T / 2], [1 - T / 2, 0.5]];
  const kites: Seg[] = [[0, 0], [1, 0], [1, 1], [0, 1]].flatMap((c) => kitePts.map((k) => ({ a: c as P, b: k, asg: 'M' })));
  /** Samples along each of our creases: 9 interior points each, weighted by length. */
  const samples = ours.flatMap((s) =>
    [1, 2, 3, 4, 5, 6, 7, 8, 9].map((k) => ({
      p: [s.a[0] + (k / 10) * (s.b[0] - s.a[0]), s.a[1] + (k / 10) * (s.b[1] - s.a[1])] as P,
      u: [(s.b[0] - s.a[0]) / norm(sub(s.b, s.a)), (s.b[1] - s.a[1]) / norm(sub(s.b, s.a))] as P,
      asg: s.asg,
      w: norm(sub(s.b, s.a)) / 9,
    })),
  );

  it.each(['traditionalCrane.svg', 'flat_crane.svg'])('%s: same M/V wherever the lines coincide; the rest is named', (name) => {
    const ref = segs(importPattern(readFileSync(join(REF, name), 'utf8'), { filename: name }).fold, true); // SVG y points down
    // The SVGs are drawn to ~1e-3 of the sheet (their kite creases run at 67.6° instead of 67.5°).
    const tol = 3e-3;
    let shared = 0, total = 0;
    const unshared = new Map<string, number>();
    for (const { p, u, asg, w } of samples) {
      total += w;
      const a = at(p, u, ref, tol);
      if (a) {
        expect(a, `${name} at ${p}`).toBe(asg);
        shared += w;
        continue;
      }
      // Ours only: which step made it (bird-base kite creases are not a step).
      const st = steps.find((c) => at(p, u, [c], 1e-9));
      const why = st ? st.step.split(' ')[0] : at(p, u, kites, 1e-9) ? 'kite' : 'other';
      unshared.set(why, (unshared.get(why) ?? 0) + w);
    }
    // The bird base and the narrowing are shared. Ours alone: the reverse folds (neck, tail and head angles) and the
    // wing line, design choices on which the two references differ from each other too; and, against
    // traditionalCrane.svg only, the narrowing crease's last stretch in each petal corner (that file stops it
    // at its own wing line): under 2% of our crease length.
    const only = [...unshared.keys()].sort();
    expect(only.filter((k) => k !== 'narrow')).toEqual(['reverse', 'wing']);
    expect((unshared.get('narrow') ?? 0) / total).toBeLessThan(0.02);
    expect(shared / total).toBeGreaterThan(0.75); // measured 0.82 against both
  });
});
