// The fold-anywhere blank square (patterns/generators/blankSquare.ts): its grid, and on the CPU solver a fold in half
// by two pins (one holding the left edge's middle, one carrying the right edge's middle over in a 160° arc about
// the centre line x = ½): in plastic hand mode it stays folded after release, creases set where it bent; with
// plasticity off the same fold springs back flat. Two point pins do not choose the fold line: the sheet bends
// across x = ½ … ¾ and crumples into a cone at each pin (a real hand holds a patch, not a point).
import { describe, expect, it } from 'vitest';
import type { CreasePattern } from '../../../app/fold/types.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { CREASE_FOLD } from '../../../app/model/types.ts';
import { blankSquare, blankVertex } from '../../../patterns/generators/blankSquare.ts';

const DEG = Math.PI / 180;
const N = 8;

describe('blankSquare', () => {
  it('is an n × n grid of cut cells: (n+1)² vertices, 2n² triangles, every interior edge a crease with no drive', () => {
    const f = blankSquare(N);
    expect(f.vertices_coords!.length).toBe((N + 1) ** 2);
    expect(f.faces_vertices!.length).toBe(2 * N * N);
    expect(f.edges_vertices!.length).toBe(2 * N * (N + 1) + N * N); // grid lines + one diagonal a cell
    expect(f.edges_assignment!.filter((a) => a === 'B').length).toBe(4 * N);
    expect(f.edges_assignment!.filter((a) => a === 'V').length).toBe(2 * N * (N + 1) + N * N - 4 * N);
    expect(new Set(f.edges_foldAngle)).toEqual(new Set([0]));
    expect(f.vertices_coords![blankVertex(N, N, N / 2)]).toEqual([1, 0.5]);
    const m = compileModel(f as unknown as CreasePattern);
    expect(Array.from(m.creaseKind).every((k) => k === CREASE_FOLD)).toBe(true);
    expect(() => blankSquare(0)).toThrow(/blankSquare: n must be a whole number in 1 … 200, got 0/);
  });
});

describe('blankSquare folded in half by two pins (CPU)', () => {
  const model = compileModel(blankSquare(N) as unknown as CreasePattern);
  const r = model.restPositions;
  const at = (x: ArrayLike<number>, k: number) => [x[3 * k], x[3 * k + 1], x[3 * k + 2]];
  const L = blankVertex(N, 0, N / 2), R = blankVertex(N, N, N / 2), C = blankVertex(N, N / 2, N / 2);
  const span = (x: ArrayLike<number>) => Math.hypot(...at(x, L).map((v, i) => v - at(x, R)[i]));
  const flat = span(r);

  function foldAndRelease(mode: 'off' | 'hand') {
    const s = new CpuSolver();
    s.load(model);
    s.setPlasticity({ mode, yieldDeg: 2 }); // the default yield (DEFAULT_YIELD_DEG)
    s.setFoldPercent(0);
    const c = at(r, C), radius = at(r, R)[0] - c[0];
    const hold = { node: L, x: r[3 * L], y: r[3 * L + 1], z: r[3 * L + 2] };
    for (let k = 1; k <= 16; k++) {
      const a = k * 10 * DEG;
      s.setPins([hold, { node: R, x: c[0] + radius * Math.cos(a), y: r[3 * R + 1], z: radius * Math.sin(a) }]);
      s.step(300);
    }
    s.step(3000);
    const held = span(s.positions) / flat;
    s.setPins([]);
    s.step(12000);
    return { held, after: span(s.positions) / flat, s };
  }

  it('hand mode: stays folded after release, with creases set sharply where it bent', () => {
    const { held, after, s } = foldAndRelease('hand');
    // Held: the pins are exact, so the span is the arc's closed form √((½ + ½cos160°)² + (½ sin160°)²) ≈ 0.17.
    expect(Math.abs(held - Math.hypot(0.5 + 0.5 * Math.cos(160 * DEG), 0.5 * Math.sin(160 * DEG)))).toBeLessThan(0.01);
    // Released: the run gives 0.20 (each set crease gives back at most the 2° yield); 0.3 is far from flat (1),
    // where the same fold with plasticity off ends (below).
    expect(after).toBeLessThan(0.3);
    const p = s.plasticAngles!;
    let c = 0;
    for (let k = 0; k < model.creaseCount; k++) if (Math.abs(p[k]) > Math.abs(p[c])) c = k;
    expect(Math.abs(p[c])).toBeGreaterThan(90 * DEG); // a sharp crease formed
  });

  it('plasticity off: the same fold springs back flat', () => {
    const { held, after } = foldAndRelease('off');
    expect(held).toBeLessThan(0.2);
    // 12000 steps of the overdamped fold modes leave far less than 1 % of the bend (the CPU run shows 1.000).
    expect(after).toBeGreaterThan(0.99);
  });
});
