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
  /** Per node→beam entry: other node, rest length, mass for the damping coefficient, 0. */
  readonly beamEntries: PackedArray;
  /** Per crease: node indices i, j, k, l. */
  readonly creaseNodes: PackedArray;
  /** Per crease: kind, hinge rest length, target angle at 100 %, rest angle. */
  readonly creaseInfo: PackedArray;
  /** Per crease: initial unwrapped fold angle (the rest angle), 0, 0, 0. */
  readonly creaseInitial: PackedArray;
  /** Per node→crease entry: crease index, role (0 i, 1 j, 2 k, 3 l), 0, 0. */
  readonly creaseEntries: PackedArray;
  /** Per node→face entry: the next and previous corner (CCW from this node), face index, 0. */
  readonly faceEntries: PackedArray;
  /** Per node→face entry: rest angle at this node, at next, at previous corner, 0. */
  readonly faceEntryAngles: PackedArray;
  /** Largest |rest coordinate|, for the blow-up bound. */
  readonly extent: number;
}

function packed(count: number): PackedArray {
  const layout = layoutFor(count);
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

  const beamEntries = packed(model.nodeBeams.length);
  for (let e = 0; e < model.nodeBeams.length; e++) {
    const entry = model.nodeBeams[e];
    const beam = Math.floor(entry / 2);
    const end = entry % 2;
    const self = model.beams[2 * beam + end];
    const other = model.beams[2 * beam + 1 - end];
    const mass = Math.min(model.nodeMass[self], model.nodeMass[other]);
    beamEntries.data.set([other, model.beamRestLength[beam], mass, 0], 4 * e);
  }

  const creaseNodes = packed(model.creaseCount);
  const creaseInfo = packed(model.creaseCount);
  const creaseInitial = packed(model.creaseCount);
  for (let c = 0; c < model.creaseCount; c++) {
    creaseNodes.data.set(model.creases.subarray(4 * c, 4 * c + 4), 4 * c);
    creaseInfo.data.set(
      [model.creaseKind[c], model.creaseRestLength[c], model.creaseTargetAngle[c], model.creaseRestAngle[c]],
      4 * c,
    );
    creaseInitial.data[4 * c] = model.creaseRestAngle[c];
  }
  const creaseEntries = packed(model.nodeCreases.length);
  for (let e = 0; e < model.nodeCreases.length; e++) {
    const entry = model.nodeCreases[e];
    creaseEntries.data[4 * e] = Math.floor(entry / 4);
    creaseEntries.data[4 * e + 1] = entry % 4;
  }

  const faceEntries = packed(model.nodeFaces.length);
  const faceEntryAngles = packed(model.nodeFaces.length);
  for (let e = 0; e < model.nodeFaces.length; e++) {
    const entry = model.nodeFaces[e];
    const f = Math.floor(entry / 3);
    const c = entry % 3;
    const c1 = (c + 1) % 3;
    const c2 = (c + 2) % 3;
    faceEntries.data.set([model.faces[3 * f + c1], model.faces[3 * f + c2], f, 0], 4 * e);
    const a = model.faceRestAngles;
    faceEntryAngles.data.set([a[3 * f + c], a[3 * f + c1], a[3 * f + c2], 0], 4 * e);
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
    faceEntryAngles,
    extent,
  };
}
