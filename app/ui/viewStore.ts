// Desktop view settings that only the view cares about (not the solver, not the API's contract): which crease
// types are drawn, the strain colour scale, automatic steps per frame, a re-centre request counter, and why the app
// started on the solver it did.
import { create } from 'zustand';
import type { Assignment } from '../fold/types';
import type { SolverChoice } from '../store';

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
  setSolverHint(h: { solver: SolverChoice; text: string } | null): void;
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
  setSolverHint: (h) => set({ solverHint: h }),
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
