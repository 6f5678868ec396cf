// Hessian of the bar-and-hinge energy, element by element, for the static solvers, all closed form: bars; creases
// and face angles k∇θ∇θᵀ + k(θ − θ*)∇²θ with ∇²θ the exact Jacobian of the analytic gradient (12×12 / 9×9). The blocks go to a BlockSink, so the envelope (Cholesky) and the sparse (CG) storage
// share one assembly.
import { CREASE_FREE, type OrigamiModel, type Pin, type SolverParams } from './types.ts';
import { foldAngle, MIN_FLAP_HEIGHT } from './creaseForces.ts';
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

// Scratch for the closed forms below (module level: no allocation per element).
const dGi = new Float64Array(36); // ∂g_i/∂x_c, 3×3 per node c
const dGl = new Float64Array(36);
const dA = new Float64Array(12); // ∂a/∂x_c
const dB = new Float64Array(12);

/** Adds s·P[v]× to the 3×3 block at `off`, P = I − 2 m m ᵀ/mm (or I when `plain`). */
function addProjectedCross(out: Float64Array, off: number, s: number, mx: number, my: number, mz: number, mm: number, plain: boolean, vx: number, vy: number, vz: number): void {
  out[off + 1] -= s * vz; out[off + 2] += s * vy;
  out[off + 3] += s * vz; out[off + 5] -= s * vx;
  out[off + 6] -= s * vy; out[off + 7] += s * vx;
  if (plain) return;
  // mᵀ[v]× = (m × v)ᵀ
  const t = (-2 * s) / mm;
  const cx = my * vz - mz * vy, cy = mz * vx - mx * vz, cz = mx * vy - my * vx;
  out[off] += t * mx * cx; out[off + 1] += t * mx * cy; out[off + 2] += t * mx * cz;
  out[off + 3] += t * my * cx; out[off + 4] += t * my * cy; out[off + 5] += t * my * cz;
  out[off + 6] += t * mz * cx; out[off + 7] += t * mz * cy; out[off + 8] += t * mz * cz;
}

function addOuter(out: Float64Array, off: number, s: number, ax: number, ay: number, az: number, bx: number, by: number, bz: number): void {
  out[off] += s * ax * bx; out[off + 1] += s * ax * by; out[off + 2] += s * ax * bz;
  out[off + 3] += s * ay * bx; out[off + 4] += s * ay * by; out[off + 5] += s * ay * bz;
  out[off + 6] += s * az * bx; out[off + 7] += s * az * by; out[off + 8] += s * az * bz;
}

/**
 * Fold angle of the hinge (p0, p1, p2, p3) = nodes (i, j, k, l) of foldAngle, with p[0 … 12) local coordinates:
 * writes its gradient (foldAngle's) into g and k ggᵀ + stress·J into H (12×12, row-major), J the exact Jacobian of
 * that gradient (the defaults give J itself), and returns the angle. With g_i = |e| m/|m|², g_l = |e| n/|n|², g_j = (a−1)g_i − b g_l, g_k = (b−1)g_l − a g_i,
 * H is the derivative of those four; where foldAngle floors |m|² at (h_min e²)², the floor's own e-dependence.
 */
export function foldAngleHessian(p: Float64Array, g: Float64Array, H: Float64Array, k = 0, stress = 1): number {
  const theta = foldAngle(p, 0, 1, 2, 3, g);
  const aix = p[0] - p[3], aiy = p[1] - p[4], aiz = p[2] - p[5];
  const ex = p[6] - p[3], ey = p[7] - p[4], ez = p[8] - p[5];
  const blx = p[6] - p[9], bly = p[7] - p[10], blz = p[8] - p[11];
  const e2 = ex * ex + ey * ey + ez * ez;
  if (!(e2 > 0)) { H.fill(0, 0, 144); return theta; }
  const e = Math.sqrt(e2);
  const mx = aiy * ez - aiz * ey, my = aiz * ex - aix * ez, mz = aix * ey - aiy * ex;
  const nx = bly * ez - blz * ey, ny = blz * ex - blx * ez, nz = blx * ey - bly * ex;
  const floor = MIN_FLAP_HEIGHT * e2 * (MIN_FLAP_HEIGHT * e2);
  const mm = mx * mx + my * my + mz * mz, nn = nx * nx + ny * ny + nz * nz;
  // Floored, G = |e| m/(c e⁴): d|e|/|e| − 4 d|e|/|e| gives −3 where the unfloored form has 1, and no m̂m̂ᵀ term.
  const mFloored = !(mm > floor), nFloored = !(nn > floor);
  const M = mFloored ? floor : mm, N = nFloored ? floor : nn;
  const a = (aix * ex + aiy * ey + aiz * ez) / e2, b = (blx * ex + bly * ey + blz * ez) / e2;
  dGi.fill(0); dGl.fill(0);
  // g_i(a_i, e): ∂/∂a_i = −(|e|/M) P[e]×, ∂/∂e = α m eᵀ/(|e| M) + (|e|/M) P[a_i]×. Nodes: i = ∂a_i, k = ∂e, j = −both.
  addProjectedCross(dGi, 0, -e / M, mx, my, mz, mm, mFloored, ex, ey, ez);
  addProjectedCross(dGi, 18, e / M, mx, my, mz, mm, mFloored, aix, aiy, aiz);
  addOuter(dGi, 18, (mFloored ? -3 : 1) / (e * M), mx, my, mz, ex, ey, ez);
  // g_l(b_l, e), b_l = x_k − x_l: l = −∂b_l, k = ∂b_l + ∂e, j = −∂e. ∂b_l kept in the l slot until the sums.
  addProjectedCross(dGl, 27, -e / N, nx, ny, nz, nn, nFloored, ex, ey, ez);
  addProjectedCross(dGl, 18, e / N, nx, ny, nz, nn, nFloored, blx, bly, blz);
  addOuter(dGl, 18, (nFloored ? -3 : 1) / (e * N), nx, ny, nz, ex, ey, ez);
  for (let t = 0; t < 9; t++) {
    const gie = dGi[18 + t], gia = dGi[t];
    dGi[9 + t] = -(gia + gie);
    const gle = dGl[18 + t], glb = dGl[27 + t];
    dGl[9 + t] = -gle; dGl[18 + t] = glb + gle; dGl[27 + t] = -glb;
  }
  // a = a_i·e/e²: ∂/∂a_i = e/e², ∂/∂e = (a_i − 2a e)/e². b likewise in (b_l, e).
  const inv = 1 / e2;
  dA[0] = ex * inv; dA[1] = ey * inv; dA[2] = ez * inv;
  dA[6] = (aix - 2 * a * ex) * inv; dA[7] = (aiy - 2 * a * ey) * inv; dA[8] = (aiz - 2 * a * ez) * inv;
  dA[3] = -dA[0] - dA[6]; dA[4] = -dA[1] - dA[7]; dA[5] = -dA[2] - dA[8];
  dA[9] = 0; dA[10] = 0; dA[11] = 0;
  const bex = (blx - 2 * b * ex) * inv, bey = (bly - 2 * b * ey) * inv, bez = (blz - 2 * b * ez) * inv;
  dB[0] = 0; dB[1] = 0; dB[2] = 0;
  dB[3] = -bex; dB[4] = -bey; dB[5] = -bez;
  dB[6] = ex * inv + bex; dB[7] = ey * inv + bey; dB[8] = ez * inv + bez;
  dB[9] = -ex * inv; dB[10] = -ey * inv; dB[11] = -ez * inv;
  for (let r = 0; r < 3; r++) {
    const gi = g[r], gl = g[9 + r], ki = k * gi, kj = k * g[3 + r], kk = k * g[6 + r], kl = k * gl;
    const ri = r * 12, rj = ri + 36, rk = ri + 72, rl = ri + 108;
    for (let c = 0; c < 4; c++) {
      for (let s = 0; s < 3; s++) {
        const col = 3 * c + s, t = 9 * c + 3 * r + s, gc = g[col];
        const di = dGi[t], dl = dGl[t], ia = gi * dA[col], lb = gl * dB[col];
        H[ri + col] = ki * gc + stress * di;
        H[rj + col] = kj * gc + stress * ((a - 1) * di + ia - b * dl - lb);
        H[rk + col] = kk * gc + stress * ((b - 1) * dl + lb - a * di - ia);
        H[rl + col] = kl * gc + stress * dl;
      }
    }
  }
  return theta;
}

/**
 * Corner angle α at p0 of (p0, p1, p2), p[0 … 9) local: writes cornerAngle's gradient into g and k ggᵀ + stress·J
 * into H (9×9), J the exact Jacobian of that gradient. With u = p1 − p0, v = p2 − p0, N̂ = (u × v)/|u × v|, w = N̂ × u, z = N̂ × v: g1 = −w/|u|²,
 * g2 = z/|v|², g0 = −g1 − g2, and ∂g1/∂v = ∂g2/∂u = −N̂N̂ᵀ/|N|. A degenerate corner (zero gradient) gets zero.
 */
export function cornerAngleHessian(p: Float64Array, g: Float64Array, H: Float64Array, k = 0, stress = 1): number {
  const alpha = cornerAngle(p, 0, 1, 2, g);
  H.fill(0, 0, 81);
  if (g[3] === 0 && g[4] === 0 && g[5] === 0 && g[6] === 0 && g[7] === 0 && g[8] === 0) return alpha;
  const ux = p[3] - p[0], uy = p[4] - p[1], uz = p[5] - p[2];
  const vx = p[6] - p[0], vy = p[7] - p[1], vz = p[8] - p[2];
  let Nx = uy * vz - uz * vy, Ny = uz * vx - ux * vz, Nz = ux * vy - uy * vx;
  const nl = Math.sqrt(Nx * Nx + Ny * Ny + Nz * Nz);
  Nx /= nl; Ny /= nl; Nz /= nl;
  const u2 = ux * ux + uy * uy + uz * uz, v2 = vx * vx + vy * vy + vz * vz, d = ux * vx + uy * vy + uz * vz;
  const wx = Ny * uz - Nz * uy, wy = Nz * ux - Nx * uz, wz = Nx * uy - Ny * ux;
  const zx = Ny * vz - Nz * vy, zy = Nz * vx - Nx * vz, zz = Nx * vy - Ny * vx;
  // ∂g1/∂u = −([u]×Q[v]×/|N| + [N̂]×)/|u|² + 2 w uᵀ/|u|⁴ with [u]×Q[v]× = v uᵀ − (u·v) I + w zᵀ (Q = I − N̂N̂ᵀ);
  // ∂g2/∂v = (−[v]×Q[u]×/|N| + [N̂]×)/|v|² − 2 z vᵀ/|v|⁴ with [v]×Q[u]× = u vᵀ − (u·v) I + z wᵀ.
  const A11 = dGi, A22 = dGl, A12 = dA; // scratch: 9 entries each
  A11.fill(0, 0, 9); A22.fill(0, 0, 9); A12.fill(0, 0, 9);
  const su = -1 / (nl * u2), sv = -1 / (nl * v2);
  addOuter(A11, 0, su, vx, vy, vz, ux, uy, uz); addOuter(A11, 0, su, wx, wy, wz, zx, zy, zz);
  A11[0] -= su * d; A11[4] -= su * d; A11[8] -= su * d;
  addProjectedCross(A11, 0, -1 / u2, 0, 0, 0, 1, true, Nx, Ny, Nz);
  addOuter(A11, 0, 2 / (u2 * u2), wx, wy, wz, ux, uy, uz);
  addOuter(A22, 0, sv, ux, uy, uz, vx, vy, vz); addOuter(A22, 0, sv, zx, zy, zz, wx, wy, wz);
  A22[0] -= sv * d; A22[4] -= sv * d; A22[8] -= sv * d;
  addProjectedCross(A22, 0, 1 / v2, 0, 0, 0, 1, true, Nx, Ny, Nz);
  addOuter(A22, 0, -2 / (v2 * v2), zx, zy, zz, vx, vy, vz);
  addOuter(A12, 0, -1 / nl, Nx, Ny, Nz, Nx, Ny, Nz);
  for (let r = 0; r < 3; r++) {
    for (let s = 0; s < 3; s++) {
      const t = 3 * r + s;
      const h11 = stress * A11[t], h12 = stress * A12[t], h21 = h12, h22 = stress * A22[t];
      const k0 = k * g[r], k1 = k * g[3 + r], k2 = k * g[6 + r], c0 = g[s], c1 = g[3 + s], c2 = g[6 + s];
      H[(3 + r) * 9 + 3 + s] = k1 * c1 + h11; H[(3 + r) * 9 + 6 + s] = k1 * c2 + h12; H[(3 + r) * 9 + s] = k1 * c0 - (h11 + h12);
      H[(6 + r) * 9 + 3 + s] = k2 * c1 + h21; H[(6 + r) * 9 + 6 + s] = k2 * c2 + h22; H[(6 + r) * 9 + s] = k2 * c0 - (h21 + h22);
      H[r * 9 + 3 + s] = k0 * c1 - (h11 + h21); H[r * 9 + 6 + s] = k0 * c2 - (h12 + h22); H[r * 9 + s] = k0 * c0 + h11 + h12 + h21 + h22;
    }
  }
  return alpha;
}

export class HessianAssembler {
  private readonly local = new Float64Array(12);
  private readonly g = new Float64Array(12);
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
      this.secondOrder(x, nodes, 4, k, stress);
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
          this.secondOrder(x, nodes, 3, kFace, stress);
          sink.addBlock(nodes, 3, B);
        }
      }
    }
    if (to < this.elementCount) return;
    for (const p of this.pulls) sink.addNodeDiagonal(p.node, p.stiffness as number);
    for (let v = 0; v < model.nodeCount; v++) if (this.fixed[v]) sink.fixNode(v);
  }

  /** Fills this.block with k ∇φ∇φᵀ + stress·∇²φ for φ the fold angle (4 nodes) or the corner angle (3 nodes). */
  private secondOrder(x: Float64Array, nodes: Int32Array, count: number, k: number, stress: number): void {
    const loc = this.local;
    for (let t = 0; t < count; t++) for (let d = 0; d < 3; d++) loc[3 * t + d] = x[3 * nodes[t] + d];
    if (count === 4) foldAngleHessian(loc, this.g, this.block, k, stress);
    else cornerAngleHessian(loc, this.g, this.block, k, stress);
  }
}
