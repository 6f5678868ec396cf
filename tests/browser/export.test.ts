// Export buttons in the panel download files that parse: FOLD (parseFold), SVG (svgToFold), OBJ, STL (counts
// against the loaded model), GLB (container, counts, POSITION data, front/back materials, strain colours), a PNG
// screenshot, and the export options (scale, filename) on GLB/OBJ. One page for the file. Recording: record.test.ts.
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { parseFold } from '../../app/fold/parseFold.ts';
import { svgToFold } from '../../app/fold/svg.ts';
import { importPattern } from '../../app/fold/import.ts';
import { compileModel } from '../../app/model/compile.ts';
import { intersectingPairs } from '../../app/model/selfIntersection.ts';
import { strainVertexColors } from '../../app/export/strainColors.ts';
import { PAPER_BACK_HEX, PAPER_FRONT_HEX } from '../../app/model/paperColors.ts';
import { DEFAULT_STRAIN_CLIP } from '../../app/ui/viewStore.ts';
import { Color } from 'three';
import { setPaperColours } from './appPage.ts';
import { startHarness, type Harness, type TestPage } from './harness.ts';

let h: Harness;
let t: TestPage;

beforeAll(async () => {
  h = await startHarness();
  t = await h.openPage('/index.html?pattern=waterbomb-base&solver=gpu');
  await t.page.evaluate(() => window.origami!.ready());
  await t.page.evaluate(async () => {
    const o = window.origami!;
    await o.pause();
    await o.setFoldPercent(60);
    await o.step(1500);
  });
  // Open the collapsed export folder of the panel.
  await t.page.locator('#leva__root').getByText('export', { exact: true }).click();
});
afterAll(async () => {
  await h?.close();
});

/** glTF 2.0 §4.4: 12-byte header (magic 'glTF', version 2, total length), then a JSON chunk and a BIN chunk. */
function parseGlb(glb: Buffer) {
  expect(glb.subarray(0, 4).toString('latin1')).toBe('glTF');
  expect(glb.readUInt32LE(4)).toBe(2);
  expect(glb.readUInt32LE(8)).toBe(glb.length);
  const jsonLen = glb.readUInt32LE(12);
  expect(glb.subarray(16, 20).toString('latin1')).toBe('JSON');
  const json = JSON.parse(glb.subarray(20, 20 + jsonLen).toString('utf8'));
  const binLen = glb.readUInt32LE(20 + jsonLen);
  expect(glb.subarray(24 + jsonLen, 28 + jsonLen).toString('latin1')).toBe('BIN\0');
  expect(28 + jsonLen + binLen).toBe(glb.length);
  return { json, bin: glb.subarray(28 + jsonLen) };
}

/** An index accessor's values (UNSIGNED_SHORT 5123 or UNSIGNED_INT 5125, tightly packed). */
function readIndices(json: { accessors: any[]; bufferViews: any[] }, bin: Buffer, index: number): number[] {
  const acc = json.accessors[index];
  const view = json.bufferViews[acc.bufferView];
  const off = (view.byteOffset ?? 0) + (acc.byteOffset ?? 0);
  const size = acc.componentType === 5125 ? 4 : 2;
  const out: number[] = [];
  for (let i = 0; i < acc.count; i++) out.push(size === 4 ? bin.readUInt32LE(off + 4 * i) : bin.readUInt16LE(off + 2 * i));
  return out;
}

async function download(label: string): Promise<{ name: string; bytes: Buffer }> {
  const [dl] = await Promise.all([
    t.page.waitForEvent('download', { timeout: 30_000 }),
    t.page.locator('#leva__root').getByRole('button', { name: label, exact: true }).click(),
  ]);
  const path = await dl.path();
  return { name: dl.suggestedFilename(), bytes: readFileSync(path) };
}

describe('export', () => {
  test('folded FOLD parses and its folded frame is the solver state (positions()) vertex by vertex', async () => {
    const { name, bytes } = await download('folded FOLD');
    const pos = await t.page.evaluate(() => window.origami!.positions());
    expect(name).toBe('waterbomb-base-folded.fold');
    const fold = parseFold(bytes.toString('utf8'), name).fold;
    const frame = fold.file_frames![0].vertices_coords!;
    expect(frame.length).toBe(pos.length);
    // Paused: the state does not change between the export's read and ours; both are the same float32 values.
    frame.forEach((p, i) => expect(p).toEqual(pos[i]));
    // And it is folded: a 60 % waterbomb base leaves the plane.
    expect(Math.max(...frame.map((p) => Math.abs(p[2])))).toBeGreaterThan(0);
    expect(fold.edges_assignment!.filter((a) => a === 'M' || a === 'V').length).toBeGreaterThan(0);
    // The exact judge, here in node on the file's own coordinates, finds no crossing faces: the frame says so.
    const text = readFileSync(new URL('../../patterns/library/waterbomb-base.fold', import.meta.url), 'utf8');
    const faces = compileModel(importPattern(text, { filename: 'waterbomb-base.fold' }).fold).faces;
    expect(intersectingPairs(Float64Array.from(frame.flat()), faces)).toEqual([]);
    expect(fold.file_frames![0].frame_attributes).toEqual(['3D', 'nonSelfIntersecting']);
  });

  test('crease pattern SVG parses back to the same mountain and valley creases', async () => {
    const { name, bytes } = await download('crease pattern SVG');
    expect(name).toMatch(/\.svg$/);
    const back = svgToFold(bytes.toString('utf8'), { source: name }).fold;
    const original = parseFold(
      readFileSync(new URL('../../patterns/library/waterbomb-base.fold', import.meta.url), 'utf8'),
      'waterbomb-base.fold',
    ).fold;
    const count = (a: readonly string[], x: string) => a.filter((y) => y === x).length;
    for (const x of ['M', 'V']) expect(count(back.edges_assignment!, x)).toBe(count(original.edges_assignment!, x));
  });

  test('OBJ and STL have the model’s vertex and triangle counts', async () => {
    const stats = await t.page.evaluate(() => window.origami!.stats());
    const obj = (await download('OBJ')).bytes.toString('utf8');
    expect(obj.split('\n').filter((l) => l.startsWith('v ')).length).toBe(stats.nodes);
    expect(obj.split('\n').filter((l) => l.startsWith('f ')).length).toBe(stats.faces);
    const stl = (await download('STL')).bytes;
    expect(stl.readUInt32LE(80)).toBe(stats.faces);
    expect(stl.length).toBe(84 + 50 * stats.faces);
  });

  test('GLB (three’s GLTFExporter) is a valid glTF 2.0 container whose POSITION data is the solver state', async () => {
    const stats = await t.page.evaluate(() => window.origami!.stats());
    const pos = await t.page.evaluate(() => window.origami!.positions());
    const { json, bin } = parseGlb((await download('glTF (GLB)')).bytes);
    const prim = json.meshes[0].primitives[0];
    const posAcc = json.accessors[prim.attributes.POSITION];
    expect(posAcc.count).toBe(stats.nodes);
    expect(json.accessors[prim.indices].count).toBe(3 * stats.faces);
    // The stored floats are the float32 of positions() in FOLD vertex order (paused: same state as the export's).
    const view = json.bufferViews[posAcc.bufferView];
    const off = (view.byteOffset ?? 0) + (posAcc.byteOffset ?? 0);
    const stride = view.byteStride ?? 12;
    pos.forEach((p, i) => {
      for (let k = 0; k < 3; k++) expect(bin.readFloatLE(off + i * stride + 4 * k)).toBe(Math.fround(p[k]));
    });
    // glTF is y-up: the node rotation (unit quaternion) must take the pattern normal +z to +y.
    const node = json.nodes[json.scenes[json.scene ?? 0].nodes[0]];
    const [x, y, z, w] = node.rotation;
    const cross = (a: number[], b: number[]) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    const q = [x, y, z];
    const tv = cross(q, [0, 0, 1]).map((c) => 2 * c);
    const r = [0, 0, 1].map((c, i) => c + w * tv[i] + cross(q, tv)[i]);
    // The quaternion components are printed doubles of cos/sin 45°: the rotated vector is exact to ~1e-15.
    expect(r[0]).toBeCloseTo(0, 12);
    expect(r[1]).toBeCloseTo(1, 12);
    expect(r[2]).toBeCloseTo(0, 12);
  });

  test('GLB carries the front and back paper colours: two single-sided primitives, the back wound the other way', async () => {
    const stats = await t.page.evaluate(() => window.origami!.stats());
    const { json, bin } = parseGlb((await download('glTF (GLB)')).bytes);
    const prims = json.meshes[0].primitives;
    expect(prims.length).toBe(2);
    const [front, back] = prims;
    // One vertex list for both sides (same POSITION accessor), no shared normals to contradict either side.
    expect(back.attributes.POSITION).toBe(front.attributes.POSITION);
    expect(front.attributes.NORMAL).toBeUndefined();
    const fi = readIndices(json, bin, front.indices);
    const bi = readIndices(json, bin, back.indices);
    expect(fi.length).toBe(3 * stats.faces);
    expect(bi.length).toBe(fi.length);
    // Triangle by triangle, the back is the front with two corners swapped: the opposite winding, hence the
    // opposite flat normal, so a viewer culls exactly one of each coincident pair.
    for (let k = 0; k < fi.length; k += 3) expect([bi[k], bi[k + 1], bi[k + 2]]).toEqual([fi[k], fi[k + 2], fi[k + 1]]);
    const mf = json.materials[front.material];
    const mb = json.materials[back.material];
    // Single-sided (glTF's default, doubleSided absent or false): otherwise each would paint both sides.
    expect(mf.doubleSided ?? false).toBe(false);
    expect(mb.doubleSided ?? false).toBe(false);
    // glTF colours are linear: the app's paper colours through three's sRGB → linear, as GLTFExporter writes them.
    // Same double arithmetic on both sides of the exporter; 1e-9 only absorbs printing of the JSON numbers.
    const expectColor = (got: number[], want: Color) => [want.r, want.g, want.b].forEach((c, i) => expect(got[i]).toBeCloseTo(c, 9));
    expectColor(mf.pbrMetallicRoughness.baseColorFactor, new Color(PAPER_FRONT_HEX));
    expectColor(mb.pbrMetallicRoughness.baseColorFactor, new Color(PAPER_BACK_HEX));
  });

  test("GLB keeps the view's paper colours: set in the panel's view folder, they are the two materials' colours", async () => {
    const setColours = (front: string, back: string) => setPaperColours(t.page, front, back);
    // Open the collapsed view folder of the panel.
    await t.page.locator('#leva__root').getByText('view', { exact: true }).click();
    await setColours('#ff0000', '#0000ff');
    try {
      const { json } = parseGlb((await download('glTF (GLB)')).bytes);
      const [front, back] = json.meshes[0].primitives.map((p: { material: number }) => json.materials[p.material]);
      // Pure red and pure blue are (1, 0, 0) and (0, 0, 1) in linear RGB as in sRGB: no transfer function needed.
      expect(front.pbrMetallicRoughness.baseColorFactor.slice(0, 3)).toEqual([1, 0, 0]);
      expect(back.pbrMetallicRoughness.baseColorFactor.slice(0, 3)).toEqual([0, 0, 1]);
    } finally {
      await setColours(PAPER_FRONT_HEX, PAPER_BACK_HEX);
    }
  });

  test('GLB with strain shown: COLOR_0 per vertex is the strain ramp of the exported positions, on both sides', async () => {
    await t.page.evaluate(() => window.origami!.setStrain(true));
    const pos = await t.page.evaluate(() => window.origami!.positions());
    const { json, bin } = parseGlb((await download('glTF (GLB)')).bytes);
    await t.page.evaluate(() => window.origami!.setStrain(false));
    const prims = json.meshes[0].primitives;
    expect(prims.length).toBe(1);
    expect(json.materials[prims[0].material].doubleSided).toBe(true);
    const acc = json.accessors[prims[0].attributes.COLOR_0];
    expect(acc.count).toBe(pos.length);
    expect(acc.type).toBe('VEC3');
    const view = json.bufferViews[acc.bufferView];
    const off = (view.byteOffset ?? 0) + (acc.byteOffset ?? 0);
    const stride = view.byteStride ?? 12;
    // Oracle: the same ramp computed here in node (float64) from positions() and the library file's model; the
    // file stores float32 (ulp ≤ 6e-8 below 1) and Math.pow in the sRGB decode may differ by an ulp between V8s.
    const text = readFileSync(new URL('../../patterns/library/waterbomb-base.fold', import.meta.url), 'utf8');
    const model = compileModel(importPattern(text, { filename: 'waterbomb-base.fold' }).fold);
    const want = strainVertexColors(model, pos.flat(), DEFAULT_STRAIN_CLIP);
    const greens = new Set<number>();
    for (let v = 0; v < pos.length; v++) {
      for (let k = 0; k < 3; k++) expect(Math.abs(bin.readFloatLE(off + v * stride + 4 * k) - want[3 * v + k])).toBeLessThan(1e-6);
      greens.add(Math.round(want[3 * v + 1] * 1000));
    }
    // Not one flat colour: a 60 % waterbomb base strains its nodes unevenly.
    expect(greens.size).toBeGreaterThan(1);
  });

  test('PNG screenshot is a PNG of the canvas size with more than one colour', async () => {
    const { bytes } = await download('PNG screenshot');
    expect([...bytes.subarray(0, 8)]).toEqual([137, 80, 78, 71, 13, 10, 26, 10]);
    const size = await t.page.evaluate(() => {
      const c = document.querySelector('canvas')!;
      return [c.width, c.height];
    });
    expect([bytes.readUInt32BE(16), bytes.readUInt32BE(20)]).toEqual(size);
    // An empty (cleared) drawing buffer compresses to almost nothing; the rendered sheet does not.
    expect(bytes.length).toBeGreaterThan(5000);
  });

  test('export options: GLB POSITION and its accessor min/max scaled by the panel’s scale; the filename applied', async () => {
    await t.page.locator('#leva__root').getByText('export options', { exact: true }).click();
    const scale = t.page.locator('#leva__root input[id="export options.scale"]');
    const filename = t.page.locator('#leva__root input[id="export options.filename"]');
    await scale.fill('2.5');
    await scale.press('Enter');
    await filename.fill('my crane/v2');
    await filename.press('Enter');
    const pos = await t.page.evaluate(() => window.origami!.positions());
    const { name, bytes } = await download('glTF (GLB)');
    const obj = await download('OBJ');
    await scale.fill('1');
    await scale.press('Enter');
    await filename.fill('');
    await filename.press('Enter');
    // The rule: runs of characters other than letters, digits, '.', '-', '_' become one '_'.
    expect(name).toBe('my_crane_v2.glb');
    expect(obj.name).toBe('my_crane_v2.obj');
    const { json, bin } = parseGlb(bytes);
    const acc = json.accessors[json.meshes[0].primitives[0].attributes.POSITION];
    const view = json.bufferViews[acc.bufferView];
    const off = (view.byteOffset ?? 0) + (acc.byteOffset ?? 0);
    const stride = view.byteStride ?? 12;
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    pos.forEach((p, i) => {
      for (let k = 0; k < 3; k++) {
        const want = Math.fround(p[k] * 2.5);
        expect(bin.readFloatLE(off + i * stride + 4 * k)).toBe(want);
        lo[k] = Math.min(lo[k], want);
        hi[k] = Math.max(hi[k], want);
      }
    });
    expect(acc.min).toEqual(lo);
    expect(acc.max).toEqual(hi);
    expect(t.errors).toEqual([]);
  });
});
