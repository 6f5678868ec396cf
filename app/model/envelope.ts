// Symmetric positive-definite solve for the static solver: reverse Cuthill–McKee node order and an envelope
// (profile) Cholesky factorisation. Bar-and-hinge stiffness matrices are banded once nodes are ordered well,
// so this costs ~n·b² (b = envelope width) instead of n³.

/** Reverse Cuthill–McKee order of a graph in CSR form: perm[old] = new. Handles disconnected graphs. */
export function reverseCuthillMcKee(start: Int32Array, adj: Int32Array): Int32Array {
  const n = start.length - 1;
  const degree = (v: number) => start[v + 1] - start[v];
  const order = new Int32Array(n);
  const seen = new Uint8Array(n);
  let head = 0, tail = 0;
  const byDegree = Array.from({ length: n }, (_, v) => v).sort((p, q) => degree(p) - degree(q));
  const scratch: number[] = [];
  for (const root of byDegree) {
    if (seen[root]) continue;
    seen[root] = 1;
    order[tail++] = root;
    while (head < tail) {
      const v = order[head++];
      scratch.length = 0;
      for (let t = start[v]; t < start[v + 1]; t++) if (!seen[adj[t]]) { seen[adj[t]] = 1; scratch.push(adj[t]); }
      scratch.sort((p, q) => degree(p) - degree(q));
      for (const w of scratch) order[tail++] = w;
    }
  }
  const perm = new Int32Array(n);
  for (let t = 0; t < n; t++) perm[order[n - 1 - t]] = t;
  return perm;
}

/** Lower triangle of a symmetric matrix stored by rows, row r holding columns firstCol[r] … r. */
export class EnvelopeMatrix {
  readonly n: number;
  readonly firstCol: Int32Array;
  readonly rowStart: Int32Array;
  readonly values: Float64Array;

  constructor(firstCol: Int32Array) {
    this.n = firstCol.length;
    this.firstCol = firstCol;
    this.rowStart = new Int32Array(this.n + 1);
    for (let r = 0; r < this.n; r++) this.rowStart[r + 1] = this.rowStart[r] + (r - firstCol[r] + 1);
    this.values = new Float64Array(this.rowStart[this.n]);
  }

  /** Adds v at (r, c) of the symmetric matrix; call once per unordered pair (r ≠ c) or once on the diagonal. */
  add(r: number, c: number, v: number): void {
    if (c > r) { const t = r; r = c; c = t; }
    this.values[this.rowStart[r] + c - this.firstCol[r]] += v;
  }

  get(r: number, c: number): number {
    if (c > r) { const t = r; r = c; c = t; }
    if (c < this.firstCol[r]) return 0;
    return this.values[this.rowStart[r] + c - this.firstCol[r]];
  }

  /**
   * In-place Cholesky A = L Lᵀ into `out` (same envelope; fill-in stays inside it).
   * Returns false when a pivot is not positive (matrix not positive definite).
   */
  factorInto(out: EnvelopeMatrix): boolean {
    return this.factorRows(out, 0, this.n);
  }

  /**
   * Rows [from, to) of the Cholesky factor into `out`, rows before `from` already there: a factorisation run in
   * slices is bit for bit the one run in one call. `out` may be this matrix (in place). False on a bad pivot.
   */
  factorRows(out: EnvelopeMatrix, from: number, to: number): boolean {
    const { firstCol, rowStart } = this;
    const a = this.values, l = out.values;
    for (let r = from; r < to; r++) {
      const fr = firstCol[r], rr = rowStart[r] - fr;
      for (let c = fr; c <= r; c++) {
        const fc = firstCol[c], rc = rowStart[c] - fc;
        let s = a[rr + c];
        for (let k = Math.max(fr, fc); k < c; k++) s -= l[rr + k] * l[rc + k];
        if (c < r) l[rr + c] = s / l[rc + c];
        else {
          if (!(s > 0)) return false;
          l[rr + r] = Math.sqrt(s);
        }
      }
    }
    return true;
  }

  /** Solves L Lᵀ x = b with this matrix holding L; x may alias b. */
  solveFactored(b: Float64Array, x: Float64Array): void {
    const { n, firstCol, rowStart } = this;
    const l = this.values;
    if (x !== b) x.set(b);
    for (let r = 0; r < n; r++) {
      const rr = rowStart[r] - firstCol[r];
      let s = x[r];
      for (let k = firstCol[r]; k < r; k++) s -= l[rr + k] * x[k];
      x[r] = s / l[rr + r];
    }
    for (let r = n - 1; r >= 0; r--) {
      const rr = rowStart[r] - firstCol[r];
      x[r] /= l[rr + r];
      const xr = x[r];
      for (let k = firstCol[r]; k < r; k++) x[k] -= l[rr + k] * xr;
    }
  }
}
