// A BlockSink that assembles into a dense n×n matrix, for tests that compare the Hessian with dense oracles.
import type { BlockSink } from '../../../app/model/hessian.ts';

/** The same assembly into a dense matrix (symmetrised as the stores do). */
export class DenseSink implements BlockSink {
  readonly a: Float64Array;
  constructor(readonly n: number) { this.a = new Float64Array(n * n); }
  clear(): void { this.a.fill(0); }
  addBlock(nodes: ArrayLike<number>, count: number, B: Float64Array): void {
    const s = 3 * count;
    for (let p = 0; p < s; p++) {
      for (let q = 0; q < s; q++) this.a[(3 * nodes[Math.floor(p / 3)] + (p % 3)) * this.n + 3 * nodes[Math.floor(q / 3)] + (q % 3)] += 0.5 * (B[p * s + q] + B[q * s + p]);
    }
  }
  addNodeDiagonal(node: number, v: number): void { for (let d = 0; d < 3; d++) this.a[(3 * node + d) * (this.n + 1)] += v; }
  fixNode(node: number): void {
    for (let d = 0; d < 3; d++) {
      const r = 3 * node + d;
      for (let c = 0; c < this.n; c++) { this.a[r * this.n + c] = 0; this.a[c * this.n + r] = 0; }
      this.a[r * (this.n + 1)] = 1;
    }
  }
}
