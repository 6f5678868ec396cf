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
  /** Per node: beam CSR [start, end), crease CSR [start, end). */
  readonly nodeAdjacency: PackedArray;
  /** Per node: face CSR [start, end), mass, pin slot (−1: none; the solver rewrites it). */
  readonly nodeInfo: PackedArray;
  /** Per node→beam entry: other node's texel x, y (node layout), rest length, mass for the damping coefficient. */
  readonly beamEntries: PackedArray;
  /** Per crease: nodes i, j, k, l as packed texel coordinates (see packTexel). */
  readonly creaseNodes: PackedArray;
  /** Per crease: kind, hinge rest length, target angle at 100 %, rest angle. */
  readonly creaseInfo: PackedArray;
  /** Per crease: initial unwrapped fold angle (the rest angle), 0, 0, 0. */
  readonly creaseInitial: PackedArray;
  /** Per node→crease entry: crease texel x, y (crease layout), role (0 i, 1 j, 2 k, 3 l), 0. */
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
  const nodeAdjacency = packed(n);
  const nodeInfo = packed(n);
  let extent = 0;
  for (let v = 0; v < n; v++) {
    for (let c = 0; c < 3; c++) {
      const x = model.restPositions[3 * v + c];
      restPositions.data[4 * v + c] = x;
      extent = Math.max(extent, Math.abs(x));
    }
    nodeAdjacency.data.set(
      [model.nodeBeamStart[v], model.nodeBeamStart[v + 1], model.nodeCreaseStart[v], model.nodeCreaseStart[v + 1]],
      4 * v,
    );
    nodeInfo.data.set([model.nodeFaceStart[v], model.nodeFaceStart[v + 1], model.nodeMass[v], -1], 4 * v);
  }

  // Entries hold texel coordinates, not indices: the node pass then needs no integer division per element
  // (slow on SwiftShader and on many GPUs).
  const nw = restPositions.layout.width;
  const beamEntries = packed(model.nodeBeams.length);
  for (let e = 0; e < model.nodeBeams.length; e++) {
    const entry = model.nodeBeams[e];
    const beam = Math.floor(entry / 2);
    const end = entry % 2;
    const self = model.beams[2 * beam + end];
    const other = model.beams[2 * beam + 1 - end];
    const mass = Math.min(model.nodeMass[self], model.nodeMass[other]);
    beamEntries.data.set([other % nw, Math.floor(other / nw), model.beamRestLength[beam], mass], 4 * e);
  }

  const creaseNodes = packed(model.creaseCount);
  const creaseInfo = packed(model.creaseCount);
  const creaseInitial = packed(model.creaseCount);
  for (let c = 0; c < model.creaseCount; c++) {
    for (let r = 0; r < 4; r++) creaseNodes.data[4 * c + r] = packTexel(model.creases[4 * c + r], nw);
    creaseInfo.data.set(
      [model.creaseKind[c], model.creaseRestLength[c], model.creaseTargetAngle[c], model.creaseRestAngle[c]],
      4 * c,
    );
    creaseInitial.data[4 * c] = model.creaseRestAngle[c];
    creaseInitial.data[4 * c + 2] = model.creaseRestAngle[c]; // θ_p (crease.frag.glsl)
  }
  const cw = creaseNodes.layout.width;
  const creaseEntries = packed(model.nodeCreases.length);
  for (let e = 0; e < model.nodeCreases.length; e++) {
    const entry = model.nodeCreases[e];
    const c = Math.floor(entry / 4);
    creaseEntries.data[4 * e] = c % cw;
    creaseEntries.data[4 * e + 1] = Math.floor(c / cw);
    creaseEntries.data[4 * e + 2] = entry % 4;
  }

  const faceEntries = packed(model.nodeFaces.length);
  for (let e = 0; e < model.nodeFaces.length; e++) {
    const entry = model.nodeFaces[e];
    const f = Math.floor(entry / 3);
    const c = entry % 3;
    const c1 = (c + 1) % 3;
    const c2 = (c + 2) % 3;
    const a = model.faceRestAngles;
    faceEntries.data.set(
      [packTexel(model.faces[3 * f + c1], nw), packTexel(model.faces[3 * f + c2], nw), a[3 * f + c], a[3 * f + c1]],
      4 * e,
    );
  }

  return {
    restPositions,
    nodeAdjacency,
    nodeInfo,
    beamEntries,
    creaseNodes,
    creaseInfo,
    creaseInitial,
    creaseEntries,
    faceEntries,
    extent,
  };
}
