// Wavefront OBJ of the folded sheet: one `v` per vertex (FOLD vertex order, so line k+1 of the vertices is
// FOLD vertex k) and one `f` per triangle (1-based). Numbers keep float32-and-better precision.
import { checkMesh, type MeshData } from './meshData';

export function meshToObj(mesh: MeshData, name = 'origami'): string {
  const { vertexCount, triangleCount } = checkMesh(mesh, 'OBJ export');
  const p = mesh.positions;
  const t = mesh.triangles;
  const lines: string[] = [`# Origami XR folded state: ${vertexCount} vertices, ${triangleCount} triangles`, `o ${name.replace(/\s+/g, '_')}`];
  for (let i = 0; i < vertexCount; i++) lines.push(`v ${num(p[3 * i])} ${num(p[3 * i + 1])} ${num(p[3 * i + 2])}`);
  for (let f = 0; f < triangleCount; f++) lines.push(`f ${t[3 * f] + 1} ${t[3 * f + 1] + 1} ${t[3 * f + 2] + 1}`);
  return lines.join('\n') + '\n';
}

/** Shortest decimal that reads back to the same double (JS number printing), never exponent-free garbage. */
function num(x: number): string {
  return Object.is(x, -0) ? '0' : String(x);
}
