// Desktop view settings that only the view cares about (not the solver, not the API's contract): which crease
// types are drawn, the strain colour scale, automatic steps per frame, a re-centre request counter, the camera's
// direction preset and auto-rotation, the paper's two colours, and why the app started on the solver it did.
import { create } from 'zustand';
import type { Assignment } from '../fold/types.ts';
import { checkHexColor, PAPER_BACK_HEX, PAPER_FRONT_HEX } from '../model/paperColors.ts';
import { VIEW_PRESETS, type ViewPreset } from '../engine/framing.ts';
import type { SolverChoice } from '../store.ts';

/** Full red at this strain (|Δl|/l0) unless the user sets another clip; the paper's display saturates at ~1 %. */
export const DEFAULT_STRAIN_CLIP = 0.01;

export interface ViewState {
  lineVisible: Record<Assignment, boolean>;
  strainClip: number;
  autoSteps: boolean;
  /** Bumped by the re-centre button; the camera framing re-runs on each change. */
  recenterTick: number;
  pasteOpen: boolean;
  /** Left-drag on the paper: 'pull' grabs the nearest node (shift-drag moves the camera), 'orbit' always moves the camera. */
  mouseMode: 'pull' | 'orbit';
  /** Set once at startup when a rule (not the user) picked the solver: shown while that solver runs. */
  solverHint: { solver: SolverChoice; text: string } | null;
  /** The direction the camera frames the model from (framing.ts VIEW_PRESETS); re-centre uses it too. */
  viewPreset: ViewPreset;
  /** OrbitControls auto-rotation about the vertical, and its speed (OrbitControls units: 1 = a turn in ~1 min at 60 fps). */
  autoRotate: boolean;
  autoRotateSpeed: number;
  /** The paper's front and back colours, sRGB '#rrggbb' (the GLB export uses them too). */
  paperFront: string;
  paperBack: string;
  setSolverHint(h: { solver: SolverChoice; text: string } | null): void;
  /** Frames the current shape from the preset's direction (a re-centre from there). */
  setViewPreset(p: ViewPreset): void;
  setAutoRotate(on: boolean): void;
  setAutoRotateSpeed(v: number): void;
  setPaperColors(c: { front?: string; back?: string }): void;
  setMouseMode(m: 'pull' | 'orbit'): void;
  setPasteOpen(open: boolean): void;
  setLineVisible(a: Assignment, on: boolean): void;
  setStrainClip(v: number): void;
  setAutoSteps(on: boolean): void;
  recenter(): void;
}

export const useView = create<ViewState>()((set, get) => ({
  lineVisible: { M: true, V: true, B: true, C: true, U: true, F: true, J: true },
  strainClip: DEFAULT_STRAIN_CLIP,
  autoSteps: false,
  recenterTick: 0,
  pasteOpen: false,
  mouseMode: 'pull',
  solverHint: null,
  viewPreset: 'default',
  autoRotate: false,
  autoRotateSpeed: 2,
  paperFront: PAPER_FRONT_HEX,
  paperBack: PAPER_BACK_HEX,
  setSolverHint: (h) => set({ solverHint: h }),
  setViewPreset: (p) => {
    if (!Object.hasOwn(VIEW_PRESETS, p)) {
      throw new Error(`view preset must be one of ${Object.keys(VIEW_PRESETS).join(', ')}, got ${JSON.stringify(p)}`);
    }
    set({ viewPreset: p, recenterTick: get().recenterTick + 1 });
  },
  setAutoRotate: (on) => set({ autoRotate: on }),
  setAutoRotateSpeed: (v) => {
    if (!Number.isFinite(v)) throw new Error(`auto-rotate speed must be a finite number, got ${String(v)}`);
    set({ autoRotateSpeed: v });
  },
  setPaperColors: (c) => {
    const front = c.front === undefined ? get().paperFront : checkHexColor(c.front, 'the paper front colour').toLowerCase();
    const back = c.back === undefined ? get().paperBack : checkHexColor(c.back, 'the paper back colour').toLowerCase();
    set({ paperFront: front, paperBack: back });
  },
  setMouseMode: (m) => set({ mouseMode: m }),
  setPasteOpen: (open) => set({ pasteOpen: open }),
  setLineVisible: (a, on) => {
    if (get().lineVisible[a] !== on) set({ lineVisible: { ...get().lineVisible, [a]: on } });
  },
  setStrainClip: (v) => {
    if (!(v > 0) || !Number.isFinite(v)) throw new Error(`strain clip must be a positive number, got ${String(v)}`);
    set({ strainClip: v });
  },
  setAutoSteps: (on) => set({ autoSteps: on }),
  recenter: () => set({ recenterTick: get().recenterTick + 1 }),
}));
