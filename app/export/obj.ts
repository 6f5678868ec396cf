// Wavefront OBJ of the folded sheet through three's OBJExporter: one `v` per vertex in FOLD vertex order
// (line k+1 of the vertices is FOLD vertex k, float32 values) and one `f` per triangle (1-based).
import { OBJExporter } from 'three/examples/jsm/exporters/OBJExporter.js';
import type { MeshData } from './meshData.ts';
import { meshToThree } from './threeMesh.ts';

export function meshToObj(mesh: MeshData, name = 'origami'): string {
  return new OBJExporter().parse(meshToThree(mesh, 'OBJ export', name));
}
