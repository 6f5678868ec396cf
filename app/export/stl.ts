// Binary STL of the folded sheet through three's STLExporter (a unit normal and three float32 vertices per
// triangle). Paper has no thickness, so the file is an open surface; slicers want a solid, viewers and CAD
// take it as is.
import { STLExporter } from 'three/examples/jsm/exporters/STLExporter.js';
import type { MeshData } from './meshData.ts';
import { meshToThree } from './threeMesh.ts';

export function meshToStl(mesh: MeshData): ArrayBuffer {
  return new STLExporter().parse(meshToThree(mesh, 'STL export'), { binary: true }).buffer;
}
