import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { exportFile } from '../../../app/export/exportFile';
import { importPattern } from '../../../app/fold/import';
import { parseFold } from '../../../app/fold/parseFold';
import { compileModel } from '../../../app/model/compile';

const text = readFileSync(new URL('../../../patterns/library/waterbomb-base.fold', import.meta.url), 'utf8');
const cp = importPattern(text, { filename: 'waterbomb-base.fold' }).fold;
const model = compileModel(cp);
/** A made-up folded state: rest positions lifted by a known function of x, so every vertex is distinct. */
const positions = cp.vertices_coords.map(([x, y]) => [x, y, 0.25 * x * x - y]);

describe('exportFile', () => {
  it('folded FOLD: parses, keeps the crease pattern as frame 0 and the given positions as the folded frame', () => {
    const f = exportFile('fold', { pattern: cp, model, positions, baseName: 'waterbomb-base.fold' });
    expect(f.filename).toBe('waterbomb-base-folded.fold');
    const parsed = parseFold(f.data as string, f.filename).fold;
    expect(parsed.vertices_coords!.length).toBe(cp.vertices_coords.length);
    expect(parsed.edges_assignment).toEqual(cp.edges_assignment);
    const frame = parsed.file_frames![0];
    expect(frame.frame_classes).toEqual(['foldedForm']);
    expect(frame.vertices_coords).toEqual(positions);
  });

  it('OBJ/STL/GLB have one vertex per node and one triangle per model face', () => {
    const obj = exportFile('obj', { pattern: cp, model, positions, baseName: 'wb' }).data as string;
    expect(obj.split('\n').filter((l) => l.startsWith('v ')).length).toBe(model.nodeCount);
    expect(obj.split('\n').filter((l) => l.startsWith('f ')).length).toBe(model.faceCount);
    const stl = exportFile('stl', { pattern: cp, model, positions, baseName: 'wb' }).data as ArrayBuffer;
    expect(new DataView(stl).getUint32(80, true)).toBe(model.faceCount);
    const glb = exportFile('glb', { pattern: cp, model, positions, baseName: 'wb' });
    expect(glb.filename).toBe('wb.glb');
    expect(new DataView(glb.data as ArrayBuffer).getUint32(0, true)).toBe(0x46546c67);
  });

  it('says what is missing rather than writing a broken file', () => {
    expect(() => exportFile('obj', { pattern: cp, model, baseName: 'wb' })).toThrow(/no positions/);
    expect(() => exportFile('stl', { pattern: cp, model, positions: positions.slice(1), baseName: 'wb' })).toThrow(/positions for/);
    expect(() => exportFile('fold', { pattern: cp, model, positions: [[NaN, 0, 0], ...positions.slice(1)], baseName: 'wb' })).toThrow(/vertex 0/);
  });
});
