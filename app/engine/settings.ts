// The engine's port to the app's settings: the fields it reads and the setters it calls. The zustand store
// (app/store.ts) satisfies it as it is; node tests pass a plain object. Read with get(), never per-frame subscribed.
import type { CreasePattern, PatternFormat } from '../fold/types.ts';
import type { PlasticityOptions } from '../model/plasticity.ts';
import type { OrigamiModel, SolverParams } from '../model/types.ts';
import type { SolverId } from './solvers.ts';

/** Self-contact (app/model/contact.ts): the paper never passes through itself. */
export interface ContactSetting {
  enabled: boolean;
  /** Paper thickness as a fraction of the sheet's largest side (the solver's internal unit). */
  thickness: number;
}

export interface LoadedPattern {
  /** Example id, or null for a pattern given as text (API load, file drop). */
  id: string | null;
  name: string;
  /** The file's format (what its coordinates' units are: app/fold/dimensions.ts). */
  format?: PatternFormat;
  pattern: CreasePattern;
  model: OrigamiModel;
  warnings: string[];
}

export interface ImportStatus {
  name: string;
  stage: string;
  /** 0 … 100. */
  percent: number;
}

/** What the engine reads of the settings. */
export interface EngineSettings {
  foldPercent: number;
  params: SolverParams;
  contact: ContactSetting;
  paused: boolean;
  solver: SolverId;
  strain: boolean;
  stepsPerFrame: number;
  current: LoadedPattern | null;
  lastError: string | null;
  plasticity: PlasticityOptions;
  setError(message: string | null): void;
  setSolver(s: SolverId): void;
  setPaused(paused: boolean): void;
  setCurrent(c: LoadedPattern): void;
  setImporting(i: ImportStatus | null): void;
}

/** A settings store: zustand's getState/subscribe shape. */
export interface SettingsStore<S extends EngineSettings = EngineSettings> {
  getState(): S;
  subscribe(listener: (next: S, prev: S) => void): () => void;
}
