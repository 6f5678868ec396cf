// The traditional bases against the Origami Simulator base patterns (reference data by other people, compared
// only) and, for the bird base, against the crane folded from it: same crease lines, same M/V where they coincide.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import type { CreasePattern } from '../../../app/fold/types.ts';
import { type Seg, compareLines, mergeCollinear, normalisedCreases } from './compareLines.ts';
import { ORIGAMI_SIMULATOR_DIR } from '../../fixtures/reference.ts';

const HERE = dirname(fileURLToPath(import.meta.url));
const LIB = join(HERE, '../../../patterns/library');
const REF = join(ORIGAMI_SIMULATOR_DIR, 'Bases');
const load = (dir: string, name: string) => importPattern(readFileSync(join(dir, name), 'utf8'), { filename: name }).fold;
const lines = (f: CreasePattern, flipY = false) => mergeCollinear(normalisedCreases(f, flipY));
// The SVGs are drawn on a 2016 px square with points rounded to the grid: their bird-base kite points sit at
// 432/2016 = 0.2143 of the side instead of tan(22.5°)/2 = 0.2071 (0.007 off). Distinct crease ends in these
// bases are ≥ 0.05 apart, so 0.01 cannot pair the wrong lines.
const TOL = 0.01;
const T = Math.SQRT2 - 1;
const isKite = (s: Seg) => {
  const corner = (p: readonly number[]) => (p[0] === 0 || p[0] === 1) && (p[1] === 0 || p[1] === 1);
  const kitePt = (p: readonly number[]) =>
    [[0.5, T / 2], [0.5, 1 - T / 2], [T / 2, 0.5], [1 - T / 2, 0.5]].some((k) => Math.hypot(p[0] - k[0], p[1] - k[1]) < 1e-9);
  return (corner(s.a) && kitePt(s.b)) || (corner(s.b) && kitePt(s.a));
};

describe('bases against the Origami Simulator patterns (best of the 8 square symmetries and a global M↔V swap)', () => {
  it('square base: all 3 lines coincide, same M/V', () => {
    const c = compareLines(lines(load(LIB, 'square-base.fold')), lines(load(REF, 'squareBase.svg'), true), TOL);
    expect([c.ours, c.theirs, c.agree, c.disagree.length]).toEqual([3, 3, 3, 0]);
  });

  it('waterbomb base: our 3 lines agree; the reference also half-folds the other book fold (flat in ours)', () => {
    const c = compareLines(lines(load(LIB, 'waterbomb-base.fold')), lines(load(REF, 'waterbombBase.svg'), true), TOL);
    expect([c.ours, c.agree, c.disagree.length, c.theirsOnly.length]).toEqual([3, 3, 0, 1]);
  });

  it('bird base: all 11 shared lines agree, kite creases included (the valley-kite version disagrees on 3 or 8)', () => {
    const ours = lines(load(LIB, 'bird-base.fold'));
    const ref = lines(load(REF, 'birdBase.svg'), true);
    const c = compareLines(ours, ref, TOL);
    // Shared: 8 kite creases, the 2 inner midlines (merged through the centre), the diagonal AC. Ours only: the 2
    // petal hinges; the reference's only: the outer midlines and the diagonal BD (it folds the base another way).
    expect([c.ours, c.theirs, c.matched, c.agree, c.disagree.length, c.oursOnly.length]).toEqual([13, 16, 11, 11, 0, 2]);
    expect(ours.filter(isKite).map((s) => s.asg)).toEqual(Array(8).fill('M'));
    // Teeth: the kite creases valley (the earlier bases.ts) cannot agree everywhere, whichever side is up.
    const valley = ours.map((s) => (isKite(s) ? { ...s, asg: 'V' as const } : s));
    const w = compareLines(valley, ref, TOL);
    expect(w.matched).toBe(11);
    expect(w.disagree.length).toBe(3); // best case: all swapped, so the midlines and AC disagree instead
  });
});

describe('frog base', () => {
  const frog = () => lines(load(LIB, 'frog-base.fold'));
  const ref = () => lines(load(REF, 'frogBase.svg'), true);

  it('agrees with the Origami Simulator frog base on every shared line (31 of 31); only its diagonal BD is not ours', () => {
    const c = compareLines(frog(), ref(), TOL);
    // Ours: 8 kites, 4 squash lines through O, 8 K-to-edge-midpoint, 8 K-to-edge, 2 midlines, diagonal AC. The
    // reference also folds BD, which makes its 16-crease centre break Maekawa (8 M / 8 V); ours leaves BD flat.
    expect([c.ours, c.theirs, c.matched, c.agree, c.disagree.length, c.oursOnly.length]).toEqual([31, 32, 31, 31, 0, 0]);
    const bd = c.theirsOnly.map((s) => [s.a, s.b].map((p) => p.map((v) => Math.round(v * 100) / 100)));
    expect(bd).toHaveLength(1);
    expect(bd[0].flat().sort()).toEqual([0, 0, 1, 1]); // a corner-to-corner line
  });

  it('teeth: valley kite creases (as the earlier search gave 7 of 8) cannot agree everywhere, whichever side is up', () => {
    const isFrogKite = (s: Seg) => {
      const corner = (p: readonly number[]) => (p[0] === 0 || p[0] === 1) && (p[1] === 0 || p[1] === 1);
      const len = Math.hypot(s.a[0] - s.b[0], s.a[1] - s.b[1]);
      // Kite: corner to K, length √((1 − √½)/2) = sin 22.5° = 0.3827; the merged diagonal from a corner is √2.
      return (corner(s.a) || corner(s.b)) && Math.abs(len - Math.sin(Math.PI / 8)) < 1e-9;
    };
    const ours = frog();
    expect(ours.filter(isFrogKite).map((s) => s.asg)).toEqual(Array(8).fill('M'));
    const w = compareLines(ours.map((s) => (isFrogKite(s) ? { ...s, asg: 'V' as const } : s)), ref(), TOL);
    expect(w.matched).toBe(31);
    expect(w.disagree.length).toBe(8);
  });

  it('is symmetric under the half turn (every crease maps onto a crease with the same M/V)', () => {
    const segs = normalisedCreases(load(LIB, 'frog-base.fold'), false);
    // 12-decimal coordinates in the file: 1e-9 is far above their rounding.
    const same = (p: readonly number[], q: readonly number[]) => Math.hypot(p[0] - q[0], p[1] - q[1]) < 1e-9;
    for (const s of segs) {
      const a = [1 - s.a[0], 1 - s.a[1]], b = [1 - s.b[0], 1 - s.b[1]];
      const img = segs.find((t) => (same(a, t.a) && same(b, t.b)) || (same(a, t.b) && same(b, t.a)));
      expect(img, `half-turn image of (${s.a})–(${s.b})`).toBeDefined();
      expect(img!.asg).toBe(s.asg);
    }
    expect(segs.length).toBeGreaterThanOrEqual(31);
  });
});

describe('bird base inside the crane', () => {
  it('every bird-base crease lies on a crane crease with the same M/V (the spine AC excepted: reverse folds flip it)', () => {
    const bird = normalisedCreases(load(LIB, 'bird-base.fold'), false);
    const crane = normalisedCreases(load(LIB, 'crane.fold'), false);
    const onAC = (s: Seg) => Math.abs(s.a[0] - s.a[1]) < 1e-9 && Math.abs(s.b[0] - s.b[1]) < 1e-9;
    let checked = 0;
    for (const s of bird.filter((x) => !onAC(x))) {
      for (const t of [0.25, 0.5, 0.75]) {
        const p = [s.a[0] + t * (s.b[0] - s.a[0]), s.a[1] + t * (s.b[1] - s.a[1])];
        const hit = crane.find((c) => {
          const d = [c.b[0] - c.a[0], c.b[1] - c.a[1]], L = Math.hypot(d[0], d[1]);
          const along = ((p[0] - c.a[0]) * d[0] + (p[1] - c.a[1]) * d[1]) / L;
          // Both files carry 12-decimal coordinates: 1e-9 is far above their rounding.
          return Math.abs((p[0] - c.a[0]) * d[1] - (p[1] - c.a[1]) * d[0]) / L < 1e-9 && along > -1e-9 && along < L + 1e-9;
        });
        expect(hit, `a crane crease through (${p})`).toBeDefined();
        expect(hit!.asg, `crane M/V at (${p})`).toBe(s.asg);
        checked++;
      }
    }
    // 4 inner midline pieces, 8 kites, 2 hinges, each cut by the crane's later folds at most into a few pieces.
    expect(checked).toBeGreaterThanOrEqual(3 * 14);
  });
});
