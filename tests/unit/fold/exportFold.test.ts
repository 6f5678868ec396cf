import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { creasePatternToFold, foldedStateToFold, foldedStatesToFold, stringifyFold } from '../../../app/fold/exportFold.ts';
import { parseFold } from '../../../app/fold/parseFold.ts';
import { ASSIGNMENTS, FoldError } from '../../../app/fold/types.ts';
import type { Assignment, CreasePattern, FoldFile } from '../../../app/fold/types.ts';
import { validateFold } from '../../../app/fold/validate.ts';

const cp: CreasePattern = {
  file_title: 'diagonal',
  frame_unit: 'mm',
  vertices_coords: [[0, 0], [10, 0], [10, 10], [0, 10]],
  edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
  edges_assignment: ['B', 'B', 'B', 'B', 'V'],
  edges_foldAngle: [0, 0, 0, 0, 180],
  faces_vertices: [[0, 1, 2], [0, 2, 3]],
  faces_edges: [[0, 1, 4], [4, 2, 3]],
  'custom:stale': [1, 2, 3],
};

describe('creasePatternToFold', () => {
  it('writes FOLD 1.2 with the project as creator, file class singleModel and frame class creasePattern', () => {
    const f = creasePatternToFold(cp, { author: 'someone' });
    expect(f.file_spec).toBe(1.2);
    expect(f.file_creator).toBe('Origami XR');
    expect(f.file_classes).toEqual(['singleModel']);
    expect(f.frame_classes).toEqual(['creasePattern']);
    expect(f.file_title).toBe('diagonal');
    expect(f.file_author).toBe('someone');
    expect(f.frame_unit).toBe('mm');
  });
  it('a folded form stays a folded form', () => {
    expect(creasePatternToFold({ ...cp, frame_classes: ['foldedForm'] }).frame_classes).toEqual(['foldedForm']);
  });
  it('keeps geometry, assignments, angles and faces, drops derived and custom fields, copies arrays', () => {
    const f = creasePatternToFold(cp);
    for (const k of ['vertices_coords', 'edges_vertices', 'edges_assignment', 'edges_foldAngle', 'faces_vertices'] as const) {
      expect(f[k]).toEqual(cp[k]);
      expect(f[k]).not.toBe(cp[k]);
    }
    expect(f.faces_edges).toBeUndefined();
    expect(f['custom:stale']).toBeUndefined();
    (f.vertices_coords as number[][])[0][0] = 99;
    expect(cp.vertices_coords[0][0]).toBe(0);
  });
  it('is valid FOLD: validates without a warning and round-trips through text', () => {
    const f = creasePatternToFold(cp);
    expect(validateFold(f).warnings).toEqual([]);
    expect(parseFold(stringifyFold(f)).fold).toEqual(f);
  });
});

describe('foldedStateToFold', () => {
  const folded = [0, 0, 0, 10, 0, 0, 0, 0, 0, 0, 10, 0]; // vertex 2 folded onto vertex 0 across the diagonal
  it('writes the crease pattern as frame 0 and the folded state as an inheriting foldedForm frame', () => {
    const f = foldedStateToFold(cp, Float64Array.from(folded));
    expect(f.vertices_coords).toEqual(cp.vertices_coords);
    expect(f.file_frames).toEqual([
      {
        frame_classes: ['foldedForm'],
        frame_attributes: ['3D'],
        frame_inherit: true,
        frame_parent: 0,
        vertices_coords: [[0, 0, 0], [10, 0, 0], [0, 0, 0], [0, 10, 0]],
      },
    ]);
  });
  it('the folded frame, read through frame_inherit, has the pattern’s edges and the 3D coordinates', () => {
    const f = foldedStateToFold(cp, folded);
    // Strip the top-level geometry: parseFold then resolves file_frames[0] through its parent.
    const { vertices_coords: _v, ...rest } = JSON.parse(stringifyFold(f)) as FoldFile;
    const { fold } = parseFold(JSON.stringify({ ...rest, file_frames: f.file_frames }));
    expect(fold.vertices_coords[2]).toEqual([0, 0, 0]);
    expect(fold.edges_vertices).toEqual(cp.edges_vertices);
    expect(fold.frame_classes).toEqual(['foldedForm']);
  });
  it('carries measured fold angles and titles, one frame per state, in order', () => {
    const flat = [0, 0, 0, 10, 0, 0, 10, 10, 0, 0, 10, 0];
    const f = foldedStatesToFold(cp, [
      { coords: flat, edgesFoldAngle: [0, 0, 0, 0, 0], title: 'flat' },
      { coords: folded, edgesFoldAngle: [0, 0, 0, 0, 180], title: 'folded' },
    ]);
    expect(f.file_frames!.map((fr) => [fr.frame_title, fr.edges_foldAngle, fr.frame_attributes])).toEqual([
      ['flat', [0, 0, 0, 0, 0], ['3D']],
      ['folded', [0, 0, 0, 0, 180], ['3D']],
    ]);
    expect(validateFold(JSON.parse(stringifyFold(f))).warnings).toEqual([]);
    expect(() => foldedStatesToFold(cp, [{ coords: flat }, { coords: folded, edgesFoldAngle: [0, 0] }])).toThrow(
      'states[1].edgesFoldAngle: has 2 angles, expected one per edge (5)',
    );
  });
  it('refuses a wrong-sized or non-finite position array', () => {
    expect(() => foldedStateToFold(cp, [0, 0, 0])).toThrow(FoldError);
    const bad = folded.slice();
    bad[7] = NaN;
    expect(() => foldedStateToFold(cp, bad)).toThrow('coords3d[2]: vertex 2 has a non-finite position (0, NaN, 0)');
  });
});

describe('stringifyFold', () => {
  it('puts one property per line, one element per line for long arrays, short arrays inline', () => {
    const big: CreasePattern = {
      ...cp,
      vertices_coords: Array.from({ length: 200 }, (_, i) => [i, i * 0.5]),
    };
    const text = stringifyFold(creasePatternToFold(big));
    const lines = text.split('\n');
    expect(lines).toContain('    [199,99.5]');
    expect(lines).toContain('  "edges_assignment": ["B","B","B","B","V"],');
    expect(lines[0]).toBe('{');
    expect(text.endsWith('}\n')).toBe(true);
  });
  it('any JSON object reads back as JSON.stringify would write it', () => {
    fc.assert(
      fc.property(fc.dictionary(fc.string(), fc.jsonValue()), (obj) => {
        expect(JSON.parse(stringifyFold(obj as FoldFile))).toEqual(JSON.parse(JSON.stringify(obj)));
      }),
      { numRuns: 200 },
    );
  });
  it('random valid FOLD objects survive stringify → parseFold unchanged and without warnings', () => {
    fc.assert(
      fc.property(validFold(), (fold) => {
        const { fold: back, warnings } = parseFold(stringifyFold(fold));
        expect(warnings).toEqual([]);
        expect(back).toEqual(fold);
      }),
      { numRuns: 150 },
    );
  });
});

/** Any JSON value as it reads back from text (fc.jsonValue may give −0, which no file can hold). */
const jsonText = fc.jsonValue().map((v) => JSON.parse(JSON.stringify(v)) as unknown);
/** −0 becomes 0 in JSON text, so the generator writes 0 (documented in stringifyFold). */
const num = fc.double({ noNaN: true, noDefaultInfinity: true }).map((x) => x + 0);
const angleFor = (a: Assignment) =>
  a === 'M' ? fc.double({ min: -180, max: 0, noNaN: true }).map((x) => x + 0)
  : a === 'V' ? fc.double({ min: 0, max: 180, noNaN: true }).map((x) => x + 0)
  : a === 'F' || a === 'J' ? fc.constant(0)
  : fc.option(fc.double({ min: -180, max: 180, noNaN: true }).map((x) => x + 0), { nil: null });

function validFold(): fc.Arbitrary<FoldFile> {
  return fc
    .record({ nv: fc.integer({ min: 3, max: 25 }), dim: fc.constantFrom(2, 3), ne: fc.integer({ min: 0, max: 40 }) })
    .chain(({ nv, dim, ne }) =>
      fc.record(
        {
          file_spec: fc.constantFrom(1, 1.1, 1.2),
          file_title: fc.string(),
          vertices_coords: fc.array(fc.array(num, { minLength: dim, maxLength: dim }), { minLength: nv, maxLength: nv }),
          edges: fc.array(
            fc.tuple(fc.nat(nv - 1), fc.integer({ min: 1, max: nv - 1 }), fc.constantFrom(...ASSIGNMENTS)).chain(([a, off, s]) =>
              angleFor(s).map((t) => ({ ev: [a, (a + off) % nv] as [number, number], s, t })),
            ),
            { minLength: ne, maxLength: ne },
          ),
          faces_vertices: fc.array(fc.uniqueArray(fc.nat(nv - 1), { minLength: 3, maxLength: Math.max(3, nv) }), { maxLength: 10 }),
          'ox:custom': jsonText,
          file_frames: fc.array(fc.dictionary(fc.string(), jsonText, { maxKeys: 4 }), { maxLength: 2 }),
        },
        { requiredKeys: ['vertices_coords', 'edges'] },
      ),
    )
    .map(({ edges, ...rest }) => {
      const fold: FoldFile = { ...rest };
      if (fold.faces_vertices && fold.faces_vertices.some((f) => f.length < 3)) delete fold.faces_vertices;
      fold.edges_vertices = edges.map((e) => e.ev);
      fold.edges_assignment = edges.map((e) => e.s);
      fold.edges_foldAngle = edges.map((e) => e.t);
      return fold;
    });
}
