import { describe, expect, it } from 'vitest';
import { validateFold } from '../../../app/fold/validate.ts';
import { errorOf } from './errorOf.ts';

/** A unit square with one diagonal valley, as a fresh object each time (tests mutate it). */
const square = (): Record<string, unknown> => ({
  vertices_coords: [[0, 0], [1, 0], [1, 1], [0, 1]],
  edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
  edges_assignment: ['B', 'B', 'B', 'B', 'V'],
  edges_foldAngle: [0, 0, 0, 0, 180],
  faces_vertices: [[0, 1, 2], [0, 2, 3]],
});

const message = (patch: Record<string, unknown>) => errorOf(() => validateFold({ ...square(), ...patch }, 'sq.fold')).message;

describe('validateFold rejects bad fields, naming file, field and index', () => {
  it.each<[string, Record<string, unknown>, string]>([
    ['coords not an array', { vertices_coords: 5 }, 'sq.fold: vertices_coords: must be an array, got a number'],
    ['missing coords', { vertices_coords: undefined }, 'sq.fold: vertices_coords: missing'],
    ['no vertices', { vertices_coords: [] }, 'sq.fold: vertices_coords: is empty'],
    ['coordinate as a string', { vertices_coords: [[0, 0], [1, 0], [1, '1'], [0, 1]] }, 'sq.fold: vertices_coords[2][1]: "1" is not a finite number'],
    ['coordinate null (how JSON.stringify writes NaN)', { vertices_coords: [[0, 0], [1, 0], [1, 1], [null, 1]] }, 'sq.fold: vertices_coords[3][0]: null is not a finite number'],
    ['NaN coordinate', { vertices_coords: [[0, 0], [NaN, 0], [1, 1], [0, 1]] }, 'sq.fold: vertices_coords[1][0]: NaN is not a finite number'],
    ['Infinity (JSON 1e400)', { vertices_coords: [[0, 0], [1, 0], [1, 1], [0, Infinity]] }, 'sq.fold: vertices_coords[3][1]: Infinity is not a finite number'],
    ['2D and 3D mixed', { vertices_coords: [[0, 0], [1, 0, 0], [1, 1], [0, 1]] }, 'sq.fold: vertices_coords[1]: has 3 coordinates but vertices_coords[0] has 2'],
    ['1D', { vertices_coords: [[0], [1], [1], [0]] }, 'sq.fold: vertices_coords[0]: has 1 coordinates (expected 2 or 3)'],
    ['edge out of range', { edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 40]] }, 'sq.fold: edges_vertices[4][1]: refers to vertex 40 of 4 (indices 0–3)'],
    ['negative index', { edges_vertices: [[0, 1], [-1, 2], [2, 3], [3, 0], [0, 2]] }, 'sq.fold: edges_vertices[1][0]: refers to vertex -1 of 4 (indices 0–3)'],
    ['fractional index', { edges_vertices: [[0, 1], [1, 2.5], [2, 3], [3, 0], [0, 2]] }, 'sq.fold: edges_vertices[1][1]: 2.5 is not a vertex index'],
    ['edge not a pair', { edges_vertices: [[0, 1], [1, 2, 3], [2, 3], [3, 0], [0, 2]] }, 'sq.fold: edges_vertices[1]: must be a pair of vertex indices, got [1,2,3]'],
    ['face out of range', { faces_vertices: [[0, 1, 2], [0, 2, 7]] }, 'sq.fold: faces_vertices[1][2]: refers to vertex 7 of 4 (indices 0–3)'],
    ['face of two vertices', { faces_vertices: [[0, 1, 2], [0, 2]] }, 'sq.fold: faces_vertices[1]: has 2 vertices (a face needs at least 3)'],
    ['assignment length', { edges_assignment: ['B', 'B', 'B', 'B'] }, 'sq.fold: edges_assignment: has 4 entries but edges_vertices has 5'],
    ['angle length', { edges_foldAngle: [0, 0, 0, 0, 180, 0] }, 'sq.fold: edges_foldAngle: has 6 entries but edges_vertices has 5'],
    ['unknown assignment X', { edges_assignment: ['B', 'B', 'X', 'B', 'V'] }, 'sq.fold: edges_assignment[2]: unknown assignment "X" (expected one of B M V F U C J)'],
    ['assignment not a string', { edges_assignment: ['B', 'B', 'B', 3, 'V'] }, 'sq.fold: edges_assignment[3]: unknown assignment 3 (expected one of B M V F U C J)'],
    ['assignment "constructor"', { edges_assignment: ['B', 'B', 'B', 'constructor', 'V'] }, 'sq.fold: edges_assignment[3]: unknown assignment "constructor" (expected one of B M V F U C J)'],
    ['angle past 180', { edges_foldAngle: [0, 0, 0, 0, 270] }, 'sq.fold: edges_foldAngle[4]: 270 is outside [-180, 180] degrees'],
    ['angle a string', { edges_foldAngle: [0, '0', 0, 0, 180] }, 'sq.fold: edges_foldAngle[1]: "0" is not a finite number or null'],
    ['edges_faces out of range', { edges_faces: [[0], [0], [1], [1], [0, 2]] }, 'sq.fold: edges_faces[4][1]: refers to face 2 of 2 (indices 0–1)'],
    ['faces_edges length', { faces_edges: [[0, 1, 4]] }, 'sq.fold: faces_edges: has 1 entries but there are 2 faces'],
    ['faceOrders order', { faceOrders: [[0, 1, 2]] }, 'sq.fold: faceOrders[0][2]: must be 1, -1 or 0, got 2'],
    ['edges without edges_vertices', { edges_vertices: undefined }, 'sq.fold: edges_assignment: is given but edges_vertices is missing'],
    ['file_frames not an array', { file_frames: {} }, 'sq.fold: file_frames: must be an array, got an object'],
  ])('%s', (_what, patch, expected) => {
    expect(message(patch)).toBe(expected);
  });
  it('a top level that is not an object', () => {
    expect(errorOf(() => validateFold([1, 2], 'a.fold')).message).toBe('a.fold: top level must be a JSON object, got an array');
    expect(errorOf(() => validateFold(null, 'a.fold')).message).toBe('a.fold: top level must be a JSON object, got null');
  });
  it('no edges and no faces', () => {
    expect(errorOf(() => validateFold({ vertices_coords: [[0, 0]] }, 'a.fold')).message).toMatch(/^a\.fold: edges_vertices: missing/);
  });
  it('a long bad value is shortened in the message', () => {
    const m = message({ edges_vertices: [[0, 1], Array.from({ length: 1000 }, (_, i) => i), [2, 3], [3, 0], [0, 2]] });
    expect(m.length).toBeLessThan(120);
  });
});

describe('validateFold normalises', () => {
  it('does not modify its input', () => {
    const input = { ...square(), edges_assignment: ['b', 'b', 'b', 'b', 'v'], edges_foldAngle: [0, 0, 0, 0, -90] };
    const copy = structuredClone(input);
    validateFold(input);
    expect(input).toEqual(copy);
  });
  it('a valley with a negative angle is flipped, with one warning for all such edges', () => {
    const { fold, warnings } = validateFold({
      ...square(),
      edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2], [1, 3]],
      edges_assignment: ['B', 'B', 'B', 'B', 'V', 'V'],
      edges_foldAngle: [0, 0, 0, 0, -90, -45],
      faces_vertices: undefined,
    });
    expect(fold.edges_foldAngle).toEqual([0, 0, 0, 0, 90, 45]);
    expect(warnings).toEqual(['edges_foldAngle: 2 edges valley with a negative angle, sign flipped (first: edges_foldAngle[4] = -90)']);
  });
  it('a mountain with a positive angle is flipped; F and J are driven flat; M/V null get ±180', () => {
    const { fold, warnings } = validateFold({
      vertices_coords: [[0, 0], [1, 0], [2, 0], [3, 0], [4, 0]],
      edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 4], [4, 0]],
      edges_assignment: ['M', 'F', 'J', 'M', 'V'],
      edges_foldAngle: [30, 10, -5, null, null],
    });
    expect(fold.edges_foldAngle).toEqual([-30, 0, 0, -180, 180]);
    expect(warnings).toHaveLength(5);
  });
  it('B, C and U keep the angle they are given, null included', () => {
    const { fold, warnings } = validateFold({
      vertices_coords: [[0, 0], [1, 0], [2, 0]],
      edges_vertices: [[0, 1], [1, 2], [2, 0]],
      edges_assignment: ['B', 'C', 'U'],
      edges_foldAngle: [null, 0, 45],
    });
    expect(fold.edges_foldAngle).toEqual([null, 0, 45]);
    expect(warnings).toEqual([]);
  });
  it('angles a rounding error past ±180 are clamped', () => {
    const { fold } = validateFold({ ...square(), edges_foldAngle: [0, 0, 0, 0, 180.00000000000003] });
    expect(fold.edges_foldAngle[4]).toBe(180);
  });
  it('default angles: M −180, V +180, F/J/B/C 0, U null', () => {
    const { fold, warnings } = validateFold({
      vertices_coords: [[0, 0], [1, 0], [2, 0], [3, 0], [4, 0], [5, 0], [6, 0]],
      edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 4], [4, 5], [5, 6], [6, 0]],
      edges_assignment: ['M', 'V', 'F', 'J', 'B', 'C', 'U'],
    });
    expect(fold.edges_foldAngle).toEqual([-180, 180, 0, 0, 0, 0, null]);
    expect(warnings).toEqual([]);
  });
  it('missing assignments: one-face edges B, the rest from the angle sign, one warning', () => {
    const { fold, warnings } = validateFold({ ...square(), edges_assignment: undefined, edges_foldAngle: [0, 0, 0, 0, -60] });
    expect(fold.edges_assignment).toEqual(['B', 'B', 'B', 'B', 'M']);
    expect(warnings).toHaveLength(1);
    const noAngles = validateFold({ ...square(), edges_assignment: undefined, edges_foldAngle: undefined, faces_vertices: undefined });
    expect(noAngles.fold.edges_assignment).toEqual(['U', 'U', 'U', 'U', 'U']);
    expect(noAngles.fold.edges_foldAngle).toEqual([null, null, null, null, null]);
  });
  it('a self-loop is dropped from every edge field, and edge references are renumbered', () => {
    const input = {
      ...square(),
      edges_vertices: [[0, 1], [1, 2], [2, 2], [2, 3], [3, 0], [0, 2]],
      edges_assignment: ['B', 'B', 'V', 'B', 'B', 'V'],
      edges_foldAngle: [0, 0, 90, 0, 0, 180],
      edges_custom: ['a', 'b', 'loop', 'c', 'd', 'e'],
      faces_edges: [[0, 1, 5], [5, 3, 4]],
      vertices_edges: [[0, 4, 5], [0, 1], [1, 2, 3, 5], [3, 4]],
      edgeOrders: [[2, 5, 1], [0, 5, -1]],
    };
    const { fold, warnings } = validateFold(input);
    expect(fold.edges_vertices).toEqual([[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]]);
    expect(fold.edges_assignment).toEqual(['B', 'B', 'B', 'B', 'V']);
    expect(fold.edges_foldAngle).toEqual([0, 0, 0, 0, 180]);
    expect(fold.edges_custom).toEqual(['a', 'b', 'c', 'd', 'e']);
    // Oracle: each face's edges still join its own vertices after renumbering.
    expect(fold.faces_edges).toEqual([[0, 1, 4], [4, 2, 3]]);
    expect(fold.vertices_edges).toEqual([[0, 3, 4], [0, 1], [1, 2, 4], [2, 3]]);
    expect(fold.edgeOrders).toEqual([[0, 4, -1]]);
    expect(warnings).toEqual(['edges_vertices: dropped 1 self-loop edge (first: edges_vertices[2])']);
  });
  it('3D coordinates are accepted', () => {
    const { fold } = validateFold({ ...square(), vertices_coords: [[0, 0, 0], [1, 0, 0], [1, 1, 0.5], [0, 1, 0]] });
    expect(fold.vertices_coords[2]).toEqual([1, 1, 0.5]);
  });
});
