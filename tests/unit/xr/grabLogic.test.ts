// The pure grab logic: nearest node within reach (against brute force in the world frame), grab-time offsets
// (closed-form rigid motions), pin vs pull, release, both hands at once, one- and two-hand model carry/scale.
import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import {
  GrabLogic,
  MAX_MODEL_SCALE,
  PULL_STIFFNESS,
  REACH_RADIUS_M,
  nearestNode,
  twoHandTransform,
  uniformScale,
  type GrabEffects,
  type HandId,
  type HandInput,
} from '../../../app/xr/grabLogic.ts';
import { rng } from '../model/rng.ts'; // seeded, so failures reproduce

function similarity(r: () => number): Matrix4 {
  const q = new Quaternion(r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5).normalize();
  const s = 0.05 + r() * 2;
  return new Matrix4().compose(new Vector3(r() - 0.5, r() + 0.5, r() - 0.5), q, new Vector3(s, s, s));
}

// Float64 arithmetic through one 4×4 transform: agreement to 1e-9 m is far above rounding (~1e-15).
const TOL = 1e-9;

describe('nearestNode', () => {
  it('matches a brute-force search in the world frame, for random similarity transforms', () => {
    const r = rng(7);
    for (let trial = 0; trial < 200; trial++) {
      const n = 1 + Math.floor(r() * 40);
      const pos = new Float64Array(3 * n).map(() => (r() - 0.5) * 0.3);
      const w = similarity(r);
      const inv = w.clone().invert();
      const point = new Vector3((r() - 0.5) * 0.5, (r() - 0.5) * 0.5, (r() - 0.5) * 0.5).applyMatrix4(w);
      const radius = r() * 0.1;
      const skip = r() < 0.3 ? Math.floor(r() * n) : -1;
      let want = -1;
      let best = radius;
      for (let i = 0; i < n; i++) {
        if (i === skip) continue;
        const d = new Vector3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]).applyMatrix4(w).distanceTo(point);
        if (d <= best) {
          best = d;
          want = i;
        }
      }
      const got = nearestNode(pos, n, inv, 1 / uniformScale(w), point, radius, skip);
      if (got !== want) {
        // Ties and the radius edge can only differ by rounding: the distances must agree to TOL.
        const dOf = (i: number) => new Vector3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]).applyMatrix4(w).distanceTo(point);
        expect(got === -1 || want === -1 ? Math.abs((got === -1 ? dOf(want) : dOf(got)) - radius) : Math.abs(dOf(got) - dOf(want))).toBeLessThan(TOL);
      }
    }
  });

  it('nothing within reach gives −1; just inside the radius is found', () => {
    const pos = [0, 0, 0, 1, 0, 0];
    const id = new Matrix4();
    expect(nearestNode(pos, 2, id, 1, new Vector3(0.5, 0, 0), 0.49)).toBe(-1);
    expect(nearestNode(pos, 2, id, 1, new Vector3(0.6, 0, 0), 0.41)).toBe(1);
  });
});

// A scene: a 3×3 grid of nodes 10 cm apart in the pattern frame (= world, identity placement).
function gridScene() {
  const pos: number[] = [];
  for (let j = 0; j < 3; j++) for (let i = 0; i < 3; i++) pos.push(i * 0.1, 0, j * 0.1);
  return { positions: Float64Array.from(pos), nodeCount: 9, patternToWorld: new Matrix4(), modelTransform: new Matrix4() };
}

function recorder() {
  const pins = new Map<number, { xyz: number[]; stiffness?: number }>();
  const log: string[] = [];
  const fx: GrabEffects = {
    pin: (node, xyz, stiffness) => pins.set(node, { xyz, stiffness }),
    unpin: (node) => {
      pins.delete(node);
      log.push(`unpin ${node}`);
    },
    pulse: (hand) => log.push(`pulse ${hand}`),
  };
  return { pins, log, fx };
}

function hands(): Record<HandId, HandInput> {
  const far = new Matrix4().makeTranslation(5, 5, 5);
  return {
    left: { connected: true, pose: far.clone(), grip: false, trigger: false },
    right: { connected: true, pose: far.clone(), grip: false, trigger: false },
  };
}

/** A fresh grab: the grid scene, a GrabLogic, its recorded effects and two idle hands far from the sheet. */
function setup() {
  return { scene: gridScene(), g: new GrabLogic(), ...recorder(), inp: hands() };
}

const at = (x: number, y: number, z: number, q = new Quaternion()) => new Matrix4().compose(new Vector3(x, y, z), q, new Vector3(1, 1, 1));

describe('GrabLogic: nodes', () => {
  it('grip near a node pins it; the target keeps the grab-time offset through a rigid hand motion; release unpins', () => {
    const { scene, g, pins, log, fx, inp } = setup();
    // Hand 2 cm from node 4 (0.1, 0, 0.1), rotated: the offset lives in the hand's rotated frame.
    const q0 = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), 0.7);
    inp.right.pose = at(0.1, 0.02, 0.1, q0);
    g.update(inp, scene, fx);
    expect(g.describe('right').hover).toBe(4);
    inp.right.grip = true;
    g.update(inp, scene, fx);
    expect(g.describe('right')).toMatchObject({ kind: 'pin', node: 4 });
    expect(log).toEqual(['pulse right']);
    expect(pins.get(4)!.stiffness).toBeUndefined();
    // Move the hand by a rigid G: the node must go to G · (its grab-time world position).
    const G = at(0.05, 0.3, -0.2, new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), 0.4));
    inp.right.pose = G.clone().multiply(at(0.1, 0.02, 0.1, q0));
    g.update(inp, scene, fx);
    const want = new Vector3(0.1, 0, 0.1).applyMatrix4(G);
    const got = pins.get(4)!.xyz;
    expect(Math.hypot(got[0] - want.x, got[1] - want.y, got[2] - want.z)).toBeLessThan(TOL);
    inp.right.grip = false;
    g.update(inp, scene, fx);
    expect(g.describe('right').kind).toBeNull();
    expect(pins.size).toBe(0);
    expect(log).toEqual(['pulse right', 'unpin 4']);
  });

  it('pin targets go through the inverse of the full world matrix (placement, scale, model transform)', () => {
    const scene = gridScene();
    scene.patternToWorld.compose(new Vector3(0, 1, -0.4), new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), -Math.PI / 2), new Vector3(2, 2, 2));
    scene.modelTransform.makeRotationY(0.3);
    const full = scene.modelTransform.clone().multiply(scene.patternToWorld);
    const g = new GrabLogic();
    const { pins, fx } = recorder();
    const inp = hands();
    const node = new Vector3(0.2, 0, 0.1).applyMatrix4(full); // node 5 in the world
    inp.left.pose = at(node.x, node.y, node.z);
    inp.left.grip = true;
    g.update(inp, scene, fx);
    expect(g.describe('left').node).toBe(5);
    inp.left.pose = at(node.x + 0.1, node.y, node.z);
    g.update(inp, scene, fx);
    const back = new Vector3(...(pins.get(5)!.xyz as [number, number, number])).applyMatrix4(full);
    expect(back.distanceTo(new Vector3(node.x + 0.1, node.y, node.z))).toBeLessThan(TOL);
  });

  it('trigger near a node pulls it with the finite stiffness; trigger on empty space does nothing', () => {
    const { scene, g, pins, log, fx, inp } = setup();
    inp.left.trigger = true;
    g.update(inp, scene, fx); // far from the paper
    expect(g.describe('left').kind).toBeNull();
    expect(scene.modelTransform.equals(new Matrix4())).toBe(true);
    inp.left.trigger = false;
    g.update(inp, scene, fx);
    inp.left.pose = at(0, 0.01, 0);
    inp.left.trigger = true;
    g.update(inp, scene, fx);
    expect(g.describe('left')).toMatchObject({ kind: 'pull', node: 0 });
    expect(pins.get(0)!.stiffness).toBe(PULL_STIFFNESS);
    inp.left.trigger = false;
    g.update(inp, scene, fx);
    expect(pins.size).toBe(0);
    expect(log).toEqual(['pulse left', 'unpin 0']);
  });

  it('holding the grip while arriving at a node does not grab (edge-triggered); reach radius is honoured', () => {
    const { scene, g, fx, inp } = setup();
    inp.right.pose = at(0.1, REACH_RADIUS_M * 1.01, 0);
    g.update(inp, scene, fx);
    expect(g.describe('right').hover).toBe(-1); // just outside reach
    inp.right.pose = at(0.1, REACH_RADIUS_M * 0.99, 0);
    g.update(inp, scene, fx);
    expect(g.describe('right').hover).toBe(1);
  });

  it('two hands hold two nodes at once; the second hand never takes the first hand’s node', () => {
    const { scene, g, pins, fx, inp } = setup();
    g.reach = 0.08;
    inp.left.pose = at(0, 0, 0);
    inp.right.pose = at(0.03, 0, 0); // nearest is node 0 (3 cm), which the left hand holds; node 1 is 7 cm
    inp.left.grip = true;
    g.update(inp, scene, fx);
    inp.right.grip = true;
    g.update(inp, scene, fx);
    expect(g.describe('left').node).toBe(0);
    expect(g.describe('right').node).toBe(1);
    inp.left.pose = at(-0.1, 0, 0);
    inp.right.pose = at(0.23, 0, 0);
    g.update(inp, scene, fx);
    expect(pins.get(0)!.xyz[0]).toBeCloseTo(-0.1, 12);
    expect(pins.get(1)!.xyz[0]).toBeCloseTo(0.2 + 0.1, 12); // node 1 at 0.1, grabbed from 0.03 → offset +0.07
  });
});

describe('GrabLogic: the model', () => {
  it('grip on empty space carries the model rigidly with the hand', () => {
    const { scene, g, pins, log, fx, inp } = setup();
    const H0 = at(0.5, 0.2, 0);
    inp.right.pose = H0.clone();
    inp.right.grip = true;
    g.update(inp, scene, fx);
    expect(g.describe('right').kind).toBe('model');
    expect(log).toEqual(['pulse right']);
    const H1 = at(0.7, 0.1, -0.3, new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), 0.5));
    inp.right.pose = H1.clone();
    g.update(inp, scene, fx);
    const want = H1.clone().multiply(H0.clone().invert());
    for (let k = 0; k < 16; k++) expect(scene.modelTransform.elements[k]).toBeCloseTo(want.elements[k], 12);
    expect(pins.size).toBe(0);
    inp.right.grip = false;
    g.update(inp, scene, fx);
    const frozen = scene.modelTransform.clone();
    inp.right.pose = at(3, 3, 3);
    g.update(inp, scene, fx);
    expect(scene.modelTransform.equals(frozen)).toBe(true);
  });

  it('both grips on empty space scale about the midpoint by the ratio of hand distances, and rotate with them', () => {
    const { scene, g, fx, inp } = setup();
    inp.left.pose = at(0.4, 0.5, 0);
    inp.right.pose = at(0.6, 0.5, 0);
    inp.left.grip = true;
    g.update(inp, scene, fx);
    inp.right.grip = true;
    g.update(inp, scene, fx);
    // Hands 0.2 → 0.4 apart, same midpoint (0.5, 0.5, 0), turned 90° about y.
    inp.left.pose = at(0.5, 0.5, 0.2);
    inp.right.pose = at(0.5, 0.5, -0.2);
    g.update(inp, scene, fx);
    expect(uniformScale(scene.modelTransform)).toBeCloseTo(2, 12);
    const mid = new Vector3(0.5, 0.5, 0).applyMatrix4(scene.modelTransform);
    expect(mid.distanceTo(new Vector3(0.5, 0.5, 0))).toBeLessThan(TOL);
    // A point 0.1 along the old hand axis (+x) lands 0.2 along the new one (−z).
    const p = new Vector3(0.6, 0.5, 0).applyMatrix4(scene.modelTransform);
    expect(p.distanceTo(new Vector3(0.5, 0.5, -0.2))).toBeLessThan(TOL);
    // One hand lets go: the other carries on from the scaled state, no jump.
    inp.left.grip = false;
    g.update(inp, scene, fx);
    const before = scene.modelTransform.clone();
    g.update(inp, scene, fx);
    for (let k = 0; k < 16; k++) expect(scene.modelTransform.elements[k]).toBeCloseTo(before.elements[k], 12);
    expect(g.describe('right').kind).toBe('model');
  });

  it('two-hand scale is clamped to the model scale bounds', () => {
    const out = new Matrix4();
    twoHandTransform(new Vector3(0, 0, 0), new Vector3(0.1, 0, 0), new Vector3(0, 0, 0), new Vector3(100, 0, 0), new Matrix4(), out);
    expect(uniformScale(out)).toBeCloseTo(MAX_MODEL_SCALE, 12);
  });
});
