import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { svgToFold } from '../../../app/fold/svg.ts';
import { FoldError } from '../../../app/fold/types.ts';
import type { FoldFile } from '../../../app/fold/types.ts';

const svg = (body: string, attrs = ''): string => `<svg xmlns="http://www.w3.org/2000/svg" ${attrs}>${body}</svg>`;
const imp = (body: string, opts = {}) => svgToFold(svg(body), { source: 't.svg', ...opts });

/** Each edge as [[x0, y0], [x1, y1], assignment, angle]. */
const edges = (f: FoldFile) =>
  f.edges_vertices!.map(([a, b], k) => [f.vertices_coords![a], f.vertices_coords![b], f.edges_assignment![k], f.edges_foldAngle![k]] as const);

// Coordinates below are products of exact binary fractions or a single cos/sin: 1e-9 is far beyond round-off.
const closeTo = (a: readonly number[], b: readonly number[]): void => a.forEach((v, k) => expect(v).toBeCloseTo(b[k], 9));

describe('svgToFold: geometry', () => {
  it('flips y so that SVG "down" becomes FOLD −y', () => {
    const { fold } = imp('<line stroke="#00f" x1="1" y1="2" x2="3" y2="4"/>');
    expect(fold.vertices_coords).toEqual([[1, -2], [3, -4]]);
    expect(fold.edges_vertices).toEqual([[0, 1]]);
    expect(fold.faces_vertices).toBeUndefined();
  });

  it('shares vertices along polylines and closes polygons and rects', () => {
    const f1 = imp('<polyline stroke="red" points="0,0 1,0 1,1 0,1"/>').fold;
    expect(f1.vertices_coords!.length).toBe(4);
    expect(f1.edges_vertices).toEqual([[0, 1], [1, 2], [2, 3]]);
    const f2 = imp('<polygon stroke="red" points="0,0 1,0 1,1"/>').fold;
    expect(f2.edges_vertices).toEqual([[0, 1], [1, 2], [2, 0]]);
    const f3 = imp('<rect stroke="black" x="1" y="2" width="3" height="4"/>').fold;
    expect(f3.vertices_coords).toEqual([[1, -2], [4, -2], [4, -6], [1, -6]]);
    expect(f3.edges_vertices).toEqual([[0, 1], [1, 2], [2, 3], [3, 0]]);
    expect(f3.edges_assignment).toEqual(['B', 'B', 'B', 'B']);
  });

  it('maps a rotated group to the rotated coordinates (closed form)', () => {
    const a = 30;
    const { fold } = imp(`<g transform="rotate(${a})"><line stroke="#f00" x1="10" y1="0" x2="0" y2="5"/></g>`);
    const r = (a * Math.PI) / 180;
    // SVG rotate: (x, y) → (x cos − y sin, x sin + y cos); then y → −y.
    closeTo(fold.vertices_coords![0], [10 * Math.cos(r), -(10 * Math.sin(r))]);
    closeTo(fold.vertices_coords![1], [-5 * Math.sin(r), -(5 * Math.cos(r))]);
  });

  it('composes nested group transforms outermost first', () => {
    const { fold } = imp('<g transform="translate(100 0)"><g transform="scale(2)"><line stroke="#f00" x1="1" y1="1" x2="2" y2="1"/></g></g>');
    expect(fold.vertices_coords).toEqual([[102, -2], [104, -2]]);
  });

  it('reads path commands absolute and relative', () => {
    const { fold } = imp('<path stroke="#00f" d="M10 10 h5 v5 l-5 0 z"/>');
    expect(fold.vertices_coords).toEqual([[10, -10], [15, -10], [15, -15], [10, -15]]);
    expect(fold.edges_vertices!.length).toBe(4);
  });

  it('keeps user units: the root viewBox and width do not rescale', () => {
    const { fold } = svgToFold(svg('<line stroke="#f00" x1="1" y1="0" x2="2" y2="0"/>', 'viewBox="0 0 10 10" width="1000px" height="1000px"'));
    expect(fold.vertices_coords).toEqual([[1, -0], [2, -0]].map(([x]) => [x, 0]));
  });

  it('applies a nested <svg> viewport (x, y, viewBox)', () => {
    const { fold } = imp('<svg x="10" y="0" width="20" height="20" viewBox="0 0 10 10"><line stroke="#f00" x1="1" y1="0" x2="2" y2="0"/></svg>');
    expect(fold.vertices_coords).toEqual([[12, 0], [14, 0]]);
  });

  it('flattens circles and curves within tolerance and says so once', () => {
    const r = 50;
    const tolRel = 1e-3;
    const { fold, warnings } = imp(`<circle stroke="#000" cx="0" cy="0" r="${r}"/><path stroke="#f00" d="M0 0 Q10 10 20 0"/>`, { curveTolerance: tolRel });
    const flattened = warnings.filter((w) => /flattened/.test(w));
    expect(flattened.length).toBe(1);
    // Vertices lie on the circle; chords bulge inward by at most the tolerance (diag of the 100×100 box × 1e-3).
    const tol = tolRel * Math.hypot(100, 100);
    const border = edges(fold).filter((e) => e[2] === 'B');
    expect(border.length).toBeGreaterThan(8);
    for (const [p, q] of border) {
      expect(Math.hypot(p[0], p[1])).toBeCloseTo(r, 9);
      const mid = Math.hypot((p[0] + q[0]) / 2, (p[1] + q[1]) / 2);
      expect(r - mid).toBeLessThanOrEqual(tol);
    }
    // Closed: every border vertex has exactly two border edges.
    const deg = new Map<string, number>();
    for (const [p, q] of border) for (const v of [p, q]) deg.set(String(v), (deg.get(String(v)) ?? 0) + 1);
    expect([...deg.values()].every((d) => d === 2)).toBe(true);
  });
});

describe('svgToFold: colours and angles', () => {
  it.each([
    ['#f00', 'M'], ['#FF0000', 'M'], ['red', 'M'], ['rgb(255,0,0)', 'M'], ['hsl(0,100%,50%)', 'M'],
    ['#00f', 'V'], ['blue', 'V'], ['#000', 'B'], ['#231F20', 'B'], ['#0f0', 'C'], ['lime', 'C'],
    ['#ff0', 'F'], ['#FFFF00', 'F'], ['#f0f', 'U'], ['magenta', 'U'],
  ])('stroke %s is %s', (c, a) => {
    expect(imp(`<line stroke="${c}" x1="0" y1="0" x2="1" y2="0"/>`).fold.edges_assignment).toEqual([a]);
  });

  it('does not guess other hues: green, navy, grey, white are unknown', () => {
    const { warnings } = imp(['green', 'navy', '#888', 'white'].map((c) => `<line stroke="${c}" x1="0" y1="0" x2="1" y2="0"/>`).join('') + '<line stroke="red" x1="0" y1="0" x2="1" y2="0"/>');
    expect(warnings.filter((w) => /not a crease colour/.test(w))[0]).toMatch(/skipped 4 element/);
  });

  it('angle = opacity × stroke-opacity × 180°, mountains negative, facets/borders/cuts 0, undriven null', () => {
    const { fold } = imp(
      '<line stroke="#f00" x1="0" y1="0" x2="1" y2="0"/>' +
        '<line stroke="#00f" opacity="0.5" x1="0" y1="1" x2="1" y2="1"/>' +
        '<line stroke="#f00" stroke-opacity="0.25" opacity="0.5" x1="0" y1="2" x2="1" y2="2"/>' +
        '<line stroke="rgba(0,0,255,0.5)" x1="0" y1="3" x2="1" y2="3"/>' +
        '<line stroke="#ff0" opacity="0.5" x1="0" y1="4" x2="1" y2="4"/>' +
        '<line stroke="#000" x1="0" y1="5" x2="1" y2="5"/>' +
        '<line stroke="#0f0" x1="0" y1="6" x2="1" y2="6"/>' +
        '<line stroke="#f0f" opacity="0.5" x1="0" y1="7" x2="1" y2="7"/>' +
        '<line stroke="#00f" style="opacity: 50%" x1="0" y1="8" x2="1" y2="8"/>',
    );
    expect(fold.edges_foldAngle).toEqual([-180, 90, -22.5, 90, 0, 0, 0, null, 90]);
  });

  it('reads the fixture: style sheet, ids, classes, inheritance, group opacity, rotation, unknown colours', () => {
    const text = readFileSync(new URL('../../fixtures/svg/styled.svg', import.meta.url), 'utf8');
    const { fold, warnings } = svgToFold(text, { source: 'styled.svg' });
    const e = edges(fold);
    expect(e.map((x) => x[2])).toEqual(['B', 'B', 'B', 'B', 'M', 'V', 'V', 'V']);
    expect(e.map((x) => x[3])).toEqual([0, 0, 0, 0, -180, 90, 90, 45]);
    // rotate(90 50 50) maps the vertical (50,0)-(50,100) onto the horizontal (100,50)-(0,50).
    closeTo(e[7][0], [100, -50]);
    closeTo(e[7][1], [0, -50]);
    const unknown = warnings.filter((w) => /not a crease colour/.test(w));
    expect(unknown.length).toBe(1);
    expect(unknown[0]).toMatch(/skipped 3 element/);
    expect(unknown[0]).toMatch(/#808080 ×1/);
    expect(unknown[0]).toMatch(/gray ×1/);
    expect(unknown[0]).toMatch(/#336699 ×1/);
  });

  it('cascade: attribute < style sheet < inline style, !important wins', () => {
    const sheet = '<style>.a{stroke:#00f} .b{stroke:#0f0 !important}</style>';
    const a = (attrs: string) => imp(`${sheet}<line ${attrs} x1="0" y1="0" x2="1" y2="0"/>`).fold.edges_assignment![0];
    expect(a('stroke="#f00" class="a"')).toBe('V');
    expect(a('stroke="#f00" class="a" style="stroke:#ff0"')).toBe('F');
    expect(a('class="a b" style="stroke:#ff0"')).toBe('C');
  });

  it('inherits stroke and stroke-opacity from ancestors, multiplies opacity down the tree', () => {
    const { fold } = imp('<g stroke="#00f" stroke-opacity="0.5" opacity="0.5"><g opacity="0.5"><line x1="0" y1="0" x2="1" y2="0"/></g><line stroke-opacity="1" x1="0" y1="1" x2="1" y2="1"/></g>');
    expect(fold.edges_assignment).toEqual(['V', 'V']);
    expect(fold.edges_foldAngle).toEqual([180 * 0.5 * 0.25, 90]);
  });

  it('uses currentColor through the color property', () => {
    expect(imp('<g color="red"><line stroke="currentColor" x1="0" y1="0" x2="1" y2="0"/></g>').fold.edges_assignment).toEqual(['M']);
  });
});

describe('svgToFold: skipping and errors', () => {
  const keep = '<line stroke="#f00" x1="0" y1="0" x2="1" y2="0"/>';
  it('skips display:none subtrees, unstroked shapes, <use>, <defs> and <symbol> content with warnings', () => {
    const { fold, warnings } = imp(
      keep +
        '<g style="display:none"><line stroke="#f00" x1="0" y1="1" x2="1" y2="1"/></g>' +
        '<line display="none" stroke="#f00" x1="0" y1="1" x2="1" y2="1"/>' +
        '<line x1="0" y1="2" x2="1" y2="2"/>' +
        '<line stroke="none" x1="0" y1="2" x2="1" y2="2"/>' +
        '<defs><line id="l" stroke="#f00" x1="0" y1="3" x2="1" y2="3"/></defs><use href="#l"/>' +
        '<symbol><path stroke="#f00" d="M0 0 L1 1"/></symbol><text>hi</text>',
    );
    expect(fold.edges_vertices!.length).toBe(1);
    const w = warnings.join('\n');
    expect(w).toMatch(/2 hidden/);
    expect(w).toMatch(/2 element\(s\) without a stroke/);
    expect(w).toMatch(/1 <use>.*2 shape\(s\) inside <defs>\/<symbol>/);
    expect(w).toMatch(/<text> ×1/);
  });

  it('keeps a path up to a syntax error and warns', () => {
    const { fold, warnings } = imp('<path stroke="#f00" d="M0 0 L1 0 L2 X"/>');
    expect(fold.edges_vertices!.length).toBe(1);
    expect(warnings.join()).toMatch(/t\.svg <path> at line 1 d.*kept the path/);
  });

  it('skips an element with a broken transform, naming it', () => {
    const { fold, warnings } = imp(`${keep}<g transform="rotate(1,2)">${keep}</g>`);
    expect(fold.edges_vertices!.length).toBe(1);
    expect(warnings.join()).toMatch(/<g> at line 1 transform/);
  });

  it('handles 10^4 nested groups without a stack overflow', () => {
    const n = 10_000;
    const { fold } = imp('<g stroke="#00f">'.repeat(n) + '<line x1="0" y1="0" x2="1" y2="0"/>' + '</g>'.repeat(n));
    expect(fold.edges_assignment).toEqual(['V']);
  });

  it('does not expand billion-laughs entities', () => {
    let decls = '<!ENTITY a0 "#f00">';
    for (let k = 1; k < 12; k++) decls += `<!ENTITY a${k} "${`&a${k - 1};`.repeat(10)}">`;
    const text = `<?xml version="1.0"?><!DOCTYPE svg [${decls}]>` + svg(`<line stroke="&a11;" x1="0" y1="0" x2="1" y2="0"/>${keep}`);
    const { fold, warnings } = svgToFold(text);
    expect(fold.edges_vertices!.length).toBe(1);
    expect(warnings.join()).toMatch(/not expanded/);
  });

  it('copes with a huge attribute value', () => {
    const pts = Array.from({ length: 200_000 }, (_, k) => `${k},${k % 2}`).join(' ');
    const { fold } = imp(`<polyline stroke="#f00" points="${pts}"/>`);
    expect(fold.edges_vertices!.length).toBe(199_999);
  });

  it.each([
    ['<svg><g><line stroke="#f00"/></svg>', /line 1 column 30.*<\/svg>.*<g> opened at line 1 column 6/],
    ['<svg>\n<line stroke="#f00" x1="0"', /line 2 column 1.*unclosed tag/],
    ['<html/>', /expected <svg>/],
    [svg('<line stroke="#808080" x1="0" y1="0" x2="1" y2="0"/>'), /no crease lines.*1 element/],
    [svg(''), /no crease lines/],
  ])('rejects %j with a FoldError', (text, re) => {
    expect(() => svgToFold(text, { source: 'bad.svg' })).toThrow(FoldError);
    expect(() => svgToFold(text, { source: 'bad.svg' })).toThrow(re);
  });

  it('reads svg:-prefixed elements and ignores foreign namespaces', () => {
    const text = '<svg:svg xmlns:svg="http://www.w3.org/2000/svg" xmlns:inkscape="x"><inkscape:grid/><svg:line stroke="#00f" x1="0" y1="0" x2="1" y2="0"/></svg:svg>';
    expect(svgToFold(text).fold.edges_assignment).toEqual(['V']);
  });

  it('throws nothing but FoldError for random path data, transforms and colours (property)', () => {
    const bits = fc.constantFrom('M', 'l', 'c', 'A', 'z', 'Q', 't', '0', '1', '-', '.', '5e3', ' ', ',', 'rotate(', 'scale(', ')', '#', 'f', 'rgb(', '%');
    const str = fc.array(bits, { maxLength: 25 }).map((a) => a.join(''));
    fc.assert(
      fc.property(str, str, str, (d, tr, col) => {
        const esc = (x: string) => x.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
        try {
          svgToFold(svg(`<g transform="${esc(tr)}"><path stroke="${esc(col)}" d="${esc(d)}"/><line stroke="red" x1="0" y1="0" x2="1" y2="0"/></g>`));
        } catch (e) {
          if (!(e instanceof FoldError)) throw e;
        }
      }),
      { numRuns: 1500 },
    );
  });
});
