// Binary glTF 2.0 (.glb) of the folded sheet, written directly (no DOM, so node can run and test it):
// one mesh, float32 POSITION (pattern frame, the file's units), uint32 indices, a double-sided paper material.
// glTF is y-up; the node's rotation (−90° about x) lays the sheet flat without touching the vertex data.
import { checkMesh, type MeshData } from './meshData';

export const GLB_MAGIC = 0x46546c67; // 'glTF'
export const GLB_CHUNK_JSON = 0x4e4f534a; // 'JSON'
export const GLB_CHUNK_BIN = 0x004e4942; // 'BIN\0'

const ARRAY_BUFFER = 34962;
const ELEMENT_ARRAY_BUFFER = 34963;
const FLOAT = 5126;
const UNSIGNED_INT = 5125;
const TRIANGLES = 4;

export interface GlbOptions {
  name?: string;
  /** Linear RGB 0..1 of the paper (front colour; the back shares it: glTF has one colour per material). */
  color?: [number, number, number];
}

export function meshToGlb(mesh: MeshData, opts: GlbOptions = {}): ArrayBuffer {
  const { vertexCount, triangleCount } = checkMesh(mesh, 'glTF export');
  const posBytes = 12 * vertexCount;
  const idxBytes = 12 * triangleCount;
  const binLength = posBytes + idxBytes; // both multiples of 4: no padding between them
  const bin = new ArrayBuffer(binLength);
  const pos = new Float32Array(bin, 0, 3 * vertexCount);
  for (let i = 0; i < 3 * vertexCount; i++) pos[i] = mesh.positions[i];
  const idx = new Uint32Array(bin, posBytes, 3 * triangleCount);
  for (let i = 0; i < 3 * triangleCount; i++) idx[i] = mesh.triangles[i];
  // Accessor bounds are required for POSITION; taken from the float32 values actually stored.
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < vertexCount; i++) {
    for (let k = 0; k < 3; k++) {
      const v = pos[3 * i + k];
      if (v < min[k]) min[k] = v;
      if (v > max[k]) max[k] = v;
    }
  }
  if (vertexCount === 0) throw new Error('glTF export: the mesh has no vertices');
  const [r, g, b] = opts.color ?? [0.9, 0.86, 0.78];
  const json = {
    asset: { version: '2.0', generator: 'Origami XR' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0, name: opts.name ?? 'origami', rotation: [-Math.SQRT1_2, 0, 0, Math.SQRT1_2] }],
    meshes: [{ name: opts.name ?? 'origami', primitives: [{ attributes: { POSITION: 0 }, indices: 1, material: 0, mode: TRIANGLES }] }],
    materials: [
      { name: 'paper', doubleSided: true, pbrMetallicRoughness: { baseColorFactor: [r, g, b, 1], metallicFactor: 0, roughnessFactor: 0.9 } },
    ],
    buffers: [{ byteLength: binLength }],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: posBytes, target: ARRAY_BUFFER },
      { buffer: 0, byteOffset: posBytes, byteLength: idxBytes, target: ELEMENT_ARRAY_BUFFER },
    ],
    accessors: [
      { bufferView: 0, componentType: FLOAT, count: vertexCount, type: 'VEC3', min, max },
      { bufferView: 1, componentType: UNSIGNED_INT, count: 3 * triangleCount, type: 'SCALAR' },
    ],
  };
  const jsonBytes = new TextEncoder().encode(JSON.stringify(json));
  const jsonPadded = pad4(jsonBytes.length);
  const total = 12 + 8 + jsonPadded + 8 + binLength;
  const out = new ArrayBuffer(total);
  const view = new DataView(out);
  const bytes = new Uint8Array(out);
  view.setUint32(0, GLB_MAGIC, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonPadded, true);
  view.setUint32(16, GLB_CHUNK_JSON, true);
  bytes.set(jsonBytes, 20);
  // The spec pads the JSON chunk with spaces.
  bytes.fill(0x20, 20 + jsonBytes.length, 20 + jsonPadded);
  const binStart = 20 + jsonPadded;
  view.setUint32(binStart, binLength, true);
  view.setUint32(binStart + 4, GLB_CHUNK_BIN, true);
  bytes.set(new Uint8Array(bin), binStart + 8);
  return out;
}

function pad4(n: number): number {
  return (n + 3) & ~3;
}
