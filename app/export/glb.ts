// Binary glTF 2.0 (.glb) of the folded sheet through three's GLTFExporter. Its binary path reads a Blob
// with FileReader, so this runs in the browser (node 20 has no FileReader); it is tested there.
//
// Colours as the app shows them. glTF has one colour per material and no "back face colour", so the paper is two
// primitives over one POSITION accessor: the triangles as they are with the front (cream) material and the same
// triangles wound the other way with the back (kami orange) one, both single-sided — a viewer culls whichever faces
// away, so each side shows its own colour and the coincident pair never fights for depth. No normals are written:
// glTF viewers then compute flat ones from the winding, which is right for both primitives. With strain colours
// (COLOR_0 per vertex) both sides show the strain, as in the app: one double-sided, white, vertex-coloured primitive.
import { BufferAttribute, BufferGeometry, Color, DoubleSide, FrontSide, Mesh, MeshStandardMaterial, type Side } from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { checkHexColor, DEFAULT_PAPER_COLORS, type PaperColors } from '../model/paperColors.ts';
import { checkMesh, type MeshData } from './meshData.ts';

export interface GlbOptions {
  /** Linear RGB per vertex (strainVertexColors): exported as COLOR_0 instead of the two paper colours. */
  vertexColors?: Float32Array;
  /** The two sides' colours (sRGB hex), as the view shows them; the default paper colours when absent. */
  colors?: PaperColors;
}

export async function meshToGlb(mesh: MeshData, name = 'origami', opts: GlbOptions = {}): Promise<ArrayBuffer> {
  const { vertexCount } = checkMesh(mesh, 'glTF export');
  if (vertexCount === 0) throw new Error('glTF export: the mesh has no vertices');
  const colors = opts.colors ?? DEFAULT_PAPER_COLORS;
  checkHexColor(colors.front, 'glTF export: the front colour');
  checkHexColor(colors.back, 'glTF export: the back colour');
  const m = paperMesh(mesh, opts.vertexColors, vertexCount, colors);
  m.name = name;
  // glTF is y-up: the node's −90° about x takes the pattern's +z to +y, laying the sheet flat without
  // touching the vertex data. trs keeps it a rotation rather than a matrix.
  m.rotation.x = -Math.PI / 2;
  const out = await new GLTFExporter().parseAsync(m, { binary: true, trs: true });
  if (!(out instanceof ArrayBuffer)) throw new Error('glTF export: the exporter returned JSON, not a binary file');
  return out;
}

function paperMesh(mesh: MeshData, colors: Float32Array | undefined, vertexCount: number, sides: PaperColors): Mesh {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(Float32Array.from(mesh.positions), 3));
  const tri = mesh.triangles;
  if (colors) {
    if (colors.length !== 3 * vertexCount) throw new Error(`glTF export: ${colors.length / 3} vertex colours for ${vertexCount} vertices`);
    geometry.setAttribute('color', new BufferAttribute(colors, 3));
    geometry.setIndex(new BufferAttribute(Uint32Array.from(tri), 1));
    const material = paper('paper (strain)', new Color(1, 1, 1), DoubleSide);
    material.vertexColors = true;
    return new Mesh(geometry, material);
  }
  const t = tri.length;
  const index = new Uint32Array(2 * t);
  for (let i = 0; i < t; i += 3) {
    index[i] = tri[i];
    index[i + 1] = tri[i + 1];
    index[i + 2] = tri[i + 2];
    // The back: the same triangle, wound the other way (its front faces the paper's back).
    index[t + i] = tri[i];
    index[t + i + 1] = tri[i + 2];
    index[t + i + 2] = tri[i + 1];
  }
  geometry.setIndex(new BufferAttribute(index, 1));
  geometry.addGroup(0, t, 0);
  geometry.addGroup(t, t, 1);
  return new Mesh(geometry, [paper('paper front', new Color(sides.front), FrontSide), paper('paper back', new Color(sides.back), FrontSide)]);
}

function paper(name: string, color: Color, side: Side): MeshStandardMaterial {
  const m = new MeshStandardMaterial({ color: color.clone(), side, metalness: 0, roughness: 0.9 });
  m.name = name;
  return m;
}
