import { describe, expect, it } from 'vitest';
import { meshToObj } from '../../../app/export/obj.ts';
import { randomMesh, SQUARE } from './meshFixtures.ts';

/** A minimal OBJ reader written for the test: v and f lines only, f indices 1-based (plain or v/vt/vn). */
function readObj(text: string): { v: number[][]; f: number[][] } {
  const v: number[][] = [];
  const f: number[][] = [];
  for (const line of text.split('\n')) {
    const w = line.trim().split(/\s+/);
    if (w[0] === 'v') v.push(w.slice(1).map(Number));
    else if (w[0] === 'f') f.push(w.slice(1).map((s) => parseInt(s.split('/')[0], 10) - 1));
  }
  return { v, f };
}

describe('OBJ export', () => {
  it('has one v per vertex and one f per triangle, 1-based, for the unit square', () => {
    const { v, f } = readObj(meshToObj(SQUARE));
    expect(v).toEqual([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]);
    expect(f).toEqual([[0, 1, 2], [0, 2, 3]]);
  });

  // three's exporter reads float32 vertex data and prints each value's shortest round-trip decimal, so the
  // file holds exactly the float32 of each given coordinate.
  it('coordinates read back as exactly the float32 of the given positions and faces keep their vertex order', () => {
    const mesh = randomMesh(200, 300);
    const { v, f } = readObj(meshToObj(mesh));
    expect(v.length).toBe(200);
    expect(f.length).toBe(300);
    for (let i = 0; i < 200; i++) for (let k = 0; k < 3; k++) expect(v[i][k]).toBe(Math.fround(mesh.positions[3 * i + k]));
    for (let t = 0; t < 300; t++) for (let k = 0; k < 3; k++) expect(f[t][k]).toBe(mesh.triangles[3 * t + k]);
  });

  it('names the bad vertex or triangle instead of writing a broken file', () => {
    expect(() => meshToObj({ positions: [0, 0, 0, NaN, 0, 0, 1, 1, 0], triangles: [0, 1, 2] })).toThrow(/vertex 1 .*non-finite/);
    expect(() => meshToObj({ positions: [0, 0, 0, 1, 0, 0, 1, 1, 0], triangles: [0, 1, 3] })).toThrow(/triangle 0 names vertex 3/);
    expect(() => meshToObj({ positions: [0, 0], triangles: [] })).toThrow(/not 3 per vertex/);
  });
});
