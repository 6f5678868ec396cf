// Export options (scale, units, filename) on the OBJ and STL files: coordinates against the unscaled export and
// against the input positions × the factor computed here from the sheet's size; the filename rule.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { exportFile } from '../../../app/export/exportFile.ts';
import { exportScaleFactor, sanitiseFileBase, type ExportOptions } from '../../../app/export/exportOptions.ts';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import type { CreasePattern } from '../../../app/fold/types.ts';

const text = readFileSync(new URL('../../../patterns/library/waterbomb-base.fold', import.meta.url), 'utf8');
const cp = importPattern(text, { filename: 'waterbomb-base.fold' }).fold;
const model = compileModel(cp);
const positions = cp.vertices_coords.map(([x, y]) => [x, y, 0.25 * x * x - y]);
/** The rest sheet's largest side, pattern units, measured here from the file's coordinates. */
const side = Math.max(
  ...[0, 1].map((k) => Math.max(...cp.vertices_coords.map((p) => p[k])) - Math.min(...cp.vertices_coords.map((p) => p[k]))),
);

const objVertices = (obj: string) =>
  obj
    .split('\n')
    .filter((l) => l.startsWith('v '))
    .map((l) => l.slice(2).trim().split(/\s+/).map(Number));
const stlVertices = (stl: ArrayBuffer) => {
  const v = new DataView(stl);
  const out: number[] = [];
  for (let t = 0; t < v.getUint32(80, true); t++) for (let k = 0; k < 9; k++) out.push(v.getFloat32(84 + 50 * t + 12 + 4 * k, true));
  return out;
};
const obj = async (options?: ExportOptions) => (await exportFile('obj', { pattern: cp, model, positions, baseName: 'wb', options })).data as string;
const stl = async (options?: ExportOptions) => (await exportFile('stl', { pattern: cp, model, positions, baseName: 'wb', options })).data as ArrayBuffer;

describe('export options: scale and units', () => {
  it('scale multiplies every OBJ coordinate: float32 of position × scale, and the unscaled file × scale to float32 rounding', async () => {
    const one = objVertices(await obj());
    const three = objVertices(await obj({ scale: 3 }));
    expect(three.length).toBe(positions.length);
    three.forEach((v, i) =>
      v.forEach((c, k) => {
        expect(c).toBe(Math.fround(positions[i][k] * 3));
        // Both files hold float32s: within one float32 ulp (2^-23 relative) of each other × 3.
        expect(Math.abs(c - 3 * one[i][k])).toBeLessThanOrEqual(Math.abs(3 * one[i][k]) * 2 ** -23);
      }),
    );
  });

  it('scale multiplies every STL vertex the same way', async () => {
    const half = stlVertices(await stl({ scale: 0.5 }));
    const one = stlVertices(await stl());
    // × 0.5 is exact in binary floating point: the scaled file is the unscaled one halved, bit for bit.
    expect(half).toEqual(one.map((c) => c * 0.5));
    expect(half.some((c) => c !== 0)).toBe(true);
  });

  it('mm: the sheet’s largest side becomes the sheet size in mm; m is the same in metres (÷ 1000)', async () => {
    expect(exportScaleFactor(cp, { units: 'mm', sheetSizeMm: 150 })).toBeCloseTo(150 / side, 12);
    expect(exportScaleFactor(cp, { units: 'mm', sheetSizeMm: 150, scale: 2 })).toBeCloseTo(300 / side, 12);
    const mm = objVertices(await obj({ units: 'mm', sheetSizeMm: 200 }));
    const m = objVertices(await obj({ units: 'm', sheetSizeMm: 200 }));
    mm.forEach((v, i) =>
      v.forEach((c, k) => {
        expect(c).toBeCloseTo(Math.fround((positions[i][k] * 200) / side), 3);
        expect(Math.abs(c - 1000 * m[i][k])).toBeLessThanOrEqual(Math.abs(c) * 2 ** -22);
      }),
    );
    // The exported rest extent in x is the sheet size: the sheet's x range × factor.
    const xs = cp.vertices_coords.map((p) => p[0]);
    const xr = Math.max(...xs) - Math.min(...xs);
    const ex = mm.map((v) => v[0]);
    expect(Math.max(...ex) - Math.min(...ex)).toBeCloseTo((200 * xr) / side, 3);
  });

  it('pattern units with scale 1 leave the file as it was; a unit square in mm is the sheet size', () => {
    expect(exportScaleFactor(cp)).toBe(1);
    const square: CreasePattern = { ...cp, vertices_coords: [[0, 0], [2, 0], [2, 2], [0, 2]] };
    expect(exportScaleFactor(square, { units: 'mm', sheetSizeMm: 150 })).toBe(75);
    expect(exportScaleFactor(square, { units: 'm', sheetSizeMm: 150 })).toBe(0.075);
  });

  it('bad options are named', () => {
    expect(() => exportScaleFactor(cp, { scale: 0 })).toThrow(/scale must be a positive number, got 0/);
    expect(() => exportScaleFactor(cp, { scale: NaN })).toThrow(/scale must be a positive number/);
    expect(() => exportScaleFactor(cp, { units: 'inch' as 'mm' })).toThrow(/units must be one of pattern, mm, m, got inch/);
    expect(() => exportScaleFactor(cp, { units: 'mm', sheetSizeMm: -1 })).toThrow(/sheet size must be a positive number of mm/);
  });
});

describe('export options: filename', () => {
  it('the filename replaces the pattern name, its own extension kept once', async () => {
    const f = await exportFile('stl', { pattern: cp, model, positions, baseName: 'wb', options: { filename: 'my part.stl' } });
    expect(f.filename).toBe('my_part.stl');
    const g = await exportFile('obj', { pattern: cp, model, positions, baseName: 'wb', options: { filename: '  ' } });
    expect(g.filename).toBe('wb.obj');
  });

  it('sanitises: runs of other characters → one _, no leading dots, no path, at most 100 characters', () => {
    expect(sanitiseFileBase('crane v2', 'obj')).toBe('crane_v2');
    expect(sanitiseFileBase('../../etc/passwd', 'obj')).toBe('etc_passwd');
    expect(sanitiseFileBase('C:\\temp\\kranich*?.glb', 'glb')).toBe('C_temp_kranich');
    expect(sanitiseFileBase('grue-ø.1_final.OBJ', 'obj')).toBe('grue-_.1_final');
    expect(sanitiseFileBase('model.stl', 'obj')).toBe('model.stl');
    expect(sanitiseFileBase('a'.repeat(300)).length).toBe(100);
    expect(() => sanitiseFileBase('???')).toThrow(/the filename "\?\?\?" has no usable characters/);
    expect(() => sanitiseFileBase('...', 'obj')).toThrow(/no usable characters/);
  });
});
