// Packs a compiled OrigamiModel into RGBA float arrays, one vec4 per texel (see README.md for the layout).
// Pure: no three.js, so it can be checked in node. Indices are stored as floats (exact below 2^24).
import type { OrigamiModel } from '../model/types.ts';
import { layoutFor, type TextureLayout } from './textureLayout.ts';

export interface PackedArray {
  readonly layout: TextureLayout;
  readonly data: Float32Array;
}

export interface PackedModel {
  /** Per node: rest xyz, 0 (w is the solver's sticky "went non-finite" marker). */
  readonly restPositions: PackedArray;
  /** Per node: beam CSR [start, end), crease list start, end of crease list 0 (see creaseEntries). */
  readonly nodeAdjacency: PackedArray;
  /** Per node: ends of crease lists 1 and 2, mass, pin slot (−1: none; the solver rewrites it). */
  readonly nodeInfo: PackedArray;
  /** Per node: end of crease list 3, face CSR [start, end), 0. */
  readonly nodeRanges: PackedArray;
  /** Per node→beam entry: other node's texel x, y (node layout), rest length, mass for the damping coefficient. */
  readonly beamEntries: PackedArray;
  /** Per crease: nodes i, j, k, l as packed texel coordinates (see packTexel). */
  readonly creaseNodes: PackedArray;
  /** Per crease: kind, hinge rest length, target angle at 100 %, rest angle. */
  readonly creaseInfo: PackedArray;
  /** Per crease: 0, 0, 0, the initial unwrapped fold angle (the rest angle): the crease state's attachment 0. */
  readonly creaseInitial: PackedArray;
  /**
   * Per node→crease entry: crease texel x, y (crease layout), 0, 0. Each node's entries form four lists in a row,
   * the creases where it is i, j, k, l, so that each list reads one fixed output of the crease pass (GLSL ES 3.00
   * cannot pick a sampler by a runtime index); list r ends where list r + 1 starts (nodeAdjacency.w, nodeInfo.xy,
   * nodeRanges.x).
   */
  readonly creaseEntries: PackedArray;
  /**
   * Per node→face entry: the next and the previous corner (CCW from this node) as packed texel coordinates,
   * the rest angle at this node and at the next corner (the third is π minus both: a triangle's angles sum to π).
   */
  readonly faceEntries: PackedArray;
  /** Largest |rest coordinate|, for the blow-up bound. */
  readonly extent: number;
}

/** Largest texture width whose texel coordinates pack into one float exactly: x + 4096·y < 2^24. */
export const PACK_WIDTH = 4096;

/** Texel (n % width, ⌊n / width⌋) as one exact float x + 4096·y; shaders unpack with & 4095 and >> 12. */
export function packTexel(n: number, width: number): number {
  return (n % width) + PACK_WIDTH * Math.floor(n / width);
}

function packed(count: number): PackedArray {
  const layout = layoutFor(count, PACK_WIDTH);
  return { layout, data: new Float32Array(layout.width * layout.height * 4) };
}

export function packModel(model: OrigamiModel): PackedModel {
  const n = model.nodeCount;
  const restPositions = packed(n);
  const nw = restPositions.layout.width;
  const creaseNodes = packed(model.creaseCount);
  const creaseInfo = packed(model.creaseCount);
  const creaseInitial = packed(model.creaseCount);
  for (let c = 0; c < model.creaseCount; c++) {
    for (let r = 0; r < 4; r++) creaseNodes.data[4 * c + r] = packTexel(model.creases[4 * c + r], nw);
    creaseInfo.data.set(
      [model.creaseKind[c], model.creaseRestLength[c], model.creaseTargetAngle[c], model.creaseRestAngle[c]],
      4 * c,
    );
    creaseInitial.data[4 * c + 3] = model.creaseRestAngle[c];
  }

  // Each node's crease entries in four lists in a row, by role (see PackedModel.creaseEntries). Entries hold
  // texel coordinates, not indices: the node pass then needs no integer division per element (slow on SwiftShader).
  const cw = creaseNodes.layout.width;
  const creaseEntries = packed(model.nodeCreases.length);
  const listEnds = new Uint32Array(4 * n);
  let e = 0;
  for (let v = 0; v < n; v++) {
    for (let role = 0; role < 4; role++) {
      for (let q = model.nodeCreaseStart[v]; q < model.nodeCreaseStart[v + 1]; q++) {
        const entry = model.nodeCreases[q];
        if (entry % 4 !== role) continue;
        const c = Math.floor(entry / 4);
        creaseEntries.data[4 * e] = c % cw;
        creaseEntries.data[4 * e + 1] = Math.floor(c / cw);
        e++;
      }
      listEnds[4 * v + role] = e;
    }
  }

  const nodeAdjacency = packed(n);
  const nodeInfo = packed(n);
  const nodeRanges = packed(n);
  let extent = 0;
  for (let v = 0; v < n; v++) {
    for (let c = 0; c < 3; c++) {
      const x = model.restPositions[3 * v + c];
      restPositions.data[4 * v + c] = x;
      extent = Math.max(extent, Math.abs(x));
    }
    const ends = listEnds.subarray(4 * v, 4 * v + 4);
    nodeAdjacency.data.set([model.nodeBeamStart[v], model.nodeBeamStart[v + 1], model.nodeCreaseStart[v], ends[0]], 4 * v);
    nodeInfo.data.set([ends[1], ends[2], model.nodeMass[v], -1], 4 * v);
    nodeRanges.data.set([ends[3], model.nodeFaceStart[v], model.nodeFaceStart[v + 1], 0], 4 * v);
  }

  const beamEntries = packed(model.nodeBeams.length);
  for (let b = 0; b < model.nodeBeams.length; b++) {
    const entry = model.nodeBeams[b];
    const beam = Math.floor(entry / 2);
    const end = entry % 2;
    const self = model.beams[2 * beam + end];
    const other = model.beams[2 * beam + 1 - end];
    const mass = Math.min(model.nodeMass[self], model.nodeMass[other]);
    beamEntries.data.set([other % nw, Math.floor(other / nw), model.beamRestLength[beam], mass], 4 * b);
  }

  const faceEntries = packed(model.nodeFaces.length);
  for (let q = 0; q < model.nodeFaces.length; q++) {
    const entry = model.nodeFaces[q];
    const f = Math.floor(entry / 3);
    const c = entry % 3;
    const c1 = (c + 1) % 3;
    const c2 = (c + 2) % 3;
    const a = model.faceRestAngles;
    faceEntries.data.set(
      [packTexel(model.faces[3 * f + c1], nw), packTexel(model.faces[3 * f + c2], nw), a[3 * f + c], a[3 * f + c1]],
      4 * q,
    );
  }

  return {
    restPositions,
    nodeAdjacency,
    nodeInfo,
    nodeRanges,
    beamEntries,
    creaseNodes,
    creaseInfo,
    creaseInitial,
    creaseEntries,
    faceEntries,
    extent,
  };
}
