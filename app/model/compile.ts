// Crease pattern (triangulated FOLD) → OrigamiModel: nodes, beams on every edge, a crease on every edge shared by
// two triangles, face-angle springs, node → element adjacency (CSR). Compiled once per pattern.
import { FoldError, type CreasePattern } from '../fold/types.ts';
import {
  CREASE_FACET,
  CREASE_FOLD,
  CREASE_FREE,
  type OrigamiModel,
} from './types.ts';
import { foldAngle } from './creaseForces.ts';
import { cornerAngle } from './faceForces.ts';

export interface CompileOptions {
  /** Overrides the internal frame's scale (default: the largest extent of the pattern's bounding box). */
  scale?: number;
}

/** A triangle whose area is below this fraction of its longest edge squared is degenerate. */
const DEGENERATE_AREA = 1e-12;

export function compileModel(cp: CreasePattern, opts: CompileOptions = {}): OrigamiModel {
  const coords = cp.vertices_coords;
  if (!Array.isArray(coords) || coords.length === 0) throw new FoldError('vertices_coords', 'no vertices');
  const n = coords.length;

  // Bounding box → internal frame: (pattern − center) / scale, scale = max extent, so size does not change physics.
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let v = 0; v < n; v++) {
    const c = coords[v];
    if (!Array.isArray(c) || (c.length !== 2 && c.length !== 3)) {
      throw new FoldError(`vertices_coords[${v}]`, 'expected 2 or 3 coordinates');
    }
    for (let d = 0; d < 3; d++) {
      const x = d < c.length ? c[d] : 0;
      if (typeof x !== 'number' || !Number.isFinite(x)) {
        throw new FoldError(`vertices_coords[${v}]`, `coordinate ${d} is not a finite number`);
      }
      lo[d] = Math.min(lo[d], x);
      hi[d] = Math.max(hi[d], x);
    }
  }
  const center: [number, number, number] = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
  const scale = opts.scale ?? Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  if (!(scale > 0) || !Number.isFinite(scale)) throw new FoldError('vertices_coords', 'all vertices coincide');
  const flat = hi[2] - lo[2] <= 1e-12 * scale;
  const rest = new Float64Array(3 * n);
  let radius2 = 0;
  for (let v = 0; v < n; v++) {
    const c = coords[v];
    for (let d = 0; d < 3; d++) rest[3 * v + d] = ((d < c.length ? c[d] : 0) - center[d]) / scale;
    radius2 = Math.max(radius2, rest[3 * v] ** 2 + rest[3 * v + 1] ** 2 + rest[3 * v + 2] ** 2);
  }
  // Origami Simulator's unit of length is this bounding-sphere radius (about the bounding box's centre).
  const faceStiffnessScale = Math.sqrt(radius2);

  // Edges.
  const ev = cp.edges_vertices;
  if (!Array.isArray(ev)) throw new FoldError('edges_vertices', 'missing');
  const ne = ev.length;
  if (!Array.isArray(cp.edges_assignment) || cp.edges_assignment.length !== ne) {
    throw new FoldError('edges_assignment', `expected ${ne} entries, one per edge`);
  }
  if (!Array.isArray(cp.edges_foldAngle) || cp.edges_foldAngle.length !== ne) {
    throw new FoldError('edges_foldAngle', `expected ${ne} entries, one per edge`);
  }
  const edgeOf = new Map<number, number>();
  for (let e = 0; e < ne; e++) {
    const pair = ev[e];
    if (!Array.isArray(pair) || pair.length !== 2) throw new FoldError(`edges_vertices[${e}]`, 'expected 2 vertices');
    const [a, b] = pair;
    checkVertex(a, n, `edges_vertices[${e}]`);
    checkVertex(b, n, `edges_vertices[${e}]`);
    if (a === b) throw new FoldError(`edges_vertices[${e}]`, `edge joins vertex ${a} to itself`);
    const key = Math.min(a, b) * n + Math.max(a, b);
    if (edgeOf.has(key)) throw new FoldError(`edges_vertices[${e}]`, `duplicate of edge ${edgeOf.get(key)}`);
    edgeOf.set(key, e);
  }

  // Faces: triangles, valid, non-degenerate, CCW when flat; record the faces on each edge with direction.
  const fv = cp.faces_vertices;
  if (!Array.isArray(fv) || fv.length === 0) throw new FoldError('faces_vertices', 'no faces');
  const nf = fv.length;
  const faces = new Uint32Array(3 * nf);
  const faceRestAngles = new Float64Array(3 * nf);
  // Up to two faces per edge: face index and the third vertex; `forward` = face runs edges_vertices[e][0] → [1].
  const edgeFace = new Int32Array(2 * ne).fill(-1);
  const edgeThird = new Int32Array(2 * ne);
  const edgeForward = new Uint8Array(2 * ne);
  for (let f = 0; f < nf; f++) {
    const face = fv[f];
    const where = `faces_vertices[${f}]`;
    if (!Array.isArray(face)) throw new FoldError(where, 'not a list of vertices');
    if (face.length !== 3) {
      throw new FoldError(where, `face has ${face.length} vertices; the model needs triangles (triangulate first)`);
    }
    for (const v of face) checkVertex(v, n, where);
    const [p, q, r] = face;
    if (p === q || q === r || r === p) throw new FoldError(where, 'degenerate triangle (repeated vertex)');
    const area2 = triangleArea2(rest, p, q, r, flat);
    const lmax2 = Math.max(dist2(rest, p, q), dist2(rest, q, r), dist2(rest, r, p));
    if (Math.abs(area2) <= 2 * DEGENERATE_AREA * lmax2) throw new FoldError(where, 'degenerate triangle (zero area)');
    if (flat && area2 < 0) throw new FoldError(where, 'triangle is clockwise; flat patterns need CCW faces (seen from +z)');
    faces.set(face, 3 * f);
    for (let c = 0; c < 3; c++) {
      const a = face[c], b = face[(c + 1) % 3], third = face[(c + 2) % 3];
      const e = edgeOf.get(Math.min(a, b) * n + Math.max(a, b));
      if (e === undefined) throw new FoldError(where, `its side ${a}–${b} is not in edges_vertices`);
      const slot = edgeFace[2 * e] < 0 ? 0 : edgeFace[2 * e + 1] < 0 ? 1 : -1;
      if (slot < 0) throw new FoldError(`edges_vertices[${e}]`, `edge ${a}–${b} is shared by more than two faces`);
      edgeFace[2 * e + slot] = f;
      edgeThird[2 * e + slot] = third;
      edgeForward[2 * e + slot] = ev[e][0] === a ? 1 : 0;
      faceRestAngles[3 * f + c] = cornerAngle(rest, a, b, third);
    }
  }

  // Beams on every edge.
  const beams = new Uint32Array(2 * ne);
  const beamRestLength = new Float64Array(ne);
  const beamEdge = new Uint32Array(ne);
  for (let e = 0; e < ne; e++) {
    beams[2 * e] = ev[e][0];
    beams[2 * e + 1] = ev[e][1];
    beamRestLength[e] = Math.sqrt(dist2(rest, ev[e][0], ev[e][1]));
    beamEdge[e] = e;
  }

  // Creases on every edge between two triangles (B and C edges stay beams only).
  const creaseList: number[] = [];
  const kindList: number[] = [];
  const targetList: number[] = [];
  for (let e = 0; e < ne; e++) {
    if (edgeFace[2 * e + 1] < 0) continue;
    const asg = cp.edges_assignment[e];
    if (asg === 'B' || asg === 'C') continue;
    if (edgeForward[2 * e] === edgeForward[2 * e + 1]) {
      throw new FoldError(
        `faces_vertices[${edgeFace[2 * e + 1]}]`,
        `orientation differs from face ${edgeFace[2 * e]} across edge ${e}`,
      );
    }
    // Face A runs u → v: order (i, j, k, l) = (third of A, v, u, third of B) so that face (i, k, j) is A, CCW.
    const s = edgeForward[2 * e] ? 0 : 1;
    const u = ev[e][0], v = ev[e][1];
    creaseList.push(edgeThird[2 * e + s], v, u, edgeThird[2 * e + (1 - s)]);
    const angle = cp.edges_foldAngle[e];
    if (asg === 'M' || asg === 'V') {
      if (angle === null || angle === undefined) {
        kindList.push(CREASE_FREE);
        targetList.push(NaN);
      } else {
        if (typeof angle !== 'number' || !Number.isFinite(angle)) {
          throw new FoldError(`edges_foldAngle[${e}]`, 'not a finite number');
        }
        kindList.push(CREASE_FOLD);
        // The assignment decides the sign (FOLD: valley positive), the file's angle the magnitude.
        targetList.push(((asg === 'V' ? 1 : -1) * Math.abs(angle) * Math.PI) / 180);
      }
    } else if (asg === 'F' || asg === 'J') {
      kindList.push(CREASE_FACET);
      targetList.push(NaN); // rest angle, below
    } else if (asg === 'U') {
      kindList.push(CREASE_FREE);
      targetList.push(NaN);
    } else {
      throw new FoldError(`edges_assignment[${e}]`, `unknown assignment "${String(asg)}"`);
    }
  }
  const creaseCount = kindList.length;
  const creases = Uint32Array.from(creaseList);
  const creaseKind = Uint8Array.from(kindList);
  const creaseRestLength = new Float64Array(creaseCount);
  const creaseRestAngle = new Float64Array(creaseCount);
  const creaseTargetAngle = new Float64Array(creaseCount);
  const creaseEdge = new Uint32Array(creaseCount);
  {
    let c = 0;
    for (let e = 0; e < ne; e++) {
      if (edgeFace[2 * e + 1] < 0 || cp.edges_assignment[e] === 'B' || cp.edges_assignment[e] === 'C') continue;
      creaseEdge[c++] = e;
    }
  }
  for (let c = 0; c < creaseCount; c++) {
    const [i, j, k, l] = creases.subarray(4 * c, 4 * c + 4);
    creaseRestLength[c] = Math.sqrt(dist2(rest, j, k));
    creaseRestAngle[c] = flat ? 0 : foldAngle(rest, i, j, k, l);
    creaseTargetAngle[c] = Number.isNaN(targetList[c]) ? creaseRestAngle[c] : targetList[c];
  }

  const nodeBeams = csr(n, beams);
  const nodeCreases = csr(n, creases);
  const nodeFaces = csr(n, faces);

  return {
    nodeCount: n,
    restPositions: rest,
    nodeMass: new Float64Array(n).fill(1),
    beamCount: ne,
    beams,
    beamRestLength,
    creaseCount,
    creases,
    creaseKind,
    creaseRestLength,
    creaseRestAngle,
    creaseTargetAngle,
    faceCount: nf,
    faces,
    faceRestAngles,
    beamEdge,
    creaseEdge,
    nodeBeamStart: nodeBeams.start,
    nodeBeams: nodeBeams.entries,
    nodeCreaseStart: nodeCreases.start,
    nodeCreases: nodeCreases.entries,
    nodeFaceStart: nodeFaces.start,
    nodeFaces: nodeFaces.entries,
    scale,
    faceStiffnessScale,
    center,
  };
}

function checkVertex(v: unknown, n: number, where: string): asserts v is number {
  if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v >= n) {
    throw new FoldError(where, `vertex index ${String(v)} is not in 0…${n - 1}`);
  }
}

function dist2(p: Float64Array, a: number, b: number): number {
  const dx = p[3 * a] - p[3 * b], dy = p[3 * a + 1] - p[3 * b + 1], dz = p[3 * a + 2] - p[3 * b + 2];
  return dx * dx + dy * dy + dz * dz;
}

/** Twice the area; signed (CCW positive) for a flat pattern, the magnitude of the cross product otherwise. */
function triangleArea2(p: Float64Array, a: number, b: number, c: number, flat: boolean): number {
  const ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
  const vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1], vz = p[3 * c + 2] - p[3 * a + 2];
  const z = ux * vy - uy * vx;
  if (flat) return z;
  const x = uy * vz - uz * vy, y = uz * vx - ux * vz;
  return Math.sqrt(x * x + y * y + z * z);
}

/** Node → element·slots + role, CSR (elems is flat with `slots` entries per element, so the flat index is it). */
function csr(n: number, elems: Uint32Array): { start: Uint32Array; entries: Uint32Array } {
  const start = new Uint32Array(n + 1);
  for (let t = 0; t < elems.length; t++) start[elems[t] + 1]++;
  for (let v = 0; v < n; v++) start[v + 1] += start[v];
  const fill = start.slice(0, n);
  const entries = new Uint32Array(elems.length);
  for (let t = 0; t < elems.length; t++) entries[fill[elems[t]]++] = t; // t = element·slots + role
  return { start, entries };
}
