// Hands → boundary conditions, as a pure module (three.js math only, no DOM, no React, no XR objects) so node
// tests can drive it. Each frame the XR component hands in the two hands' poses and buttons; this decides:
//   grip (or pinch) near the paper   → pin the nearest node to the hand, with its grab-time offset;
//   trigger near the paper           → pull it with a spring (finite stiffness) the same way;
//   grip on empty space              → carry the whole model (rigid: move + rotate);
//   both grips on empty space        → move, rotate and scale it about the hands' midpoint.
// Frames: hand poses and the model transform are world (metres); node positions and pin targets are the
// pattern frame (FOLD units) the simulation's pin() takes; `patternToWorld` (the sheet's world matrix
// WITHOUT the model transform) links them: world = modelTransform · patternToWorld · pattern.
import { Matrix4, Quaternion, Vector3 } from 'three';
import type { OrigamiModel } from '../model/types.ts';
import { gripPatch, separatingCrease } from './creaseGrab.ts';

/** How far (world metres) from a node a hand may be to grab it: about a fingertip's reach. */
export const REACH_RADIUS_M = 0.05;
/** Spring stiffness of a trigger pull, the solver's internal units (the same scale as EA = 20 by default). */
export const PULL_STIFFNESS = 4;
/** Bounds on the model transform's scale, so a two-hand scale cannot make the sheet vanish or swallow the room. */
export const MIN_MODEL_SCALE = 0.1;
export const MAX_MODEL_SCALE = 10;
/** Most nodes one hand's grip holds in a crease grab besides its own (the triangles around the grabbed node). */
export const MAX_GRIP_PATCH = 32;

export type HandId = 'left' | 'right';
export const HAND_IDS: readonly HandId[] = ['left', 'right'];
export type GrabKind = 'pin' | 'pull' | 'model';

/** One hand this frame: pose of its grab point in the world; buttons as booleans (pressed past half). */
export interface HandInput {
  connected: boolean;
  /** World ← hand-local: the grab point is the origin. */
  pose: Matrix4;
  grip: boolean;
  trigger: boolean;
}

/** What the logic does to the world, injected so tests can record it. */
export interface GrabEffects {
  pin(node: number, patternXyz: [number, number, number], stiffness?: number): void;
  unpin(node: number): void;
  /** A short haptic pulse on the hand that just grabbed. */
  pulse(hand: HandId): void;
  /** A hand let go of what it held (not called by releaseAll): the end of one undoable grab or carry. */
  released?(hand: HandId, kind: GrabKind): void;
  /** The crease a two-hand crease grab holds (model crease index), or −1 when that grab ends. */
  creaseGrab?(crease: number): void;
}

/** The model as the logic sees it this frame. */
export interface GrabScene {
  /** Node positions, pattern frame, flat xyz (the last read-back); null until one arrived. */
  positions: ArrayLike<number> | null;
  nodeCount: number;
  /** Pattern → world without the model transform (worldFrame.patternToWorld at the current placement). */
  patternToWorld: Matrix4;
  /** World ← world: the carried/scaled model; the logic updates it in place. */
  modelTransform: Matrix4;
  /** The compiled model, for the crease grab (which crease lies between the hands); without it there is none. */
  model?: OrigamiModel | null;
}

export interface HandState {
  kind: GrabKind | null;
  node: number;
  /** Grab point in hand-local coordinates at grab time (node grabs). */
  readonly offset: Vector3;
  /** Node under reach (not grabbing), −1 if none; for the highlight marker. */
  hover: number;
  /** World position of the hovered / held node (valid when hover ≥ 0 or kind is pin/pull). */
  readonly marker: Vector3;
  prevGrip: boolean;
  prevTrigger: boolean;
  /** Crease grab: the other nodes this hand's grip holds, their count, and their hand-local offsets (xyz each). */
  readonly patch: Int32Array;
  patchCount: number;
  readonly patchOffsets: Float64Array;
}

const vA = new Vector3();
const vB = new Vector3();
const vC = new Vector3();
const mA = new Matrix4();
const mB = new Matrix4();
const qA = new Quaternion();

/** Uniform scale of a similarity transform (length of its first column). */
export function uniformScale(m: Matrix4): number {
  const e = m.elements;
  return Math.hypot(e[0], e[1], e[2]);
}

/**
 * Index of the node nearest to `pointWorld` within `radius` (world units), or −1. `worldToPattern` is the inverse
 * of the full pattern → world matrix (a similarity), `patternPerWorld` its length ratio: the search runs in the
 * pattern frame so no node is transformed. `skip` is a node to leave out (the other hand's).
 */
export function nearestNode(
  positions: ArrayLike<number>,
  nodeCount: number,
  worldToPattern: Matrix4,
  patternPerWorld: number,
  pointWorld: Vector3,
  radius: number,
  skip = -1,
): number {
  const p = vC.copy(pointWorld).applyMatrix4(worldToPattern);
  const r = radius * patternPerWorld;
  let best = -1;
  let bestD2 = r * r;
  for (let i = 0; i < nodeCount; i++) {
    if (i === skip) continue;
    const dx = positions[3 * i] - p.x;
    const dy = positions[3 * i + 1] - p.y;
    const dz = positions[3 * i + 2] - p.z;
    const d2 = dx * dx + dy * dy + dz * dz;
    if (d2 <= bestD2) {
      bestD2 = d2;
      best = i;
    }
  }
  return best;
}

/** Hand-local offset of a world point at grab time: inv(pose) · point. */
export function grabOffset(pose: Matrix4, pointWorld: Vector3, out: Vector3): Vector3 {
  return out.copy(pointWorld).applyMatrix4(mA.copy(pose).invert());
}

/** Where a held node goes: pose · offset (world). */
export function heldTarget(pose: Matrix4, offset: Vector3, out: Vector3): Vector3 {
  return out.copy(offset).applyMatrix4(pose);
}

/**
 * Two-hand model transform: the transform that maps the hands' grab-time segment (a0→b0) onto the current one
 * (a→b) — translate the midpoint, rotate the direction, scale by the length ratio — applied after `start`.
 * The scale is clamped so the model's total scale stays within [MIN_MODEL_SCALE, MAX_MODEL_SCALE].
 */
export function twoHandTransform(a0: Vector3, b0: Vector3, a: Vector3, b: Vector3, start: Matrix4, out: Matrix4): Matrix4 {
  const d0 = vA.subVectors(b0, a0);
  const d = vB.subVectors(b, a);
  const l0 = d0.length();
  const l = d.length();
  if (l0 < 1e-6 || l < 1e-6) return out.copy(start);
  const s0 = uniformScale(start);
  const s = Math.min(MAX_MODEL_SCALE / s0, Math.max(MIN_MODEL_SCALE / s0, l / l0));
  qA.setFromUnitVectors(d0.multiplyScalar(1 / l0), d.multiplyScalar(1 / l));
  const mid0 = vA.addVectors(a0, b0).multiplyScalar(0.5);
  const mid = vB.addVectors(a, b).multiplyScalar(0.5);
  // out = T(mid) · R · S(s) · T(−mid0) · start
  mB.makeTranslation(-mid0.x, -mid0.y, -mid0.z);
  mA.makeRotationFromQuaternion(qA).scale(vC.set(s, s, s));
  mA.setPosition(mid.x, mid.y, mid.z);
  return out.multiplyMatrices(mA, mB).multiply(start);
}

export function createHandState(): HandState {
  return {
    kind: null,
    node: -1,
    offset: new Vector3(),
    hover: -1,
    marker: new Vector3(),
    prevGrip: false,
    prevTrigger: false,
    patch: new Int32Array(MAX_GRIP_PATCH),
    patchCount: 0,
    patchOffsets: new Float64Array(3 * MAX_GRIP_PATCH),
  };
}

/**
 * The per-frame decision for both hands. Keeps the grabs between frames; allocation-free per frame.
 */
export class GrabLogic {
  readonly hands: Record<HandId, HandState> = { left: createHandState(), right: createHandState() };
  reach = REACH_RADIUS_M;
  pullStiffness = PULL_STIFFNESS;
  private readonly full = new Matrix4();
  private readonly fullInv = new Matrix4();
  /** One-hand carry: hand-local model transform, inv(H0)·M0. */
  private readonly carryLocal = new Matrix4();
  private carrier: HandId | null = null;
  /** Two-hand carry: grab-time hand points and model transform. */
  private twoHand = false;
  private readonly a0 = new Vector3();
  private readonly b0 = new Vector3();
  private readonly start = new Matrix4();
  private readonly target = new Vector3();
  private readonly pa = new Vector3();
  private readonly pb = new Vector3();
  /** The crease the two hands hold between them (model crease index), −1 for none; `creaseCheck`: a node grab began. */
  private crease = -1;
  private creaseCheck = false;
  private readonly xyz: [number, number, number] = [0, 0, 0];

  update(input: Record<HandId, HandInput>, scene: GrabScene, fx: GrabEffects): void {
    // 1. Releases first, so a hand that lets go and the other that grabs in one frame see a consistent state.
    for (const id of HAND_IDS) {
      const h = this.hands[id];
      const inp = input[id];
      const grip = inp.connected && inp.grip;
      const trig = inp.connected && inp.trigger;
      const kind = h.kind;
      if (kind === null || (kind === 'pull' ? trig : grip)) continue;
      this.release(id, fx);
      fx.released?.(id, kind);
    }
    // 2. Model carry from the hands that hold it (before node targets, which go through the new transform).
    this.carry(input, scene);
    this.full.multiplyMatrices(scene.modelTransform, scene.patternToWorld);
    this.fullInv.copy(this.full).invert();
    const patternPerWorld = 1 / uniformScale(this.full);
    // 3. Hover, new grabs, held targets.
    for (const id of HAND_IDS) {
      const h = this.hands[id];
      const inp = input[id];
      const grip = inp.connected && inp.grip;
      const trig = inp.connected && inp.trigger;
      const other = this.hands[id === 'left' ? 'right' : 'left'];
      const otherNode = other.kind === 'pin' || other.kind === 'pull' ? other.node : -1;
      h.hover = -1;
      if (h.kind === null && inp.connected && scene.positions) {
        vA.setFromMatrixPosition(inp.pose);
        h.hover = nearestNode(scene.positions, scene.nodeCount, this.fullInv, patternPerWorld, vA, this.reach, otherNode);
        if (h.hover >= 0) this.nodeWorld(scene, h.hover, h.marker);
      }
      if (h.kind === null && grip && !h.prevGrip) {
        if (h.hover >= 0) this.grabNode(id, 'pin', inp.pose, fx);
        else this.grabModel(id, input, scene, fx);
      } else if (h.kind === null && trig && !h.prevTrigger && h.hover >= 0) {
        this.grabNode(id, 'pull', inp.pose, fx);
      }
      if ((h.kind === 'pin' || h.kind === 'pull') && h.node < scene.nodeCount) {
        heldTarget(inp.pose, h.offset, h.marker);
        this.target.copy(h.marker).applyMatrix4(this.fullInv);
        fx.pin(h.node, [this.target.x, this.target.y, this.target.z], h.kind === 'pull' ? this.pullStiffness : undefined);
      }
      h.prevGrip = grip;
      h.prevTrigger = trig;
    }
    // 4. Crease grab: both hands on nodes either side of a crease hold a patch each, so turning them folds it.
    if (this.creaseCheck) {
      this.creaseCheck = false;
      this.beginCreaseGrab(input, scene, fx);
    }
    if (this.crease >= 0) for (const id of HAND_IDS) this.holdPatch(id, input[id].pose, fx);
  }

  /** The crease a crease grab holds (model crease index), −1 for none. */
  get activeCrease(): number {
    return this.crease;
  }

  private beginCreaseGrab(input: Record<HandId, HandInput>, scene: GrabScene, fx: GrabEffects): void {
    const l = this.hands.left;
    const r = this.hands.right;
    const m = scene.model;
    const nodeGrab = (h: HandState) => (h.kind === 'pin' || h.kind === 'pull') && h.node >= 0 && h.node < scene.nodeCount;
    if (this.crease >= 0 || !m || !scene.positions || !nodeGrab(l) || !nodeGrab(r) || m.nodeCount !== scene.nodeCount) return;
    const c = separatingCrease(m, l.node, r.node);
    if (c < 0) return;
    this.crease = c;
    for (const id of HAND_IDS) {
      const h = this.hands[id];
      h.patchCount = gripPatch(m, h.node, c, h.patch);
      mA.copy(input[id].pose).invert();
      for (let q = 0; q < h.patchCount; q++) {
        this.nodeWorld(scene, h.patch[q], vA).applyMatrix4(mA);
        vA.toArray(h.patchOffsets, 3 * q);
      }
    }
    fx.creaseGrab?.(c);
  }

  /** Pins a hand's grip patch where the hand has carried it (same stiffness as its own grab). */
  private holdPatch(id: HandId, pose: Matrix4, fx: GrabEffects): void {
    const h = this.hands[id];
    const k = h.kind === 'pull' ? this.pullStiffness : undefined;
    for (let q = 0; q < h.patchCount; q++) {
      vA.fromArray(h.patchOffsets, 3 * q).applyMatrix4(pose).applyMatrix4(this.fullInv);
      vA.toArray(this.xyz);
      fx.pin(h.patch[q], this.xyz, k);
    }
  }

  private endCreaseGrab(fx: GrabEffects): void {
    if (this.crease < 0) return;
    this.crease = -1;
    for (const id of HAND_IDS) {
      const h = this.hands[id];
      for (let q = 0; q < h.patchCount; q++) fx.unpin(h.patch[q]);
      h.patchCount = 0;
    }
    fx.creaseGrab?.(-1);
  }

  /** Lets go of everything (session end, model change). */
  releaseAll(fx: GrabEffects): void {
    for (const id of HAND_IDS) this.release(id, fx);
  }

  /** Which grab a hand holds, for stats and tests. */
  describe(id: HandId): { kind: GrabKind | null; node: number; hover: number } {
    const h = this.hands[id];
    return { kind: h.kind, node: h.kind === 'pin' || h.kind === 'pull' ? h.node : -1, hover: h.hover };
  }

  private grabNode(id: HandId, kind: 'pin' | 'pull', pose: Matrix4, fx: GrabEffects): void {
    const h = this.hands[id];
    h.kind = kind;
    h.node = h.hover;
    grabOffset(pose, h.marker, h.offset);
    h.hover = -1;
    this.creaseCheck = true;
    fx.pulse(id);
  }

  private grabModel(id: HandId, input: Record<HandId, HandInput>, scene: GrabScene, fx: GrabEffects): void {
    const h = this.hands[id];
    h.kind = 'model';
    h.node = -1;
    const other = id === 'left' ? 'right' : 'left';
    if (this.hands[other].kind === 'model') this.beginTwoHand(input, scene);
    else this.beginCarry(id, input[id].pose, scene);
    fx.pulse(id);
  }

  private release(id: HandId, fx: GrabEffects): void {
    const h = this.hands[id];
    if (h.kind === 'pin' || h.kind === 'pull') {
      this.endCreaseGrab(fx);
      fx.unpin(h.node);
    }
    const wasModel = h.kind === 'model';
    h.kind = null;
    h.node = -1;
    if (!wasModel) return;
    if (this.twoHand) {
      // The other hand keeps carrying from where the model is now.
      this.twoHand = false;
      const other = id === 'left' ? 'right' : 'left';
      this.carrier = other;
      this.pendingRebase = true;
    } else if (this.carrier === id) {
      this.carrier = null;
    }
  }

  private pendingRebase = false;

  private beginCarry(id: HandId, pose: Matrix4, scene: GrabScene): void {
    this.carrier = id;
    this.twoHand = false;
    this.carryLocal.copy(pose).invert().multiply(scene.modelTransform);
  }

  private beginTwoHand(input: Record<HandId, HandInput>, scene: GrabScene): void {
    this.twoHand = true;
    this.carrier = null;
    this.a0.setFromMatrixPosition(input.left.pose);
    this.b0.setFromMatrixPosition(input.right.pose);
    this.start.copy(scene.modelTransform);
  }

  private carry(input: Record<HandId, HandInput>, scene: GrabScene): void {
    if (this.twoHand) {
      this.pa.setFromMatrixPosition(input.left.pose);
      this.pb.setFromMatrixPosition(input.right.pose);
      twoHandTransform(this.a0, this.b0, this.pa, this.pb, this.start, scene.modelTransform);
      return;
    }
    if (!this.carrier) return;
    const pose = input[this.carrier].pose;
    if (this.pendingRebase) {
      this.pendingRebase = false;
      this.beginCarry(this.carrier, pose, scene);
    }
    scene.modelTransform.multiplyMatrices(pose, this.carryLocal);
  }

  /** World position of node i from the last read-back. */
  private nodeWorld(scene: GrabScene, i: number, out: Vector3): Vector3 {
    const p = scene.positions!;
    return out.set(p[3 * i], p[3 * i + 1], p[3 * i + 2]).applyMatrix4(this.full);
  }
}
