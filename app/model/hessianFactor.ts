// Preconditioner for the L-BFGS polish (lbfgs.ts): a Cholesky factor of H + σD, H the float64 Hessian of the model's
// energy at one iterate (hessian.ts), D the Gershgorin masses there (nodeMasses.ts). Off equilibrium H is indefinite,
// and singular along the rigid motions, so σ starts at `sigma` and grows ×10 until every pivot is positive. Nested-
// dissection order and a supernodal sparse Cholesky (sparseCholesky.ts SparseSystem); the assembly (element by
// element) and the factorisation (supernode by supernode) are resumable, so the worker runs them in frame slices,
// bit for bit the factor of one call (docs/decisions/lbfgs-polish.md, sparse-cholesky.md).
import type { OrigamiModel, Pin, SolverParams } from './types.ts';
import type { EvalState } from './forces.ts';
import { HessianAssembler } from './hessian.ts';
import { SparseSystem } from './sparseCholesky.ts';
import { gershgorinMasses } from './nodeMasses.ts';

/** σ tried first (bench/experiments/precondProbe.ts). */
export const FACTOR_SIGMA = 1e-4;
/** σ past which the factor is given up (H + σD is then mostly D: the diagonal preconditioner does as well). */
const SIGMA_MAX = 10;
/** Elements assembled between two looks at the clock. */
export const ELEMENTS_A_LOOK = 64;
/** Work (multiply-adds) charged for one element's assembly: 12 gradient pairs of a 4-node hinge, roughly. */
const ELEMENT_WORK = 2000;

export class HessianFactor {
  private readonly sys: SparseSystem;
  private readonly assembler: HessianAssembler;
  private readonly mass: Float64Array;
  private element = 0;
  private state: 'idle' | 'assembling' | 'factoring' | 'ready' | 'failed' = 'idle';
  /** The point being factored and its unwrapped fold angles (copied: the caller's may move meanwhile). */
  private readonly x: Float64Array;
  private readonly at: EvalState;
  /** σ of the factor under way (or made). */
  sigma: number;
  /** Times the factorisation started over at a larger σ since `begin`. */
  restarts = 0;

  constructor(
    private readonly model: OrigamiModel,
    private readonly params: SolverParams,
    foldFraction: number,
    private readonly pulls: readonly Pin[],
    private readonly fixed: Uint8Array,
    private readonly sigma0 = FACTOR_SIGMA,
  ) {
    if (!(sigma0 > 0)) throw new Error(`HessianFactor: sigma must be > 0, got ${String(sigma0)}`);
    this.sys = new SparseSystem(model);
    this.assembler = new HessianAssembler(model, params, foldFraction, pulls, fixed);
    this.mass = new Float64Array(model.nodeCount);
    this.x = new Float64Array(3 * model.nodeCount);
    this.at = { creaseAngle: new Float64Array(model.creaseCount) };
    this.sigma = sigma0;
  }

  /** Stored entries of the factor. */
  get size(): number {
    return this.sys.size;
  }
  /** Slices of the factorisation (its supernodes): `advance` factors at least one a call. */
  get slices(): number {
    return this.sys.chol.superCount;
  }
  get ready(): boolean {
    return this.state === 'ready';
  }
  /** No σ up to SIGMA_MAX gave a positive definite matrix. */
  get failed(): boolean {
    return this.state === 'failed';
  }
  get pending(): boolean {
    return this.state === 'assembling' || this.state === 'factoring';
  }

  /** Starts a factor at x (copied): `advance` assembles H there, then factors H + σD from σ = sigma. */
  begin(x: Float64Array, state: EvalState): void {
    this.x.set(x);
    this.at.creaseAngle.set(state.creaseAngle);
    this.sys.clear();
    this.element = 0;
    this.sigma = this.sigma0;
    this.restarts = 0;
    this.state = 'assembling';
  }

  /** L ← H + σD (fixed nodes keep their identity rows), from the first supernode. */
  private load(): void {
    const sys = this.sys;
    sys.load();
    for (let v = 0; v < this.model.nodeCount; v++) {
      if (this.fixed[v]) continue;
      const add = this.sigma * this.mass[v];
      for (let d = 0; d < 3; d++) sys.addDiagonal(v, d, add);
    }
    sys.chol.begin();
    this.state = 'factoring';
  }

  /**
   * Assembles elements, then factors supernodes, until `budgetMs` is spent or `work` multiply-adds are done (counted, not
   * timed: a work budget slices the same way on any machine); at least one slice a call, so every call makes
   * progress; a bad pivot starts over at 10σ. Returns whether the factorisation is over (ready or failed).
   */
  advance(budgetMs = Infinity, work = Infinity): boolean {
    const t0 = performance.now();
    let done = 0;
    if (this.state === 'assembling') {
      const count = this.assembler.elementCount;
      do {
        const to = Math.min(count, this.element + ELEMENTS_A_LOOK);
        this.assembler.assembleRange(this.x, this.at, this.sys, this.element, to);
        done += (to - this.element) * ELEMENT_WORK;
        this.element = to;
      } while (this.element < count && performance.now() - t0 < budgetMs && done < work);
      if (this.element < count) return false;
      gershgorinMasses(this.model, this.params, this.x, this.pulls, this.mass);
      this.load();
      done += this.size;
      if (performance.now() - t0 >= budgetMs || done >= work) return false;
    }
    if (this.state !== 'factoring') return true;
    const chol = this.sys.chol;
    do {
      const w = chol.factorNext();
      if (w >= 0) done += w;
      else if (this.sigma * 10 > SIGMA_MAX) {
        this.state = 'failed';
        return true;
      } else {
        this.sigma *= 10;
        this.restarts++;
        this.load();
      }
    } while (!chol.done && performance.now() - t0 < budgetMs && done < work);
    if (chol.done) this.state = 'ready';
    return this.state === 'ready';
  }

  /** z ← (H + σD)⁻¹ r, in the model's node order (z may alias r). Allocates nothing. */
  solve(r: Float64Array, z: Float64Array): void {
    if (this.state !== 'ready') throw new Error(`HessianFactor.solve: the factor is ${this.state}, not ready`);
    this.sys.solveFactored(r, z);
  }

  /** Work of one L-BFGS iteration with this factor, in `advance`'s units: the solve's two sweeps and an evaluation. */
  get iterationWork(): number {
    return 2 * this.size + ELEMENT_WORK * this.assembler.elementCount / 12;
  }

  /** The factor's stored values (tests compare a sliced factorisation with one in one call). */
  get values(): Float64Array {
    return this.sys.chol.values;
  }
}
