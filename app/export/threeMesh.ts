// The folded sheet as a plain three.js mesh, the input three's OBJ and STL exporters take (glb.ts builds its own,
// two-sided one):
// positions in FOLD vertex order as float32 (what the solver holds), the model's triangle index, and a
// double-sided paper material. The mesh data is checked first so bad input fails with a named element.
import { BufferAttribute, BufferGeometry, Color, DoubleSide, Mesh, MeshStandardMaterial } from 'three';
import { PAPER_FRONT_HEX } from '../model/paperColors.ts';
import { checkMesh, type MeshData } from './meshData.ts';

export function meshToThree(mesh: MeshData, what: string, name = 'origami'): Mesh {
  checkMesh(mesh, what);
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(Float32Array.from(mesh.positions), 3));
  geometry.setIndex(new BufferAttribute(Uint32Array.from(mesh.triangles), 1));
  // OBJ (no .mtl written) and STL carry no colour: the front colour is a placeholder.
  const material = new MeshStandardMaterial({ color: new Color(PAPER_FRONT_HEX), side: DoubleSide, metalness: 0, roughness: 0.9 });
  const out = new Mesh(geometry, material);
  out.name = name;
  return out;
}
