import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { locateJsonError, MAX_JSON_DEPTH, parseFold } from '../../../app/fold/parseFold.ts';
import { errorOf } from './errorOf.ts';
import { REFERENCE_DIR } from '../../fixtures/reference.ts';

const REFERENCE = REFERENCE_DIR;

function foldFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    return statSync(p).isDirectory() ? foldFiles(p) : name.endsWith('.fold') ? [p] : [];
  });
}

const square = {
  vertices_coords: [[0, 0], [1, 0], [1, 1], [0, 1]],
  edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
  edges_assignment: ['B', 'B', 'B', 'B', 'V'],
};

describe('parseFold on real files', () => {
  const files = foldFiles(REFERENCE);
  it('finds the reference FOLD files', () => {
    // 5 fold-spec examples + 5 Origami Simulator box-pleat files (README); fewer means the folder moved.
    expect(files.length).toBeGreaterThanOrEqual(10);
  });
  it.each(files.map((f) => [f.slice(REFERENCE.length + 1), f]))('%s parses and validates', (_name, file) => {
    const text = readFileSync(file, 'utf8');
    const raw = JSON.parse(text);
    const { fold, warnings } = parseFold(text, file);
    // Oracle: the raw JSON itself. Geometry and edges are kept as written; assignments are the file's, upper case.
    expect(fold.vertices_coords).toEqual(raw.vertices_coords);
    expect(fold.edges_vertices).toEqual(raw.edges_vertices);
    expect(fold.edges_assignment).toEqual(raw.edges_assignment.map((a: string) => a.toUpperCase()));
    expect(fold.edges_foldAngle).toHaveLength(raw.edges_vertices.length);
    if (raw.edges_foldAngle) expect(fold.edges_foldAngle).toEqual(raw.edges_foldAngle); // these files are consistent
    expect(warnings).toEqual([]);
  });
  it('fills missing fold angles from assignments (simple.fold has none: V +180, M −180, B 0)', () => {
    const { fold } = parseFold(readFileSync(join(REFERENCE, 'fold-spec/simple.fold'), 'utf8'));
    expect(fold.edges_foldAngle).toEqual([180, -180, -180, 0, 0, 0, 0, 0, 0]);
  });
  it('keeps 3D coordinates (box.fold)', () => {
    const { fold } = parseFold(readFileSync(join(REFERENCE, 'fold-spec/box.fold'), 'utf8'));
    expect(fold.vertices_coords.every((c) => c.length === 3)).toBe(true);
  });
});

describe('parseFold JSON errors name the source and line:column', () => {
  it.each([
    ['truncated object', '{"vertices_coords": [[0,0],', 'f.fold:1:28', /ends early/],
    ['truncated string', '{"vertices_coords', 'f.fold:1:2', /string not closed/],
    ['missing colon', '{\n  "a" 1\n}', 'f.fold:2:7', /expected ':'/],
    ['trailing comma', '{\n  "a": [1,\n  ]\n}', 'f.fold:3:3', /expected a JSON value, got '\]'/],
    ['NaN literal', '{"a": NaN}', 'f.fold:1:7', /expected a JSON value, got 'N'/],
    ['empty file', '', 'f.fold:1:1', /ends early/],
    ['garbage after the value', '{}\n}', 'f.fold:2:1', /after the end/],
    ['single quotes', "{'a': 1}", 'f.fold:1:2', /property name in double quotes/],
    ['bad escape', '{"a": "\\q"}', 'f.fold:1:8', /bad escape/],
    ['raw newline in a string', '{"a": "x\ny"}', 'f.fold:1:9', /control character/],
  ])('%s', (_what, text, where, problem) => {
    const e = errorOf(() => parseFold(text, 'f.fold'));
    expect(e.where).toBe(where);
    expect(e.message).toMatch(problem);
    expect(e.message.startsWith(`${where}: invalid JSON`)).toBe(true);
  });
  it('the scanner accepts what JSON.parse accepts', () => {
    const texts = ['{}', '[]', '0', '-0.5e+3', '"\\u00e9\\n"', '{"a":[true,false,null,{"b":[]}]}', ' \t\r\n{"x" : 1 } '];
    for (const t of texts) {
      expect(() => JSON.parse(t)).not.toThrow();
      expect(locateJsonError(t)).toBeNull();
    }
  });
  it('the scanner rejects what JSON.parse rejects', () => {
    for (const t of ['01', '1.', '.5', '+1', '-', 'tru', '[1,]', '{"a":1,}', '"\\u12"', '{"a"}', '[', '[]]']) {
      expect(() => JSON.parse(t)).toThrow(SyntaxError);
      expect(locateJsonError(t)).not.toBeNull();
    }
  });
  it('skips a UTF-8 byte-order mark', () => {
    expect(parseFold('\uFEFF' + JSON.stringify(square)).fold.vertices_coords).toHaveLength(4);
  });
  it(`refuses nesting deeper than ${MAX_JSON_DEPTH} and accepts ${MAX_JSON_DEPTH}`, () => {
    const nest = (d: number) => '['.repeat(d) + ']'.repeat(d);
    const ok = JSON.stringify({ ...square, custom: 'X' }).replace('"X"', nest(MAX_JSON_DEPTH - 1));
    expect(parseFold(ok).fold.custom).toBeDefined();
    const deep = JSON.stringify({ ...square, custom: 'X' }).replace('"X"', nest(MAX_JSON_DEPTH));
    expect(errorOf(() => parseFold(deep, 'd.fold')).message).toMatch(/^d\.fold:1:\d+: JSON nested deeper than 512/);
  });
  it('brackets inside strings do not count as nesting', () => {
    const text = JSON.stringify({ ...square, note: '['.repeat(10_000) + '"\\' });
    expect(parseFold(text).fold.note).toHaveLength(10_002);
  });
});

describe('parseFold accepts what other tools write', () => {
  it('lower-case assignments, upper-cased without a warning', () => {
    const { fold, warnings } = parseFold(JSON.stringify({ ...square, edges_assignment: ['b', 'b', 'B', 'b', 'm'] }));
    expect(fold.edges_assignment).toEqual(['B', 'B', 'B', 'B', 'M']);
    expect(fold.edges_foldAngle).toEqual([0, 0, 0, 0, -180]);
    expect(warnings).toEqual([]);
  });
  it("FOLD 1.0's edges_foldAngles is renamed", () => {
    const { fold } = parseFold(JSON.stringify({ ...square, edges_foldAngles: [0, 0, 0, 0, 90] }));
    expect(fold.edges_foldAngle).toEqual([0, 0, 0, 0, 90]);
    expect(fold.edges_foldAngles).toBeUndefined();
  });
  it('both spellings: the FOLD 1.1 one wins, with a warning', () => {
    const { fold, warnings } = parseFold(
      JSON.stringify({ ...square, edges_foldAngle: [0, 0, 0, 0, 90], edges_foldAngles: [0, 0, 0, 0, 45] }),
    );
    expect(fold.edges_foldAngle[4]).toBe(90);
    expect(warnings.join()).toMatch(/edges_foldAngles/);
  });
  it('geometry only in file_frames: the first frame with vertices_coords is used, frames kept', () => {
    const frames = [{ frame_title: 'empty' }, { ...square, frame_title: 'cp' }];
    const { fold, warnings } = parseFold(JSON.stringify({ file_spec: 1.1, file_frames: frames }));
    expect(fold.vertices_coords).toEqual(square.vertices_coords);
    expect(fold.frame_title).toBe('cp');
    expect(fold.file_frames).toEqual(frames);
    expect(warnings.join()).toMatch(/file_frames\[1\]/);
  });
  it('a frame that inherits gets its parent’s edges', () => {
    const { edges_vertices, edges_assignment, ...rest } = square;
    const frames = [
      { edges_vertices, edges_assignment, vertices_coords: rest.vertices_coords },
      { frame_inherit: true, frame_parent: 1, vertices_coords: [[0, 0, 0], [1, 0, 0], [1, 1, 1], [0, 1, 0]] },
    ];
    // Top level has no geometry; frame 1 (file_frames[0]) is the first with vertices_coords.
    expect(parseFold(JSON.stringify({ file_frames: frames })).fold.vertices_coords[2]).toEqual([1, 1]);
    // Frame 2 inherits edges from frame 1: only reachable through resolveFrame when frame 1 lacks coords.
    const frames2 = [{ edges_vertices, edges_assignment }, frames[1]];
    const { fold } = parseFold(JSON.stringify({ file_frames: frames2 }));
    expect(fold.vertices_coords[2]).toEqual([1, 1, 1]);
    expect(fold.edges_vertices).toEqual(edges_vertices);
    expect(fold.frame_inherit).toBeUndefined();
  });
  it('errors in a promoted frame name the frame', () => {
    const frames = [{ ...square, edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 9], [0, 2]] }];
    expect(errorOf(() => parseFold(JSON.stringify({ file_frames: frames }), 'x.fold')).message).toBe(
      'x.fold: file_frames[0].edges_vertices[3][1]: refers to vertex 9 of 4 (indices 0–3)',
    );
  });
  it('a frame_parent cycle is an error, not a hang', () => {
    const frames = [{ frame_inherit: true, frame_parent: 2 }, { frame_inherit: true, frame_parent: 1 }];
    expect(errorOf(() => parseFold(JSON.stringify({ file_frames: frames }))).message).toMatch(/cycle/);
  });
  it('missing faces_vertices is fine; missing edges are built from faces', () => {
    expect(parseFold(JSON.stringify(square)).fold.faces_vertices).toBeUndefined();
    const { fold, warnings } = parseFold(
      JSON.stringify({ vertices_coords: square.vertices_coords, faces_vertices: [[0, 1, 2], [0, 2, 3]] }),
    );
    // Oracle: a square split by its diagonal has 4 boundary edges and 1 shared one.
    expect(fold.edges_vertices).toHaveLength(5);
    const diagonal = fold.edges_vertices.findIndex(([a, b]) => a + b === 2 && a !== 1);
    expect(fold.edges_assignment[diagonal]).toBe('U');
    expect(fold.edges_assignment.filter((a) => a === 'B')).toHaveLength(4);
    expect(warnings.join()).toMatch(/built 5 edges/);
  });
});
