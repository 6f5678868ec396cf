// app/gpgpu/packModel.ts's gather entries against the model they were packed from: for every node of real patterns,
// its crease entries (crease texel, role) are exactly the creases that name it in that role, each once, and its
// face entries name the other two corners of exactly the faces it is a corner of, with their rest angles. An
// invariant of the model's own arrays, so the oracle is exact equality (the angles: their float32 values).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import type { OrigamiModel } from '../../../app/model/types.ts';
import { packModel, packTexel } from '../../../app/gpgpu/packModel.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { ORIGAMI_SIMULATOR_DIR } from '../../fixtures/reference.ts';

const REF = ORIGAMI_SIMULATOR_DIR;
const fromFile = (path: string) => compileModel(importPattern(readFileSync(join(REF, path), 'utf8'), { filename: path }).fold);
const MODELS: [string, () => OrigamiModel][] = [
  ['Miura 6×5', () => compileModel(miuraOri({ cellsX: 6, cellsY: 5, a: 1, b: 1, gamma: Math.PI / 3 }).pattern)],
  ['waterbomb base', () => fromFile('Bases/waterbombBase.svg')],
  ['bird base', () => fromFile('Bases/birdBase.svg')],
];

describe('packModel: gather entries', () => {
  for (const [name, make] of MODELS) {
    it(`${name}: every node's crease entries are exactly the creases naming it, with its role`, () => {
      const model = make();
      expect(model.creaseCount).toBeGreaterThan(0);
      const p = packModel(model);
      const cw = p.creaseNodes.layout.width;
      const A = p.nodeAdjacency.data, E = p.creaseEntries.data;
      const expected: string[][] = Array.from({ length: model.nodeCount }, () => []);
      for (let c = 0; c < model.creaseCount; c++) {
        for (let r = 0; r < 4; r++) expected[model.creases[4 * c + r]].push(`${c}:${r}`);
      }
      for (let v = 0; v < model.nodeCount; v++) {
        const got: string[] = [];
        for (let e = A[4 * v + 2]; e < A[4 * v + 3]; e++) {
          const x = E[4 * e], y = E[4 * e + 1], role = E[4 * e + 2];
          expect(x).toBeLessThan(cw);
          const c = x + cw * y;
          expect(model.creases[4 * c + role]).toBe(v);
          got.push(`${c}:${role}`);
        }
        expect(got.sort()).toEqual(expected[v].slice().sort());
      }
    });

    it(`${name}: every node's face entries are the next and previous corners of its faces, with rest angles`, () => {
      const model = make();
      const p = packModel(model);
      const nw = p.restPositions.layout.width;
      const I = p.nodeInfo.data, F = p.faceEntries.data;
      const expected: string[][] = Array.from({ length: model.nodeCount }, () => []);
      const key = (next: number, prev: number, here: number, atNext: number) => `${next}:${prev}:${here}:${atNext}`;
      for (let f = 0; f < model.faceCount; f++) {
        for (let c = 0; c < 3; c++) {
          const at = (k: number) => model.faces[3 * f + ((c + k) % 3)];
          const angle = (k: number) => Math.fround(model.faceRestAngles[3 * f + ((c + k) % 3)]);
          expected[at(0)].push(key(packTexel(at(1), nw), packTexel(at(2), nw), angle(0), angle(1)));
        }
      }
      for (let v = 0; v < model.nodeCount; v++) {
        const got: string[] = [];
        for (let e = I[4 * v]; e < I[4 * v + 1]; e++) got.push(key(F[4 * e], F[4 * e + 1], F[4 * e + 2], F[4 * e + 3]));
        expect(got.sort()).toEqual(expected[v].slice().sort());
      }
    });
  }

  it('crease nodes, info and the initial angle match the model', () => {
    const model = MODELS[1][1]();
    const p = packModel(model);
    const nw = p.restPositions.layout.width;
    for (let c = 0; c < model.creaseCount; c++) {
      for (let r = 0; r < 4; r++) expect(p.creaseNodes.data[4 * c + r]).toBe(packTexel(model.creases[4 * c + r], nw));
      expect(p.creaseInfo.data[4 * c]).toBe(model.creaseKind[c]);
      expect(p.creaseInitial.data[4 * c]).toBe(Math.fround(model.creaseRestAngle[c]));
    }
  });
});
