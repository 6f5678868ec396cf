// Binary STL of the folded sheet (little-endian: 80-byte header, uint32 triangle count, then per triangle a
// unit normal, three vertices as float32 and a zero attribute word). Paper has no thickness, so the file is an
// open surface; slicers want a solid, but viewers and CAD take it as is.
import { checkMesh, triangleNormal, type MeshData } from './meshData';

export const STL_HEADER_BYTES = 80;
export const STL_TRIANGLE_BYTES = 50;

export function meshToStl(mesh: MeshData): ArrayBuffer {
  const { triangleCount } = checkMesh(mesh, 'STL export');
  const buf = new ArrayBuffer(STL_HEADER_BYTES + 4 + STL_TRIANGLE_BYTES * triangleCount);
  const view = new DataView(buf);
  const header = 'Origami XR folded state (binary STL)';
  for (let i = 0; i < header.length; i++) view.setUint8(i, header.charCodeAt(i));
  view.setUint32(STL_HEADER_BYTES, triangleCount, true);
  const n = new Float64Array(3);
  const p = mesh.positions;
  let off = STL_HEADER_BYTES + 4;
  for (let f = 0; f < triangleCount; f++) {
    triangleNormal(mesh, f, n);
    view.setFloat32(off, n[0], true);
    view.setFloat32(off + 4, n[1], true);
    view.setFloat32(off + 8, n[2], true);
    off += 12;
    for (let c = 0; c < 3; c++) {
      const v = 3 * mesh.triangles[3 * f + c];
      view.setFloat32(off, p[v], true);
      view.setFloat32(off + 4, p[v + 1], true);
      view.setFloat32(off + 8, p[v + 2], true);
      off += 12;
    }
    view.setUint16(off, 0, true);
    off += 2;
  }
  return buf;
}
