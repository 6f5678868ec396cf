// Static solve by L-BFGS (Nocedal & Wright, Numerical Optimization, 2nd ed., Alg. 7.4 and 7.5) in float64 on the
// model's total energy (forces.ts `evaluate`, plus pulls as springs; pinned nodes fixed), preconditioned by the
// Gershgorin masses (nodeMasses.ts): the initial inverse Hessian is γ·M⁻¹, with γ = sᵀy / yᵀM⁻¹y of the newest
// pair. The line search is backtracking Armijo from the unit step, first shortened so that no node moves more
// than `maxMove`: a descent from the current state that takes no long jump stays on the branch it started on.
// Incremental: `iterate` runs a bounded slice (iterations or ms), so a worker can run it between frames. With
// `preconditioner: 'hessian'` the initial inverse Hessian is instead a Cholesky factor of H + σD at the start
// (hessianFactor.ts, γ = 1), made in slices by `factorSlice` and optionally refreshed every `refreshEvery` iterations.
// Contact and plasticity are not in this energy: the settle solver keeps FIRE for those (settleSolver.ts).
import type { OrigamiModel, Pin, SolverParams } from './types.ts';
import { createEvalState, evaluate, type EvalState } from './forces.ts';
import { gershgorinMasses } from './nodeMasses.ts';
import { residual } from './metrics.ts';
import { HessianFactor } from './hessianFactor.ts';

export interface LbfgsOptions {
  /** Correction pairs kept (default LBFGS_MEMORY). */
  memory?: number;
  /** Relative residual (metrics.ts `residual`) to stop at (default 1e-9, as solveStatic). */
  tol?: number;
  /** Start, xyz per node, internal frame (default: the rest positions). */
  initial?: Float64Array;
  /** Unwrapped fold angles that go with `initial` (default: unwrapped from the rest angles). */
  initialAngles?: Float64Array;
  pins?: readonly Pin[];
  /** Largest node move per iteration, internal units (default: the mean bar length, as solveStatic's maxStep). */
  maxMove?: number;
  /**
   * Initial inverse Hessian: 'gershgorin' (default: γ·M⁻¹) or 'hessian' (a Cholesky factor of H + σD at the start,
   * hessianFactor.ts; the first `iterate` finishes it unless `factorSlice` did). The Gershgorin diagonal stays in use
   * while a factor is made, and where none can be (σ past its bound).
   */
  preconditioner?: 'gershgorin' | 'hessian';
  /** σ to try first for the Hessian factor (default hessianFactor.ts FACTOR_SIGMA). */
  sigma?: number;
  /** With 'hessian': a new factor at the current iterate every this many iterations (default 0: never). */
  refreshEvery?: number;
}

/** Where a solve stands after a slice. */
export interface LbfgsProgress {
  /** Iterations (accepted steps) since construction. */
  iterations: number;
  /** Energy and gradient evaluations since construction. */
  evaluations: number;
  /** Relative residual at the current iterate (force norm over the start's force scale; exact when converged). */
  residual: number;
  energy: number;
  converged: boolean;
  /** No step lowered the energy, even along the preconditioned gradient: a round-off floor above `tol`. */
  stalled: boolean;
  /** Hessian factors completed (preconditioner 'hessian'; 0 otherwise). */
  factorizations: number;
}

/** Armijo's sufficient-decrease constant (Nocedal & Wright's 1e-4). */
const ARMIJO = 1e-4;
/** Halvings before a direction is given up (2⁻³⁰ of the first step: far below any useful move). */
const MAX_HALVINGS = 30;
/** Default correction pairs: 8 took no more iterations than 12 or 20 to 1e-4 on the box pleat (lbfgsProbe.ts). */
export const LBFGS_MEMORY = 8;

/** What L-BFGS minimises: energy and forces (−∇E) at a point; side state of the last point kept by `commit`. */
export interface LbfgsObjective {
  evaluate(x: Float64Array, force: Float64Array): number;
  /** The point of the last `evaluate` was accepted (e.g. keep its unwrapped fold angles). */
  commit(): void;
}

export interface LbfgsCoreOptions {
  memory?: number;
  /** Largest move per iteration of any 3-vector (node) of x. */
  maxMove: number;
  /** Convergence test on the accepted point's force norm (may refine it; returns whether converged). */
  converged: (forceNorm: number) => boolean;
}

/**
 * The L-BFGS iteration on any objective over xyz triples, with H₀ = γ·diag(`invDiag`). Scratch is allocated once:
 * a step allocates nothing.
 */
export class Lbfgs {
  readonly x: Float64Array;
  /** −∇E at x. */
  readonly force: Float64Array;
  private readonly trial: Float64Array;
  private readonly trialForce: Float64Array;
  private readonly dir: Float64Array;
  private readonly alpha: Float64Array;
  private readonly s: Float64Array[];
  private readonly y: Float64Array[];
  private readonly rho: Float64Array;
  private readonly memory: number;
  private readonly maxMove: number;
  private count = 0;
  private newest = -1;
  private gamma = 1;
  private pre: ((r: Float64Array, z: Float64Array) => void) | null = null;
  private preOut: Float64Array | null = null;
  energy: number;
  forceNorm: number;
  iterations = 0;
  evaluations = 0;
  converged = false;
  stalled = false;

  constructor(
    private readonly objective: LbfgsObjective,
    x0: Float64Array,
    private readonly invDiag: Float64Array,
    private readonly opts: LbfgsCoreOptions,
  ) {
    const ndof = x0.length;
    this.memory = opts.memory ?? LBFGS_MEMORY;
    this.maxMove = opts.maxMove;
    if (!(Number.isInteger(this.memory) && this.memory >= 1)) throw new Error(`Lbfgs: memory must be an integer ≥ 1, got ${String(opts.memory)}`);
    if (!(this.maxMove > 0)) throw new Error(`Lbfgs: maxMove must be > 0, got ${String(opts.maxMove)}`);
    if (ndof % 3 !== 0 || invDiag.length !== ndof) throw new Error(`Lbfgs: x has ${ndof} values and invDiag ${invDiag.length}: both must be the same multiple of 3`);
    this.x = Float64Array.from(x0);
    this.force = new Float64Array(ndof);
    this.trial = new Float64Array(ndof);
    this.trialForce = new Float64Array(ndof);
    this.dir = new Float64Array(ndof);
    this.alpha = new Float64Array(this.memory);
    this.rho = new Float64Array(this.memory);
    this.s = Array.from({ length: this.memory }, () => new Float64Array(ndof));
    this.y = Array.from({ length: this.memory }, () => new Float64Array(ndof));
    this.energy = objective.evaluate(this.x, this.force);
    objective.commit();
    this.evaluations = 1;
    this.forceNorm = Math.sqrt(dot(this.force, this.force));
    this.converged = opts.converged(this.forceNorm);
  }

  get done(): boolean {
    return this.converged || this.stalled;
  }

  /**
   * H₀ as an operator z = H₀r (a Hessian factor's solve, used unscaled: γ = 1), or null: γ·diag(invDiag) again. The
   * curvature pairs are kept: they hold whatever H₀ is.
   */
  setPreconditioner(apply: ((r: Float64Array, z: Float64Array) => void) | null): void {
    this.pre = apply;
    if (apply && !this.preOut) this.preOut = new Float64Array(this.x.length);
  }

  /** One iteration: direction, capped Armijo search, pair update, convergence test. */
  step(): void {
    if (this.done) return;
    const x = this.x, g = this.force, d = this.dir; // g holds −∇E
    this.direction();
    let slope = dot(g, d); // −∇E·d: > 0 for descent
    if (!(slope > 0)) {
      // Not a descent direction (round-off in the pairs): forget them, take the preconditioned gradient.
      this.forget();
      this.direction();
      slope = dot(g, d);
      if (!(slope > 0)) { this.stalled = true; return; }
    }
    let big = 0;
    for (let o = 0; o < d.length; o += 3) big = Math.max(big, d[o] * d[o] + d[o + 1] * d[o + 1] + d[o + 2] * d[o + 2]);
    big = Math.sqrt(big);
    let t = big > this.maxMove ? this.maxMove / big : 1;
    const trial = this.trial;
    for (let half = 0; half < MAX_HALVINGS; half++, t *= 0.5) {
      for (let i = 0; i < x.length; i++) trial[i] = x[i] + t * d[i];
      const e = this.objective.evaluate(trial, this.trialForce);
      this.evaluations++;
      // Armijo, with solveStatic's round-off allowance: near the minimum E changes by less than its own rounding.
      if (e <= this.energy - ARMIJO * t * slope || (t === 1 && e - this.energy <= 1e-14 * Math.abs(this.energy))) {
        this.accept(t, e);
        this.iterations++;
        this.forceNorm = Math.sqrt(dot(g, g));
        this.converged = this.opts.converged(this.forceNorm);
        return;
      }
    }
    // No decrease: the pairs misled (start the memory over), or, along the plain preconditioned gradient, a floor.
    if (this.count === 0) this.stalled = true;
    else this.forget();
  }

  private forget(): void {
    this.count = 0; this.newest = -1; this.gamma = 1;
  }

  /** Takes the trial point (step t along dir, energy e, forces in trialForce) and stores the pair s, y. */
  private accept(t: number, e: number): void {
    const slot = (this.newest + 1) % this.memory;
    const s = this.s[slot], y = this.y[slot], d = this.dir, g = this.force, tf = this.trialForce, w = this.invDiag;
    let sy = 0, yy = 0, ss = 0, yhy = 0;
    for (let i = 0; i < s.length; i++) {
      s[i] = t * d[i];
      y[i] = g[i] - tf[i]; // ∇E_new − ∇E_old
      sy += s[i] * y[i]; yy += y[i] * y[i]; ss += s[i] * s[i]; yhy += y[i] * y[i] * w[i];
    }
    this.x.set(this.trial);
    this.objective.commit();
    g.set(tf);
    this.energy = e;
    // Keep the pair only where the curvature along s is clearly positive (else the update is not positive definite).
    if (sy > 1e-10 * Math.sqrt(ss * yy) && yhy > 0) {
      this.newest = slot;
      this.count = Math.min(this.count + 1, this.memory);
      this.rho[slot] = 1 / sy;
      this.gamma = sy / yhy;
    }
  }

  /**
   * dir ← H·force = −H∇E by the two-loop recursion, H₀ = γ·diag(invDiag). Each pass over the vectors fuses one
   * pair's update with the next pair's dot product: half the memory traffic of the textbook loops.
   */
  private direction(): void {
    if (this.pre) {
      this.directionWith(this.pre, this.preOut as Float64Array);
      return;
    }
    const q = this.dir, m = this.memory, a = this.alpha, rho = this.rho, n = q.length, count = this.count;
    const w = this.invDiag, gamma = this.gamma;
    q.set(this.force);
    if (count === 0) {
      for (let i = 0; i < n; i++) q[i] *= gamma * w[i];
      return;
    }
    // First loop, newest to oldest: a_j = ρ_j s_jᵀq, q −= a_j y_j.
    let j = this.newest;
    let aj = rho[j] * dot(this.s[j], q);
    for (let k = 0; k < count; k++) {
      a[j] = aj;
      const y = this.y[j];
      const next = (j - 1 + m) % m;
      if (k + 1 < count) {
        const sn = this.s[next];
        let d = 0;
        for (let i = 0; i < n; i++) { q[i] -= aj * y[i]; d += sn[i] * q[i]; }
        aj = rho[next] * d;
      } else {
        // Last pair: the update, the scaling by H₀ and the second loop's first dot product in one pass.
        const first = (this.newest - count + 1 + m) % m, y0 = this.y[first];
        let d = 0;
        for (let i = 0; i < n; i++) { q[i] = (q[i] - aj * y[i]) * gamma * w[i]; d += y0[i] * q[i]; }
        aj = d;
      }
      j = next;
    }
    // Second loop, oldest to newest: b = ρ_j y_jᵀq, q += (a_j − b) s_j.
    j = (this.newest - count + 1 + m) % m;
    let yq = aj;
    for (let k = 0; k < count; k++) {
      const c = a[j] - rho[j] * yq, s = this.s[j];
      const next = (j + 1) % m;
      if (k + 1 < count) {
        const yn = this.y[next];
        let d = 0;
        for (let i = 0; i < n; i++) { q[i] += c * s[i]; d += yn[i] * q[i]; }
        yq = d;
      } else {
        for (let i = 0; i < n; i++) q[i] += c * s[i];
      }
      j = next;
    }
  }

  /** The two-loop recursion with H₀ an operator (textbook loops: the solve dominates the cost). */
  private directionWith(pre: (r: Float64Array, z: Float64Array) => void, z: Float64Array): void {
    const q = this.dir, m = this.memory, a = this.alpha, rho = this.rho, count = this.count;
    q.set(this.force);
    let j = this.newest;
    for (let k = 0; k < count; k++, j = (j - 1 + m) % m) {
      a[j] = rho[j] * dot(this.s[j], q);
      axpy(-a[j], this.y[j], q);
    }
    pre(q, z);
    q.set(z);
    j = (this.newest - count + 1 + m) % m;
    for (let k = 0; k < count; k++, j = (j + 1) % m) axpy(a[j] - rho[j] * dot(this.y[j], q), this.s[j], q);
  }
}

/** L-BFGS on a model's total energy (header comment). */
export class LbfgsSolver {
  private readonly core: Lbfgs;
  private readonly state: EvalState;
  private readonly trialState: EvalState;
  private readonly fixed: Uint8Array;
  private readonly pulls: Pin[] = [];
  private readonly pins: readonly Pin[];
  private readonly ff: number;
  private readonly tol: number;
  private scale = 1;
  private rel = Infinity;
  /** The start (the convergence test runs once before the core exists). */
  private readonly start: Float64Array;
  private factor: HessianFactor | null = null;
  private factorPending = false;
  private factorAt = 0;
  private readonly refreshEvery: number;
  private readonly sigma: number | undefined;
  private readonly solveFactor = (r: Float64Array, z: Float64Array) => (this.factor as HessianFactor).solve(r, z);
  /** Hessian factors completed. */
  factorizations = 0;
  /** ms spent assembling and factoring Hessians. */
  factorMs = 0;
  /** ms of one energy-and-force evaluation, timed at the start. */
  readonly msPerEvaluation: number;
  /** Smoothed ms per iteration (at first one evaluation's): a worker gives a factor slice a frame's iterations' time. */
  msPerIteration: number;

  constructor(
    private readonly model: OrigamiModel,
    private readonly params: SolverParams,
    foldPercent: number,
    opts: LbfgsOptions = {},
  ) {
    const n = model.nodeCount, ndof = 3 * n;
    this.tol = opts.tol ?? 1e-9;
    if (!(this.tol > 0)) throw new Error(`LbfgsSolver: tol must be > 0, got ${String(opts.tol)}`);
    if (opts.initial && opts.initial.length !== ndof) throw new Error(`LbfgsSolver: initial has ${opts.initial.length} values, the model needs ${ndof}`);
    this.ff = foldPercent / 100;
    let meanBar = 0;
    for (let b = 0; b < model.beamCount; b++) meanBar += model.beamRestLength[b] / model.beamCount;

    const x = Float64Array.from(opts.initial ?? model.restPositions);
    this.start = x;
    this.fixed = new Uint8Array(n);
    this.pins = opts.pins ?? [];
    for (const p of this.pins) {
      if (!(Number.isInteger(p.node) && p.node >= 0 && p.node < n)) throw new Error(`LbfgsSolver: pin node ${p.node} is not a node of this model (0…${n - 1})`);
      if (Number.isFinite(p.stiffness ?? Infinity)) { this.pulls.push(p); continue; }
      this.fixed[p.node] = 1;
      const o = 3 * p.node;
      x[o] = p.x; x[o + 1] = p.y; x[o + 2] = p.z;
    }
    this.state = createEvalState(model);
    this.trialState = createEvalState(model);
    if (opts.initialAngles) this.state.creaseAngle.set(opts.initialAngles);
    else evaluate(model, params, this.ff, x, null, this.state);
    this.trialState.creaseAngle.set(this.state.creaseAngle);

    const mass = gershgorinMasses(model, params, x, this.pulls);
    const invMass = new Float64Array(ndof);
    for (let v = 0; v < n; v++) {
      const w = this.fixed[v] ? 0 : 1 / mass[v];
      invMass[3 * v] = invMass[3 * v + 1] = invMass[3 * v + 2] = w;
    }
    const first = residual(model, params, this.ff, x, { state: this.state, pins: this.pins });
    this.scale = first.scale > 0 ? first.scale : 1;
    const objective: LbfgsObjective = {
      evaluate: (p, out) => {
        this.trialState.creaseAngle.set(this.state.creaseAngle); // unwrap every trial against the accepted angles
        return this.total(p, this.trialState, out);
      },
      commit: () => this.state.creaseAngle.set(this.trialState.creaseAngle),
    };
    const t0 = performance.now();
    this.core = new Lbfgs(objective, x, invMass, {
      memory: opts.memory,
      maxMove: opts.maxMove ?? meanBar,
      converged: (norm) => this.test(norm),
    });
    this.msPerEvaluation = performance.now() - t0; // one evaluation (and, converged at once, one residual)
    this.msPerIteration = this.msPerEvaluation;
    const pre = opts.preconditioner ?? 'gershgorin';
    if (pre !== 'gershgorin' && pre !== 'hessian') throw new Error(`LbfgsSolver: preconditioner must be 'gershgorin' or 'hessian', got "${String(pre)}"`);
    this.refreshEvery = opts.refreshEvery ?? 0;
    if (!(this.refreshEvery >= 0)) throw new Error(`LbfgsSolver: refreshEvery must be ≥ 0, got ${String(opts.refreshEvery)}`);
    this.sigma = opts.sigma;
    if (pre === 'hessian' && !this.core.done) this.beginFactor();
  }

  /** A Hessian factor is being made (`factorSlice` or the next `iterate` goes on with it). */
  get factoring(): boolean {
    return this.factorPending;
  }

  /**
   * Starts a Hessian factor at the current iterate, assembled and factored in `factorSlice` calls (or by the next
   * `iterate`). The Gershgorin diagonal is H₀ until it is done.
   */
  beginFactor(): void {
    const t0 = performance.now();
    this.factor ??= new HessianFactor(this.model, this.params, this.ff, this.pulls, this.fixed, this.sigma);
    this.core.setPreconditioner(null);
    this.factor.begin(this.core.x, this.state);
    this.factorPending = true;
    this.factorMs += performance.now() - t0;
  }

  /**
   * Goes on with a pending factor for about `budgetMs`, or `work` (hessianFactor.ts units; at least one slice);
   * returns whether none is pending now.
   */
  factorSlice(budgetMs = Infinity, work = Infinity): boolean {
    const f = this.factor;
    if (!f || !this.factorPending) return true;
    const t0 = performance.now();
    const over = f.advance(budgetMs, work);
    this.factorMs += performance.now() - t0;
    if (!over) return false;
    this.factorPending = false;
    this.factorAt = this.core.iterations;
    if (f.ready) {
      this.factorizations++;
      this.core.setPreconditioner(this.solveFactor);
    }
    return true;
  }

  /** σ of the last factor made (NaN: none). */
  get factorSigma(): number {
    return this.factor?.ready ? this.factor.sigma : NaN;
  }

  /** Work of one iteration with the Hessian factor, in factor-work units (0: no factor). */
  get iterationWork(): number {
    return this.factor?.iterationWork ?? 0;
  }

  /** Entries stored in the Hessian factor (0: none). */
  get factorSize(): number {
    return this.factor?.size ?? 0;
  }

  get positions(): Float64Array {
    return this.core.x;
  }

  /** Unwrapped fold angle per crease at the current iterate. */
  get creaseAngles(): Float64Array {
    return this.state.creaseAngle;
  }

  /** Forces (−∇E, pulls included, fixed nodes 0) at the current iterate. */
  get forces(): Float64Array {
    return this.core.force;
  }

  get progress(): LbfgsProgress {
    const c = this.core;
    return { iterations: c.iterations, evaluations: c.evaluations, residual: this.rel, energy: c.energy, converged: c.converged, stalled: c.stalled, factorizations: this.factorizations };
  }

  get done(): boolean {
    return this.core.done;
  }

  /**
   * Runs until converged, stalled, `iterations` more steps, or `budgetMs` of wall time (checked after each step, so a
   * slice overruns by at most one step). A Hessian factor due or pending is made first, for at most `factorBudgetMs`
   * of this call or `factorWork` (at least one slice; default: to the end), the call returning when that runs out.
   * Returns where it stands.
   */
  iterate(limit: { iterations?: number; budgetMs?: number; factorBudgetMs?: number; factorWork?: number } = {}): LbfgsProgress {
    const maxIt = limit.iterations ?? Infinity, budget = limit.budgetMs ?? Infinity, factorBudget = limit.factorBudgetMs ?? Infinity;
    if (!(maxIt >= 0) || !(budget >= 0) || !(factorBudget >= 0)) throw new Error(`LbfgsSolver.iterate: iterations, budgetMs and factorBudgetMs must be ≥ 0, got ${String(limit.iterations)}, ${String(limit.budgetMs)} and ${String(limit.factorBudgetMs)}`);
    const t0 = performance.now(), f0 = this.factorMs;
    let stepMs = 0, steps = 0;
    for (let k = 0; k < maxIt && !this.core.done; k++) {
      if (this.refreshEvery > 0 && this.factor?.ready && !this.factorPending && this.core.iterations - this.factorAt >= this.refreshEvery) this.beginFactor();
      if (this.factorPending) {
        const left = Math.min(budget - (performance.now() - t0), factorBudget - (this.factorMs - f0));
        if (!this.factorSlice(left, limit.factorWork ?? Infinity)) break;
      }
      const s0 = performance.now();
      this.core.step();
      const now = performance.now();
      stepMs += now - s0; steps++;
      if (now - t0 >= budget) break;
    }
    if (steps > 0) this.msPerIteration = 0.5 * (this.msPerIteration + stepMs / steps);
    return this.progress;
  }

  /** Relative residual against the start's force scale; under tol, confirmed by metrics.ts (its scale follows x). */
  private test(norm: number): boolean {
    this.rel = norm / this.scale;
    if (this.rel > this.tol) return false;
    const r = residual(this.model, this.params, this.ff, this.core ? this.core.x : this.start, { state: this.state, pins: this.pins });
    if (r.scale > 0) this.scale = r.scale;
    this.rel = r.relative;
    return this.rel <= this.tol;
  }

  /** Energy with the pulls; forces (−∇E, fixed nodes zeroed) into `out`. */
  private total(pos: Float64Array, st: EvalState, out: Float64Array): number {
    let e = evaluate(this.model, this.params, this.ff, pos, out, st);
    for (const p of this.pulls) {
      const k = p.stiffness as number, o = 3 * p.node;
      const ux = p.x - pos[o], uy = p.y - pos[o + 1], uz = p.z - pos[o + 2];
      e += 0.5 * k * (ux * ux + uy * uy + uz * uz);
      out[o] += k * ux; out[o + 1] += k * uy; out[o + 2] += k * uz;
    }
    const fixed = this.fixed;
    for (let v = 0; v < fixed.length; v++) if (fixed[v]) out[3 * v] = out[3 * v + 1] = out[3 * v + 2] = 0;
    return e;
  }
}

function dot(a: Float64Array, b: Float64Array): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += a[i] * b[i];
  return s;
}

/** y += c·x. */
function axpy(c: number, x: Float64Array, y: Float64Array): void {
  for (let i = 0; i < y.length; i++) y[i] += c * x[i];
}
