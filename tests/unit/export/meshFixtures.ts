// Small meshes for the exporter tests, with geometry known in closed form.
import type { MeshData } from '../../../app/export/meshData.ts';

/** A unit square in the z = 0 plane, two CCW triangles: both normals are +z exactly. */
export const SQUARE: MeshData = {
  positions: [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0],
  triangles: [0, 1, 2, 0, 2, 3],
};

/** A square folded 90° along its diagonal 0–2: triangle 0 stays in z = 0, triangle 1 stands in the plane x = y. */
export function foldedSquare(): MeshData {
  const h = Math.SQRT1_2;
  return {
    // Vertex 3 rotates about the diagonal from (0, 1, 0) to (0.5, 0.5, h).
    positions: [0, 0, 0, 1, 0, 0, 1, 1, 0, 0.5, 0.5, h],
    triangles: [0, 1, 2, 0, 2, 3],
  };
}

/** Deterministic pseudo-random mesh (LCG) with awkward coordinates: negatives, tiny and large magnitudes. */
export function randomMesh(nv: number, nt: number, seed = 7): MeshData {
  let s = seed >>> 0;
  const rnd = () => ((s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32);
  const positions = new Float64Array(3 * nv);
  for (let i = 0; i < positions.length; i++) positions[i] = (rnd() - 0.5) * 10 ** Math.floor(rnd() * 6 - 2);
  const triangles = new Uint32Array(3 * nt);
  for (let t = 0; t < nt; t++) {
    // Three distinct vertices per triangle.
    const a = Math.floor(rnd() * nv);
    const b = (a + 1 + Math.floor(rnd() * (nv - 2))) % nv;
    let c = (b + 1 + Math.floor(rnd() * (nv - 2))) % nv;
    if (c === a) c = (c + 1) % nv === b ? (c + 2) % nv : (c + 1) % nv;
    triangles.set([a, b, c], 3 * t);
  }
  return { positions, triangles };
}
