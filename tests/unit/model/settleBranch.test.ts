// The worker's settle (SettleSolver, finish on) comes to rest on the branch the explicit dynamics follows from the
// same input, on one tile of the original's BoxPleatTessellation (625 nodes; the L-BFGS polish path, which the app
// takes from FINISH_MIN_NODES, forced here by a lower threshold). The oracle is computed here from the dynamics,
// not from the settle: the explicit scheme run on after the slider stops, polished by Newton to 1e-9, from two
// checkpoints that must agree (docs/decisions/settle-branch.md).
import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { SettleSolver } from '../../../app/model/settleSolver.ts';
import { solveStatic } from '../../../app/model/staticSolver.ts';
import { alignedError, sheetDiagonal } from '../../../app/model/metrics.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../../../app/model/types.ts';
import { cpuRestSample, isAtRest, restThresholds } from '../../../app/engine/sleep.ts';
import { boxPleatCrop } from '../../fixtures/boxPleatCrop.ts';

const PERCENT = 50, RAMP_FRAMES = 30, STEPS = 50; // the settle bench's input (bench/settle.ts)
const params = { ...DEFAULT_PARAMS, damping: 0.1 };

/** The explicit dynamics from the slider ramp, polished by Newton from `after` steps past the ramp's end. */
function dynamicsBranch(model: OrigamiModel, after: number[]): Float64Array[] {
  const s = new CpuSolver();
  s.load(model);
  s.setParams(params);
  for (let f = 0; f < RAMP_FRAMES; f++) { s.setFoldPercent((PERCENT * (f + 1)) / RAMP_FRAMES); s.step(STEPS); }
  const out: Float64Array[] = [];
  let done = 0;
  for (const k of after) {
    s.step(k - done);
    done = k;
    const r = solveStatic(model, params, PERCENT, { initial: Float64Array.from(s.positions), initialAngles: Float64Array.from(s.creaseAngles) });
    expect(r.converged).toBe(true);
    out.push(r.positions);
  }
  return out;
}

/** The default path from the same input until the app's rest rule holds at two frames in a row. */
function settle(model: OrigamiModel, maxFrames = 400): { positions: Float64Array; frames: number; lbfgs: boolean } {
  const s = new SettleSolver({ finish: true, finishMinNodes: 100 });
  s.load(model);
  s.setParams(params);
  const thresholds = restThresholds(model, params);
  const sample = { kinetic: 0, residual: 0 };
  let streak = 0;
  for (let frame = 0; frame < maxFrames; frame++) {
    if (frame < RAMP_FRAMES) s.setFoldPercent((PERCENT * (frame + 1)) / RAMP_FRAMES);
    s.step(STEPS);
    cpuRestSample(model.nodeMass, s.velocities, s.forces, null, sample);
    streak = isAtRest(sample, thresholds) ? streak + 1 : 0;
    if (frame >= RAMP_FRAMES && streak >= 2) return { positions: Float64Array.from(s.positions), frames: frame + 1 - RAMP_FRAMES, lbfgs: s.lastLbfgs !== null };
  }
  throw new Error(`settle: not at rest within ${maxFrames} frames`);
}

describe('the settle stays on the branch the dynamics follows', () => {
  it('a box-pleat tile at 50 %: the default path rests on the explicit dynamics\' polished shape', { timeout: 120_000 }, () => {
    const model = boxPleatCrop(2, 2, 24);
    expect(model.nodeCount).toBe(625);
    const diag = sheetDiagonal(model.restPositions);
    const [early, late] = dynamicsBranch(model, [5_000, 10_000]);
    // The oracle's own check: two checkpoints of the dynamics polish to one shape (5k–40k within 1.4e-9 of the diagonal:
    // Newton's 1e-9 residual over the soft modes' stiffness); the tile is folded well away from flat.
    expect(alignedError(early, late).max / diag).toBeLessThan(1e-6);
    expect(alignedError(model.restPositions, late).max / diag).toBeGreaterThan(0.05);
    const s = settle(model);
    expect(s.lbfgs).toBe(true); // the L-BFGS polish handed over, the path under test
    // Measured 3.8e-6: L-BFGS hands over at a relative residual of 1e-7 (LBFGS_SETTLE_TOL) and FIRE stops at the rest
    // rule; another equilibrium of this tile is ≥ 6.5e-2 away (found from perturbed starts, settle-branch.md).
    expect(alignedError(s.positions, late).max / diag).toBeLessThan(1e-4);
  });
});
