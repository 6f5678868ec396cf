// App state that React shows and the panel edits. Deliberately small: node positions NEVER go through
// React or this store (they live in the solver and its position texture); the per-frame loop reads this
// with getState() and never subscribes.
import { create } from 'zustand';
import { MAX_STEPS_PER_FRAME } from './model/paramSpec.ts';
import { defaultThickness } from './model/contact.ts';
import { checkPlasticity, PLASTICITY_OFF, type PlasticityOptions } from './model/plasticity.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type SolverParams } from './model/types.ts';
import type { ContactSetting, ImportStatus, LoadedPattern } from './engine/settings.ts';
import { DEFAULT_STEPS_PER_FRAME, HARDWARE_DEFAULT, type SolverId } from './engine/solvers.ts';

export type { ContactSetting, ImportStatus, LoadedPattern };

/** Ids of the solver registry (app/engine/solvers.ts SOLVERS: the menu, the API and the driver all read it). */
export type SolverChoice = SolverId;
/** Each choice's default steps per frame, from its backend (app/engine/solvers.ts BACKENDS). */
export { DEFAULT_STEPS_PER_FRAME };

/**
 * Contact off, 0.5 % of the sheet (0.75 mm on a 15 cm square) until a pattern loads: then each load sets the
 * model's `defaultThickness` (a quarter mean bar, at most 0.5 %), until a thickness is set (panel or API).
 */
export const DEFAULT_CONTACT: Readonly<ContactSetting> = Object.freeze({ enabled: false, thickness: 0.005 });

/** The thickness range the panel and the API accept: below 1e-4 the step bound crawls, above 5 % it is a board. */
export const THICKNESS_RANGE: readonly [number, number] = [1e-4, 0.05];

/** The thickness a load gives the contact setting: the model's default, within THICKNESS_RANGE. */
export function modelThickness(model: OrigamiModel): number {
  return Math.min(THICKNESS_RANGE[1], Math.max(THICKNESS_RANGE[0], defaultThickness(model)));
}

export interface OrigamiState {
  foldPercent: number;
  params: SolverParams;
  contact: ContactSetting;
  /** Whether a thickness was set (panel or API): loads then keep it instead of the model's default. */
  thicknessChosen: boolean;
  paused: boolean;
  solver: SolverChoice;
  strain: boolean;
  /** How the sheet folds: to the pattern's fold percent, or by hand (the solver's side of 'hand' is elsewhere). */
  foldMode: FoldMode;
  /** Solver steps per rendered frame. */
  stepsPerFrame: number;
  current: LoadedPattern | null;
  /** Plain-words message of the last import or solver failure; null once dismissed or after a good load. */
  lastError: string | null;
  /** World position (metres, y-up) of the sheet's centre: origin on the desktop, table height in XR. */
  placement: readonly [number, number, number];
  /** An import running off the main thread (Engine.loadAsync): what, which stage, how far; null when none. */
  importing: ImportStatus | null;
  /** Plastic creases (app/model/plasticity.ts): mode 'off' (default), 'pattern' or 'hand', and the yield angle. */
  plasticity: PlasticityOptions;

  setFoldPercent(p: number): void;
  /** Throws on bad options (checkPlasticity); mode 'off' keeps the last yield angle when none is given. */
  setPlasticity(p: PlasticityOptions): void;
  setParams(p: Partial<SolverParams>): void;
  /** Throws (naming the field) on a non-boolean `enabled` or a thickness outside THICKNESS_RANGE. */
  setContact(c: Partial<ContactSetting>): void;
  setPaused(paused: boolean): void;
  setSolver(s: SolverChoice): void;
  setStrain(on: boolean): void;
  setFoldMode(m: FoldMode): void;
  setStepsPerFrame(n: number): void;
  setCurrent(c: LoadedPattern): void;
  setError(message: string | null): void;
  setPlacement(p: readonly [number, number, number]): void;
  setImporting(i: ImportStatus | null): void;
}

export type FoldMode = 'pattern' | 'hand';


/**
 * The material the app starts with: the model's DEFAULT_PARAMS (the paper's, ζ 0.45) with the explicit mode's
 * damping lowered to ζ 0.1, measured in docs/DAMPING.md (bench/dampingSweep.ts): ζ 0.45 over-damps the folding
 * mode (the damping scales with the bars' stiffness, not the creases'); 0.1 reaches 1e-3 in 5.6× fewer steps on
 * the 10×10 Miura (7,530 vs 42,350) and 4.5× on the crane, ringing back past 1e-2 by at most 1.9e-2 panel lengths
 * (the Miura; the crane not at all); below 0.1 the Miura rings visibly (ζ 0.05: 7.9e-2, 14 times) and is slower
 * again. Only the explicit solvers read ζ (FIRE and heavy ball ignore it).
 */
export const APP_DEFAULT_PARAMS: Readonly<SolverParams> = Object.freeze({ ...DEFAULT_PARAMS, damping: 0.1 });

export function clampFoldPercent(p: number): number {
  if (!Number.isFinite(p)) throw new Error(`fold percent must be a finite number, got ${String(p)}`);
  return Math.max(-100, Math.min(100, p));
}

export const useOrigami = create<OrigamiState>()((set, get) => ({
  foldPercent: 0,
  params: { ...APP_DEFAULT_PARAMS },
  contact: { ...DEFAULT_CONTACT },
  thicknessChosen: false,
  paused: false,
  // The explicit scheme stays the default: it animates (the fold, pulls and XR grabs move as a sheet would), and
  // with ζ 0.1 it settles the 10×10 Miura in ~7.5k steps (~40 frames at 200 steps a frame). FIRE settles in
  // ~0.9k (docs/BENCHMARKS.md) but its path is not physical; it and heavy ball are one menu pick away.
  solver: HARDWARE_DEFAULT,
  strain: false,
  foldMode: 'pattern',
  stepsPerFrame: DEFAULT_STEPS_PER_FRAME[HARDWARE_DEFAULT],
  current: null,
  lastError: null,
  placement: [0, 0, 0],
  importing: null,
  plasticity: PLASTICITY_OFF,

  setFoldPercent: (p) => {
    const v = clampFoldPercent(p);
    if (v !== get().foldPercent) set({ foldPercent: v });
  },
  setPlasticity: (p) => {
    checkPlasticity(p);
    const old = get().plasticity;
    const yieldDeg = p.mode === 'off' && !(p.yieldDeg > 0 && p.yieldDeg <= 180) ? old.yieldDeg : p.yieldDeg;
    if (p.mode !== old.mode || yieldDeg !== old.yieldDeg) set({ plasticity: { mode: p.mode, yieldDeg } });
  },
  setParams: (p) => set({ params: { ...get().params, ...p } }),
  setContact: (c) => {
    const next = { ...get().contact, ...c };
    if (typeof next.enabled !== 'boolean') throw new Error(`contact.enabled must be true or false, got ${JSON.stringify(next.enabled)}`);
    const [lo, hi] = THICKNESS_RANGE;
    if (!(typeof next.thickness === 'number' && next.thickness >= lo && next.thickness <= hi)) {
      throw new Error(`contact.thickness must be a fraction of the sheet in ${lo} … ${hi}, got ${JSON.stringify(next.thickness)}`);
    }
    if (c.thickness !== undefined && !get().thicknessChosen) set({ thicknessChosen: true });
    const cur = get().contact;
    if (next.enabled !== cur.enabled || next.thickness !== cur.thickness) set({ contact: next });
  },
  setPaused: (paused) => {
    if (paused !== get().paused) set({ paused });
  },
  setSolver: (s) => {
    if (s !== get().solver) set({ solver: s, stepsPerFrame: DEFAULT_STEPS_PER_FRAME[s] });
  },
  setStrain: (on) => {
    if (on !== get().strain) set({ strain: on });
  },
  setFoldMode: (m) => {
    if (m !== 'pattern' && m !== 'hand') throw new Error(`fold mode must be 'pattern' or 'hand', got ${JSON.stringify(m)}`);
    if (m !== get().foldMode) set({ foldMode: m });
  },
  setStepsPerFrame: (n) => {
    const v = Math.max(0, Math.min(MAX_STEPS_PER_FRAME, Math.round(n)));
    if (v !== get().stepsPerFrame) set({ stepsPerFrame: v });
  },
  setCurrent: (c) => {
    const { contact, thicknessChosen } = get();
    const thickness = thicknessChosen ? contact.thickness : modelThickness(c.model);
    set({ current: c, lastError: null, ...(thickness !== contact.thickness ? { contact: { ...contact, thickness } } : {}) });
  },
  setError: (message) => set({ lastError: message }),
  setPlacement: (p) => {
    if (!p.every((v) => Number.isFinite(v))) throw new Error(`placement must be 3 finite numbers, got ${JSON.stringify(p)}`);
    set({ placement: [p[0], p[1], p[2]] });
  },
  setImporting: (i) => set({ importing: i }),
}));
