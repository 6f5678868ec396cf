// Exact test of a triangulated surface for self-intersection: the judge of the contact term's tests and the
// check behind a folded FOLD's `nonSelfIntersecting` attribute. Two triangles intersect when their interiors share a
// point: an edge of one passes through the other's interior, or, sharing no vertex, both lie in one plane and overlap
// there (two layers of paper in the same place). Touching is not an intersection; triangles that share a vertex or an
// edge are judged as trianglesIntersect says. Orientation signs are exact: a float64 determinant with a forward error bound, and exact BigInt
// arithmetic on the float64 inputs when the bound cannot decide.

const EPS = 2 ** -53;
/** Error bound of the float64 orient3d below, relative to its permanent (Shewchuk's o3derrboundA). */
const ORIENT_BOUND = (7 + 56 * EPS) * EPS;

/** Sign (−1, 0, 1) of det[a − d, b − d, c − d] for points given by index into xyz arrays, exactly. */
export function orient3d(x: Float64Array, a: number, b: number, c: number, d: number): number {
  const dx = x[3 * d], dy = x[3 * d + 1], dz = x[3 * d + 2];
  const adx = x[3 * a] - dx, ady = x[3 * a + 1] - dy, adz = x[3 * a + 2] - dz;
  const bdx = x[3 * b] - dx, bdy = x[3 * b + 1] - dy, bdz = x[3 * b + 2] - dz;
  const cdx = x[3 * c] - dx, cdy = x[3 * c + 1] - dy, cdz = x[3 * c + 2] - dz;
  const bc = bdx * cdy - cdx * bdy, ca = cdx * ady - adx * cdy, ab = adx * bdy - bdx * ady;
  const det = adz * bc + bdz * ca + cdz * ab;
  const permanent =
    (Math.abs(bdx * cdy) + Math.abs(cdx * bdy)) * Math.abs(adz) +
    (Math.abs(cdx * ady) + Math.abs(adx * cdy)) * Math.abs(bdz) +
    (Math.abs(adx * bdy) + Math.abs(bdx * ady)) * Math.abs(cdz);
  if (Math.abs(det) > ORIENT_BOUND * permanent) return det > 0 ? 1 : -1;
  return orient3dExact(x, a, b, c, d);
}

/** The same determinant in exact integer arithmetic: every float64 is an integer multiple of 2^-1074. */
function orient3dExact(x: Float64Array, a: number, b: number, c: number, d: number): number {
  const big = (i: number, axis: number) => exactScaled(x[3 * i + axis]);
  const v = (i: number) => [big(i, 0) - big(d, 0), big(i, 1) - big(d, 1), big(i, 2) - big(d, 2)];
  const [ax, ay, az] = v(a), [bx, by, bz] = v(b), [cx, cy, cz] = v(c);
  const det = az * (bx * cy - cx * by) + bz * (cx * ay - ax * cy) + cz * (ax * by - bx * ay);
  return det > 0n ? 1 : det < 0n ? -1 : 0;
}

const view = new DataView(new ArrayBuffer(8));

/** v · 2^1074 as a BigInt, exactly (finite v). */
function exactScaled(v: number): bigint {
  if (!Number.isFinite(v)) throw new Error(`self-intersection test: coordinate ${String(v)} is not finite`);
  view.setFloat64(0, v);
  const hi = view.getUint32(0), lo = view.getUint32(4);
  const exp = (hi >>> 20) & 0x7ff;
  let mant = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  if (exp > 0) mant |= 1n << 52n;
  const scaled = mant << BigInt(Math.max(exp - 1, 0));
  return hi >>> 31 ? -scaled : scaled;
}

/** Whether segment pq passes through the interior of triangle abc (strictly: both sides, inside all three edges). */
function segmentCrossesTriangle(x: Float64Array, p: number, q: number, a: number, b: number, c: number): boolean {
  const sp = orient3d(x, a, b, c, p), sq = orient3d(x, a, b, c, q);
  if (sp === 0 || sq === 0 || sp === sq) return false;
  const s1 = orient3d(x, p, q, a, b), s2 = orient3d(x, p, q, b, c), s3 = orient3d(x, p, q, c, a);
  return s1 !== 0 && s1 === s2 && s2 === s3;
}

/** Sign of the 2D orientation of a, b, c projected along `drop` (0, 1, 2: the axis left out), exactly. */
function orient2d(x: Float64Array, a: number, b: number, c: number, drop: number): number {
  const u = drop === 0 ? 1 : 0, v = drop === 2 ? 1 : 2;
  const acx = x[3 * a + u] - x[3 * c + u], acy = x[3 * a + v] - x[3 * c + v];
  const bcx = x[3 * b + u] - x[3 * c + u], bcy = x[3 * b + v] - x[3 * c + v];
  const l = acx * bcy, r = acy * bcx, det = l - r;
  // Shewchuk's ccwerrboundA.
  if (Math.abs(det) > (3 + 16 * EPS) * EPS * (Math.abs(l) + Math.abs(r))) return det > 0 ? 1 : -1;
  const big = (i: number, k: number) => exactScaled(x[3 * i + k]);
  const ex = (big(a, u) - big(c, u)) * (big(b, v) - big(c, v)) - (big(a, v) - big(c, v)) * (big(b, u) - big(c, u));
  return ex > 0n ? 1 : ex < 0n ? -1 : 0;
}

/** Whether coplanar triangles overlap in their interiors: no edge line of either separates them (exact signs). */
function coplanarOverlap(x: Float64Array, t1: ArrayLike<number>, t2: ArrayLike<number>): boolean {
  // Project along the axis of the plane normal's largest component (the projection keeps areas non-zero).
  const a = t1[0], b = t1[1], c = t1[2];
  const ux = x[3 * b] - x[3 * a], uy = x[3 * b + 1] - x[3 * a + 1], uz = x[3 * b + 2] - x[3 * a + 2];
  const vx = x[3 * c] - x[3 * a], vy = x[3 * c + 1] - x[3 * a + 1], vz = x[3 * c + 2] - x[3 * a + 2];
  const n = [Math.abs(uy * vz - uz * vy), Math.abs(uz * vx - ux * vz), Math.abs(ux * vy - uy * vx)];
  const drop = n[0] >= n[1] && n[0] >= n[2] ? 0 : n[1] >= n[2] ? 1 : 2;
  const separates = (s: ArrayLike<number>, o: ArrayLike<number>) => {
    for (let e = 0; e < 3; e++) {
      const p = s[e], q = s[(e + 1) % 3], r = s[(e + 2) % 3];
      const inside = orient2d(x, p, q, r, drop);
      if (inside === 0) return true; // a degenerate triangle has no interior
      if (orient2d(x, p, q, o[0], drop) * inside <= 0 && orient2d(x, p, q, o[1], drop) * inside <= 0 && orient2d(x, p, q, o[2], drop) * inside <= 0) return true;
    }
    return false;
  };
  return !separates(t1, t2) && !separates(t2, t1);
}

/**
 * Whether two triangles (vertex index triples) intersect (header comment). Sharing an edge, they are neighbours across
 * a crease: never. Sharing one vertex, they intersect when the edge of either opposite that vertex crosses the other:
 * an edge from the shared vertex can meet the other triangle only at that vertex unless the two are coplanar, and
 * coplanar neighbours that overlap are a flat fold at zero thickness, not a crossing.
 */
export function trianglesIntersect(x: Float64Array, t1: ArrayLike<number>, t2: ArrayLike<number>): boolean {
  let shared = 0, v = -1;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      if (t1[i] === t2[j]) {
        shared++;
        v = t1[i];
      }
    }
  }
  if (shared >= 2) return false;
  if (shared === 1) {
    const [a, b] = opposite(t1, v), [c, d] = opposite(t2, v);
    return segmentCrossesTriangle(x, a, b, t2[0], t2[1], t2[2]) || segmentCrossesTriangle(x, c, d, t1[0], t1[1], t1[2]);
  }
  if (orient3d(x, t1[0], t1[1], t1[2], t2[0]) === 0 && orient3d(x, t1[0], t1[1], t1[2], t2[1]) === 0 && orient3d(x, t1[0], t1[1], t1[2], t2[2]) === 0) {
    return coplanarOverlap(x, t1, t2);
  }
  for (let e = 0; e < 3; e++) {
    if (segmentCrossesTriangle(x, t1[e], t1[(e + 1) % 3], t2[0], t2[1], t2[2])) return true;
    if (segmentCrossesTriangle(x, t2[e], t2[(e + 1) % 3], t1[0], t1[1], t1[2])) return true;
  }
  return false;
}

/** The two corners of triangle t other than v. */
function opposite(t: ArrayLike<number>, v: number): [number, number] {
  return t[0] === v ? [t[1], t[2]] : t[1] === v ? [t[2], t[0]] : [t[0], t[1]];
}

/**
 * Pairs of triangles (indices into `faces`, three vertex indices each) that intersect at positions x; stops once
 * `limit` pairs are found. Sweep over x-sorted bounding boxes, then the exact test.
 */
export function intersectingPairs(x: Float64Array, faces: ArrayLike<number>, limit = Infinity): [number, number][] {
  const nf = Math.floor(faces.length / 3);
  const lo = new Float64Array(3 * nf), hi = new Float64Array(3 * nf);
  for (let t = 0; t < nf; t++) {
    for (let axis = 0; axis < 3; axis++) {
      let l = Infinity, h = -Infinity;
      for (let k = 0; k < 3; k++) {
        const v = x[3 * faces[3 * t + k] + axis];
        l = Math.min(l, v);
        h = Math.max(h, v);
      }
      lo[3 * t + axis] = l;
      hi[3 * t + axis] = h;
    }
  }
  const order = Array.from({ length: nf }, (_, t) => t).sort((a, b) => lo[3 * a] - lo[3 * b]);
  const out: [number, number][] = [];
  const t1 = [0, 0, 0], t2 = [0, 0, 0];
  for (let i = 0; i < nf && out.length < limit; i++) {
    const a = order[i];
    for (let j = i + 1; j < nf; j++) {
      const b = order[j];
      if (lo[3 * b] > hi[3 * a]) break;
      if (lo[3 * b + 1] > hi[3 * a + 1] || lo[3 * a + 1] > hi[3 * b + 1]) continue;
      if (lo[3 * b + 2] > hi[3 * a + 2] || lo[3 * a + 2] > hi[3 * b + 2]) continue;
      for (let k = 0; k < 3; k++) {
        t1[k] = faces[3 * a + k];
        t2[k] = faces[3 * b + k];
      }
      if (trianglesIntersect(x, t1, t2)) {
        out.push(a < b ? [a, b] : [b, a]);
        if (out.length >= limit) break;
      }
    }
  }
  return out;
}

/**
 * Whether any two triangles intersect at x: the check behind a FOLD frame's selfIntersecting / nonSelfIntersecting
 * attribute (app export and CLI alike), on the coordinates the frame carries.
 */
export function selfIntersects(x: Float64Array, faces: ArrayLike<number>): boolean {
  return intersectingPairs(x, faces, 1).length > 0;
}
