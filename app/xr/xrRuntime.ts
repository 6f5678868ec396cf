// The imperative side of immersive mode, outside React: per XR frame it reads both hands (controllers or
// tracked hands) from the XRFrame, runs the grab logic, turns held nodes into pins on the simulation, and
// sizes the solver's steps per frame to the session's frame budget. Session start/end move the sheet to
// table height and back, and restore the desktop settings, so leaving XR returns to the view as it was.
import { Matrix4, Quaternion, Vector3 } from 'three';
import type { OrigamiModel } from '../model/types.ts';
import { stepsFollowFrameTime } from '../engine/autoSteps.ts';
import { appEngine } from '../scene/engineContext.tsx';
import { patternToWorld } from '../display/worldFrame.ts';
import { useOrigami } from '../store.ts';
import { useHighlight } from '../ui/highlightStore.ts';
import { arPlacement } from './arPlacement.ts';
import { GrabLogic, HAND_IDS, type GrabEffects, type GrabKind, type HandId, type HandInput } from './grabLogic.ts';
import { modelTransform, resetModelTransform } from './modelTransform.ts';
import { panelProbe, type PanelStats } from './panelProbe.ts';
import { StepBudget } from './stepBudget.ts';

/** Where the sheet's centre sits in XR (local-floor metres): table height, 40 cm in front of a standing user. */
export const XR_PLACEMENT: readonly [number, number, number] = [0, 1.1, -0.4];
/** How often node positions are read back (async) for reach tests and the highlight, ms. */
const READ_MS = 80;
/** A pinch counts once the thumb and index tips are this close (m) — used when the hand has no pinch button. */
const PINCH_CLOSE_M = 0.02;
const DEFAULT_RATE_HZ = 72;

export interface XrHandStats {
  connected: boolean;
  mode: 'controller' | 'hand' | null;
  kind: GrabKind | null;
  node: number;
  hover: number;
  /** World position of the grab point. */
  point: [number, number, number];
}

export interface XrStats {
  presenting: boolean;
  /** Solver steps per frame chosen by the frame-budget controller (the store's stepsPerFrame while in XR). */
  stepsPerFrame: number;
  budgetMs: number;
  /** Frame intervals since the display rate was last set, and those longer than budgetMs. */
  budgetFrames: number;
  overBudgetFrames: number;
  meanFrameMs: number | null;
  /** Views in the last viewer pose (2 = stereo), their eyes, and the viewports three.js drew them into. */
  views: number;
  eyes: string[];
  viewports: [number, number, number, number][];
  framebuffer: [number, number] | null;
  frames: number;
  hapticPulses: number;
  hands: Record<HandId, XrHandStats>;
  modelTransform: number[];
  /** The store's placement (world position of the sheet's centre). */
  placement: [number, number, number];
  /** immersive-ar placing: places done, each controller's reticle (hit point) or null. */
  ar: ReturnType<typeof arPlacement.stats>;
  /** The in-headset panel as laid out (XrPanel.tsx); null when it is not shown. */
  panel: PanelStats | null;
  /** The two-hand crease grab: the crease held (model index, FOLD edge) and the nodes each grip holds; null when none. */
  creaseGrab: { crease: number; edge: number; held: Record<HandId, number[]> } | null;
  /** The FOLD edge the highlight store shows for a crease grab (what CreaseHighlight draws), or null. */
  highlightEdge: number | null;
}

type Haptic = { pulse?: (value: number, duration: number) => Promise<boolean> };

class XrRuntime {
  readonly grab = new GrabLogic();
  readonly budget = new StepBudget();
  presenting = false;
  /** Called when a hand lets go of a node ('pin', 'pull') or the model ('model'): app/ui/undo.ts records a step. */
  onGrabEnd: ((kind: GrabKind) => void) | null = null;
  private readonly inputs: Record<HandId, HandInput> = {
    left: { connected: false, pose: new Matrix4(), grip: false, trigger: false },
    right: { connected: false, pose: new Matrix4(), grip: false, trigger: false },
  };
  private readonly modes: Record<HandId, 'controller' | 'hand' | null> = { left: null, right: null };
  private readonly sources: Record<HandId, XRInputSource | null> = { left: null, right: null };
  private readonly p2w = new Matrix4();
  private positions: Float64Array | null = null;
  private positionsModel: OrigamiModel | null = null;
  private reading = false;
  private lastRead = 0;
  private lastFrame = 0;
  private budgetMs = 1000 / DEFAULT_RATE_HZ;
  /** Frame intervals measured since the budget was last set, and how many of them took longer than it. */
  private budgetFrames = 0;
  private overBudgetFrames = 0;
  private saved: { placement: readonly [number, number, number]; steps: number } | null = null;
  private views = 0;
  private readonly eyes: string[] = [];
  private readonly viewports: [number, number, number, number][] = [];
  private framebuffer: [number, number] | null = null;
  private frames = 0;
  private hapticPulses = 0;
  private readonly vA = new Vector3();
  private readonly vB = new Vector3();
  private readonly q = new Quaternion();
  private readonly one = new Vector3(1, 1, 1);

  private readonly effects: GrabEffects = {
    pin: (node, xyz, stiffness) => appEngine().pin(node, xyz, stiffness),
    unpin: (node) => {
      const m = appEngine().currentModel;
      if (m && node >= 0 && node < m.nodeCount) appEngine().unpin(node);
    },
    released: (_hand, kind) => this.onGrabEnd?.(kind),
    // The held crease is highlighted like a hovered one (CreaseHighlight), by its FOLD edge.
    creaseGrab: (c) => {
      const m = appEngine().currentModel;
      useHighlight.getState().setActive(c >= 0 && m ? m.creaseEdge[c] : null);
    },
    pulse: (hand) => {
      this.hapticPulses++;
      const act = this.sources[hand]?.gamepad?.hapticActuators?.[0] as Haptic | undefined;
      try {
        void act?.pulse?.(0.6, 40)?.catch?.(() => undefined);
      } catch {
        // Haptics are feedback only; a runtime without them is fine.
      }
    },
  };

  sessionStarted(session: XRSession): void {
    const s = useOrigami.getState();
    this.saved = { placement: s.placement, steps: s.stepsPerFrame };
    this.presenting = true;
    this.frames = 0;
    this.lastFrame = 0;
    resetModelTransform();
    s.setPlacement(XR_PLACEMENT);
    this.budget.reset(s.stepsPerFrame);
    this.setBudget(session.frameRate);
    // The runtime may switch the display rate mid-session (updateTargetFrameRate, or on its own).
    session.addEventListener('frameratechange', () => {
      if (this.presenting) this.setBudget(session.frameRate);
    });
    this.positions = null;
  }

  /** The frame budget for a display rate (Hz; the default when unknown); restarts the over-budget count. */
  private setBudget(rate: number | undefined): void {
    this.budgetMs = 1000 / (rate && rate > 0 ? rate : DEFAULT_RATE_HZ);
    this.budgetFrames = 0;
    this.overBudgetFrames = 0;
  }

  sessionEnded(): void {
    this.grab.releaseAll(this.effects);
    this.presenting = false;
    resetModelTransform();
    const s = useOrigami.getState();
    if (this.saved) {
      s.setPlacement(this.saved.placement);
      s.setStepsPerFrame(this.saved.steps);
    }
    this.saved = null;
    for (const id of HAND_IDS) {
      this.inputs[id].connected = false;
      this.sources[id] = null;
      this.modes[id] = null;
    }
  }

  /** Once per XR frame, before the solver steps (so this frame's pins are in). */
  frame(frame: XRFrame, ref: XRReferenceSpace | null, eyeCameras?: readonly { viewport?: { x: number; y: number; z: number; w: number } }[]): void {
    if (!ref) return;
    this.viewports.length = 0;
    for (const c of eyeCameras ?? []) if (c.viewport) this.viewports.push([c.viewport.x, c.viewport.y, c.viewport.z, c.viewport.w]);
    const now = performance.now();
    if (this.lastFrame > 0) {
      this.budgetFrames++;
      if (now - this.lastFrame > this.budgetMs) this.overBudgetFrames++;
      // The worker's steps cost no frame time: the budget leaves its cap alone (stepsFollowFrameTime says why).
      const s = useOrigami.getState();
      s.setStepsPerFrame(this.budget.follow(now - this.lastFrame, this.budgetMs, s.stepsPerFrame, stepsFollowFrameTime(s.solver)));
    }
    this.lastFrame = now;
    this.frames++;
    this.readViews(frame, ref);
    this.readHands(frame, ref);

    const model = appEngine().currentModel;
    if (!model) return;
    if (model !== this.positionsModel) {
      // A new pattern: old node indices mean nothing now.
      this.grab.releaseAll(this.effects);
      this.positions = null;
      this.positionsModel = model;
      this.lastRead = 0;
    }
    this.refreshPositions(model, now);
    patternToWorld(model, this.p2w, useOrigami.getState().placement);
    this.grab.update(
      this.inputs,
      { positions: this.positions, nodeCount: model.nodeCount, patternToWorld: this.p2w, modelTransform, model },
      this.effects,
    );
  }

  stats(): XrStats {
    const hands = {} as Record<HandId, XrHandStats>;
    for (const id of HAND_IDS) {
      const d = this.grab.describe(id);
      const p = this.vA.setFromMatrixPosition(this.inputs[id].pose);
      hands[id] = { connected: this.inputs[id].connected, mode: this.modes[id], ...d, point: [p.x, p.y, p.z] };
    }
    return {
      presenting: this.presenting,
      stepsPerFrame: this.presenting ? useOrigami.getState().stepsPerFrame : 0,
      budgetMs: this.budgetMs,
      budgetFrames: this.budgetFrames,
      overBudgetFrames: this.overBudgetFrames,
      meanFrameMs: Number.isFinite(this.budget.lastMeanMs) ? this.budget.lastMeanMs : null,
      views: this.views,
      eyes: [...this.eyes],
      viewports: this.viewports.map((v) => [...v] as [number, number, number, number]),
      framebuffer: this.framebuffer,
      frames: this.frames,
      hapticPulses: this.hapticPulses,
      hands,
      modelTransform: Array.from(modelTransform.elements),
      placement: [...useOrigami.getState().placement] as [number, number, number],
      ar: arPlacement.stats(),
      panel: panelProbe.describe?.() ?? null,
      creaseGrab: this.creaseGrabStats(),
      highlightEdge: useHighlight.getState().active,
    };
  }

  private creaseGrabStats(): XrStats['creaseGrab'] {
    const c = this.grab.activeCrease;
    const m = appEngine().currentModel;
    if (c < 0 || !m) return null;
    const held = {} as Record<HandId, number[]>;
    for (const id of HAND_IDS) {
      const h = this.grab.hands[id];
      held[id] = [h.node, ...Array.from(h.patch.subarray(0, h.patchCount))];
    }
    return { crease: c, edge: m.creaseEdge[c], held };
  }

  private readViews(frame: XRFrame, ref: XRReferenceSpace): void {
    const pose = frame.getViewerPose(ref);
    const views = pose?.views ?? [];
    this.views = views.length;
    this.eyes.length = 0;
    for (const v of views) this.eyes.push(v.eye);
    const layer = frame.session.renderState.baseLayer;
    this.framebuffer = layer ? [layer.framebufferWidth, layer.framebufferHeight] : null;
  }

  private readHands(frame: XRFrame, ref: XRReferenceSpace): void {
    for (const id of HAND_IDS) {
      this.inputs[id].connected = false;
      this.sources[id] = null;
      this.modes[id] = null;
    }
    for (const src of frame.session.inputSources) {
      const id = src.handedness;
      if (id !== 'left' && id !== 'right') continue;
      const inp = this.inputs[id];
      if (src.hand) {
        if (!this.readTrackedHand(frame, ref, src, inp)) continue;
        this.modes[id] = 'hand';
      } else {
        const pose = frame.getPose(src.targetRaySpace, ref);
        if (!pose) continue;
        inp.pose.fromArray(pose.transform.matrix);
        const b = src.gamepad?.buttons;
        inp.trigger = (b?.[0]?.value ?? 0) > 0.5;
        inp.grip = (b?.[1]?.value ?? 0) > 0.5;
        this.modes[id] = 'controller';
      }
      inp.connected = true;
      this.sources[id] = src;
    }
  }

  /** A tracked hand: the grab point is between thumb and index tips; a pinch acts as a grip. */
  private readTrackedHand(frame: XRFrame, ref: XRReferenceSpace, src: XRInputSource, inp: HandInput): boolean {
    const hand = src.hand!;
    const thumb = hand.get('thumb-tip');
    const index = hand.get('index-finger-tip');
    const wrist = hand.get('wrist');
    const getJoint = frame.getJointPose?.bind(frame);
    const tp = thumb && getJoint ? getJoint(thumb, ref) : undefined;
    const ip = index && getJoint ? getJoint(index, ref) : undefined;
    const wp = wrist && getJoint ? getJoint(wrist, ref) : undefined;
    if (!tp || !ip) return false;
    const t = tp.transform.position;
    const i = ip.transform.position;
    this.vA.set((t.x + i.x) / 2, (t.y + i.y) / 2, (t.z + i.z) / 2);
    const o = (wp ?? ip).transform.orientation;
    this.q.set(o.x, o.y, o.z, o.w);
    inp.pose.compose(this.vA, this.q, this.one);
    const button = src.gamepad?.buttons?.[0];
    const gap = this.vB.set(t.x - i.x, t.y - i.y, t.z - i.z).length();
    inp.grip = button ? button.value > 0.5 : gap < PINCH_CLOSE_M;
    inp.trigger = false;
    return true;
  }

  /** Async read-back, throttled; the grab logic works on the latest one that arrived. */
  private refreshPositions(model: OrigamiModel, now: number): void {
    if (this.reading || now - this.lastRead < READ_MS) return;
    this.reading = true;
    this.lastRead = now;
    appEngine().positions().then(
      (p) => {
        this.reading = false;
        if (model !== appEngine().currentModel) return;
        if (!this.positions || this.positions.length !== 3 * p.length) this.positions = new Float64Array(3 * p.length);
        const out = this.positions;
        for (let k = 0; k < p.length; k++) {
          out[3 * k] = p[k][0];
          out[3 * k + 1] = p[k][1];
          out[3 * k + 2] = p[k][2];
        }
      },
      () => {
        this.reading = false;
      },
    );
  }
}

/** The app's one XR runtime. */
export const xrRuntime = new XrRuntime();
