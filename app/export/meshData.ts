// The one input every mesh exporter takes: positions (xyz per vertex, flat, pattern frame and units) and
// triangles (three vertex indices each, CCW seen from the front of the paper). Checked once, here, so bad
// data is reported in plain words before three's exporters see it.

export interface MeshData {
  /** x, y, z per vertex. */
  positions: ArrayLike<number>;
  /** Three vertex indices per triangle. */
  triangles: ArrayLike<number>;
}

/** Flattens `number[][]` (as window.origami.positions() returns) into xyz per vertex. */
export function flattenPositions(points: readonly (readonly number[])[]): Float64Array {
  const out = new Float64Array(3 * points.length);
  points.forEach((p, i) => {
    out[3 * i] = p[0];
    out[3 * i + 1] = p[1];
    out[3 * i + 2] = p[2];
  });
  return out;
}

/** Throws an Error naming the first bad vertex or triangle. */
export function checkMesh(mesh: MeshData, what: string): { vertexCount: number; triangleCount: number } {
  const { positions, triangles } = mesh;
  if (positions.length % 3 !== 0) throw new Error(`${what}: positions has ${positions.length} numbers, not 3 per vertex`);
  if (triangles.length % 3 !== 0) throw new Error(`${what}: triangles has ${triangles.length} indices, not 3 per triangle`);
  const vertexCount = positions.length / 3;
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i])) {
      throw new Error(`${what}: vertex ${Math.floor(i / 3)} has a non-finite coordinate (${String(positions[i])})`);
    }
  }
  for (let i = 0; i < triangles.length; i++) {
    const v = triangles[i];
    if (!Number.isInteger(v) || v < 0 || v >= vertexCount) {
      throw new Error(`${what}: triangle ${Math.floor(i / 3)} names vertex ${String(v)}, but there are ${vertexCount}`);
    }
  }
  return { vertexCount, triangleCount: triangles.length / 3 };
}
