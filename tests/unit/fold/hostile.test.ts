// Hostile input: huge, deep or oddly shaped. Each must end in a result or a FoldError naming field and index,
// never a crash, a hang or a stack overflow. Sizes are real (10^6 edges); time is bounded by the vitest
// timeout only (no timing assertions: the machine is shared).
import { describe, expect, it } from 'vitest';
import { stringifyFold } from '../../../app/fold/exportFold.ts';
import { parseFold } from '../../../app/fold/parseFold.ts';
import { FoldError } from '../../../app/fold/types.ts';
import { validateFold } from '../../../app/fold/validate.ts';
import { errorOf } from './errorOf.ts';

const N = 1_000_000;

/** A zigzag strip of N edges over N + 1 vertices, as FOLD text built without JSON.stringify of a big object. */
let parts: { coords: string; edges: string[]; tail: string } | undefined;
function stripText(lastEdge = `[${N - 1},${N}]`): string {
  if (!parts) {
    // Built once for both tests (the text is ~35 MB); only the last edge differs.
    const coords = new Array<string>(N + 1);
    for (let i = 0; i <= N; i++) coords[i] = `[${i},${i & 1}]`;
    const edges = new Array<string>(N - 1);
    for (let i = 0; i < N - 1; i++) edges[i] = `[${i},${i + 1}]`;
    const assign = new Array<string>(N).fill('"V"');
    const angles = new Array<string>(N).fill('-90'); // every one contradicts its valley: one warning, not 10^6
    parts = {
      coords: `{"vertices_coords":[${coords.join(',')}],"edges_vertices":[`,
      edges,
      tail: `],"edges_assignment":[${assign.join(',')}],"edges_foldAngle":[${angles.join(',')}]}`,
    };
  }
  return `${parts.coords}${parts.edges.join(',')},${lastEdge}${parts.tail}`;
}

describe('hostile sizes', () => {
  it('10^6 valid edges parse, with one aggregated warning', { timeout: 60_000 }, () => {
    const { fold, warnings } = parseFold(stripText(), 'strip.fold');
    expect(fold.edges_vertices).toHaveLength(N);
    expect(fold.vertices_coords).toHaveLength(N + 1);
    expect(fold.edges_foldAngle[N - 1]).toBe(90);
    expect(warnings).toEqual([`edges_foldAngle: ${N} edges valley with a negative angle, sign flipped (first: edges_foldAngle[0] = -90)`]);
  });
  it('10^6 edges with the last one out of range: the error names it', { timeout: 60_000 }, () => {
    const e = errorOf(() => parseFold(stripText(`[${N - 1},${N + 1}]`), 'strip.fold'));
    expect(e.message).toBe(`strip.fold: edges_vertices[${N - 1}][1]: refers to vertex ${N + 1} of ${N + 1} (indices 0–${N})`);
  });
});

describe('hostile depth', () => {
  const deep = (d: number) => '['.repeat(d) + ']'.repeat(d);
  it('a document that is [[[[…]]]] 10^5 deep is refused before parsing', () => {
    expect(errorOf(() => parseFold(deep(100_000), 'deep.fold')).message).toBe('deep.fold:1:513: JSON nested deeper than 512 levels');
  });
  it('deep nesting inside a field is refused with its line and column', () => {
    const text = `{\n"vertices_coords": ${deep(100_000)}\n}`;
    // Line 2 starts with `"vertices_coords": ` (19 characters); the '{' is depth 1, so the 512th '[' (column
    // 20 + 511) is depth 513, the first one too deep.
    expect(errorOf(() => parseFold(text, 'deep.fold')).where).toBe('deep.fold:2:531');
  });
  it('truncated deep nesting is refused for depth, not reported as a stack overflow', () => {
    expect(errorOf(() => parseFold('{"a":' + '['.repeat(100_000))).message).toMatch(/nested deeper/);
  });
  it('a deep value handed to validateFold directly (no text) gives a FoldError, not a RangeError', () => {
    let v: unknown = [];
    for (let i = 0; i < 100_000; i++) v = [v];
    const e = errorOf(() => validateFold({ vertices_coords: [[0, 0], v], edges_vertices: [] }, 'api'));
    expect(e.message).toBe('api: vertices_coords[1]: has 1 coordinates but vertices_coords[0] has 2');
    const e2 = errorOf(() => validateFold({ vertices_coords: [[0, 0], [1, v]], edges_vertices: [] }, 'api'));
    expect(e2.where).toBe('api: vertices_coords[1][1]');
  });
});

describe('hostile shapes', () => {
  const square = {
    vertices_coords: [[0, 0], [1, 0], [1, 1], [0, 1]],
    edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0]],
  };
  it('"__proto__" keys do not pollute prototypes or hide fields', () => {
    const text = `{"__proto__": {"polluted": 1, "vertices_coords": 5}, ${JSON.stringify(square).slice(1)}`;
    const { fold } = parseFold(text);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(fold.vertices_coords).toHaveLength(4);
    // stringify → parse keeps the odd key as data.
    expect(parseFold(stringifyFold(fold)).fold).toEqual(fold);
  });
  it('a string where an array belongs is not iterated character by character', () => {
    expect(errorOf(() => parseFold(JSON.stringify({ ...square, edges_vertices: 'x'.repeat(1e6) }))).message).toBe(
      'input.fold: edges_vertices: must be an array, got a string',
    );
  });
  it('an array-like object is not an array', () => {
    expect(errorOf(() => parseFold(JSON.stringify({ ...square, faces_vertices: { length: 1e9 } }))).message).toBe(
      'input.fold: faces_vertices: must be an array, got an object',
    );
  });
  it('a huge bad element is shown shortened', () => {
    const row = Array.from({ length: 100_000 }, () => 1);
    const m = errorOf(() => parseFold(JSON.stringify({ ...square, edges_vertices: [[0, 1], row] }))).message;
    expect(m).toMatch(/^input\.fold: edges_vertices\[1\]: must be a pair of vertex indices, got \[1,1,1.*\.\.\.$/);
    expect(m.length).toBeLessThan(120);
  });
  it('a 10 MB string value is fine', () => {
    const { fold } = parseFold(JSON.stringify({ ...square, file_description: 'é'.repeat(10_000_000) }));
    expect(fold.file_description).toHaveLength(10_000_000);
  });
  it('1e400 (Infinity after JSON.parse) is refused with its index', () => {
    expect(errorOf(() => parseFold('{"vertices_coords":[[0,0],[1e400,0]],"edges_vertices":[[0,1]]}')).where).toBe(
      'input.fold: vertices_coords[1][0]',
    );
  });
  it('binary garbage is a JSON error, not a crash', () => {
    const bytes = String.fromCharCode(...Array.from({ length: 256 }, (_, i) => (i * 37) % 256));
    expect(errorOf(() => parseFold(bytes, 'junk.fold')).message).toMatch(/^junk\.fold:1:\d+: invalid JSON/);
  });
});
