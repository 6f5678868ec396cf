// Fuzzing the whole import (importer → validate → clean) end to end, where the other property tests stop at one
// stage (xml.test.ts: the XML parser; svg.test.ts: svgToFold on random path/transform/colour strings;
// property.test.ts: cleanPattern on random soups). For FOLD JSON, SVG and ORIPA .cp, random documents built from
// hostile pieces (extreme and malformed numbers, '&' runs, entities, odd CSS, singular transforms, mutations of
// a good file) must give either a clean pattern or a FoldError whose message names the file; never another
// exception. A hang would fail by the test timeout; inputs are small and numRuns bounded, so the file runs in
// seconds.
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { FoldError, type CreasePattern } from '../../../app/fold/types.ts';

const RUNS = Number(process.env.FUZZ_RUNS ?? 120);

/** Outcomes per format, so a test can check that the fuzz reaches a clean pattern, not only errors. */
const outcomes: Record<string, { ok: number; error: number }> = {};

/** Imports; returns 'ok' or 'error' and checks the outcome's contract. */
function importChecked(text: string, filename: string): 'ok' | 'error' {
  const tally = (outcomes[filename] ??= { ok: 0, error: 0 });
  const r = importOnce(text, filename);
  tally[r]++;
  return r;
}

function importOnce(text: string, filename: string): 'ok' | 'error' {
  let cp: CreasePattern;
  try {
    cp = importPattern(text, { filename }).fold;
  } catch (e) {
    if (!(e instanceof FoldError)) throw e;
    expect(e.message.startsWith(filename), e.message).toBe(true);
    expect(e.message).not.toMatch(/\n/);
    return 'error';
  }
  // A clean pattern: finite coordinates, in-range edges with an assignment and angle each, triangles.
  const nv = cp.vertices_coords.length;
  for (const c of cp.vertices_coords) for (const x of c) expect(Number.isFinite(x)).toBe(true);
  expect(cp.edges_assignment).toHaveLength(cp.edges_vertices.length);
  expect(cp.edges_foldAngle).toHaveLength(cp.edges_vertices.length);
  for (const [a, b] of cp.edges_vertices) expect(a >= 0 && a < nv && b >= 0 && b < nv && a !== b).toBe(true);
  expect(cp.faces_vertices.length).toBeGreaterThan(0);
  for (const f of cp.faces_vertices) {
    expect(f).toHaveLength(3);
    for (const v of f) expect(v >= 0 && v < nv).toBe(true);
  }
  return 'ok';
}

/** Numbers an importer may meet: ordinary, extreme, malformed, long. */
const numberText = fc.oneof(
  fc.integer({ min: -50, max: 150 }).map(String),
  fc.double({ noNaN: false }).map(String),
  fc.constantFrom('1e308', '-1e308', '1e-300', '1e400', '0', '-0', '.5', '5.', '1e', '--1', '1.2.3', 'NaN', 'Infinity', '0x10', '', ' 7 '),
  fc.tuple(fc.integer({ min: 1, max: 400 }), fc.constantFrom('', '!', 'e', '.5', 'px')).map(([n, end]) => '9'.repeat(n) + end),
);

afterAll(() => {
  // Each format's fuzz produced clean patterns as well as errors (else it would test only the first check).
  for (const f of ['fuzz.fold', 'fuzz.svg', 'fuzz.cp']) expect(outcomes[f]?.ok, `${f}: ${JSON.stringify(outcomes[f])}`).toBeGreaterThan(0);
  if (process.env.FUZZ_LOG) console.log(outcomes);
});

describe('FOLD JSON', () => {
  const good = {
    vertices_coords: [[0, 0], [10, 0], [10, 10], [0, 10], [5, 5]],
    edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 4], [4, 2]],
    edges_assignment: ['B', 'B', 'B', 'B', 'M', 'V'],
  };
  it('random field values and shapes', () => {
    const value = fc.oneof(
      numberText.map((s) => (Number.isFinite(Number(s)) ? Number(s) : s)),
      fc.constantFrom(null, true, 'M', 'x', [], {}),
      fc.array(fc.integer({ min: -2, max: 8 }), { maxLength: 4 }),
    );
    const fold = fc.record({
      vertices_coords: fc.oneof(fc.constant(good.vertices_coords), fc.array(fc.array(value, { maxLength: 4 }), { maxLength: 7 })),
      edges_vertices: fc.oneof(fc.constant(good.edges_vertices), fc.array(fc.array(value, { maxLength: 3 }), { maxLength: 8 })),
      edges_assignment: fc.option(fc.array(fc.constantFrom('B', 'M', 'V', 'F', 'C', 'U', 'J', 'm', 'Q', 7), { maxLength: 8 }), { nil: undefined }),
      edges_foldAngle: fc.option(fc.array(value, { maxLength: 8 }), { nil: undefined }),
      faces_vertices: fc.option(fc.array(fc.array(fc.integer({ min: -1, max: 6 }), { maxLength: 5 }), { maxLength: 4 }), { nil: undefined }),
      file_frames: fc.option(fc.array(fc.record({ frame_parent: fc.integer({ min: -1, max: 4 }), frame_inherit: fc.boolean() }), { maxLength: 3 }), { nil: undefined }),
    }, { requiredKeys: [] });
    fc.assert(fc.property(fold, (f) => void importChecked(JSON.stringify(f), 'fuzz.fold')), { numRuns: RUNS, seed: 15 });
  });
  it('mutations of a good file (cut, inserted bytes, scaled coordinates)', () => {
    const text = JSON.stringify(good);
    const mutation = fc.record({
      at: fc.nat({ max: text.length }),
      cut: fc.nat({ max: 8 }),
      insert: fc.constantFrom('', '[', ']', '{', '}', ',', '"', '\\', '1e999', '-', 'null', '\u0000', '[[[[', '"__proto__":1,'),
      scale: fc.constantFrom(1, 1e-300, 1e300, 1e160, 1e-110, 1e-90, 1e140, -1),
      edit: fc.boolean(),
    });
    fc.assert(
      fc.property(mutation, ({ at, cut, insert, scale, edit }) => {
        const scaled = scale === 1 ? text : JSON.stringify({ ...good, vertices_coords: good.vertices_coords.map((c) => c.map((x) => x * scale)) });
        importChecked(edit ? scaled.slice(0, at) + insert + scaled.slice(at + cut) : scaled, 'fuzz.fold');
      }),
      { numRuns: RUNS, seed: 16 },
    );
  });
});

describe('SVG', () => {
  const attr = fc.oneof(
    numberText,
    fc.constantFrom('&', '&amp;', '&#x41;', '&nope;', '&#0;', '"', '<', 'rgb(255,0,0)', 'red', 'blue', '#00f', 'none', 'inherit'),
  );
  const transform = fc.oneof(
    fc.constant(''),
    fc.tuple(fc.constantFrom('scale', 'matrix', 'rotate', 'translate', 'skewX', 'bogus'), fc.array(numberText, { maxLength: 6 }))
      .map(([f, a]) => ` transform="${f}(${a.join(' ')})"`),
    fc.constantFrom(' transform="matrix(0 0 0 0 0 0)"', ' transform="scale(0)"', ' transform="scale(1e-300)"', ' transform="scale(1e300)"'),
  );
  const stroke = fc.constantFrom('black', 'red', 'blue', '#ff0000', 'rgb(0,0,255)', 'hsl(0, 100%, 50%)', 'green', 'none', 'currentColor', 'rgb(1!,0,0)');
  const shape = fc.oneof(
    fc.tuple(attr, attr, attr, attr, stroke, transform).map(([a, b, c, d, s, t]) => `<line x1="${a}" y1="${b}" x2="${c}" y2="${d}" stroke="${s}"${t}/>`),
    fc.tuple(fc.array(numberText, { maxLength: 8 }), stroke).map(([p, s]) => `<polygon points="${p.join(' ')}" stroke="${s}"/>`),
    fc.tuple(fc.array(fc.oneof(fc.constantFrom('M', 'L', 'C', 'A', 'Z', 'q', 'h', ','), numberText), { maxLength: 14 }), stroke)
      .map(([d, s]) => `<path d="${d.join(' ')}" stroke="${s}"/>`),
    fc.tuple(attr, attr, stroke).map(([r, cx, s]) => `<circle cx="${cx}" cy="5" r="${r}" stroke="${s}"/>`),
  );
  const css = fc.array(fc.constantFrom('*{stroke:red}', '*{}', 'line{stroke:blue}', '.a{opacity:.5}', '#i{display:none}', 'a b{x:y}', '@media x{*{}}', '/*', '}', '{'), { maxLength: 6 });
  const doc = fc.record({
    css,
    groups: fc.array(fc.tuple(transform, fc.array(shape, { maxLength: 4 })), { maxLength: 3 }),
    text: fc.constantFrom('', '&&&&', '&amp;', 'x&#65;y', '<![CDATA[&]]>'),
  });
  it('random documents with hostile attributes, styles and transforms', () => {
    const border = '<rect x="0" y="0" width="100" height="100" stroke="black"/>';
    fc.assert(
      fc.property(doc, ({ css: c, groups, text }) => {
        const body = groups.map(([t, shapes]) => `<g${t}>${shapes.join('')}</g>`).join('');
        importChecked(`<svg xmlns="http://www.w3.org/2000/svg"><style>${c.join('')}</style><desc>${text}</desc>${border}${body}</svg>`, 'fuzz.svg');
      }),
      { numRuns: RUNS, seed: 17 },
    );
  });
});

describe('ORIPA .cp', () => {
  it('random lines of hostile tokens, and good squares with a bad line', () => {
    const line = fc.oneof(
      fc.tuple(fc.constantFrom('1', '2', '3', '0', '4', '12', '-1', 'x', '1.5'), numberText, numberText, numberText, numberText).map((t) => t.join(' ')),
      fc.tuple(fc.array(numberText, { maxLength: 7 }), fc.constantFrom(' ', '\t', '  ')).map(([t, sep]) => t.join(sep)),
      fc.constantFrom('', ' ', '\r', '\uFEFF1 0 0 1 1'),
    );
    const square = ['1 0 0 10 0', '1 10 0 10 10', '1 10 10 0 10', '1 0 10 0 0', '2 0 0 10 10'];
    fc.assert(
      fc.property(fc.array(line, { maxLength: 6 }), fc.boolean(), fc.constantFrom('\n', '\r\n', '\r'), (lines, withSquare, nl) => {
        importChecked((withSquare ? square.concat(lines) : lines).join(nl), 'fuzz.cp');
      }),
      { numRuns: RUNS, seed: 18 },
    );
  });
});
