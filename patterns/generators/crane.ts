// Traditional crane (orizuru), derived by folding: the bird base's faces are placed flat (each face an isometry
// CP → folded plane, found by reflecting across the base's creases), then every later step is a straight fold in
// the folded plane applied to a chosen set of layers. Each layer the fold line crosses is cut along the line's
// preimage (the line reflected back through that layer's own isometry): that chord is the new crease, and its
// M/V follows from which way the layer turns (toward the viewer or away) and whether the layer lies face up.
// After every step the state is checked for tears (every CP point must have one folded image), so a wrong
// choice of layers fails here rather than producing a pattern that only looks right.
//
// Frames: CP on the unit square, corners A (0,0), B (1,0), C (1,1), D (0,1), centre O, as in bases.ts. In the
// folded bird base (face A-O-pLeft kept where it is) the axis runs from the legs' tips (A, C at the origin) to the
// wings' tips (B, D at (√½, √½)); the B half of the sheet (y < x) lies in front (+z), the D half behind.
// Sequence: narrow the legs (front and back, left leg A and right leg C); inside-reverse A up as the neck and C
// as the tail; inside-reverse the head; fold both wings down. The design's free choices (neck angle, head length
// and angle, wing line) are the constants below, chosen on the 22.5° grid.
import type { Assignment, FoldFile } from '../../app/fold/types.ts';
import { birdBaseLines } from './bases.ts';
import { type Line, type Point, line, linesToFold } from './lineArt.ts';

const T = Math.SQRT2 - 1; // tan 22.5°
const DEG = Math.PI / 180;
const A: Point = [0, 0], B: Point = [1, 0], C: Point = [1, 1], D: Point = [0, 1], O: Point = [0.5, 0.5];
const pT: Point = [0.5, 1 - T / 2], pL: Point = [T / 2, 0.5], pB: Point = [0.5, T / 2], pR: Point = [1 - T / 2, 0.5];

/** Neck fold: through the spine where the legs meet the petal hinges, 22.5° off the hinge: the neck turns 45° off the body axis. */
export const NECK_LINE_DEG = 157.5;
/** Head fold: crosses the neck's spine this far (unit-square lengths) from its tip ... */
export const HEAD_LENGTH = 0.15;
/** ... at 33.75° off the spine: the head turns 67.5° from the neck, away from the tail (forward, 22.5° below level). */
export const HEAD_LINE_DEG = 123.75;
/** Wing fold: perpendicular to the axis through the top of the spine (O): the highest line that leaves the body. */
export const WING_LINE_SUM = 1; // folded x + y

/** Isometry x' = a x + b y + e, y' = c x + d y + f. */
type Iso = readonly [number, number, number, number, number, number];
const ID: Iso = [1, 0, 0, 1, 0, 0];
const apply = (m: Iso, p: Point): Point => [m[0] * p[0] + m[1] * p[1] + m[4], m[2] * p[0] + m[3] * p[1] + m[5]];
const compose = (m: Iso, n: Iso): Iso => [
  m[0] * n[0] + m[1] * n[2], m[0] * n[1] + m[1] * n[3],
  m[2] * n[0] + m[3] * n[2], m[2] * n[1] + m[3] * n[3],
  m[0] * n[4] + m[1] * n[5] + m[4], m[2] * n[4] + m[3] * n[5] + m[5],
];
const det = (m: Iso) => m[0] * m[3] - m[1] * m[2];
/** Reflection across the line through p along the unit vector u. */
function reflection(p: Point, u: Point): Iso {
  const a = 2 * u[0] * u[0] - 1, b = 2 * u[0] * u[1], d = 2 * u[1] * u[1] - 1;
  return [a, b, b, d, p[0] - (a * p[0] + b * p[1]), p[1] - (b * p[0] + d * p[1])];
}
const dir = (deg: number): Point => [Math.cos(deg * DEG), Math.sin(deg * DEG)];

export interface Layer {
  /** Convex polygon in CP coordinates. */
  poly: Point[];
  map: Iso;
  /** True for the B half (y < x): the front half of the flat model. */
  front: boolean;
  /** Which flap a layer became (after the reverse folds): 'neck', 'tail'. */
  flap?: string;
}

export interface CraneCrease {
  a: Point;
  b: Point;
  assignment: 'M' | 'V';
  step: string;
}

export interface Fold {
  step: string;
  /** The fold line in the folded plane: a point and a unit direction ... */
  at: Point;
  along: Point;
  /** ... and a point on the side that moves. */
  moving: Point;
  /** Which layers fold (tested on the layer before it is cut). */
  select: (l: Layer, img: Point[]) => boolean;
  /** Whether a selected layer turns toward the viewer (+z). */
  toward: (l: Layer) => boolean;
  flap?: string;
  /** Inside-reverse fold: the spine (diagonal AC) flips M/V where it moves. */
  reverse?: boolean;
}

const EPS = 1e-12;
const cross = (f: Fold, q: Point) => f.along[0] * (q[1] - f.at[1]) - f.along[1] * (q[0] - f.at[0]);
/** Signed distance from the fold line, positive on the moving side. */
const side = (f: Fold, q: Point) => cross(f, q) * Math.sign(cross(f, f.moving));
const key = (p: Point) => `${p[0].toFixed(9)},${p[1].toFixed(9)}`;

/** The bird base's twelve faces (the regions between birdBaseLines' creases) and their flat placement. */
export function birdBaseLayers(): Layer[] {
  const polys: Point[][] = [
    [A, O, pL], [A, pB, O], [A, B, pB], [D, A, pL], [D, pL, pT], [pL, O, pT],
    [B, pR, pB], [pR, O, pB], [B, C, pR], [C, D, pT], [C, pT, O], [C, O, pR],
  ];
  // Spread the placement from A-O-pL across shared edges, reflecting in each (every shared edge is a crease).
  const maps: (Iso | null)[] = polys.map((_, i) => (i === 0 ? ID : null));
  const todo = [0];
  while (todo.length) {
    const i = todo.shift()!;
    polys.forEach((q, j) => {
      if (maps[j]) return;
      const p = polys[i];
      for (let k = 0; k < p.length; k++) {
        const u = p[k], v = p[(k + 1) % p.length];
        if (!q.some((x) => key(x) === key(u)) || !q.some((x) => key(x) === key(v))) continue;
        const len = Math.hypot(v[0] - u[0], v[1] - u[1]);
        maps[j] = compose(maps[i]!, reflection(u, [(v[0] - u[0]) / len, (v[1] - u[1]) / len]));
        todo.push(j);
        return;
      }
    });
  }
  return polys.map((poly, i) => ({ poly, map: maps[i]!, front: poly.every((p) => p[1] <= p[0] + EPS) }));
}

/** Cuts every selected layer along the fold line, turns the moving parts, and returns the new creases. */
function fold(layers: Layer[], f: Fold, flips: [number, number][]): { layers: Layer[]; creases: CraneCrease[] } {
  const out: Layer[] = [];
  const creases: CraneCrease[] = [];
  const R = reflection(f.at, f.along);
  for (const l of layers) {
    const img = l.poly.map((p) => apply(l.map, p));
    const s = img.map((q) => side(f, q));
    if (!f.select(l, img) || s.every((x) => x <= EPS)) {
      out.push(l);
      continue;
    }
    const moved: Layer = { ...l, map: compose(R, l.map), flap: f.flap ?? l.flap };
    if (s.every((x) => x >= -EPS)) {
      for (let k = 0; k < s.length; k++) {
        if (Math.abs(s[k]) <= EPS && Math.abs(s[(k + 1) % s.length]) <= EPS) {
          throw new Error(`crane ${f.step}: a layer's edge lies on the fold line`);
        }
      }
      out.push(moved);
      markSpine(l, f, flips);
      continue;
    }
    const pos: Point[] = [], neg: Point[] = [], chord: Point[] = [];
    for (let k = 0; k < s.length; k++) {
      const p = l.poly[k], q = l.poly[(k + 1) % s.length], sp = s[k], sq = s[(k + 1) % s.length];
      if (sp >= -EPS) pos.push(p);
      if (sp <= EPS) neg.push(p);
      if (Math.abs(sp) <= EPS) chord.push(p);
      if ((sp > EPS && sq < -EPS) || (sp < -EPS && sq > EPS)) {
        const t = sp / (sp - sq);
        const x: Point = [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])];
        pos.push(x); neg.push(x); chord.push(x);
      }
    }
    if (chord.length !== 2) throw new Error(`crane ${f.step}: fold line meets a layer in ${chord.length} points`);
    const up = det(l.map) > 0;
    creases.push({ a: chord[0], b: chord[1], assignment: up === f.toward(l) ? 'V' : 'M', step: f.step });
    markSpine({ ...l, poly: pos }, f, flips);
    out.push({ ...moved, poly: pos }, { ...l, poly: neg });
  }
  checkNoTear(out, f.step);
  return { layers: out, creases };
}

/** Records, for a reverse fold, the stretch of the spine (diagonal AC, parameter x) a moving front layer carries. */
function markSpine(moving: Layer, f: Fold, flips: [number, number][]) {
  if (!f.reverse || !moving.front) return;
  const p = moving.poly;
  for (let k = 0; k < p.length; k++) {
    const u = p[k], v = p[(k + 1) % p.length];
    if (Math.abs(u[0] - u[1]) <= EPS && Math.abs(v[0] - v[1]) <= EPS && Math.abs(u[0] - v[0]) > EPS) {
      flips.push([Math.min(u[0], v[0]), Math.max(u[0], v[0])]);
    }
  }
}

/** A flat folded state has no tears: every polygon corner is placed alike by every layer whose boundary holds it. */
function checkNoTear(layers: Layer[], step: string) {
  for (const l of layers) {
    for (const p of l.poly) {
      for (const m of layers) {
        if (m === l || !onBoundary(m.poly, p)) continue;
        const a = apply(l.map, p), b = apply(m.map, p);
        if (Math.hypot(a[0] - b[0], a[1] - b[1]) > 1e-9) throw new Error(`crane ${step}: the sheet tears at (${p})`);
      }
    }
  }
}

function onBoundary(poly: Point[], p: Point): boolean {
  for (let k = 0; k < poly.length; k++) {
    const u = poly[k], v = poly[(k + 1) % poly.length];
    const ex = v[0] - u[0], ey = v[1] - u[1], len = Math.hypot(ex, ey);
    const t = ((p[0] - u[0]) * ex + (p[1] - u[1]) * ey) / (len * len);
    if (t >= -1e-12 && t <= 1 + 1e-12 && Math.abs((p[0] - u[0]) * ey - (p[1] - u[1]) * ex) / len <= 1e-9) return true;
  }
  return false;
}

const leftOfAxis = (img: Point[]) => img.every((q) => q[1] >= q[0] - 1e-9);
const rightOfAxis = (img: Point[]) => img.every((q) => q[1] <= q[0] + 1e-9);

/** The steps after the bird base, in folding order (lines in the folded plane, see the header). */
export function craneSteps(): Fold[] {
  const tip: Point = [0, 0];
  const hinge: Point = [Math.SQRT1_2 / 2, Math.SQRT1_2 / 2]; // where the petal hinges cross the axis
  const outward = (l: Layer) => l.front; // front layers turn toward the viewer, back layers away
  const inward = (l: Layer) => !l.front;
  const steps: Fold[] = [];
  // Narrowing: each leg's outer edge (at 22.5° to the axis) goes to the axis, so the line bisects them: 45° ± 11.25°.
  // Every layer of that half on the outer side moves (the front petal's corner too: it is joined to the edge flap).
  for (const [half, front] of [['front', true], ['back', false]] as const) {
    steps.push({ step: `narrow neck ${half}`, at: tip, along: dir(56.25), moving: [0, 1], select: (l) => l.front === front, toward: outward });
    steps.push({ step: `narrow tail ${half}`, at: tip, along: dir(33.75), moving: [1, 0], select: (l) => l.front === front, toward: outward });
  }
  // Neck and tail: inside-reverse folds of the narrowed legs, each on its own side of the axis.
  steps.push({ step: 'reverse neck', at: hinge, along: dir(NECK_LINE_DEG), moving: tip, select: (_, img) => leftOfAxis(img), toward: inward, flap: 'neck', reverse: true });
  steps.push({ step: 'reverse tail', at: hinge, along: dir(90 - NECK_LINE_DEG), moving: tip, select: (_, img) => rightOfAxis(img), toward: inward, flap: 'tail', reverse: true });
  // Head: the neck now runs from the hinge point straight up (its tip at the hinge point + ½·(0, 1)).
  const neckTip: Point = [hinge[0], hinge[1] + 0.5];
  const s: Point = [neckTip[0], neckTip[1] - HEAD_LENGTH];
  steps.push({ step: 'reverse head', at: s, along: dir(HEAD_LINE_DEG), moving: neckTip, select: (l) => l.flap === 'neck', toward: inward, flap: 'neck', reverse: true });
  // Wings: the front wing comes down toward the viewer, the back one away; neck and tail stay inside.
  const w: Point = [WING_LINE_SUM / 2, WING_LINE_SUM / 2];
  for (const [half, front] of [['front', true], ['back', false]] as const) {
    steps.push({ step: `wing ${half}`, at: w, along: dir(-45), moving: [1, 1], select: (l) => l.front === front && !l.flap, toward: outward });
  }
  return steps;
}

/** Folds the whole sequence; returns the final layers and every crease made after the bird base. */
export function foldCrane(steps: readonly Fold[] = craneSteps()): { layers: Layer[]; creases: CraneCrease[]; spineFlips: [number, number][] } {
  let layers = birdBaseLayers();
  checkNoTear(layers, 'bird base');
  const creases: CraneCrease[] = [];
  const spineFlips: [number, number][] = [];
  for (const f of steps) {
    const r = fold(layers, f, spineFlips);
    layers = r.layers;
    creases.push(...r.creases);
  }
  return { layers, creases, spineFlips };
}

/** The diagonal AC split where reverse folds flipped it; each piece V, flipped once per reverse fold carrying it. */
function spineLines(flips: [number, number][]): Line[] {
  const ts = [...new Set([0, 1, ...flips.flat()].map((t) => Number(t.toFixed(12))))].sort((a, b) => a - b);
  const out: Line[] = [];
  for (let i = 0; i + 1 < ts.length; i++) {
    const mid = (ts[i] + ts[i + 1]) / 2;
    const n = flips.filter(([a, b]) => a <= mid && mid <= b).length;
    out.push(line([ts[i], ts[i]], [ts[i + 1], ts[i + 1]], (n % 2 ? 'M' : 'V') as Assignment));
  }
  return out;
}

/**
 * The bird base's lines (bases.ts, traditional assignment: kite creases mountain, the edge flaps outside) without
 * the diagonal AC, which spineLines draws.
 */
export function traditionalBirdBaseLines(): Line[] {
  const isAC = (l: Line) => key(l.a) === key(A) && key(l.b) === key(C);
  const all = birdBaseLines();
  const out = all.filter((l) => !isAC(l));
  if (out.length !== all.length - 1) throw new Error('crane: unexpected bird base lines');
  return out;
}

export function craneLines(): Line[] {
  const { creases, spineFlips } = foldCrane();
  return [...traditionalBirdBaseLines(), ...spineLines(spineFlips), ...creases.map((c) => line(c.a, c.b, c.assignment))];
}

export function crane(): FoldFile {
  return linesToFold(craneLines(), {
    title: 'Traditional crane (orizuru)',
    author: 'traditional (orizuru); crease pattern generated by Origami XR',
    description:
      'Bird base, legs narrowed front and back, neck and tail inside-reverse folded (45° off the body), head inside-reverse folded, wings folded down through the top of the body. Every crease is the preimage of a fold line, found by unfolding the sequence layer by layer; each interior vertex is flat-foldable on its own (the global layer order is not verified).',
  });
}
