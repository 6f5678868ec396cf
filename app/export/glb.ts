// Binary glTF 2.0 (.glb) of the folded sheet through three's GLTFExporter. Its binary path reads a Blob
// with FileReader, so this runs in the browser (node 20 has no FileReader); it is tested there.
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import type { MeshData } from './meshData';
import { meshToThree } from './threeMesh';

export async function meshToGlb(mesh: MeshData, name = 'origami'): Promise<ArrayBuffer> {
  const m = meshToThree(mesh, 'glTF export', name);
  if (mesh.positions.length === 0) throw new Error('glTF export: the mesh has no vertices');
  // glTF is y-up: the node's −90° about x takes the pattern's +z to +y, laying the sheet flat without
  // touching the vertex data. trs keeps it a rotation rather than a matrix.
  m.rotation.x = -Math.PI / 2;
  const out = await new GLTFExporter().parseAsync(m, { binary: true, trs: true });
  if (!(out instanceof ArrayBuffer)) throw new Error('glTF export: the exporter returned JSON, not a binary file');
  return out;
}
