import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { exportFile } from '../../../app/export/exportFile.ts';
import { importPattern } from '../../../app/fold/import.ts';
import { parseFold } from '../../../app/fold/parseFold.ts';
import { compileModel } from '../../../app/model/compile.ts';

const text = readFileSync(new URL('../../../patterns/library/waterbomb-base.fold', import.meta.url), 'utf8');
const cp = importPattern(text, { filename: 'waterbomb-base.fold' }).fold;
const model = compileModel(cp);
/** A made-up folded state: rest positions lifted by a known function of x, so every vertex is distinct. */
const positions = cp.vertices_coords.map(([x, y]) => [x, y, 0.25 * x * x - y]);

describe('exportFile', () => {
  it('folded FOLD: parses, keeps the crease pattern as frame 0 and the given positions as the folded frame', async () => {
    const f = await exportFile('fold', { pattern: cp, model, positions, baseName: 'waterbomb-base.fold' });
    expect(f.filename).toBe('waterbomb-base-folded.fold');
    const parsed = parseFold(f.data as string, f.filename).fold;
    expect(parsed.vertices_coords!.length).toBe(cp.vertices_coords.length);
    expect(parsed.edges_assignment).toEqual(cp.edges_assignment);
    const frame = parsed.file_frames![0];
    expect(frame.frame_classes).toEqual(['foldedForm']);
    expect(frame.vertices_coords).toEqual(positions);
  });

  it('folded FOLD: the folded frame is 3D and its edges_foldAngle is measured on the shape', async () => {
    // The valley fold (crease x = 0.5) with its right half turned up by 90° about the crease: a 90° valley.
    const valley = importPattern(readFileSync(new URL('../../../patterns/library/valley-fold.fold', import.meta.url), 'utf8'), { filename: 'v.fold' }).fold;
    const m = compileModel(valley);
    const turned = valley.vertices_coords.map(([x, y]) => (x > 0.5 ? [0.5, y, x - 0.5] : [x, y, 0]));
    const f = await exportFile('fold', { pattern: valley, model: m, positions: turned, baseName: 'v' });
    const frame = parseFold(f.data as string, f.filename).fold.file_frames![0];
    // Two half-planes meeting at the crease cannot cross: the exact judge finds no intersecting faces.
    expect(frame.frame_attributes).toEqual(['3D', 'nonSelfIntersecting']);
    valley.edges_assignment.forEach((a, i) => {
      const want = a === 'V' ? 90 : 0; // the crease 90°; borders are no crease, and the facet joins stay flat
      expect(Math.abs((frame.edges_foldAngle![i] ?? NaN) - want), `edge ${i} (${a})`).toBeLessThan(1e-9);
    });
  });

  it('folded FOLD: a flap pushed through the other half says selfIntersecting, never nonSelfIntersecting', async () => {
    // Valley fold (vertices 2, 3 are the free edge x = 1): the flap folded over, with its free edge tilted through
    // the left half. Edge 2–3 runs from (0.1, 0, 0.1) to (0.1, 1, −0.1), crossing z = 0 at (0.1, 0.5), inside the
    // left half (0 < x < 0.5) and off both of its possible diagonals (y = 2x, y = 1 − 2x).
    const valley = importPattern(readFileSync(new URL('../../../patterns/library/valley-fold.fold', import.meta.url), 'utf8'), { filename: 'v.fold' }).fold;
    const m = compileModel(valley);
    const through = valley.vertices_coords.map(([x, y]) => (x > 0.5 ? [0.1, y, 0.1 - 0.2 * y] : [x, y, 0]));
    const f = await exportFile('fold', { pattern: valley, model: m, positions: through, baseName: 'v' });
    const frame = parseFold(f.data as string, f.filename).fold.file_frames![0];
    expect(frame.frame_attributes).toEqual(['3D', 'selfIntersecting']);
    expect(frame.vertices_coords).toEqual(through);
  });

  // GLB needs FileReader (three's GLTFExporter), which node 20 lacks: tests/browser/export.test.ts checks it.
  it('OBJ/STL have one vertex per node and one triangle per model face', async () => {
    const obj = (await exportFile('obj', { pattern: cp, model, positions, baseName: 'wb' })).data as string;
    expect(obj.split('\n').filter((l) => l.startsWith('v ')).length).toBe(model.nodeCount);
    expect(obj.split('\n').filter((l) => l.startsWith('f ')).length).toBe(model.faceCount);
    const stl = (await exportFile('stl', { pattern: cp, model, positions, baseName: 'wb' })).data as ArrayBuffer;
    expect(new DataView(stl).getUint32(80, true)).toBe(model.faceCount);
    expect(stl.byteLength).toBe(84 + 50 * model.faceCount);
  });

  it('says what is missing rather than writing a broken file', async () => {
    await expect(exportFile('obj', { pattern: cp, model, baseName: 'wb' })).rejects.toThrow(/no positions/);
    await expect(exportFile('glb', { pattern: cp, model, positions: positions.slice(1), baseName: 'wb' })).rejects.toThrow(/positions for/);
    await expect(exportFile('stl', { pattern: cp, model, positions: positions.slice(1), baseName: 'wb' })).rejects.toThrow(/positions for/);
    await expect(exportFile('fold', { pattern: cp, model, positions: [[NaN, 0, 0], ...positions.slice(1)], baseName: 'wb' })).rejects.toThrow(/vertex 0/);
  });
});
