import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { cpToFold, opxToFold } from '../../../app/fold/oripa.ts';
import { FoldError } from '../../../app/fold/types.ts';
import type { FoldFile } from '../../../app/fold/types.ts';

const fixture = (name: string): string => readFileSync(new URL(`../../fixtures/oripa/${name}`, import.meta.url), 'utf8');

/** Edges as sorted "x0,y0 x1,y1 A angle" strings, independent of vertex numbering and direction. */
function edgeSet(f: FoldFile): string[] {
  return f
    .edges_vertices!.map(([a, b], k) => {
      const p = [f.vertices_coords![a], f.vertices_coords![b]].map((c) => c.join(',')).sort();
      return `${p.join(' ')} ${f.edges_assignment![k]} ${f.edges_foldAngle![k]}`;
    })
    .sort();
}

// The square from (−200,−200) to (200,200), y flipped: ORIPA's (x, y) lands on FOLD (x, −y).
const SQUARE_BORDER = [
  '-200,-200 200,-200 B 0',
  '-200,200 200,200 B 0',
  '-200,-200 -200,200 B 0',
  '200,-200 200,200 B 0',
];
// Waterbomb base: mountains centre→corners, valleys centre→edge midpoints (symmetric under y → −y).
const WATERBOMB = [
  ...SQUARE_BORDER,
  '-200,-200 0,0 M -180', '-200,200 0,0 M -180', '0,0 200,-200 M -180', '0,0 200,200 M -180',
  '0,-200 0,0 V 180', '0,0 0,200 V 180', '-200,0 0,0 V 180', '0,0 200,0 V 180',
].sort();

describe('cpToFold', () => {
  it('reads a square with one valley diagonal, flipping y', () => {
    const { fold, warnings } = cpToFold(fixture('square-valley.cp'));
    expect(edgeSet(fold)).toEqual([...SQUARE_BORDER, '-200,200 200,-200 V 180'].sort());
    // Shared endpoints: the 4 corners only.
    expect(fold.vertices_coords!.length).toBe(4);
    expect(warnings).toEqual([]);
  });

  it('reads a waterbomb base, counting the auxiliary line in a warning', () => {
    const { fold, warnings } = cpToFold(fixture('waterbomb.cp'));
    // The file spells the centre once as "9.094947017729283E-15 -0.0": kept as written (merging is the cleaner's).
    const centreish = fold.vertices_coords!.filter(([x, y]) => Math.hypot(x, y) < 1e-12);
    expect(centreish.length).toBe(2);
    const snapped = edgeSet({ ...fold, vertices_coords: fold.vertices_coords!.map(([x, y]) => [Math.abs(x) < 1e-12 ? 0 : x, y]) });
    expect(snapped).toEqual(WATERBOMB);
    expect(warnings.join()).toMatch(/skipped 1 auxiliary/);
    expect(fold.faces_vertices).toBeUndefined();
  });

  it('accepts CRLF line ends and blank lines', () => {
    expect(cpToFold(fixture('crlf.cp')).fold.edges_vertices!.length).toBe(3);
  });

  it.each([
    ['1 0 0 1 1\n2 0 0 1\n', /^x\.cp line 2: .*5 numbers.*found 4/],
    ['1 0 0 1 1\n\n\n7x 0 0 1 1', /^x\.cp line 4: line type/],
    ['12 0 0 1 1', /^x\.cp line 1: line type/],
    ['-1 0 0 1 1', /^x\.cp line 1: line type/],
    ['2 0 0 NaN 1', /^x\.cp line 1: x2 is not a finite number/],
    ['2 0 0 1 1e999', /^x\.cp line 1: y2 is not a finite number/],
    ['2 0x10 0 1 1', /^x\.cp line 1: x1 is not/],
    ['2 0 0 1 1 1', /^x\.cp line 1: .*found 6/],
    ['', /^x\.cp: no creases/],
    ['0 0 0 1 1', /^x\.cp: no creases/],
  ])('rejects %j naming the line', (text, re) => {
    expect(() => cpToFold(text, { source: 'x.cp' })).toThrow(FoldError);
    expect(() => cpToFold(text, { source: 'x.cp' })).toThrow(re);
  });
});

describe('opxToFold', () => {
  it('reads the 2005 dialect: a square with one valley diagonal', () => {
    const { fold } = opxToFold(fixture('square-valley.opx'));
    expect(edgeSet(fold)).toEqual([...SQUARE_BORDER, '-200,200 200,-200 V 180'].sort());
  });

  it('reads the newer getField dialect with omitted zero properties: a waterbomb base', () => {
    const { fold, warnings } = opxToFold(fixture('waterbomb.opx'));
    expect(edgeSet(fold)).toEqual(WATERBOMB);
    expect(fold.vertices_coords!.length).toBe(9);
    expect(warnings.join()).toMatch(/skipped 1 auxiliary/);
  });

  it('agrees with the .cp of the same pattern', () => {
    expect(edgeSet(opxToFold(fixture('square-valley.opx')).fold)).toEqual(edgeSet(cpToFold(fixture('square-valley.cp')).fold));
  });

  const wrap = (body: string): string =>
    `<?xml version="1.0"?>\n<java class="java.beans.XMLDecoder">\n<object class="oripa.DataSet">\n${body}\n</object>\n</java>`;
  const line = (props: string): string => `<object class="oripa.OriLineProxy">${props}</object>`;
  const p = (name: string, tag: string, v: string): string => `<void property="${name}"><${tag}>${v}</${tag}></void>`;

  it.each([
    [wrap(line(p('type', 'int', '5') + p('x1', 'double', '1'))), /OriLineProxy\[0\] \(line 4\) type: line type/],
    [wrap(line(p('type', 'int', '2')) + line(p('x0', 'double', 'abc'))), /OriLineProxy\[1\] \(line 4\) x0: not a finite number/],
    [wrap(line('<void property="y1"><string>1</string></void>')), /y1: expected an <int> or <double>/],
    [wrap('<void property="lines"></void>'), /no oripa\.OriLineProxy objects/],
    ['<svg/>', /expected <java>/],
    [wrap(line(p('type', 'int', '2'))).replace('</object>\n</java>', ''), /line 3 column 1.*<object> is never closed/],
  ])('rejects bad files with a FoldError naming the object or position (%#)', (text, re) => {
    expect(() => opxToFold(text, { source: 'y.opx' })).toThrow(FoldError);
    expect(() => opxToFold(text, { source: 'y.opx' })).toThrow(re);
  });
});
