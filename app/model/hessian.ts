// Hessian of the bar-and-hinge energy, element by element, for the static solvers: bars analytic; creases and
// face angles k∇θ∇θᵀ analytic plus k(θ − θ*)∇²θ with ∇²θ from central differences of the analytic gradient (per
// element, 12×12 / 9×9). The blocks go to a BlockSink, so the envelope (Cholesky) and the sparse (CG) storage
// share one assembly.
import { CREASE_FREE, type OrigamiModel, type Pin, type SolverParams } from './types.ts';
import { foldAngle } from './creaseForces.ts';
import { faceStiffness } from './creaseConstants.ts';
import { cornerAngle } from './faceForces.ts';
import { creaseStiffness, creaseTarget, type EvalState } from './forces.ts';

/** Where assembled blocks go. Node indices are the model's. */
export interface BlockSink {
  clear(): void;
  /** Adds the s×s block B (s = 3·count) that couples `nodes[0 … count)`; B may be slightly unsymmetric. */
  addBlock(nodes: ArrayLike<number>, count: number, B: Float64Array): void;
  /** Adds v to the three diagonal entries of a node. */
  addNodeDiagonal(node: number, v: number): void;
  /** Replaces a fixed node's rows and columns by the identity (its step is zero). */
  fixNode(node: number): void;
}

/** Node adjacency over all elements (bars, creases, faces), CSR, without the node itself. */
export function nodeGraph(model: OrigamiModel): { start: Int32Array; adj: Int32Array } {
  const n = model.nodeCount;
  const nbr: Set<number>[] = Array.from({ length: n }, () => new Set<number>());
  const link = (list: Uint32Array, stride: number) => {
    for (let e = 0; e < list.length; e += stride) {
      for (let p = 0; p < stride; p++) for (let q = 0; q < stride; q++) if (p !== q) nbr[list[e + p]].add(list[e + q]);
    }
  };
  link(model.beams, 2);
  link(model.creases, 4);
  link(model.faces, 3);
  const start = new Int32Array(n + 1);
  for (let v = 0; v < n; v++) start[v + 1] = start[v] + nbr[v].size;
  const adj = new Int32Array(start[n]);
  for (let v = 0; v < n; v++) adj.set([...nbr[v]], start[v]);
  return { start, adj };
}

const localFoldAngle = (pos: Float64Array, out: Float64Array) => foldAngle(pos, 0, 1, 2, 3, out);
const localCornerAngle = (pos: Float64Array, out: Float64Array) => cornerAngle(pos, 0, 1, 2, out);

export class HessianAssembler {
  private readonly local = new Float64Array(12);
  private readonly g = new Float64Array(12);
  private readonly gp = new Float64Array(12);
  private readonly gm = new Float64Array(12);
  private readonly block = new Float64Array(144);
  private readonly nodes = new Int32Array(4);

  constructor(
    private readonly model: OrigamiModel,
    private readonly params: SolverParams,
    private readonly ff: number,
    private readonly pulls: readonly Pin[],
    private readonly fixed: Uint8Array,
  ) {}

  /** Elements in assembly order: bars, creases, faces (all three corners). */
  get elementCount(): number {
    return this.model.beamCount + this.model.creaseCount + this.model.faceCount;
  }

  assemble(x: Float64Array, state: EvalState, sink: BlockSink): void {
    sink.clear();
    this.assembleRange(x, state, sink, 0, this.elementCount);
  }

  /**
   * Adds elements [from, to) (of `elementCount`, in assembly order) to the sink, not clearing it; the range that
   * reaches the end also adds the pulls and fixes the fixed nodes. Slices in order make the very sums of `assemble`.
   */
  assembleRange(x: Float64Array, state: EvalState, sink: BlockSink, from: number, to: number): void {
    const { model, params } = this;
    const B = this.block, nodes = this.nodes;
    const nb = model.beamCount, nc = model.creaseCount;
    // Bars: k(ê êᵀ) + k (l − l0)/l (I − ê êᵀ), exact.
    for (let b = Math.max(from, 0); b < Math.min(to, nb); b++) {
      const p = model.beams[2 * b], q = model.beams[2 * b + 1];
      const d = this.g; // scratch: the bar vector
      d[0] = x[3 * p] - x[3 * q]; d[1] = x[3 * p + 1] - x[3 * q + 1]; d[2] = x[3 * p + 2] - x[3 * q + 2];
      const l = Math.hypot(d[0], d[1], d[2]), l0 = model.beamRestLength[b], k = params.EA / l0;
      const geo = l > 0 ? (k * (l - l0)) / l : 0;
      B.fill(0, 0, 36);
      for (let r = 0; r < 3; r++) {
        for (let c = 0; c < 3; c++) {
          const er = d[r] / l, ec = d[c] / l;
          const v = k * er * ec + geo * ((r === c ? 1 : 0) - er * ec);
          B[r * 6 + c] = v; B[(r + 3) * 6 + c + 3] = v; B[r * 6 + c + 3] = -v; B[(r + 3) * 6 + c] = -v;
        }
      }
      nodes[0] = p; nodes[1] = q;
      sink.addBlock(nodes, 2, B);
    }
    // Creases: k ∇θ∇θᵀ + k(θ − θ*) ∇²θ.
    for (let c = Math.max(from - nb, 0); c < Math.min(to - nb, nc); c++) {
      if (model.creaseKind[c] === CREASE_FREE) continue;
      const k = creaseStiffness(model, params, c);
      if (k === 0) continue;
      for (let t = 0; t < 4; t++) nodes[t] = model.creases[4 * c + t];
      const stress = k * (state.creaseAngle[c] - creaseTarget(model, this.ff, c));
      this.secondOrder(x, nodes, 4, model.creaseRestLength[c], k, stress, localFoldAngle);
      sink.addBlock(nodes, 4, B);
    }
    // Face-angle springs.
    const kFace = faceStiffness(model, params);
    if (kFace !== 0) {
      for (let f = Math.max(from - nb - nc, 0); f < Math.min(to - nb - nc, model.faceCount); f++) {
        for (let corner = 0; corner < 3; corner++) {
          nodes[0] = model.faces[3 * f + corner];
          nodes[1] = model.faces[3 * f + ((corner + 1) % 3)];
          nodes[2] = model.faces[3 * f + ((corner + 2) % 3)];
          const alpha = cornerAngle(x, nodes[0], nodes[1], nodes[2]);
          const stress = kFace * (alpha - model.faceRestAngles[3 * f + corner]);
          let lmin = Infinity;
          for (let a = 0; a < 3; a++) {
            const u = nodes[a], v = nodes[(a + 1) % 3];
            lmin = Math.min(lmin, Math.hypot(x[3 * u] - x[3 * v], x[3 * u + 1] - x[3 * v + 1], x[3 * u + 2] - x[3 * v + 2]));
          }
          this.secondOrder(x, nodes, 3, lmin, kFace, stress, localCornerAngle);
          sink.addBlock(nodes, 3, B);
        }
      }
    }
    if (to < this.elementCount) return;
    for (const p of this.pulls) sink.addNodeDiagonal(p.node, p.stiffness as number);
    for (let v = 0; v < model.nodeCount; v++) if (this.fixed[v]) sink.fixNode(v);
  }

  /**
   * Fills this.block with k ∇φ∇φᵀ + stress·∇²φ for a scalar φ of `count` nodes. ∇²φ by central differences of the
   * analytic gradient with step 1e-5 × `length`: truncation ~1e-10, round-off ~1e-11 relative.
   */
  private secondOrder(
    x: Float64Array,
    nodes: Int32Array,
    count: number,
    length: number,
    k: number,
    stress: number,
    phi: (pos: Float64Array, out: Float64Array) => number,
  ): void {
    const s = 3 * count, B = this.block, loc = this.local, g = this.g;
    for (let t = 0; t < count; t++) for (let d = 0; d < 3; d++) loc[3 * t + d] = x[3 * nodes[t] + d];
    phi(loc, g);
    for (let r = 0; r < s; r++) for (let c = 0; c < s; c++) B[r * s + c] = k * g[r] * g[c];
    if (stress === 0) return;
    const h = 1e-5 * length;
    for (let c = 0; c < s; c++) {
      const x0 = loc[c];
      loc[c] = x0 + h; phi(loc, this.gp);
      loc[c] = x0 - h; phi(loc, this.gm);
      loc[c] = x0;
      for (let r = 0; r < s; r++) B[r * s + c] += (stress * (this.gp[r] - this.gm[r])) / (2 * h);
    }
  }
}
