import { describe, expect, it } from 'vitest';
import { meshToStl } from '../../../app/export/stl.ts';
import type { MeshData } from '../../../app/export/meshData.ts';
import { foldedSquare, randomMesh, SQUARE } from './meshFixtures.ts';

// Binary STL layout (little-endian): 80-byte header, uint32 triangle count, then 50 bytes per triangle.
const STL_HEADER_BYTES = 80;
const STL_TRIANGLE_BYTES = 50;

/** Reads a binary STL (test's own reader): normal and three vertices per triangle. */
/** −0 and +0 are the same normal component (three's cross product can give −0); the test compares vectors. */
const unsignedZero = (n: number[]) => n.map((c) => c + 0);

function readStl(buf: ArrayBuffer): { n: number[]; v: number[][] }[] {
  const view = new DataView(buf);
  const count = view.getUint32(STL_HEADER_BYTES, true);
  const out = [];
  for (let t = 0; t < count; t++) {
    const o = STL_HEADER_BYTES + 4 + t * STL_TRIANGLE_BYTES;
    const f = (k: number) => view.getFloat32(o + 4 * k, true);
    out.push({ n: [f(0), f(1), f(2)], v: [[f(3), f(4), f(5)], [f(6), f(7), f(8)], [f(9), f(10), f(11)]] });
  }
  return out;
}

describe('STL export', () => {
  it('is 84 + 50·n bytes with the triangle count in the header', () => {
    const mesh = randomMesh(50, 77);
    const buf = meshToStl(mesh);
    expect(buf.byteLength).toBe(84 + 50 * 77);
    expect(new DataView(buf).getUint32(80, true)).toBe(77);
  });

  it('flat CCW square: both normals are exactly +z', () => {
    for (const t of readStl(meshToStl(SQUARE))) expect(unsignedZero(t.n)).toEqual([0, 0, 1]);
  });

  it('square folded 90° on its diagonal: the standing flap has the closed-form normal (1, −1, 0)/√2', () => {
    const [a, b] = readStl(meshToStl(foldedSquare()));
    expect(unsignedZero(a.n)).toEqual([0, 0, 1]);
    // Triangle (0, 2, 3) with 2 = (1,1,0), 3 = (½,½,√½): (2−0)×(3−0) = (√½, −√½, 0), unit (√½, −√½, 0).
    // float32 of √½ is good to ~6e-8.
    expect(b.n[0]).toBeCloseTo(Math.SQRT1_2, 6);
    expect(b.n[1]).toBeCloseTo(-Math.SQRT1_2, 6);
    expect(b.n[2]).toBeCloseTo(0, 7);
  });

  it('vertices are the given positions in float32, normals unit length and perpendicular to the triangle', () => {
    const mesh: MeshData = randomMesh(120, 200);
    const tris = readStl(meshToStl(mesh));
    expect(tris.length).toBe(200);
    tris.forEach((t, i) => {
      for (let c = 0; c < 3; c++) {
        const v = mesh.triangles[3 * i + c];
        for (let k = 0; k < 3; k++) expect(t.v[c][k]).toBe(Math.fround(mesh.positions[3 * v + k]));
      }
      const len = Math.hypot(...t.n);
      // Float32 storage of a unit vector: each component off by ≤ 6e-8 relative, so |n| within 1e-6 of 1.
      expect(Math.abs(len - 1)).toBeLessThan(1e-6);
      // Perpendicular to both edges, relative to the edge lengths: float32 vertices limit it to ~1e-6;
      // 1e-4 leaves room for near-degenerate random slivers.
      for (const [p, q] of [[0, 1], [0, 2]]) {
        const e = [0, 1, 2].map((k) => t.v[q][k] - t.v[p][k]);
        const el = Math.hypot(...e);
        if (el > 0) expect(Math.abs(e[0] * t.n[0] + e[1] * t.n[1] + e[2] * t.n[2]) / el).toBeLessThan(1e-4);
      }
    });
  });
});
