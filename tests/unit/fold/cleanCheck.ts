// Independent invariant checks for a cleaned crease pattern (written without the code under test):
// triangles CCW, no crossings (brute force), edges on the right number of triangles, Euler per component,
// area of the triangles = area enclosed by the boundary (B) loops, outer minus holes.
import type { CreasePattern } from '../../../app/fold/types.ts';

const orient = (a: number[], b: number[], c: number[]) => (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);

export interface CheckOptions {
  /** Test every edge pair up to this many edges, else the pairs whose x- and y-ranges overlap. */
  bruteLimit?: number;
  /** Skip geometric checks (folded or 3D forms): only topology. */
  topologyOnly?: boolean;
  /** Skip the Euler check (boundary loops ambiguous where holes touch at vertices). */
  skipEuler?: boolean;
}

/** Returns a list of problems (empty when the pattern is good). */
export function checkPattern(cp: CreasePattern, opts: CheckOptions = {}): string[] {
  const p: string[] = [];
  const V = cp.vertices_coords;
  const E = cp.edges_vertices;
  const F = cp.faces_vertices;
  const nv = V.length;
  const key = (u: number, v: number) => Math.min(u, v) * nv + Math.max(u, v);
  if (cp.edges_assignment.length !== E.length) p.push('assignment count');
  if (cp.edges_foldAngle.length !== E.length) p.push('foldAngle count');
  const edgeIdx = new Map<number, number>();
  E.forEach(([u, v], e) => {
    if (u === v) p.push(`edge ${e} is a loop`);
    if (edgeIdx.has(key(u, v))) p.push(`edge ${e} duplicates ${edgeIdx.get(key(u, v))}`);
    edgeIdx.set(key(u, v), e);
  });
  const onTri = new Int32Array(E.length);
  let scale = 0;
  for (const c of V) scale = Math.max(scale, Math.abs(c[0]), Math.abs(c[1]));
  let triArea = 0;
  F.forEach((f, i) => {
    if (f.length !== 3) p.push(`face ${i} is not a triangle`);
    if (!opts.topologyOnly) {
      const a = orient(V[f[0]], V[f[1]], V[f[2]]) / 2;
      if (!(a > 0)) p.push(`face ${i} is not CCW (area ${a})`);
      triArea += a;
    }
    for (let s = 0; s < 3; s++) {
      const e = edgeIdx.get(key(f[s], f[(s + 1) % 3]));
      if (e === undefined) p.push(`face ${i} side ${s} has no edge`);
      else onTri[e]++;
    }
  });
  E.forEach((_, e) => {
    const a = cp.edges_assignment[e];
    const want = a === 'B' ? 1 : 2;
    if (a === 'C') p.push(`edge ${e} is still a cut`);
    if (onTri[e] !== want) p.push(`edge ${e} (${a}) is on ${onTri[e]} triangles, expected ${want}`);
  });
  // Euler per component of the triangle mesh (a planar 2-complex, pinched or not): V − E + F = 1 − holes, where
  // every hole (bounded region without paper) and the outside each have one boundary cycle: 2 − cycles.
  const parent = Array.from({ length: nv }, (_, i) => i);
  const find = (x: number): number => (parent[x] === x ? x : (parent[x] = find(parent[x])));
  for (const [u, v] of E) parent[find(u)] = find(v);
  const comp = new Map<number, { v: Set<number>; e: number; f: number; bl: number }>();
  const get = (r: number) => {
    let c = comp.get(r);
    if (!c) comp.set(r, (c = { v: new Set(), e: 0, f: 0, bl: 0 }));
    return c;
  };
  for (const [u, v] of E) {
    const c = get(find(u));
    c.v.add(u);
    c.v.add(v);
    c.e++;
  }
  for (const f of F) get(find(f[0])).f++;
  const loops = boundaryLoops(cp, !opts.topologyOnly);
  for (const l of loops) get(find(l[0])).bl++;
  for (const [, c] of comp) {
    if (opts.skipEuler) break;
    const chi = c.v.size - c.e + c.f;
    if (chi !== 2 - c.bl) p.push(`component with ${c.v.size} vertices: V−E+F = ${chi}, expected 1 − holes = ${2 - c.bl}`);
  }
  if (opts.topologyOnly) return p;

  // Area enclosed by the boundary cycles (Green's theorem): each runs with the paper on its left, so the
  // signed shoelace sum is the outer areas minus the holes, islands in holes included, with no nesting needed.
  let loopArea = 0;
  for (const l of loops) {
    let a = 0;
    for (let i = 0; i < l.length; i++) {
      const q = V[l[i]], r = V[l[(i + 1) % l.length]];
      a += q[0] * r[1] - r[0] * q[1];
    }
    loopArea += a / 2;
  }
  // Tolerance: 1e-9 of the squared coordinate scale, far above round-off, far below one missing triangle.
  if (Math.abs(loopArea - triArea) > 1e-9 * Math.max(scale * scale, 1e-30) * Math.max(1, F.length / 1e3)) {
    p.push(`triangle area ${triArea} ≠ boundary area ${loopArea}`);
  }
  p.push(...crossings(cp, opts.bruteLimit ?? 300));
  return p;
}

/**
 * Boundary cycles, each oriented with the paper on its left (from the CCW triangles): the outer boundary of a
 * component runs CCW, a hole's runs CW. Where several boundary cycles meet at one vertex (a hole touching the
 * sheet's edge or another hole at a point), the walk leaves along the first boundary edge counter-clockwise from
 * the edge it came in on, i.e. it follows the empty region on its right, so each cycle goes around exactly one
 * region of the plane without paper (the outside or a hole). Without 2D geometry (topologyOnly) it takes any.
 */
export function boundaryLoops(cp: CreasePattern, useAngles = true): number[][] {
  const V = cp.vertices_coords;
  const nv = V.length;
  // Triangle sides u→v (paper on the left); a side whose reverse is no triangle's side is on the boundary.
  const sides = new Set<number>();
  for (const f of cp.faces_vertices) for (let s = 0; s < 3; s++) sides.add(f[s] * nv + f[(s + 1) % 3]);
  const out = new Map<number, number[]>(); // vertex → heads of boundary half-edges leaving it
  const half: [number, number][] = [];
  for (const k of sides) {
    const u = Math.floor(k / nv), v = k % nv;
    if (sides.has(v * nv + u)) continue;
    half.push([u, v]);
    (out.get(u) ?? out.set(u, []).get(u)!).push(v);
  }
  const used = new Set<number>();
  const loops: number[][] = [];
  const ang = (a: number, b: number) => Math.atan2(V[b][1] - V[a][1], V[b][0] - V[a][0]);
  for (const [u0, v0] of half) {
    if (used.has(u0 * nv + v0)) continue;
    const loop: number[] = [];
    let u = u0, v = v0;
    for (let guard = 0; guard <= half.length && !used.has(u * nv + v); guard++) {
      used.add(u * nv + v);
      loop.push(u);
      const all = out.get(v) ?? [];
      let next = -1;
      if (useAngles) {
        // Smallest counter-clockwise turn from the direction back to u.
        const back = ang(v, u);
        let best = Infinity;
        for (const w of all) {
          let d = ang(v, w) - back;
          while (d <= 0) d += 2 * Math.PI;
          while (d > 2 * Math.PI) d -= 2 * Math.PI;
          if (d < best) { best = d; next = w; }
        }
      } else next = all.find((w) => !used.has(v * nv + w)) ?? -1;
      if (next < 0) break;
      u = v;
      v = next;
    }
    loops.push(loop);
  }
  return loops;
}

/** Proper crossings and T-junctions, brute force over pairs (or a sample of them for big patterns). */
export function crossings(cp: CreasePattern, bruteLimit: number): string[] {
  const V = cp.vertices_coords;
  const E = cp.edges_vertices;
  const out: string[] = [];
  const test = (i: number, j: number) => {
    const [a, b] = E[i].map((v) => V[v]);
    const [c, d] = E[j].map((v) => V[v]);
    if (E[i][0] === E[j][0] || E[i][0] === E[j][1] || E[i][1] === E[j][0] || E[i][1] === E[j][1]) return;
    // Proper crossings only: the two sides of a cut coincide (all orientations 0) and are allowed.
    const l2 = Math.max(Math.hypot(b[0] - a[0], b[1] - a[1]), Math.hypot(d[0] - c[0], d[1] - c[1])) ** 2;
    const tol = 1e-12 * l2;
    const o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (((o1 > tol && o2 < -tol) || (o1 < -tol && o2 > tol)) && ((o3 > tol && o4 < -tol) || (o3 < -tol && o4 > tol))) {
      out.push(`edges ${i} and ${j} cross`);
      return;
    }
    // T-junctions and collinear overlaps: an end of one edge strictly inside the other (off its ends by more
    // than 1e-9 of its length, so the coinciding copies of a cut's end vertices do not count).
    const inside = (p: number[], q: number[], r: number[], o: number) => {
      const l2q = (q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2;
      if (Math.abs(o) > 1e-12 * l2q) return false;
      const t = ((r[0] - p[0]) * (q[0] - p[0]) + (r[1] - p[1]) * (q[1] - p[1])) / l2q;
      return t > 1e-9 && t < 1 - 1e-9;
    };
    if (inside(a, b, c, o1) || inside(a, b, d, o2) || inside(c, d, a, o3) || inside(c, d, b, o4)) {
      out.push(`edges ${i} and ${j} overlap (an end of one lies on the other)`);
    }
  };
  const n = E.length;
  if (n <= bruteLimit) {
    for (let i = 0; i < n && out.length < 5; i++) for (let j = i + 1; j < n; j++) test(i, j);
  } else {
    // Every pair whose x-ranges overlap (sorted by left end): exact, and fast enough for big patterns.
    const lo = E.map(([u, v]) => Math.min(V[u][0], V[v][0]));
    const hi = E.map(([u, v]) => Math.max(V[u][0], V[v][0]));
    const ylo = E.map(([u, v]) => Math.min(V[u][1], V[v][1]));
    const yhi = E.map(([u, v]) => Math.max(V[u][1], V[v][1]));
    const order = E.map((_, i) => i).sort((a, b) => lo[a] - lo[b]);
    for (let a = 0; a < n && out.length < 5; a++) {
      const i = order[a];
      for (let b = a + 1; b < n && lo[order[b]] <= hi[i]; b++) {
        const j = order[b];
        if (ylo[j] <= yhi[i] && ylo[i] <= yhi[j]) test(i, j);
      }
    }
  }
  return out;
}
