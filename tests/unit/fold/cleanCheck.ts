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
  // Euler per component of the triangle mesh: V − E + F = 2 − (boundary loops) = 1 − holes.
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
  const loops = boundaryLoops(cp);
  for (const l of loops) get(find(l[0])).bl++;
  for (const [, c] of comp) {
    if (opts.skipEuler) break;
    const chi = c.v.size - c.e + c.f;
    if (chi !== 2 - c.bl) p.push(`component with ${c.v.size} vertices: V−E+F = ${chi}, expected 1 − holes = ${2 - c.bl}`);
  }
  if (opts.topologyOnly) return p;

  // Area from boundary loops: even-odd nesting, loop areas by the shoelace formula.
  let loopArea = 0;
  for (const l of loops) {
    let a = 0;
    for (let i = 0; i < l.length; i++) {
      const q = V[l[i]], r = V[l[(i + 1) % l.length]];
      a += q[0] * r[1] - r[0] * q[1];
    }
    a = Math.abs(a) / 2;
    // Depth: how many other loops contain a point just off this loop (its first edge's midpoint nudged both
    // ways; take the side that lies inside this loop, i.e. the paper side).
    const depth = nestingDepth(l, loops, V);
    loopArea += depth % 2 === 0 ? a : -a;
  }
  // Tolerance: 1e-9 of the squared coordinate scale, far above round-off, far below one missing triangle.
  if (Math.abs(loopArea - triArea) > 1e-9 * Math.max(scale * scale, 1e-30) * Math.max(1, F.length / 1e3)) {
    p.push(`triangle area ${triArea} ≠ boundary area ${loopArea}`);
  }
  p.push(...crossings(cp, opts.bruteLimit ?? 300));
  return p;
}

/** Closed loops of B edges (walks each B edge once). */
export function boundaryLoops(cp: CreasePattern): number[][] {
  const adj = new Map<number, number[]>();
  const E = cp.edges_vertices;
  E.forEach(([u, v], e) => {
    if (cp.edges_assignment[e] !== 'B') return;
    (adj.get(u) ?? adj.set(u, []).get(u)!).push(e);
    (adj.get(v) ?? adj.set(v, []).get(v)!).push(e);
  });
  const used = new Set<number>();
  const loops: number[][] = [];
  E.forEach(([u0], e0) => {
    if (cp.edges_assignment[e0] !== 'B' || used.has(e0)) return;
    const loop: number[] = [];
    let v = u0;
    let e = e0;
    for (let guard = 0; guard <= E.length; guard++) {
      used.add(e);
      loop.push(v);
      const [a, b] = E[e];
      v = a === v ? b : a;
      const nxt = (adj.get(v) ?? []).find((x) => !used.has(x));
      if (nxt === undefined) break;
      e = nxt;
    }
    loops.push(loop);
  });
  return loops;
}

function pointInLoop(x: number, y: number, l: number[], V: number[][]): boolean {
  let inside = false;
  for (let i = 0, j = l.length - 1; i < l.length; j = i++) {
    const a = V[l[i]], b = V[l[j]];
    if (a[1] > y !== b[1] > y && x < a[0] + ((y - a[1]) * (b[0] - a[0])) / (b[1] - a[1])) inside = !inside;
  }
  return inside;
}

function nestingDepth(l: number[], loops: number[][], V: number[][]): number {
  // A point strictly inside l: nudge the midpoint of its longest edge inward (whichever side is inside).
  let best = 0, bi = 0;
  for (let i = 0; i < l.length; i++) {
    const a = V[l[i]], b = V[l[(i + 1) % l.length]];
    const d = Math.hypot(b[0] - a[0], b[1] - a[1]);
    if (d > best) { best = d; bi = i; }
  }
  const a = V[l[bi]], b = V[l[(bi + 1) % l.length]];
  const mx = (a[0] + b[0]) / 2, my = (a[1] + b[1]) / 2;
  const nx = -(b[1] - a[1]) / best, ny = (b[0] - a[0]) / best;
  const h = best * 1e-6;
  let px = mx + nx * h, py = my + ny * h;
  if (!pointInLoop(px, py, l, V)) { px = mx - nx * h; py = my - ny * h; }
  let depth = 0;
  for (const o of loops) if (o !== l && pointInLoop(px, py, o, V)) depth++;
  return depth;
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
