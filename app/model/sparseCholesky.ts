// Fill-reducing sparse Cholesky for the float64 Hessians (docs/decisions/sparse-cholesky.md): a node order by
// geometric nested dissection on the flat sheet, a symbolic analysis once per model (elimination tree, postorder,
// the pattern of L, supernodes of 3×3-blocked columns), a supernodal left-looking numeric factorisation that runs
// one supernode a call (so it slices into frames, bit for bit the one-call factor), and allocation-free solves.
import type { OrigamiModel } from './types.ts';
import { reverseCuthillMcKee as reverseCuthillMcKeeOrder } from './envelope.ts';
import { nodeGraph } from './hessian.ts';
import type { LinearOutcome, StaticLinearSystem } from './newtonKrylov.ts';

/** Subsets at or below this many nodes are not split further (bench/experiments/sparseOrder.ts). */
export const ND_LEAF = 8;
/** Share of explicit zeros a supernode may take on to grow (bench/experiments/sparseOrder.ts). */
export const SUPERNODE_RELAX = 0;

/**
 * Nested dissection of a graph (CSR, node graph) by its nodes' flat coordinates `xy` (2 per node): split at the
 * median along the wider axis, the smaller side's boundary as the separator, ordered last. perm[old] = new.
 */
export function nestedDissection(start: Int32Array, adj: Int32Array, xy: Float64Array, leaf = ND_LEAF): Int32Array {
  const n = start.length - 1;
  const order = new Int32Array(n);
  let placed = 0;
  const side = new Int8Array(n); // 0 outside the subset being split, 1 left, 2 right
  const coord = new Float64Array(n);
  const split = (nodes: Int32Array): void => {
    if (nodes.length <= leaf) { order.set(nodes, placed); placed += nodes.length; return; }
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (const v of nodes) {
      x0 = Math.min(x0, xy[2 * v]); x1 = Math.max(x1, xy[2 * v]);
      y0 = Math.min(y0, xy[2 * v + 1]); y1 = Math.max(y1, xy[2 * v + 1]);
    }
    const axis = x1 - x0 >= y1 - y0 ? 0 : 1;
    for (const v of nodes) coord[v] = xy[2 * v + axis];
    const sorted = Int32Array.from(nodes).sort((p, q) => coord[p] - coord[q] || p - q);
    // Split at the median's coordinate (a grid line's nodes stay on one side), by index if that leaves a side empty.
    let half = sorted.length >> 1;
    const m = coord[sorted[half]];
    let cut = half;
    while (cut > 0 && coord[sorted[cut - 1]] === m) cut--;
    if (cut > 0) half = cut;
    for (let t = 0; t < sorted.length; t++) side[sorted[t]] = t < half ? 1 : 2;
    const boundary = (s: number) => {
      const out: number[] = [];
      for (const v of sorted) {
        if (side[v] !== s) continue;
        for (let t = start[v]; t < start[v + 1]; t++) if (side[adj[t]] === 3 - s) { out.push(v); break; }
      }
      return out;
    };
    const bl = boundary(1), br = boundary(2);
    const sep = bl.length <= br.length ? bl : br;
    for (const v of sep) side[v] = 3; // leaves both sides
    const left: number[] = [], right: number[] = [];
    for (const v of sorted) if (side[v] === 1) left.push(v); else if (side[v] === 2) right.push(v);
    for (const v of nodes) side[v] = 0;
    split(Int32Array.from(left));
    split(Int32Array.from(right));
    order.set(sep, placed); placed += sep.length;
  };
  split(Int32Array.from({ length: n }, (_, v) => v));
  const perm = new Int32Array(n);
  for (let t = 0; t < n; t++) perm[order[t]] = t;
  return perm;
}

/**
 * Minimum degree on the elimination graph (exact degrees, explicit fill, ties by lowest index): perm[old] = new.
 * O(Σ degree²) set work; a few hundred ms at 5,776 nodes.
 */
export function minimumDegree(start: Int32Array, adj: Int32Array): Int32Array {
  const n = start.length - 1;
  const nb: Set<number>[] = Array.from({ length: n }, (_, v) => new Set(adj.subarray(start[v], start[v + 1])));
  const gone = new Uint8Array(n);
  const perm = new Int32Array(n);
  const list: number[] = [];
  for (let step = 0; step < n; step++) {
    let v = -1, best = Infinity;
    for (let u = 0; u < n; u++) if (!gone[u] && nb[u].size < best) { best = nb[u].size; v = u; }
    perm[v] = step;
    gone[v] = 1;
    list.length = 0;
    for (const u of nb[v]) list.push(u);
    for (const u of list) {
      const s = nb[u];
      s.delete(v);
      for (const w of list) if (w !== u) s.add(w);
    }
    nb[v].clear();
  }
  return perm;
}

/** The two widest axes of the rest positions (the flat sheet's plane), 2 per node. */
export function flatCoordinates(model: OrigamiModel): Float64Array {
  const n = model.nodeCount, p = model.restPositions;
  const ext = [0, 1, 2].map((a) => {
    let lo = Infinity, hi = -Infinity;
    for (let v = 0; v < n; v++) { lo = Math.min(lo, p[3 * v + a]); hi = Math.max(hi, p[3 * v + a]); }
    return hi - lo;
  });
  const axes = [0, 1, 2].sort((a, b) => ext[b] - ext[a]);
  const xy = new Float64Array(2 * n);
  for (let v = 0; v < n; v++) { xy[2 * v] = p[3 * v + axes[0]]; xy[2 * v + 1] = p[3 * v + axes[1]]; }
  return xy;
}

/** Column structure of the node-level factor under `perm`: sorted rows below the diagonal, and the etree parent. */
function symbolicColumns(start: Int32Array, adj: Int32Array, perm: Int32Array) {
  const n = perm.length;
  const inv = new Int32Array(n);
  for (let v = 0; v < n; v++) inv[perm[v]] = v;
  const cols: Int32Array[] = new Array<Int32Array>(n);
  const parent = new Int32Array(n).fill(-1);
  const children: number[][] = Array.from({ length: n }, () => []);
  const mark = new Int32Array(n).fill(-1);
  const rows: number[] = [];
  for (let j = 0; j < n; j++) {
    rows.length = 0;
    mark[j] = j;
    const v = inv[j];
    for (let t = start[v]; t < start[v + 1]; t++) {
      const i = perm[adj[t]];
      if (i > j && mark[i] !== j) { mark[i] = j; rows.push(i); }
    }
    for (const c of children[j]) for (const i of cols[c]) if (i > j && mark[i] !== j) { mark[i] = j; rows.push(i); }
    const col = Int32Array.from(rows).sort();
    cols[j] = col;
    if (col.length > 0) { parent[j] = col[0]; children[col[0]].push(j); }
  }
  return { cols, parent, children };
}

/** Symbolic analysis and numeric factor of a symmetric matrix with the sparsity of a node graph (3 unknowns a node). */
export class SparseCholesky {
  /** perm[node] = its place in the factor's order (etree-postordered). */
  readonly perm: Int32Array;
  /** Unknowns (3 per node). */
  readonly n: number;
  /** Supernodes: first column, width, rows (into `rowIndex`), values (into `values`, row-major, `width` a row). */
  readonly superCount: number;
  readonly superCol: Int32Array;
  readonly superWidth: Int32Array;
  readonly rowStart: Int32Array;
  readonly rowIndex: Int32Array;
  readonly valueStart: Int32Array;
  /** L, supernode by supernode; the upper triangles of the diagonal blocks are unused. */
  readonly values: Float64Array;
  /** Nonzeros of L (lower triangle, diagonal included). */
  readonly nnz: number;
  /** Multiply-adds of one factorisation (counted by `symbolicWork`). */
  readonly flops: number;
  /** Widest supernode (columns). */
  readonly maxWidth: number;
  private readonly superOf: Int32Array;
  private readonly next: Int32Array;
  private readonly head: Int32Array;
  private readonly link: Int32Array;
  private readonly map: Int32Array;
  private readonly tmp: Float64Array;
  /** Next supernode to factor; `superCount` when done. */
  cursor = 0;

  constructor(start: Int32Array, adj: Int32Array, order: Int32Array, relax = SUPERNODE_RELAX) {
    const nodes = order.length;
    // Postorder the elimination tree (same fill, contiguous subtrees: larger supernodes).
    const first = symbolicColumns(start, adj, order);
    const post = new Int32Array(nodes);
    let k = 0;
    const stack: number[] = [];
    for (let r = 0; r < nodes; r++) {
      if (first.parent[r] !== -1) continue;
      stack.push(r);
      const visit: number[] = [];
      while (stack.length) {
        const j = stack.pop() as number;
        visit.push(j);
        for (const c of first.children[j]) stack.push(c);
      }
      for (let t = visit.length - 1; t >= 0; t--) post[visit[t]] = k++; // children before parents
    }
    const perm = new Int32Array(nodes);
    for (let v = 0; v < nodes; v++) perm[v] = post[order[v]];
    this.perm = perm;
    const { cols, parent } = symbolicColumns(start, adj, perm);
    // Supernodes: j joins j−1's when j is j−1's parent and the explicit zeros that adds stay within `relax` of the
    // supernode's entries (0: fundamental supernodes only). Node-level counts; the zeros factor to exact zeros.
    const snFirst: number[] = [];
    let zeros = 0;
    for (let j = 0; j < nodes; j++) {
      if (j > 0 && parent[j - 1] === j) {
        const a = snFirst[snFirst.length - 1], width = j - a + 1, below = cols[j].length;
        // Column c of a…j holds (j − c) + below rows below its diagonal, of which cols[c].length are its own.
        const extra = (width - 1) * (below + 1 - cols[j - 1].length);
        const entries = (width * (width + 1)) / 2 + width * below;
        if (extra === 0 || zeros + extra <= relax * entries) { zeros += extra; continue; }
      }
      snFirst.push(j);
      zeros = 0;
    }
    snFirst.push(nodes);
    const ns = snFirst.length - 1;
    this.n = 3 * nodes;
    this.superCount = ns;
    this.superCol = new Int32Array(ns);
    this.superWidth = new Int32Array(ns);
    this.rowStart = new Int32Array(ns + 1);
    this.valueStart = new Int32Array(ns + 1);
    let rowTotal = 0, valTotal = 0, nnz = 0;
    for (let s = 0; s < ns; s++) {
      const w = 3 * (snFirst[s + 1] - snFirst[s]);
      const ld = w + 3 * cols[snFirst[s + 1] - 1].length;
      this.superCol[s] = 3 * snFirst[s];
      this.superWidth[s] = w;
      rowTotal += ld;
      valTotal += ld * w;
      nnz += ld * w - (w * (w - 1)) / 2;
      this.rowStart[s + 1] = rowTotal;
      this.valueStart[s + 1] = valTotal;
    }
    this.nnz = nnz;
    this.rowIndex = new Int32Array(rowTotal);
    this.superOf = new Int32Array(this.n);
    let maxW = 0;
    for (let s = 0; s < ns; s++) {
      const c0 = this.superCol[s], w = this.superWidth[s];
      maxW = Math.max(maxW, w);
      let t = this.rowStart[s];
      for (let c = 0; c < w; c++) { this.rowIndex[t++] = c0 + c; this.superOf[c0 + c] = s; }
      for (const i of cols[snFirst[s + 1] - 1]) for (let d = 0; d < 3; d++) this.rowIndex[t++] = 3 * i + d;
    }
    this.values = new Float64Array(valTotal);
    this.next = new Int32Array(ns);
    this.head = new Int32Array(ns).fill(-1);
    this.link = new Int32Array(ns);
    this.map = new Int32Array(this.n);
    this.tmp = new Float64Array(maxW);
    this.maxWidth = maxW;
    this.flops = this.symbolicWork();
  }

  /**
   * A factor with `t`'s symbolic analysis (shared, read-only) and its own values and work arrays; with `allocate`
   * false, none (a pattern kept for later `sharing` calls).
   */
  static sharing(t: SparseCholesky, allocate = true): SparseCholesky {
    const c = Object.create(SparseCholesky.prototype) as SparseCholesky;
    const size = (k: number) => (allocate ? k : 0);
    return Object.assign(c, t, {
      values: new Float64Array(size(t.valueStart[t.superCount])),
      next: new Int32Array(size(t.superCount)),
      head: new Int32Array(size(t.superCount)).fill(-1),
      link: new Int32Array(size(t.superCount)),
      map: new Int32Array(size(t.n)),
      tmp: new Float64Array(size(t.maxWidth)),
      cursor: 0,
    });
  }

  /** Index into `values` of L(r, c), r ≥ c, both in factor order; −1 outside the pattern. */
  position(r: number, c: number): number {
    const s = this.superOf[c], c0 = this.superCol[s], w = this.superWidth[s];
    let i: number;
    if (r < c0 + w) i = r - c0;
    else {
      let lo = this.rowStart[s] + w, hi = this.rowStart[s + 1] - 1;
      while (lo < hi) { const m = (lo + hi) >> 1; if (this.rowIndex[m] < r) lo = m + 1; else hi = m; }
      if (this.rowIndex[lo] !== r) return -1;
      i = lo - this.rowStart[s];
    }
    return this.valueStart[s] + i * w + (c - c0);
  }

  /** Multiply-adds of a factorisation, from the pattern alone (what `factorNext` counts). */
  private symbolicWork(): number {
    let work = 0;
    for (let s = 0; s < this.superCount; s++) {
      const w = this.superWidth[s], ld = this.rowStart[s + 1] - this.rowStart[s];
      // Dense part: row i, columns k ≤ min(i, w−1), k multiply-adds each.
      for (let i = 0; i < ld; i++) { const m = Math.min(i, w - 1); work += (m * (m + 1)) / 2; }
      // Updates to later supernodes: pairs (i ≥ j) of rows below the diagonal block, w each.
      const below = ld - w;
      work += ((below * (below + 1)) / 2) * w;
    }
    return work;
  }

  /** Starts a numeric factorisation of `values` (holding the matrix's lower triangle in the pattern). */
  begin(): void {
    this.head.fill(-1);
    this.cursor = 0;
  }

  get done(): boolean {
    return this.cursor === this.superCount;
  }

  /**
   * Factors the next supernode: applies the updates of the supernodes below it, then its dense block. Returns the
   * multiply-adds done, or −1 on a pivot that is not positive (the matrix is not positive definite).
   */
  factorNext(): number {
    const s = this.cursor;
    const L = this.values, rows = this.rowIndex, map = this.map;
    const c0 = this.superCol[s], w = this.superWidth[s], rs = this.rowStart[s], ld = this.rowStart[s + 1] - rs;
    const off = this.valueStart[s], cEnd = c0 + w;
    let work = 0;
    for (let i = 0; i < ld; i++) map[rows[rs + i]] = i;
    let d = this.head[s];
    this.head[s] = -1;
    while (d !== -1) {
      const after = this.link[d];
      const wd = this.superWidth[d], rd = this.rowStart[d], ldd = this.rowStart[d + 1] - rd, offD = this.valueStart[d];
      const p = this.next[d];
      let q = p;
      while (q < ldd && rows[rd + q] < cEnd) q++;
      // Rows come in a node's triples: three columns of S at a time, sharing each row's loads.
      for (let j = p; j < q; j += 3) {
        const cs = rows[rd + j] - c0, rJ0 = offD + j * wd, rJ1 = rJ0 + wd, rJ2 = rJ1 + wd;
        for (let jj = 0; jj < 3; jj++) {
          const rJ = rJ0 + jj * wd;
          for (let i = j + jj; i < j + 3; i++) {
            const rowI = offD + i * wd;
            let sum = 0;
            for (let m = 0; m < wd; m++) sum += L[rowI + m] * L[rJ + m];
            L[off + map[rows[rd + i]] * w + cs + jj] -= sum;
          }
        }
        let i = j + 3;
        for (; i + 1 < ldd; i += 2) { // two rows by three columns: 5 loads for 6 multiply-adds
          const rA = offD + i * wd, rB = rA + wd;
          let a0 = 0, a1 = 0, a2 = 0, b0 = 0, b1 = 0, b2 = 0;
          for (let m = 0; m < wd; m++) {
            const u = L[rA + m], v = L[rB + m], x0 = L[rJ0 + m], x1 = L[rJ1 + m], x2 = L[rJ2 + m];
            a0 += u * x0; a1 += u * x1; a2 += u * x2; b0 += v * x0; b1 += v * x1; b2 += v * x2;
          }
          const ta = off + map[rows[rd + i]] * w + cs, tb = off + map[rows[rd + i + 1]] * w + cs;
          L[ta] -= a0; L[ta + 1] -= a1; L[ta + 2] -= a2;
          L[tb] -= b0; L[tb + 1] -= b1; L[tb + 2] -= b2;
        }
        for (; i < ldd; i++) {
          const rowI = offD + i * wd;
          let s0 = 0, s1 = 0, s2 = 0;
          for (let m = 0; m < wd; m++) { const v = L[rowI + m]; s0 += v * L[rJ0 + m]; s1 += v * L[rJ1 + m]; s2 += v * L[rJ2 + m]; }
          const t = off + map[rows[rd + i]] * w + cs;
          L[t] -= s0; L[t + 1] -= s1; L[t + 2] -= s2;
        }
        work += wd * (3 * (ldd - j) - 3);
      }
      this.next[d] = q;
      if (q < ldd) { const t = this.superOf[rows[rd + q]]; this.link[d] = this.head[t]; this.head[t] = d; }
      d = after;
    }
    // The diagonal block, row by row (Cholesky–Crout).
    for (let i = 0; i < w; i++) {
      const rowI = off + i * w;
      for (let k = 0; k <= i; k++) {
        const rowK = off + k * w;
        let sum = L[rowI + k];
        for (let m = 0; m < k; m++) sum -= L[rowI + m] * L[rowK + m];
        if (k < i) L[rowI + k] = sum / L[rowK + k];
        else {
          if (!(sum > 0)) return -1;
          L[rowI + k] = Math.sqrt(sum);
        }
      }
      work += (i * (i + 1)) / 2;
    }
    // The rows below it: L_i ← A_i L_d⁻ᵀ, two rows at a time sharing the diagonal block's loads.
    let i = w;
    for (; i + 1 < ld; i += 2) {
      const rA = off + i * w, rB = rA + w;
      for (let k = 0; k < w; k++) {
        const rowK = off + k * w;
        let a = L[rA + k], b = L[rB + k];
        for (let m = 0; m < k; m++) { const x = L[rowK + m]; a -= L[rA + m] * x; b -= L[rB + m] * x; }
        const dk = L[rowK + k];
        L[rA + k] = a / dk; L[rB + k] = b / dk;
      }
    }
    for (; i < ld; i++) {
      const rowI = off + i * w;
      for (let k = 0; k < w; k++) {
        const rowK = off + k * w;
        let sum = L[rowI + k];
        for (let m = 0; m < k; m++) sum -= L[rowI + m] * L[rowK + m];
        L[rowI + k] = sum / L[rowK + k];
      }
    }
    work += ((ld - w) * (w - 1) * w) / 2;
    if (ld > w) { this.next[s] = w; const t = this.superOf[rows[rs + w]]; this.link[s] = this.head[t]; this.head[t] = s; }
    this.cursor++;
    return work;
  }

  /** The whole factorisation in one call; false when the matrix is not positive definite. */
  factor(): boolean {
    this.begin();
    while (!this.done) if (this.factorNext() < 0) return false;
    return true;
  }

  /** Solves L Lᵀ x = b in place (factor order). Allocates nothing. */
  solveInPlace(x: Float64Array): void {
    const L = this.values, rows = this.rowIndex, t = this.tmp;
    for (let s = 0; s < this.superCount; s++) {
      const c0 = this.superCol[s], w = this.superWidth[s], rs = this.rowStart[s], ld = this.rowStart[s + 1] - rs, off = this.valueStart[s];
      for (let k = 0; k < w; k++) {
        const rowK = off + k * w;
        let v = x[c0 + k];
        for (let m = 0; m < k; m++) v -= L[rowK + m] * x[c0 + m];
        x[c0 + k] = v / L[rowK + k];
      }
      let i = w;
      for (; i + 1 < ld; i += 2) { // two rows a pass, sharing the loads of x
        const rA = off + i * w, rB = rA + w;
        let a = 0, b = 0;
        for (let k = 0; k < w; k++) { const xk = x[c0 + k]; a += L[rA + k] * xk; b += L[rB + k] * xk; }
        x[rows[rs + i]] -= a;
        x[rows[rs + i + 1]] -= b;
      }
      for (; i < ld; i++) {
        const rowI = off + i * w;
        let v = 0;
        for (let k = 0; k < w; k++) v += L[rowI + k] * x[c0 + k];
        x[rows[rs + i]] -= v;
      }
    }
    for (let s = this.superCount - 1; s >= 0; s--) {
      const c0 = this.superCol[s], w = this.superWidth[s], rs = this.rowStart[s], ld = this.rowStart[s + 1] - rs, off = this.valueStart[s];
      for (let k = 0; k < w; k++) t[k] = x[c0 + k];
      let i = w;
      for (; i + 1 < ld; i += 2) { // two rows a pass, sharing the loads and stores of t
        const rA = off + i * w, rB = rA + w, xa = x[rows[rs + i]], xb = x[rows[rs + i + 1]];
        for (let k = 0; k < w; k++) t[k] -= L[rA + k] * xa + L[rB + k] * xb;
      }
      for (; i < ld; i++) {
        const rowI = off + i * w, xi = x[rows[rs + i]];
        for (let k = 0; k < w; k++) t[k] -= L[rowI + k] * xi;
      }
      for (let k = w - 1; k >= 0; k--) {
        const rowK = off + k * w;
        const v = t[k] / L[rowK + k];
        x[c0 + k] = v;
        for (let m = 0; m < k; m++) t[m] -= L[rowK + m] * v;
      }
    }
  }
}

export type NodeOrdering = 'nd' | 'md' | 'rcm';

interface SymbolicSystem {
  start: Int32Array;
  adj: Int32Array;
  chol: SparseCholesky;
  hToL: Int32Array;
  diag: Int32Array;
}
const SYMBOLIC = new WeakMap<OrigamiModel, SymbolicSystem>();

/** Node graph, order, symbolic factor and the map from H's blocks into L (SparseSystem's fields below). */
function symbolicSystem(model: OrigamiModel, order: NodeOrdering | Int32Array): SymbolicSystem {
  const { start, adj } = nodeGraph(model);
  const n = model.nodeCount;
  const first = order instanceof Int32Array ? order
    : order === 'rcm' ? reverseCuthillMcKeeOrder(start, adj)
      : order === 'md' ? minimumDegree(start, adj)
        : nestedDissection(start, adj, flatCoordinates(model));
  if (first.length !== n) throw new Error(`SparseSystem: the order has ${first.length} entries, the model ${n} nodes`);
  const chol = new SparseCholesky(start, adj, first);
  const perm = chol.perm;
  const hToL = new Int32Array(9 * (n + adj.length)).fill(-1);
  const diag = new Int32Array(3 * n);
  for (let v = 0; v < n; v++) {
    const r = 3 * perm[v];
    for (let a = 0; a < 3; a++) {
      for (let b = 0; b <= a; b++) hToL[9 * v + 3 * a + b] = chol.position(r + a, r + b);
      diag[3 * v + a] = chol.position(r + a, r + a);
    }
    for (let t = start[v]; t < start[v + 1]; t++) {
      const c = 3 * perm[adj[t]];
      if (c > r) continue;
      for (let a = 0; a < 3; a++) for (let b = 0; b < 3; b++) hToL[9 * (n + t) + 3 * a + b] = chol.position(r + a, c + b);
    }
  }
  return { start, adj, chol, hToL, diag };
}

/**
 * The Hessian in block storage on the node graph and its sparse factor: the direct (Cholesky) backend of the
 * static solver and hessianFactor.ts's store. Node indices in the BlockSink calls are the model's.
 */
export class SparseSystem implements StaticLinearSystem {
  readonly linearIterations = 0;
  readonly chol: SparseCholesky;
  /** perm[node] = its place in the factor's order. */
  readonly perm: Int32Array;
  private readonly start: Int32Array;
  private readonly adj: Int32Array;
  /** H's lower blocks: node v's diagonal 3×3 at 9v; slot t of the graph (row node v, column adj[t]) at 9(n + t). */
  private readonly h: Float64Array;
  /** Where each entry of `h` goes in L's values (−1: an upper or unused entry). */
  private readonly hToL: Int32Array;
  /** L's value index of each unknown's diagonal, by model order (3v + d). */
  private readonly diag: Int32Array;
  private readonly tmp: Float64Array;

  constructor(model: OrigamiModel, order: NodeOrdering | Int32Array = 'nd') {
    const n = model.nodeCount;
    // The default order's symbolic analysis is made once per model (each settle polish and Newton finish reuses it).
    const cached = order === 'nd' ? SYMBOLIC.get(model) : undefined;
    const sym = cached ?? symbolicSystem(model, order);
    if (order === 'nd' && !cached) SYMBOLIC.set(model, { ...sym, chol: SparseCholesky.sharing(sym.chol, false) });
    this.start = sym.start;
    this.adj = sym.adj;
    this.chol = cached ? SparseCholesky.sharing(sym.chol) : sym.chol;
    this.perm = this.chol.perm;
    this.hToL = sym.hToL;
    this.diag = sym.diag;
    this.h = new Float64Array(9 * (n + sym.adj.length));
    this.tmp = new Float64Array(3 * n);
  }

  /** Stored entries of the factor. */
  get size(): number {
    return this.chol.values.length;
  }

  clear(): void {
    this.h.fill(0);
  }

  private slot(row: number, col: number): number {
    for (let t = this.start[row]; t < this.start[row + 1]; t++) if (this.adj[t] === col) return 9 * (this.perm.length + t);
    throw new Error(`SparseSystem: nodes ${row} and ${col} share no element`);
  }

  addBlock(nodes: ArrayLike<number>, count: number, B: Float64Array): void {
    const s = 3 * count, h = this.h, perm = this.perm;
    for (let p = 0; p < count; p++) {
      const u = nodes[p];
      for (let a = 0; a < 3; a++) for (let b = 0; b <= a; b++) h[9 * u + 3 * a + b] += 0.5 * (B[(3 * p + a) * s + 3 * p + b] + B[(3 * p + b) * s + 3 * p + a]);
      for (let q = 0; q < p; q++) {
        const w = nodes[q];
        if (w === u) continue;
        const uRow = perm[u] > perm[w];
        const base = uRow ? this.slot(u, w) : this.slot(w, u);
        for (let a = 0; a < 3; a++) {
          for (let b = 0; b < 3; b++) {
            const v = 0.5 * (B[(3 * p + a) * s + 3 * q + b] + B[(3 * q + b) * s + 3 * p + a]); // (u a, w b)
            h[base + (uRow ? 3 * a + b : 3 * b + a)] += v;
          }
        }
      }
    }
  }

  addNodeDiagonal(node: number, v: number): void {
    for (let d = 0; d < 3; d++) this.h[9 * node + 4 * d] += v;
  }

  fixNode(node: number): void {
    const h = this.h;
    h.fill(0, 9 * node, 9 * node + 9);
    for (let d = 0; d < 3; d++) h[9 * node + 4 * d] = 1;
    for (let t = this.start[node]; t < this.start[node + 1]; t++) {
      const w = this.adj[t];
      const base = this.slot(node, w), back = this.slot(w, node);
      h.fill(0, base, base + 9);
      h.fill(0, back, back + 9);
    }
  }

  maxDiagonal(): number {
    let m = 0;
    for (let v = 0; v < this.perm.length; v++) for (let d = 0; d < 3; d++) m = Math.max(m, Math.abs(this.h[9 * v + 4 * d]));
    return m;
  }

  /** L's values ← H (then `addDiagonal` and `chol.begin` / `factorNext`). */
  load(): void {
    const L = this.chol.values, h = this.h, to = this.hToL;
    L.fill(0);
    for (let e = 0; e < h.length; e++) { const p = to[e]; if (p >= 0) L[p] += h[e]; }
  }

  /** Adds v to L's copy of diagonal entry 3·node + d (model order), after `load`. */
  addDiagonal(node: number, d: number, v: number): void {
    this.chol.values[this.diag[3 * node + d]] += v;
  }

  /** z ← (L Lᵀ)⁻¹ r in the model's node order (z may alias r). Allocates nothing. */
  solveFactored(r: Float64Array, z: Float64Array): void {
    const perm = this.perm, t = this.tmp;
    for (let v = 0; v < perm.length; v++) {
      const o = 3 * perm[v];
      t[o] = r[3 * v]; t[o + 1] = r[3 * v + 1]; t[o + 2] = r[3 * v + 2];
    }
    this.chol.solveInPlace(t);
    for (let v = 0; v < perm.length; v++) {
      const o = 3 * perm[v];
      z[3 * v] = t[o]; z[3 * v + 1] = t[o + 1]; z[3 * v + 2] = t[o + 2];
    }
  }

  /** Solves (H + shift) dx = rhs in the model's order; 'fail' when H + shift is not positive definite. */
  solve(shift: number, rhs: Float64Array, out: Float64Array): LinearOutcome {
    this.load();
    if (shift !== 0) for (let r = 0; r < this.diag.length; r++) this.chol.values[this.diag[r]] += shift;
    if (!this.chol.factor()) return 'fail';
    this.solveFactored(rhs, out);
    return 'ok';
  }
}
