import { describe, expect, it } from 'vitest';
import { GLB_CHUNK_BIN, GLB_CHUNK_JSON, GLB_MAGIC, meshToGlb } from '../../../app/export/glb';
import { randomMesh, SQUARE } from './meshFixtures';

/** Splits a GLB into its header fields and two chunks, checking the container rules of glTF 2.0 §4.4. */
function readGlb(buf: ArrayBuffer) {
  const view = new DataView(buf);
  const magic = view.getUint32(0, true);
  const version = view.getUint32(4, true);
  const length = view.getUint32(8, true);
  const jsonLen = view.getUint32(12, true);
  const jsonType = view.getUint32(16, true);
  const json = JSON.parse(new TextDecoder().decode(new Uint8Array(buf, 20, jsonLen)));
  const binOff = 20 + jsonLen;
  const binLen = view.getUint32(binOff, true);
  const binType = view.getUint32(binOff + 4, true);
  return { magic, version, length, jsonLen, jsonType, json, binOff: binOff + 8, binLen, binType };
}

describe('GLB export', () => {
  it('has the glTF magic, version 2, the true total length and 4-byte aligned JSON and BIN chunks', () => {
    const buf = meshToGlb(randomMesh(33, 41));
    const g = readGlb(buf);
    expect(g.magic).toBe(GLB_MAGIC);
    expect(String.fromCharCode(...new Uint8Array(buf, 0, 4))).toBe('glTF');
    expect(g.version).toBe(2);
    expect(g.length).toBe(buf.byteLength);
    expect(g.jsonType).toBe(GLB_CHUNK_JSON);
    expect(g.binType).toBe(GLB_CHUNK_BIN);
    expect(g.jsonLen % 4).toBe(0);
    expect(g.binLen % 4).toBe(0);
    expect(20 + g.jsonLen + 8 + g.binLen).toBe(buf.byteLength);
    expect(g.json.asset.version).toBe('2.0');
    expect(g.json.buffers[0].byteLength).toBe(g.binLen);
  });

  it('POSITION and indices read back through the accessors equal the given mesh (positions in float32)', () => {
    const mesh = randomMesh(60, 90);
    const buf = meshToGlb(mesh);
    const g = readGlb(buf);
    const prim = g.json.meshes[0].primitives[0];
    const posAcc = g.json.accessors[prim.attributes.POSITION];
    const idxAcc = g.json.accessors[prim.indices];
    expect(posAcc.count).toBe(60);
    expect(posAcc.type).toBe('VEC3');
    expect(idxAcc.count).toBe(270);
    const posView = g.json.bufferViews[posAcc.bufferView];
    const idxView = g.json.bufferViews[idxAcc.bufferView];
    const pos = new Float32Array(buf.slice(g.binOff + posView.byteOffset, g.binOff + posView.byteOffset + posView.byteLength));
    const idx = new Uint32Array(buf.slice(g.binOff + idxView.byteOffset, g.binOff + idxView.byteOffset + idxView.byteLength));
    for (let i = 0; i < 180; i++) expect(pos[i]).toBe(Math.fround(mesh.positions[i]));
    expect(Array.from(idx)).toEqual(Array.from(mesh.triangles));
    // min/max are required for POSITION and must bound the data.
    for (let k = 0; k < 3; k++) {
      const col = Array.from({ length: 60 }, (_, i) => pos[3 * i + k]);
      expect(posAcc.min[k]).toBe(Math.min(...col));
      expect(posAcc.max[k]).toBe(Math.max(...col));
    }
  });

  it('lays the sheet flat in glTF’s y-up frame: the node rotation takes the pattern normal +z to +y', () => {
    const g = readGlb(meshToGlb(SQUARE));
    const [x, y, z, w] = g.json.nodes[0].rotation;
    // Rotate (0, 0, 1) by the unit quaternion (x, y, z, w): v' = v + 2w(q×v) + 2q×(q×v).
    const q = [x, y, z];
    const cross = (a: number[], b: number[]) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    const v = [0, 0, 1];
    const t = cross(q, v).map((c) => 2 * c);
    const r = v.map((c, i) => c + w * t[i] + cross(q, t)[i]);
    expect(r[0]).toBeCloseTo(0, 12);
    expect(r[1]).toBeCloseTo(1, 12);
    expect(r[2]).toBeCloseTo(0, 12);
    expect(g.json.materials[0].doubleSided).toBe(true);
  });
});
