// app/gpgpu/packModel.ts's crease lists against the model they were packed from: for every node of real patterns,
// the four lists (creases where it is i, j, k, l) hold exactly the creases that name it in that role, each once,
// as texels of the crease layout. An invariant of the model's own arrays, so the oracle is exact equality.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import type { OrigamiModel } from '../../../app/model/types.ts';
import { packModel, packTexel } from '../../../app/gpgpu/packModel.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';

const HERE = dirname(fileURLToPath(import.meta.url));
const REF = join(HERE, '../../../../shared/patterns/reference/origamisimulator');
const fromFile = (path: string) => compileModel(importPattern(readFileSync(join(REF, path), 'utf8'), { filename: path }).fold);
const MODELS: [string, () => OrigamiModel][] = [
  ['Miura 6×5', () => compileModel(miuraOri({ cellsX: 6, cellsY: 5, a: 1, b: 1, gamma: Math.PI / 3 }).pattern)],
  ['waterbomb base', () => fromFile('Bases/waterbombBase.svg')],
  ['bird base', () => fromFile('Bases/birdBase.svg')],
];

/** Per node, the lists as (crease, role) pairs read back from the packed arrays. */
function listsOf(model: OrigamiModel): { crease: number; role: number }[][] {
  const p = packModel(model);
  const cw = p.creaseNodes.layout.width;
  const A = p.nodeAdjacency.data, I = p.nodeInfo.data, R = p.nodeRanges.data, E = p.creaseEntries.data;
  const out: { crease: number; role: number }[][] = [];
  for (let v = 0; v < model.nodeCount; v++) {
    const bounds = [A[4 * v + 2], A[4 * v + 3], I[4 * v], I[4 * v + 1], R[4 * v]];
    const entries: { crease: number; role: number }[] = [];
    for (let role = 0; role < 4; role++) {
      expect(bounds[role + 1]).toBeGreaterThanOrEqual(bounds[role]);
      for (let e = bounds[role]; e < bounds[role + 1]; e++) {
        const x = E[4 * e], y = E[4 * e + 1];
        expect(x).toBeLessThan(cw);
        entries.push({ crease: x + cw * y, role });
      }
    }
    out.push(entries);
  }
  return out;
}

describe('packModel: crease lists by role', () => {
  for (const [name, make] of MODELS) {
    it(`${name}: every node's lists are exactly the creases naming it, by role`, () => {
      const model = make();
      expect(model.creaseCount).toBeGreaterThan(0);
      const lists = listsOf(model);
      const expected: string[][] = Array.from({ length: model.nodeCount }, () => []);
      for (let c = 0; c < model.creaseCount; c++) {
        for (let r = 0; r < 4; r++) expected[model.creases[4 * c + r]].push(`${c}:${r}`);
      }
      for (let v = 0; v < model.nodeCount; v++) {
        const got = lists[v].map((e) => `${e.crease}:${e.role}`);
        for (const e of lists[v]) expect(model.creases[4 * e.crease + e.role]).toBe(v);
        expect(got.slice().sort()).toEqual(expected[v].slice().sort());
      }
    });
  }

  it('lists of consecutive nodes are contiguous, start at the model CSR and cover every entry once', () => {
    const model = MODELS[0][1]();
    const p = packModel(model);
    for (let v = 0; v < model.nodeCount; v++) {
      expect(p.nodeAdjacency.data[4 * v + 2]).toBe(model.nodeCreaseStart[v]);
      expect(p.nodeRanges.data[4 * v]).toBe(model.nodeCreaseStart[v + 1]);
      expect(p.nodeRanges.data.subarray(4 * v + 1, 4 * v + 3)).toEqual(
        new Float32Array([model.nodeFaceStart[v], model.nodeFaceStart[v + 1]]),
      );
    }
    expect(p.creaseEntries.layout.count).toBe(model.nodeCreases.length);
  });

  it('crease nodes, info and the initial angle (attachment 0 w) match the model', () => {
    const model = MODELS[1][1]();
    const p = packModel(model);
    const nw = p.restPositions.layout.width;
    for (let c = 0; c < model.creaseCount; c++) {
      for (let r = 0; r < 4; r++) expect(p.creaseNodes.data[4 * c + r]).toBe(packTexel(model.creases[4 * c + r], nw));
      expect(p.creaseInitial.data[4 * c + 3]).toBe(Math.fround(model.creaseRestAngle[c]));
      expect(p.creaseInitial.data[4 * c]).toBe(0);
    }
  });
});
