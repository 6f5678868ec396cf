// compileModel: counts, frames, adjacency, 3D rest geometry and the errors for bad input.
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { evaluate } from '../../../app/model/forces.ts';
import { CREASE_FACET, CREASE_FOLD, CREASE_FREE, DEFAULT_PARAMS } from '../../../app/model/types.ts';
import { FoldError, type CreasePattern } from '../../../app/fold/types.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { fromTriangles, singleCrease } from './patterns.ts';

describe('face stiffness in Origami Simulator units', () => {
  // A 4 × 2 sheet: its bounding-sphere radius is the half diagonal √5, the model frame's unit its extent 4.
  const cp = fromTriangles([[2, 1], [6, 1], [6, 3], [2, 3]], [[0, 1, 2], [0, 2, 3]], { '0-2': { assignment: 'F', angle: 0 } });
  const m = compileModel(cp);
  it('records R / extent', () => {
    expect(m.faceStiffnessScale).toBeCloseTo(Math.sqrt(5) / 4, 15);
  });
  it('the face-angle energy is ½ kFace · R/extent · Σ (α − α0)², in any file unit', () => {
    // Shear node 2 by 0.1 in the model frame; only the face springs are on.
    const params = { ...DEFAULT_PARAMS, EA: 0, kFold: 0, kFacet: 0, kFace: 0.2 };
    const x = Float64Array.from(m.restPositions);
    x[6] += 0.1;
    const angle = (p: number[], q: number[], r: number[]) => {
      const u = [q[0] - p[0], q[1] - p[1]], v = [r[0] - p[0], r[1] - p[1]];
      return Math.atan2(Math.abs(u[0] * v[1] - u[1] * v[0]), u[0] * v[0] + u[1] * v[1]);
    };
    const pt = (a: Float64Array, i: number) => [a[3 * i], a[3 * i + 1]];
    let sum = 0;
    for (const [a, b, c] of [[0, 1, 2], [0, 2, 3]]) {
      for (const [p, q, r] of [[a, b, c], [b, c, a], [c, a, b]]) {
        sum += (angle(pt(x, p), pt(x, q), pt(x, r)) - angle(pt(m.restPositions, p), pt(m.restPositions, q), pt(m.restPositions, r))) ** 2;
      }
    }
    expect(evaluate(m, params, 0, x, null)).toBeCloseTo(0.5 * 0.2 * (Math.sqrt(5) / 4) * sum, 14);
    // The same sheet in millimetres (× 25.4) has the same model frame and energy.
    const mm = compileModel({ ...cp, vertices_coords: cp.vertices_coords.map((c) => c.map((v) => v * 25.4)) });
    expect(mm.faceStiffnessScale).toBeCloseTo(m.faceStiffnessScale, 14);
  });
});

describe('compileModel', () => {
  it('frames the pattern: internal = (pattern − center) / max extent', () => {
    const cp = fromTriangles([[2, 1], [6, 1], [6, 3], [2, 3]], [[0, 1, 2], [0, 2, 3]], { '0-2': { assignment: 'F', angle: 0 } });
    const m = compileModel(cp);
    expect(m.scale).toBe(4);
    expect(m.center).toEqual([4, 2, 0]);
    expect(Array.from(m.restPositions.subarray(0, 3))).toEqual([-0.5, -0.25, 0]);
    expect(m.beamCount).toBe(5);
    expect(m.creaseCount).toBe(1);
    expect(m.creaseKind[0]).toBe(CREASE_FACET);
    expect(m.creaseRestLength[0]).toBeCloseTo(Math.hypot(1, 0.5), 15);
    // Face angles sum to π per triangle.
    for (let f = 0; f < m.faceCount; f++) {
      expect(m.faceRestAngles[3 * f] + m.faceRestAngles[3 * f + 1] + m.faceRestAngles[3 * f + 2]).toBeCloseTo(Math.PI, 14);
    }
  });

  it('builds consistent CSR adjacency for every element kind', () => {
    const { pattern } = miuraOri({ cellsX: 2, cellsY: 2, a: 1, b: 1, gamma: Math.PI / 3 });
    const m = compileModel(pattern);
    const check = (start: Uint32Array, list: Uint32Array, elems: Uint32Array, slots: number) => {
      expect(start[m.nodeCount]).toBe(elems.length);
      for (let v = 0; v < m.nodeCount; v++) {
        for (let t = start[v]; t < start[v + 1]; t++) expect(elems[list[t]]).toBe(v); // entry = element·slots + role
      }
      expect(list.length % slots).toBe(0);
    };
    check(m.nodeBeamStart, m.nodeBeams, m.beams, 2);
    check(m.nodeCreaseStart, m.nodeCreases, m.creases, 4);
    check(m.nodeFaceStart, m.nodeFaces, m.faces, 3);
  });

  it('maps assignments to crease kinds and targets', () => {
    const kinds = (a: 'M' | 'V' | 'F' | 'J' | 'U' | 'B', angle: number | null) => {
      const m = compileModel(singleCrease(a, angle));
      return m.creaseCount === 0 ? null : [m.creaseKind[0], m.creaseTargetAngle[0]];
    };
    expect(kinds('V', 120)).toEqual([CREASE_FOLD, (120 * Math.PI) / 180]);
    expect(kinds('M', -120)).toEqual([CREASE_FOLD, (-120 * Math.PI) / 180]);
    expect(kinds('F', 0)).toEqual([CREASE_FACET, 0]);
    expect(kinds('J', 0)).toEqual([CREASE_FACET, 0]);
    expect(kinds('U', null)).toEqual([CREASE_FREE, 0]);
    expect(kinds('V', null)?.[0]).toBe(CREASE_FREE); // FOLD: a null angle is a free hinge
    expect(kinds('B', 0)).toBeNull();
  });

  it('takes rest lengths and angles from 3D coordinates (folded Miura is stress-free at 100 %)', () => {
    const { pattern, folded } = miuraOri({ cellsX: 2, cellsY: 2, a: 1, b: 1, gamma: Math.PI / 3, theta: Math.PI / 5 });
    const cp3: CreasePattern = { ...pattern, vertices_coords: pattern.vertices_coords.map((_, v) => [folded[3 * v], folded[3 * v + 1], folded[3 * v + 2]]) };
    const m = compileModel(cp3);
    const flat = compileModel(pattern);
    for (let c = 0; c < m.creaseCount; c++) {
      // The rest angle is the folded angle, which equals the file's target on the rigid path.
      if (m.creaseKind[c] === CREASE_FOLD) expect(m.creaseRestAngle[c]).toBeCloseTo(m.creaseTargetAngle[c], 12);
      else expect(m.creaseRestAngle[c]).toBeCloseTo(0, 12);
    }
    for (let b = 0; b < m.beamCount; b++) expect(m.beamRestLength[b] * m.scale).toBeCloseTo(flat.beamRestLength[b] * flat.scale, 12);
    const f = new Float64Array(3 * m.nodeCount);
    expect(evaluate(m, DEFAULT_PARAMS, 1, m.restPositions, f)).toBeLessThan(1e-24);
    expect(Math.max(...f.map(Math.abs))).toBeLessThan(1e-12);
  });

  it('rejects bad input with errors naming the element', () => {
    const base = singleCrease('V', 90);
    const bad = (patch: Partial<CreasePattern>, where: RegExp) => {
      const cp = { ...base, ...patch } as CreasePattern;
      expect(() => compileModel(cp)).toThrow(where);
      try { compileModel(cp); } catch (e) { expect(e).toBeInstanceOf(FoldError); }
    };
    bad({ faces_vertices: [[0, 1, 2, 3]] }, /faces_vertices\[0\].*triangles/);
    bad({ faces_vertices: [[0, 1, 2], [1, 0, 7]] }, /faces_vertices\[1\].*vertex index 7/);
    bad({ faces_vertices: [[0, 2, 1], [1, 0, 3]] }, /faces_vertices\[0\].*clockwise/);
    bad({ vertices_coords: [[0, 0], [1, 0], [2, 0], [0.5, -1]] }, /faces_vertices\[0\].*degenerate/);
    bad({ faces_vertices: [[0, 1, 2], [0, 3, 2]] }, /faces_vertices\[1\].*not in edges_vertices/);
    bad({ vertices_coords: [[0, 0], [1, 0], [0.5, NaN], [0.5, -1]] }, /vertices_coords\[2\]/);
    bad({ edges_assignment: ['V'] }, /edges_assignment/);
  });
});
