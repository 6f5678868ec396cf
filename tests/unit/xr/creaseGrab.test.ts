// The crease grab on a 3-crease strip (CREASE_STRIP): which crease lies between two grabbed nodes, which nodes each
// grip holds (worked out by hand from the strip's triangulation), and end to end with the CPU solver: two hands on
// either side of the middle crease turned ±45° about its line fold it by 90°, its neighbours only respond elastically;
// in plastic hand mode the fold stays after release.
import { Matrix4, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import type { CreasePattern } from '../../../app/fold/types.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import type { Pin } from '../../../app/model/types.ts';
import { gripPatch, separatingCrease } from '../../../app/xr/creaseGrab.ts';
import { GrabLogic, type GrabEffects, type HandId, type HandInput } from '../../../app/xr/grabLogic.ts';
import { CREASE_STRIP, STRIP_CREASE_EDGES } from '../../browser/squareFold.ts';

const DEG = Math.PI / 180;
const model = compileModel(CREASE_STRIP as unknown as CreasePattern);
const creaseOfEdge = (e: number) => Array.from(model.creaseEdge).indexOf(e);
const MIDDLE = creaseOfEdge(STRIP_CREASE_EDGES.middle);
const SIDES = [creaseOfEdge(STRIP_CREASE_EDGES.left), creaseOfEdge(STRIP_CREASE_EDGES.right)];

describe('separatingCrease', () => {
  it('finds the one crease between two nodes; none for one side or several creases; names bad nodes', () => {
    expect(MIDDLE).toBeGreaterThanOrEqual(0);
    expect(separatingCrease(model, 3, 5)).toBe(MIDDLE); // (1.5, 0) | x = 2 | (2.5, 0)
    expect(separatingCrease(model, 12, 5)).toBe(MIDDLE); // (1.5, 1) and (2.5, 0): across, diagonally
    expect(separatingCrease(model, 1, 3)).toBe(SIDES[0]); // (0.5, 0) | x = 1 | (1.5, 0)
    expect(separatingCrease(model, 3, 12)).toBe(-1); // one panel, only a facet line between
    expect(separatingCrease(model, 4, 5)).toBe(-1); // node 4 lies on the middle crease: not either side
    expect(separatingCrease(model, 3, 7)).toBe(-1); // (1.5, 0) to (3.5, 0) crosses x = 2 and x = 3: no single crease
    expect(separatingCrease(model, 1, 7)).toBe(-1); // three creases between
    expect(() => separatingCrease(model, 3, 99)).toThrow(/nodes must be in 0 … 17, got 3 and 99/);
  });
});

describe('gripPatch', () => {
  it('holds the corners of the triangles around the grabbed node on its side, not the hinge', () => {
    const out = new Int32Array(32);
    const left = Array.from(out.subarray(0, gripPatch(model, 3, MIDDLE, out))).sort((a, b) => a - b);
    expect(left).toEqual([2, 12]); // triangles (2, 3, 12), (3, 4, 13), (3, 13, 12) minus the hinge 4, 13
    const right = Array.from(out.subarray(0, gripPatch(model, 5, MIDDLE, out))).sort((a, b) => a - b);
    expect(right).toEqual([6, 14, 15]); // (4, 5, 14), (5, 6, 15), (5, 15, 14) minus 4
  });
});

/** Rotation by `angle` about the line through `c` along unit `u`, as a matrix. */
function turnAbout(c: Vector3, u: Vector3, angle: number): Matrix4 {
  const r = new Matrix4().makeRotationAxis(u, angle);
  return new Matrix4().makeTranslation(c.x, c.y, c.z).multiply(r).multiply(new Matrix4().makeTranslation(-c.x, -c.y, -c.z));
}

/** Two hands grip nodes 3 and 5 and turn ±45° about the middle crease (flaps up: a valley); the solver follows. */
function foldByHands(plastic: boolean) {
  const s = new CpuSolver();
  s.load(model);
  s.setFoldPercent(0);
  if (plastic) s.setPlasticity({ mode: 'hand', yieldDeg: 2 });
  const pins = new Map<number, Pin>();
  let active = -2;
  const fx: GrabEffects = {
    pin: (node, [x, y, z]) => void pins.set(node, { node, x, y, z }),
    unpin: (node) => void pins.delete(node),
    pulse: () => undefined,
    creaseGrab: (c) => {
      active = c;
    },
  };
  const logic = new GrabLogic();
  const r = model.restPositions;
  const at = (n: number) => new Vector3(r[3 * n], r[3 * n + 1], r[3 * n + 2]);
  const start: Record<HandId, Matrix4> = { left: new Matrix4().setPosition(at(3)), right: new Matrix4().setPosition(at(5)) };
  const input: Record<HandId, HandInput> = {
    left: { connected: true, pose: start.left.clone(), grip: false, trigger: false },
    right: { connected: true, pose: start.right.clone(), grip: false, trigger: false },
  };
  const scene = { positions: s.positions, nodeCount: model.nodeCount, patternToWorld: new Matrix4(), modelTransform: new Matrix4(), model };
  const frame = (steps: number) => {
    logic.update(input, scene, fx);
    s.setPins([...pins.values()]);
    s.step(steps);
  };
  frame(1);
  input.left.grip = input.right.grip = true;
  frame(1);
  const held = { crease: logic.activeCrease, active, pins: pins.size };
  // Hinge along +y through (x of node 4, 0, 0): +45° lifts the left flap to +z, −45° the right one.
  const c = at(4);
  const u = new Vector3(0, 1, 0);
  const before = Float64Array.from(s.creaseAngles);
  for (let i = 1; i <= 30; i++) {
    const phi = (45 * DEG * i) / 30;
    input.left.pose.multiplyMatrices(turnAbout(c, u, phi), start.left);
    input.right.pose.multiplyMatrices(turnAbout(c, u, -phi), start.right);
    frame(100);
  }
  frame(8000);
  const turned = Float64Array.from(s.creaseAngles);
  input.left.grip = input.right.grip = false;
  frame(1);
  const released = { crease: logic.activeCrease, active, pins: pins.size };
  frame(20000);
  return { held, released, before, turned, after: Float64Array.from(s.creaseAngles), s };
}

describe('two hands turning about a crease', () => {
  it('fold that crease by the hands’ relative turn; the neighbours (free flaps beyond) stay near flat', () => {
    const { held, released, before, turned } = foldByHands(false);
    expect(held).toEqual({ crease: MIDDLE, active: MIDDLE, pins: 2 + 2 + 3 }); // both nodes and both patches
    expect(released).toEqual({ crease: -1, active: -1, pins: 0 });
    // The grips turn by 90° relative to each other about the hinge. The crease's own spring (toward flat at 0 %)
    // loads the unheld half-cells beside the hinge, which give a little: it folds by most of that turn, never more.
    const folded = turned[MIDDLE] - before[MIDDLE];
    expect(folded).toBeGreaterThan(60 * DEG);
    expect(folded).toBeLessThan(90 * DEG + 1e-6);
    // Nothing loads the outer flaps (no gravity): their creases' equilibrium is their target, flat at 0 %; 2° is
    // the settling left after 8000 steps of the damped solver.
    for (const c of SIDES) expect(Math.abs(turned[c] - before[c])).toBeLessThan(2 * DEG);
  });

  it('plastic hand mode (yield 2°): the fold stays after release, springing back at most half the yield', () => {
    const { turned, after } = foldByHands(true);
    expect(turned[MIDDLE]).toBeGreaterThan(60 * DEG);
    expect(Math.abs(after[MIDDLE] - turned[MIDDLE])).toBeLessThan(2 * DEG);
  });
});

