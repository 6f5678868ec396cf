// The settle method on the CPU (settlePolicy.ts): the paper's explicit CpuSolver while the fold percent or the
// pins move, FireSolver once they have been still for the policy's quiet frames (one step() call is one frame: the
// app's frame loop and the worker's chunks both call it once a frame period). Both solvers get every setting; the
// hand-over copies positions, unwrapped crease angles and plastic rest angles θ_p into the other one, velocity zero.
// In the polish no node moves more than SETTLE_MOVE_CAP of the sheet diagonal a frame (no visible snap). With
// `finish`, from FINISH_MIN_NODES nodes: L-BFGS (lbfgs.ts) replaces FIRE, run in slices of a frame's steps (one
// iteration per step asked), the shown state chasing its iterate under the move cap, and FIRE takes over its
// result (docs/decisions/lbfgs-polish.md), its H₀ a Cholesky factor of the Hessian made in frame slices and
// refreshed every LBFGS_REFRESH_EVERY iterations (hessianFactor.ts); or, with finishMethod 'newton', a Newton solve from FIRE's state once
// FIRE's residual is low, if it stays on FIRE's branch, reached over as many frames as the move cap asks
// (docs/decisions/settle-policy.md). Both leave contact and plasticity to FIRE (not in their energy). With `finish`
// below FINISH_MIN_NODES: SMALL_QUIET_FRAMES, no ramp-in, the cap matched to the animation, the Newton finish.
import type { OrigamiModel, Pin, Solver, SolverParams } from './types.ts';
import type { ContactOptions, ContactStats } from './contact.ts';
import type { PlasticityOptions } from './plasticity.ts';
import { CpuSolver } from './cpuSolver.ts';
import { FireSolver } from './fireSolver.ts';
import { samePins } from './samePins.ts';
import { RAMP_IN_DOUBLINGS, SETTLE_MOVE_CAP, SettlePolicy, type SettleMethod } from './settlePolicy.ts';
import { maxNodeMove, sheetDiagonal } from './metrics.ts';
import { solveStatic } from './staticSolver.ts';
import { LbfgsSolver } from './lbfgs.ts';

export interface SettleOptions {
  quietFrames?: number;
  /** Polish frames ramped in (settlePolicy.ts RAMP_IN_DOUBLINGS; 0: none). */
  rampDoublings?: number;
  /** Largest node move per polish frame over the sheet diagonal (Infinity: none). */
  moveCap?: number;
  /** Newton finish after FIRE (the worker's settle solver; it blocks the thread for its solve). */
  finish?: boolean;
  /** The finish only from this many nodes (default FINISH_MIN_NODES). */
  finishMinNodes?: number;
  /** 'lbfgs' (default): L-BFGS in frame slices instead of FIRE; 'newton': FIRE, then one blocking Newton solve. */
  finishMethod?: 'lbfgs' | 'newton';
  /** The L-BFGS polish's relative residual to hand over to FIRE at (default LBFGS_SETTLE_TOL). */
  lbfgsTol?: number;
  /**
   * The L-BFGS polish's initial inverse Hessian: 'hessian' (default: a Cholesky factor of H + σD, made in frame
   * slices, refreshed every LBFGS_REFRESH_EVERY iterations) or 'gershgorin' (the diagonal alone, as before).
   */
  lbfgsPreconditioner?: 'hessian' | 'gershgorin';
  /** With `finish`, below finishMinNodes: the small-model rule (SMALL_QUIET_FRAMES, no ramp-in, matched cap, Newton finish). Default true. */
  small?: boolean;
}

/**
 * The settle's L-BFGS stops at this relative residual and hands over to FIRE, which reaches the rest rule in a few
 * steps from there (box pleat: error 1e-5 of the diagonal from the Newton reference at ~3e-7, lbfgsProbe.ts).
 */
export const LBFGS_SETTLE_TOL = 1e-7;
/** An L-BFGS polish that has not converged after this many iterations hands over to FIRE where it is. */
export const LBFGS_SETTLE_MAX_ITERATIONS = 30_000;
/**
 * The polish's Hessian factor is made anew every this many iterations: the hand-over Hessian alone leaves 1,634
 * iterations on the box pleat; refreshed every 20 / 50 / 100 it takes 162 / 244 / 312 at 9 / 5 / 4 factors, about
 * the same CPU (bench/experiments/precondProbe.ts, docs/decisions/lbfgs-polish.md).
 */
export const LBFGS_REFRESH_EVERY = 50;

/** What the last L-BFGS polish did (for tests and the bench). */
export interface LbfgsReport {
  converged: boolean;
  iterations: number;
  evaluations: number;
  residual: number;
  /** Largest node move from the hand-over state over the sheet diagonal. */
  move: number;
  /** Worker ms spent in L-BFGS iterations and its Hessian factors. */
  ms: number;
  /** Hessian factors made (0 with the Gershgorin preconditioner). */
  factorizations: number;
  /** Of `ms`, the ms spent assembling and factoring Hessians. */
  factorMs: number;
}

/**
 * From this many nodes the worker's polish is L-BFGS (or, with finishMethod 'newton', FIRE and one Newton solve);
 * below it the small-pattern rule (SMALL_QUIET_FRAMES; docs/decisions/settle-policy.md §Small patterns).
 */
export const FINISH_MIN_NODES = 1000;

/**
 * The worker's settle below FINISH_MIN_NODES (docs/decisions/settle-policy.md §Small patterns): the polish after this
 * many still frames, with no ramp-in, its cap raised to the last explicit frame's move when that was faster (the
 * polish never outruns the animation just shown), and the Newton finish from FINISH_RESIDUAL (cheap at this size).
 */
export const SMALL_QUIET_FRAMES = 3;

/** FIRE's relative residual (metrics.ts `residual`) below which the Newton finish is tried. */
export const FINISH_RESIDUAL = 1e-4;
/**
 * The branch check: a finish that moves a node more than this fraction of the diagonal from FIRE's state is refused
 * (another equilibrium: a flap flipped moves by a flap's size; on the same branch the moves measured from a residual
 * of 1e-4 are ≤ 6.7e-2, bench/experiments/settleFinishProbe.ts).
 */
export const FINISH_MAX_MOVE = 0.1;

/**
 * Why a float64 finish from a relaxed state may not be shown ('' when it may): it must be finite, stay on the branch
 * (no node moved more than FINISH_MAX_MOVE of the diagonal), not raise the energy and lower the residual. The rule of
 * both finishes: this settle's Newton finish and the GPU settle's (staticFinish.ts).
 */
export function finishRefusal(x: Float64Array, move: number, energyBefore: number, energyAfter: number, residualBefore: number, residualAfter: number): string {
  if (!x.every(Number.isFinite)) return 'not finite';
  if (!(move <= FINISH_MAX_MOVE)) return `moved ${move.toExponential(2)} of the diagonal (another branch)`;
  if (!(energyAfter <= energyBefore)) return 'energy rose';
  if (!(residualAfter < residualBefore)) return 'residual did not fall';
  return '';
}
/** From this many nodes the finish's linear solve is CG (Newton–Krylov), below it sparse Cholesky. */
export const FINISH_CG_NODES = 4000;

/** What the last Newton finish did (for tests and the bench). */
export interface FinishReport {
  accepted: boolean;
  /** Largest node move from FIRE's state over the sheet diagonal. */
  move: number;
  energyBefore: number;
  energyAfter: number;
  residual: number;
  iterations: number;
  ms: number;
}

export class SettleSolver implements Solver {
  /** Made afresh at each load: the small-model rule has its own quiet frames and ramp-in. */
  policy: SettlePolicy;
  private readonly quietFrames: number | undefined;
  private readonly rampDoublings: number;
  private readonly smallRule: boolean;
  /** The loaded model is under the small-model rule. */
  private small = false;
  /** This polish's move cap over the diagonal (moveCap, or the last explicit frame's move if larger: small rule). */
  private polishCap = 0;
  private lastExplicitMove = 0;
  readonly explicit = new CpuSolver();
  readonly fire = new FireSolver();
  private pins: Pin[] = [];
  private fold = 0;
  private diag = 1;
  private model: OrigamiModel | null = null;
  private readonly moveCap: number;
  private readonly finish: boolean;
  private readonly finishMinNodes: number;
  private readonly finishMethod: 'lbfgs' | 'newton';
  private readonly lbfgsTol: number;
  private readonly lbfgsPreconditioner: 'hessian' | 'gershgorin';
  /** The L-BFGS polish under way (null: none); the shown state chases its iterate. */
  private lbfgs: LbfgsSolver | null = null;
  private lbfgsFrom: Float64Array = new Float64Array(0);
  private lbfgsMs = 0;
  /** The last L-BFGS polish (null before one). */
  lastLbfgs: LbfgsReport | null = null;
  private plastic = false;
  private contactOn = false;
  /** The finish is tried once per polish: set at the switch to it, cleared when tried. */
  private finishPending = false;
  private forceScale = NaN;
  /** The last finish (null before one). */
  lastFinish: FinishReport | null = null;
  /** Worker ms the last step() spent in the finish (the worker's chunk sizer leaves it out). */
  finishMs = 0;
  /** An accepted finish is reached over `blendFrames` frames: FIRE's state → the Newton result, straight. */
  private blendFrom: Float64Array = new Float64Array(0);
  private blendTo: Float64Array = new Float64Array(0);
  private blendAngles: Float64Array = new Float64Array(0);
  private blendX = new Float64Array(0);
  private blendFrames = 0;
  private x0 = new Float64Array(0);
  private blendAt = 0;

  constructor(quietFrames?: number | SettleOptions, options: SettleOptions = {}) {
    const o = typeof quietFrames === 'object' ? quietFrames : { ...options, quietFrames };
    this.quietFrames = o.quietFrames;
    this.rampDoublings = o.rampDoublings ?? RAMP_IN_DOUBLINGS;
    this.policy = new SettlePolicy(this.quietFrames, this.rampDoublings);
    this.smallRule = o.small ?? true;
    this.moveCap = o.moveCap ?? SETTLE_MOVE_CAP;
    this.finish = o.finish ?? false;
    this.finishMinNodes = o.finishMinNodes ?? FINISH_MIN_NODES;
    this.finishMethod = o.finishMethod ?? 'lbfgs';
    this.lbfgsTol = o.lbfgsTol ?? LBFGS_SETTLE_TOL;
    this.lbfgsPreconditioner = o.lbfgsPreconditioner ?? 'hessian';
    if (this.lbfgsPreconditioner !== 'hessian' && this.lbfgsPreconditioner !== 'gershgorin') throw new Error(`SettleSolver: lbfgsPreconditioner must be 'hessian' or 'gershgorin', got "${String(o.lbfgsPreconditioner)}"`);
    if (!(this.lbfgsTol > 0)) throw new Error(`SettleSolver: lbfgsTol must be > 0, got ${String(o.lbfgsTol)}`);
    if (this.finishMethod !== 'lbfgs' && this.finishMethod !== 'newton') throw new Error(`SettleSolver: finishMethod must be 'lbfgs' or 'newton', got "${String(o.finishMethod)}"`);
    if (!(this.moveCap > 0)) throw new Error(`SettleSolver: moveCap must be > 0, got ${String(this.moveCap)}`);
  }

  get method(): SettleMethod {
    return this.policy.method;
  }
  private get active(): CpuSolver | FireSolver {
    return this.policy.method === 'polish' ? this.fire : this.explicit;
  }
  get positions(): Float64Array {
    return this.active.positions;
  }
  get velocities(): Float64Array {
    return this.active.velocities;
  }
  get forces(): Float64Array {
    return this.active.forces;
  }
  get steps(): number {
    return this.explicit.steps + this.fire.steps;
  }
  get contactStats(): Readonly<ContactStats> | null {
    return this.active.contactStats;
  }

  load(model: OrigamiModel): void {
    this.explicit.load(model);
    this.fire.load(model);
    this.model = model;
    this.diag = sheetDiagonal(model.restPositions) || 1;
    this.pins = [];
    this.small = this.finish && this.smallRule && model.nodeCount < this.finishMinNodes;
    this.policy = this.small ? new SettlePolicy(SMALL_QUIET_FRAMES, 0) : new SettlePolicy(this.quietFrames, this.rampDoublings);
    this.lastExplicitMove = 0;
    this.finishPending = false;
    this.blendFrames = this.blendAt = 0;
    this.lbfgs = null;
  }
  setParams(params: Partial<SolverParams>): void {
    this.explicit.setParams(params);
    this.fire.setParams(params);
    this.lbfgs = null; // its energy had the old material: FIRE goes on from the shown state
  }
  setFoldPercent(percent: number): void {
    if (Number.isFinite(percent) && percent !== this.fold) {
      this.fold = percent;
      this.onInput();
    }
    this.explicit.setFoldPercent(percent);
    this.fire.setFoldPercent(percent);
  }
  setPins(pins: readonly Pin[]): void {
    const changed = !samePins(pins, this.pins);
    this.fire.setPins(pins); // validates first: a refused pin set changes nothing
    this.explicit.setPins(pins);
    if (!changed) return;
    this.pins = pins.map((p) => ({ ...p }));
    this.onInput();
  }
  setPlasticity(options: PlasticityOptions | null): void {
    this.explicit.setPlasticity(options);
    this.fire.setPlasticity(options);
    this.plastic = this.fire.plasticAngles !== null;
    if (this.plastic) this.lbfgs = null;
  }
  setContact(options: ContactOptions | null): void {
    this.explicit.setContact(options);
    this.fire.setContact(options);
    this.contactOn = options !== null;
    if (this.contactOn) this.lbfgs = null;
  }

  step(n: number): void {
    this.finishMs = 0;
    if (n <= 0) return;
    if (this.policy.frame()) {
      this.fire.setState(this.explicit.positions, this.explicit.creaseAngles);
      copyPlastic(this.explicit, this.fire);
      const eligible = this.finish && !this.plastic && !this.contactOn && ((this.model?.nodeCount ?? 0) >= this.finishMinNodes || this.small);
      this.finishPending = eligible && (this.finishMethod === 'newton' || this.small);
      this.forceScale = NaN;
      this.polishCap = this.small ? Math.max(this.moveCap, this.lastExplicitMove / this.diag) : this.moveCap;
      if (eligible && this.finishMethod === 'lbfgs' && !this.small) this.startLbfgs();
    }
    const steps = this.policy.stepsThisFrame(n);
    if (this.policy.method === 'explicit') {
      if (this.small) this.copyX0(this.explicit.positions);
      this.explicit.step(steps);
      if (this.small) this.lastExplicitMove = maxNodeMove(this.x0, this.explicit.positions);
      return;
    }
    if (this.blendAt < this.blendFrames) {
      this.blendFrame();
      return;
    }
    if (this.lbfgs) {
      this.lbfgsFrame(steps);
      return;
    }
    // The speed limit: at most moveCap of the diagonal this frame, whatever the steps a frame.
    this.fireSteps(steps, (this.polishCap * this.diag) / steps);
    if (this.finishPending) this.tryFinish();
  }

  /** FIRE steps, each node's step shortened to `maxMove` with its velocity (x ← x + dt v: the same factor on both). */
  private fireSteps(n: number, maxMove: number): void {
    if (!Number.isFinite(maxMove)) {
      this.fire.step(n);
      return;
    }
    const x = this.fire.positions;
    if (this.x0.length !== x.length) this.x0 = new Float64Array(x.length);
    const x0 = this.x0;
    for (let k = 0; k < n; k++) {
      x0.set(this.fire.positions);
      this.fire.step(1);
      const p = this.fire.positions, v = this.fire.velocities;
      for (let o = 0; o < p.length; o += 3) {
        const dx = p[o] - x0[o], dy = p[o + 1] - x0[o + 1], dz = p[o + 2] - x0[o + 2];
        const d2 = dx * dx + dy * dy + dz * dz;
        if (!(d2 > maxMove * maxMove)) continue;
        const s = maxMove / Math.sqrt(d2);
        p[o] = x0[o] + s * dx; p[o + 1] = x0[o + 1] + s * dy; p[o + 2] = x0[o + 2] + s * dz;
        v[o] *= s; v[o + 1] *= s; v[o + 2] *= s;
      }
    }
  }

  private copyX0(x: Float64Array): void {
    if (this.x0.length !== x.length) this.x0 = new Float64Array(x.length);
    this.x0.set(x);
  }

  /**
   * Once FIRE's residual is under FINISH_RESIDUAL: a Newton solve from its state, kept only if it moves no node more
   * than the frame's move cap (no snap, and the same branch) and does not raise the energy; tried once a polish.
   */
  private tryFinish(): void {
    const m = this.model;
    if (!m) return;
    if (!Number.isFinite(this.forceScale)) this.forceScale = this.fire.residualNow().scale;
    if (!(this.fire.lastForceNorm <= FINISH_RESIDUAL * this.forceScale)) return;
    const rel = this.fire.residualNow();
    this.forceScale = rel.scale;
    if (!(rel.relative <= FINISH_RESIDUAL)) return;
    this.finishPending = false;
    const t0 = performance.now();
    const start = Float64Array.from(this.fire.positions);
    const energyBefore = this.fire.potentialEnergy; // at the start of FIRE's last step
    const r = solveStatic(m, this.explicit.currentParams, this.fold, {
      initial: start,
      initialAngles: Float64Array.from(this.fire.creaseAngles),
      pins: this.pins,
      linear: m.nodeCount >= FINISH_CG_NODES ? 'cg' : 'cholesky',
      maxIter: 60,
    });
    const move = maxNodeMove(start, r.positions) / this.diag;
    const accepted = finishRefusal(r.positions, move, energyBefore, r.energy, rel.relative, r.residual) === '';
    if (accepted) {
      this.blendFrom = start;
      this.blendTo = r.positions;
      this.blendAngles = r.creaseAngles;
      if (this.blendX.length !== start.length) this.blendX = new Float64Array(start.length);
      this.blendFrames = Math.max(1, Math.ceil(move / this.polishCap));
      this.blendAt = 0;
    }
    this.finishMs = performance.now() - t0;
    this.lastFinish = { accepted, move, energyBefore, energyAfter: r.energy, residual: r.residual, iterations: r.iterations, ms: this.finishMs };
  }

  /** L-BFGS from the hand-over state (FIRE's, just set), pins and pulls as FIRE has them. */
  private startLbfgs(): void {
    const m = this.model;
    if (!m) return;
    const t0 = performance.now();
    this.lbfgsFrom = Float64Array.from(this.fire.positions);
    this.lbfgs = new LbfgsSolver(m, this.explicit.currentParams, this.fold, {
      initial: this.lbfgsFrom,
      initialAngles: this.fire.creaseAngles,
      pins: this.pins,
      tol: this.lbfgsTol,
      preconditioner: this.lbfgsPreconditioner,
      refreshEvery: LBFGS_REFRESH_EVERY,
    });
    if (this.blendX.length !== this.lbfgsFrom.length) this.blendX = new Float64Array(this.lbfgsFrom.length);
    this.blendX.set(this.lbfgsFrom);
    this.lbfgsMs = performance.now() - t0;
  }

  /**
   * One polish frame of L-BFGS: `steps` iterations (each a force evaluation, and a solve with the Hessian factor; while
   * a factor is made, its slices for `steps` iterations' work, counted not timed so that frames repeat, then
   * iterations), then the shown
   * state moves toward the iterate by at most the move cap per node; once L-BFGS is done and the shown state has
   * reached it, FIRE starts from its result (at rest there in a few steps, or going on if L-BFGS stalled).
   */
  private lbfgsFrame(steps: number): void {
    const l = this.lbfgs as LbfgsSolver;
    const t0 = performance.now();
    if (!l.done && l.progress.iterations < LBFGS_SETTLE_MAX_ITERATIONS) l.iterate({ iterations: steps, factorWork: steps * l.iterationWork });
    this.lbfgsMs += performance.now() - t0;
    const cap = this.polishCap * this.diag, shown = this.blendX, target = l.positions;
    if (this.x0.length !== shown.length) this.x0 = new Float64Array(shown.length);
    const v = this.x0; // this frame's move of the shown state
    let behind = false;
    for (let o = 0; o < shown.length; o += 3) {
      const dx = target[o] - shown[o], dy = target[o + 1] - shown[o + 1], dz = target[o + 2] - shown[o + 2];
      const d2 = dx * dx + dy * dy + dz * dz;
      const s = d2 > cap * cap ? cap / Math.sqrt(d2) : 1;
      if (s < 1) behind = true;
      v[o] = s * dx; v[o + 1] = s * dy; v[o + 2] = s * dz;
      shown[o] += v[o]; shown[o + 1] += v[o + 1]; shown[o + 2] += v[o + 2];
    }
    const finished = l.done || l.progress.iterations >= LBFGS_SETTLE_MAX_ITERATIONS;
    if (finished && !behind && target.every(Number.isFinite)) {
      const p = l.progress;
      this.lastLbfgs = { converged: p.converged, iterations: p.iterations, evaluations: p.evaluations, residual: p.residual, move: maxNodeMove(this.lbfgsFrom, target) / this.diag, ms: this.lbfgsMs, factorizations: p.factorizations, factorMs: l.factorMs };
      this.fire.setState(target, l.creaseAngles);
      this.fire.forces.set(l.forces);
      this.lbfgs = null;
      return;
    }
    if (!target.every(Number.isFinite)) { this.lbfgs = null; return; } // FIRE goes on from the shown state
    this.fire.setState(shown);
    // The rest sample reads these: L-BFGS's forces at its iterate, and as velocity this frame's move of the shown
    // state, so rest waits both for convergence and for the shown state to stop (it is not FIRE's v: setState
    // zeroes that again before FIRE steps).
    this.fire.forces.set(l.forces);
    this.fire.velocities.set(v);
  }

  /** One frame of the straight path to the finish's result (no node moves more than the cap); its forces refreshed. */
  private blendFrame(): void {
    this.blendAt++;
    if (this.blendAt >= this.blendFrames) {
      this.fire.setState(this.blendTo, this.blendAngles);
      this.blendFrames = this.blendAt = 0;
    } else {
      const t = this.blendAt / this.blendFrames, a = this.blendFrom, b = this.blendTo, x = this.blendX;
      for (let d = 0; d < x.length; d++) x[d] = a[d] + t * (b[d] - a[d]);
      this.fire.setState(x);
    }
    // The forces stay FIRE's at a residual ≥ FINISH_RESIDUAL's, above the rest threshold: rest waits for FIRE's next step.
  }

  async readPositions(): Promise<Float64Array> {
    return Float64Array.from(this.active.positions);
  }
  reset(): void {
    this.explicit.reset();
    this.fire.reset();
    this.policy.restart();
    this.finishPending = false;
    this.blendFrames = this.blendAt = 0;
    this.lbfgs = null;
  }
  setState(positions: Float64Array): void {
    this.policy.restart();
    this.finishPending = false;
    this.blendFrames = this.blendAt = 0;
    this.lbfgs = null;
    this.explicit.setState(positions);
  }
  dispose(): void {
    this.explicit.dispose();
    this.fire.dispose();
  }

  /** Polish → explicit: the explicit solver starts where FIRE is, at rest. */
  private onInput(): void {
    this.finishPending = false;
    this.blendFrames = this.blendAt = 0;
    this.lbfgs = null; // explicit starts from the shown state (FIRE's positions)
    if (!this.policy.input()) return;
    this.explicit.setState(this.fire.positions);
    this.explicit.creaseAngles.set(this.fire.creaseAngles);
    copyPlastic(this.fire, this.explicit);
  }
}

/** θ_p goes with the hand-over: each solver's return map moved only its own copy while it ran. */
function copyPlastic(from: CpuSolver | FireSolver, to: CpuSolver | FireSolver): void {
  const src = from.plasticAngles;
  if (src) to.plasticAngles?.set(src);
}
