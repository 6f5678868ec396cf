// The settle policy (app/model/settlePolicy.ts) as a state machine, and the CPU settle solver that drives it
// (app/model/settleSolver.ts): explicit while the fold or the pins move, FIRE after the quiet frames, explicit again
// on the next input; its rest shape against the Newton reference (staticSolver.ts), and the hand-over without a jump.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { DEFAULT_QUIET_FRAMES, RAMP_IN_DOUBLINGS, SETTLE_MOVE_CAP, SettlePolicy } from '../../../app/model/settlePolicy.ts';
import { FINISH_MAX_MOVE, LBFGS_REFRESH_EVERY, LBFGS_SETTLE_TOL, SMALL_QUIET_FRAMES, SettleSolver } from '../../../app/model/settleSolver.ts';
import { importPattern } from '../../../app/fold/import.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { alignedError, maxNodeMove, residual, sheetDiagonal } from '../../../app/model/metrics.ts';
import { DEFAULT_PARAMS } from '../../../app/model/types.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';

describe('SettlePolicy', () => {
  it('is explicit for quietFrames still frames, then switches to the polish once', () => {
    const p = new SettlePolicy(3);
    const switched: boolean[] = [];
    for (let i = 0; i < 6; i++) switched.push(p.frame());
    expect(switched).toEqual([false, false, false, true, false, false]);
    expect(p.method).toBe('polish');
    expect(p.switches).toBe(1);
  });

  it('an input restarts the quiet count while explicit, and switches back from the polish', () => {
    const p = new SettlePolicy(2);
    p.frame();
    p.frame();
    expect(p.input()).toBe(false); // still explicit: only the count starts over
    expect(p.frame()).toBe(false); // the frame that takes the input
    expect(p.frame()).toBe(false);
    expect(p.frame()).toBe(false);
    expect(p.frame()).toBe(true);
    expect(p.input()).toBe(true);
    expect(p.method).toBe('explicit');
    expect(p.switches).toBe(2);
  });

  it('restart (load, reset) goes back to explicit without counting a switch', () => {
    const p = new SettlePolicy(0);
    expect(p.frame()).toBe(true);
    p.restart();
    expect(p.method).toBe('explicit');
    expect(p.switches).toBe(1);
  });

  it('the polish ramps in: 1/16, 1/8, 1/4, 1/2 of the steps, then all; explicit frames take all', () => {
    const p = new SettlePolicy(0);
    expect(p.stepsThisFrame(200)).toBe(200);
    p.frame();
    const taken = Array.from({ length: RAMP_IN_DOUBLINGS + 2 }, () => p.stepsThisFrame(200));
    expect(taken).toEqual([13, 25, 50, 100, 200, 200]); // ⌈200/16⌉, ⌈200/8⌉, …
    p.input();
    expect(p.stepsThisFrame(200)).toBe(200);
    p.frame(); // the input's frame
    expect(p.frame()).toBe(true);
    expect(p.stepsThisFrame(3)).toBe(1); // never 0 steps: the polish always moves on
  });

  it('refuses a quiet count that is not a non-negative integer, naming it', () => {
    expect(() => new SettlePolicy(-1)).toThrow(/quietFrames must be an integer ≥ 0, got -1/);
    expect(() => new SettlePolicy(1.5)).toThrow(/quietFrames/);
    expect(new SettlePolicy().quietFrames).toBe(DEFAULT_QUIET_FRAMES);
  });
});

describe('sheetDiagonal, maxNodeMove', () => {
  it('closed forms: a 1 × 2 × 2 box has diagonal 3; one node moved by (3, 4, 0) moves 5', () => {
    const box = new Float64Array([0, 0, 0, 1, 2, 2, 0.5, 1, 1]);
    expect(sheetDiagonal(box)).toBe(3);
    const moved = Float64Array.from(box);
    moved[6] += 3;
    moved[7] += 4;
    expect(maxNodeMove(box, moved)).toBe(5);
  });
});

const model = compileModel(miuraOri({ cellsX: 4, cellsY: 4, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
const params = { ...DEFAULT_PARAMS, damping: 0.1 };

describe('SettleSolver', () => {
  it('folds in explicit, polishes to the Newton reference after the quiet frames, and goes back on input', () => {
    const s = new SettleSolver(5);
    s.load(model);
    s.setParams(params);
    const diag = sheetDiagonal(model.restPositions);
    const steps = 50;
    let prev = Float64Array.from(s.positions);
    const moves: number[] = [];
    const methods: string[] = [];
    // The slider: 0 → 50 % over 20 frames (an input each frame), then still.
    for (let frame = 0; frame < 420; frame++) {
      if (frame < 20) s.setFoldPercent(2.5 * (frame + 1));
      s.step(steps);
      methods.push(s.method);
      moves.push(maxNodeMove(prev, s.positions) / diag);
      prev = Float64Array.from(s.positions);
    }
    // The input frames and five quiet frames explicit, the next is the polish's first.
    const first = 20 + 5;
    expect(methods.slice(0, first).every((m) => m === 'explicit')).toBe(true);
    expect(methods.slice(first).every((m) => m === 'polish')).toBe(true);
    // No jump at the hand-over: no polish frame moves farther than the explicit frames just before the switch did.
    const explicitMove = Math.max(...moves.slice(first - 3, first));
    expect(explicitMove).toBeGreaterThan(0);
    expect(Math.max(...moves.slice(first))).toBeLessThanOrEqual(explicitMove);

    const ref = solveStatic(model, params, 50);
    expect(ref.converged).toBe(true);
    const res = residual(model, params, 0.5, s.positions, { state: { creaseAngle: s.fire.creaseAngles } });
    expect(res.relative).toBeLessThan(1e-6);
    const err = alignedError(s.positions, ref.positions).max / diag;
    expect(alignedError(model.restPositions, ref.positions).max / diag).toBeGreaterThan(0.05); // far from flat
    expect(err).toBeLessThan(1e-3);

    // An input: explicit from the state FIRE reached (no jump back to an older explicit state).
    const atRest = Float64Array.from(s.positions);
    s.setFoldPercent(60);
    expect(s.method).toBe('explicit');
    expect(maxNodeMove(atRest, s.positions)).toBe(0);
    expect(s.velocities.every((v) => v === 0)).toBe(true);
  });

  it('a moved pull is an input, the same pins again are not', () => {
    const s = new SettleSolver(1);
    s.load(model);
    s.setParams(params);
    s.step(1);
    s.step(1);
    expect(s.method).toBe('polish');
    const pin = { node: 0, x: 0.1, y: 0.2, z: 0.3, stiffness: 5 };
    s.setPins([pin]);
    expect(s.method).toBe('explicit');
    s.step(1); // the input's frame
    s.step(1);
    expect(s.method).toBe('explicit');
    s.step(1);
    expect(s.method).toBe('polish');
    s.setPins([{ ...pin }]);
    expect(s.method).toBe('polish');
    s.setPins([{ ...pin, z: 0.4 }]);
    expect(s.method).toBe('explicit');
  });
});

describe('SettleSolver on the crane: the move cap, the L-BFGS polish and the Newton finish', () => {
  // The crane is where the polish snapped: uncapped, its first full frames moved 6.4e-2 of the diagonal
  // (docs/BENCHMARKS.md §Settle), 8× the explicit frames before.
  const crane = compileModel(importPattern(readFileSync(resolve('patterns/library/crane.fold'), 'utf8'), { filename: 'crane.fold' }).fold);
  const diag = sheetDiagonal(crane.restPositions);

  /** The bench's input (slider 0 → 50 % over 30 frames of 50 steps), then still frames; per-frame moves / diagonal. */
  function run(s: SettleSolver, frames: number) {
    s.load(crane);
    s.setParams(params);
    let prev = Float64Array.from(s.positions);
    const moves: number[] = [];
    const methods: string[] = [];
    for (let frame = 0; frame < frames; frame++) {
      if (frame < 30) s.setFoldPercent((50 * (frame + 1)) / 30);
      s.step(50);
      methods.push(s.method);
      moves.push(maxNodeMove(prev, s.positions) / diag);
      prev.set(s.positions);
    }
    const first = methods.indexOf('polish');
    return { first, polish: moves.slice(first), explicit: moves.slice(first - 3, first) };
  }

  it('no polish frame moves a node more than SETTLE_MOVE_CAP of the diagonal, L-BFGS or Newton finish included', () => {
    const free = run(new SettleSolver({ moveCap: Infinity }), 200);
    // The premise: without the cap a polish frame moves more than the bound (else this test could not fail).
    expect(Math.max(...free.polish)).toBeGreaterThan(2 * SETTLE_MOVE_CAP);
    for (const finishMethod of ['lbfgs', 'newton'] as const) {
      const s = new SettleSolver({ finish: true, finishMinNodes: 0, finishMethod });
      const capped = run(s, 200);
      expect(capped.first).toBe(30 + DEFAULT_QUIET_FRAMES);
      expect(finishMethod === 'lbfgs' ? s.lastLbfgs : s.lastFinish).not.toBeNull(); // the path under test was taken
      // The cap is a per-step speed limit of cap/steps (FIRE) or per frame (the chase of L-BFGS's iterate): a frame
      // moves at most the cap, up to float64 rounding.
      expect(Math.max(...capped.polish)).toBeLessThanOrEqual(SETTLE_MOVE_CAP * (1 + 1e-9));
    }
  });

  it('the L-BFGS polish runs in frame slices, converges and hands a shape within 1e-6 of the Newton reference to FIRE', () => {
    const s = new SettleSolver({ finish: true, finishMinNodes: 0 }); // the crane is below the app's L-BFGS size
    const { first } = run(s, 200);
    const l = s.lastLbfgs;
    expect(l).not.toBeNull();
    expect(l!.converged).toBe(true);
    expect(l!.residual).toBeLessThanOrEqual(LBFGS_SETTLE_TOL);
    expect(s.lastFinish).toBeNull(); // no Newton solve
    // The default H₀ is the Hessian factor, refreshed every LBFGS_REFRESH_EVERY iterations.
    expect(l!.factorizations).toBeGreaterThanOrEqual(1);
    expect(l!.factorizations).toBeLessThanOrEqual(1 + Math.floor(l!.iterations / LBFGS_REFRESH_EVERY));
    // Sliced: a frame of 50 steps runs at most 50 iterations (the first polish frames fewer: the ramp-in), so the
    // polish spans several frames.
    expect(l!.iterations).toBeGreaterThan(5);
    expect(first).toBeLessThan(200 - Math.ceil(l!.iterations / 50));
    const ref = solveStatic(crane, params, 50);
    expect(ref.converged).toBe(true);
    expect(alignedError(crane.restPositions, ref.positions).max / diag).toBeGreaterThan(0.05); // far from flat
    // L-BFGS stops at a relative residual of 1e-7 and FIRE goes on to the rest rule: measured ~1e-8 of the diagonal
    // from Newton's 1e-9 solve; FIRE alone stops at the rest rule ~1e-5 away (bench/settle.ts), so 1e-6 tells them apart.
    expect(alignedError(s.positions, ref.positions).max / diag).toBeLessThan(1e-6);
    expect(first).toBe(30 + DEFAULT_QUIET_FRAMES);
  });

  it('with the Gershgorin diagonal alone (lbfgsPreconditioner gershgorin) the polish makes no factor and lands there too', () => {
    const s = new SettleSolver({ finish: true, finishMinNodes: 0, lbfgsPreconditioner: 'gershgorin' });
    run(s, 200);
    const l = s.lastLbfgs;
    expect(l).not.toBeNull();
    expect(l!.converged).toBe(true);
    expect(l!.factorizations).toBe(0);
    expect(l!.factorMs).toBe(0);
    expect(l!.iterations).toBeGreaterThan(50); // a frame of 50 steps runs at most 50 iterations
    const ref = solveStatic(crane, params, 50);
    // Same bound as the default's (1e-6: FIRE from L-BFGS's 1e-7 lands ~1e-8 from Newton's 1e-9 solve).
    expect(alignedError(s.positions, ref.positions).max / diag).toBeLessThan(1e-6);
    expect(() => new SettleSolver({ lbfgsPreconditioner: 'lu' as 'hessian' })).toThrow(/lbfgsPreconditioner/);
  });

  it('an input during the L-BFGS polish goes back to explicit from the shown state, and L-BFGS is dropped', () => {
    const s = new SettleSolver({ finish: true, finishMinNodes: 0 });
    run(s, 30 + DEFAULT_QUIET_FRAMES + 3); // a few polish frames: L-BFGS under way, not done
    expect(s.method).toBe('polish');
    expect(s.lastLbfgs).toBeNull();
    const shown = Float64Array.from(s.positions);
    s.setFoldPercent(60);
    expect(s.method).toBe('explicit');
    expect(Array.from(s.positions)).toEqual(Array.from(shown)); // no jump at the switch
    for (let f = 0; f < 3; f++) s.step(50);
    expect(s.method).toBe('explicit');
    expect(s.lastLbfgs).toBeNull(); // the dropped polish never handed over
  });

  it('the Newton finish (finishMethod newton) is taken, stays on FIRE\'s branch and lands within 1e-3 of the reference', () => {
    const s = new SettleSolver({ finish: true, finishMinNodes: 0, finishMethod: 'newton' }); // the crane is below the app's finish size
    run(s, 200);
    const f = s.lastFinish;
    expect(f).not.toBeNull();
    expect(f!.accepted).toBe(true);
    expect(f!.move).toBeLessThanOrEqual(FINISH_MAX_MOVE);
    expect(f!.energyAfter).toBeLessThanOrEqual(f!.energyBefore);
    // The reference: Newton from flat (the crane at 50 % has one equilibrium the dynamics and Newton both reach).
    const ref = solveStatic(crane, params, 50);
    expect(ref.converged).toBe(true);
    expect(alignedError(crane.restPositions, ref.positions).max / diag).toBeGreaterThan(0.05); // far from flat
    // Newton to a relative residual of 1e-9 from the finish's start: its end is the reference to round-off, far
    // inside 1e-3; FIRE alone rests at ~1e-5 (bench/settle.ts), so the bound tells a finish from none only loosely.
    expect(alignedError(s.positions, ref.positions).max / diag).toBeLessThan(1e-6);
  });
});

describe('the worker settle below FINISH_MIN_NODES: the small-pattern rule', () => {
  const crane = compileModel(importPattern(readFileSync(resolve('patterns/library/crane.fold'), 'utf8'), { filename: 'crane.fold' }).fold);
  const diag = sheetDiagonal(crane.restPositions);

  /** The bench's input (slider 0 → percent over 30 frames of 50 steps), then still frames until the rest rule. */
  function run(s: SettleSolver, percent: number, frames = 300) {
    s.load(crane);
    s.setParams(params);
    const prev = Float64Array.from(s.positions);
    const moves: number[] = [];
    const methods: string[] = [];
    for (let frame = 0; frame < frames; frame++) {
      if (frame < 30) s.setFoldPercent((percent * (frame + 1)) / 30);
      s.step(50);
      methods.push(s.method);
      moves.push(maxNodeMove(prev, s.positions) / diag);
      prev.set(s.positions);
    }
    return { first: methods.indexOf('polish'), moves, methods };
  }

  it('hands over after SMALL_QUIET_FRAMES, takes the Newton finish and lands on the reference (the old rule: 6 frames, FIRE alone)', () => {
    const s = new SettleSolver({ finish: true }); // the worker's: the crane (56 nodes) is below FINISH_MIN_NODES
    const { first } = run(s, 50);
    expect(SMALL_QUIET_FRAMES).toBeLessThan(DEFAULT_QUIET_FRAMES);
    expect(first).toBe(30 + SMALL_QUIET_FRAMES);
    expect(s.lastFinish).not.toBeNull();
    expect(s.lastFinish!.accepted).toBe(true);
    expect(s.lastLbfgs).toBeNull();
    const ref = solveStatic(crane, params, 50);
    expect(ref.converged).toBe(true);
    // Newton to a relative residual of 1e-9 from FIRE's state at 1e-4: the reference to round-off; FIRE alone rests
    // ~1e-5 of the diagonal away (bench/settle.ts), so 1e-6 tells the finish from none.
    expect(alignedError(s.positions, ref.positions).max / diag).toBeLessThan(1e-6);

    // The old rule (small: false) on the same input: 6 quiet frames, no finish below FINISH_MIN_NODES.
    const old = new SettleSolver({ finish: true, small: false });
    expect(run(old, 50, 60).first).toBe(30 + DEFAULT_QUIET_FRAMES);
    expect(old.lastFinish).toBeNull();
  });

  it('the polish moves no node faster than the cap or the last explicit frame, whichever is larger; no ramp-in', () => {
    // Folded flat the crane's explicit animation is still moving faster than SETTLE_MOVE_CAP when the input stops.
    const s = new SettleSolver({ finish: true });
    const { first, moves } = run(s, 100, 120);
    const lastExplicit = moves[first - 1];
    expect(lastExplicit).toBeGreaterThan(SETTLE_MOVE_CAP); // the premise: the matched cap is above the fixed one
    const polish = moves.slice(first);
    // A frame moves at most the cap (per-step limit of cap/steps, or the finish's straight path), up to rounding.
    expect(Math.max(...polish)).toBeLessThanOrEqual(lastExplicit * (1 + 1e-9));
    // It does use the room: under the fixed cap no polish frame could move more than SETTLE_MOVE_CAP.
    expect(Math.max(...polish)).toBeGreaterThan(SETTLE_MOVE_CAP * (1 + 1e-9));
    // No ramp-in: the first polish frame already moves about as far as the explicit frame before it.
    expect(polish[0]).toBeGreaterThan(0.5 * Math.min(lastExplicit, SETTLE_MOVE_CAP));
  });

  it('from FINISH_MIN_NODES nodes nothing changes: the same frames and positions as without the rule', () => {
    // finishMinNodes 50 puts the 56-node crane on the large path: both solvers must then step identically.
    const a = new SettleSolver({ finish: true, finishMinNodes: 50 });
    const b = new SettleSolver({ finish: true, finishMinNodes: 50, small: false });
    const ra = run(a, 50, 80), rb = run(b, 50, 80);
    expect(ra.first).toBe(30 + DEFAULT_QUIET_FRAMES);
    expect(ra.methods).toEqual(rb.methods);
    expect(Array.from(a.positions)).toEqual(Array.from(b.positions));
    expect(a.lastLbfgs).not.toBeNull(); // the large path's L-BFGS polish ran
  });
});
