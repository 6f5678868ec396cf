// The app's undo/redo: snapshots of {fold percent, node positions, XR model placement} in a History, pushed when a
// grab or pull is released, a fold change ends (the XR slider's release, or FOLD_SETTLE_MS and two frames after the
// last change from anywhere else), and a model carry ends. Undo/redo put the solver in the snapshot's exact state
// (Engine.setState: positions bit-identical, zero velocity). A new pattern starts a new history at its rest state.
import { create } from 'zustand';
import type { OrigamiModel } from '../model/types.ts';
import { appEngine } from '../scene/engineContext.tsx';
import { useOrigami } from '../store.ts';
import { modelTransform } from '../xr/modelTransform.ts';
import { xrRuntime } from '../xr/xrRuntime.ts';
import { History } from './history.ts';

export type UndoKind = 'load' | 'grab' | 'fold' | 'placement';

export interface Snapshot {
  kind: UndoKind;
  model: OrigamiModel;
  foldPercent: number;
  /** xyz per node, internal frame (Engine.readState); null: leave the positions as they are. */
  positions: Float64Array | null;
  /** XR model carry/scale (column-major 4×4); restored only in a session. */
  modelTransform: number[];
}

/** A fold percent unchanged this long after its last change is one undo step (a slider drag is one, not dozens). */
export const FOLD_SETTLE_MS = 400;

const history = new History<Snapshot>(64);
let restoring = false;
let foldTimer: ReturnType<typeof setTimeout> | null = null;
let foldFrame: number | null = null;

/** Where the history stands: the cursor, the entries held, the kind of the current entry. */
export interface UndoState {
  index: number;
  size: number;
  canUndo: boolean;
  canRedo: boolean;
  last: UndoKind | null;
}

/** What the buttons show (and stats report): kept in step with the history. */
export const useUndo = create<UndoState>()(() => ({
  index: -1,
  size: 0,
  canUndo: false,
  canRedo: false,
  last: null,
}));

function publish(): void {
  useUndo.setState({
    index: history.index,
    size: history.size,
    canUndo: history.canUndo,
    canRedo: history.canRedo,
    last: history.current?.kind ?? null,
  });
}

function cancelFoldTimer(): void {
  if (foldTimer !== null) clearTimeout(foldTimer);
  if (foldFrame !== null) cancelAnimationFrame(foldFrame);
  foldTimer = null;
  foldFrame = null;
}

/**
 * Runs `f` once two animation frames have begun (a change in either cancels it): a fold set every frame is a drag
 * still moving, however slow the frames. Without window frames (node, an XR session's own loop) at once.
 */
function afterTwoFrames(f: () => void): void {
  if (typeof requestAnimationFrame !== 'function' || xrRuntime.presenting) return f();
  foldFrame = requestAnimationFrame(() => {
    foldFrame = requestAnimationFrame(() => {
      foldFrame = null;
      f();
    });
  });
}

/**
 * Records the state now as one undo step (async: the positions are read back). Nothing while a restore runs, or
 * when the pattern changed before the read came back.
 */
export async function recordUndo(kind: Exclude<UndoKind, 'load'>): Promise<void> {
  if (restoring) return;
  if (kind === 'fold') cancelFoldTimer();
  const model = appEngine().currentModel;
  if (!model) return;
  const foldPercent = useOrigami.getState().foldPercent;
  const transform = Array.from(modelTransform.elements);
  let positions: Float64Array | null = null;
  try {
    const r = await appEngine().readState('undo');
    if (r.model !== model) return;
    positions = r.positions;
  } catch {
    positions = null; // a solver that failed mid-read: the step still restores fold and placement
  }
  if (model !== appEngine().currentModel || history.current?.model !== model) return;
  // A fold step with no fold change since the last entry is the same step recorded twice: the settle timer and the
  // slider's release both record it when the release comes more than FOLD_SETTLE_MS after the change.
  if (kind === 'fold' && history.current.foldPercent === foldPercent) return;
  history.push({ kind, model, foldPercent, positions, modelTransform: transform });
  publish();
}

function restore(s: Snapshot): void {
  cancelFoldTimer();
  restoring = true;
  try {
    useOrigami.getState().setFoldPercent(s.foldPercent);
    if (s.positions && s.model === appEngine().currentModel) appEngine().setState(s.model, s.positions);
    if (xrRuntime.presenting) modelTransform.fromArray(s.modelTransform);
  } finally {
    restoring = false;
  }
  publish();
}

/** Steps back one recorded state; false when there is none. */
export function undo(): boolean {
  const s = history.canUndo && history.current?.model === appEngine().currentModel ? history.undo() : null;
  if (s) restore(s);
  return s !== null;
}

/** Steps forward again after undo; false when there is nothing to redo. */
export function redo(): boolean {
  const s = history.canRedo && history.current?.model === appEngine().currentModel ? history.redo() : null;
  if (s) restore(s);
  return s !== null;
}

/** Ctrl+Z undo, Ctrl+Shift+Z or Ctrl+Y redo (⌘ on a Mac); not while typing in a field. */
export function undoKey(e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'shiftKey'>): 'undo' | 'redo' | null {
  if (!(e.ctrlKey || e.metaKey)) return null;
  const k = e.key.toLowerCase();
  if (k === 'z') return e.shiftKey ? 'redo' : 'undo';
  if (k === 'y' && !e.shiftKey) return 'redo';
  return null;
}

/** A load's first state is taken a microtask later: the loader sets the example's fold percent right after it. */
let baselinePending = false;

// A new pattern: a new history, starting at its rest state (what the solver holds right after a load).
useOrigami.subscribe((next, prev) => {
  if (next.current !== prev.current && next.current) {
    cancelFoldTimer();
    if (baselinePending) return;
    baselinePending = true;
    queueMicrotask(() => {
      baselinePending = false;
      const s = useOrigami.getState();
      const m = s.current?.model;
      if (!m) return;
      history.clear({
        kind: 'load',
        model: m,
        foldPercent: s.foldPercent,
        positions: Float64Array.from(m.restPositions),
        modelTransform: Array.from(modelTransform.elements),
      });
      publish();
    });
  } else if (next.foldPercent !== prev.foldPercent && !restoring && !baselinePending) {
    cancelFoldTimer();
    // The step ends after FOLD_SETTLE_MS and two frames without a change: on a page slower than FOLD_SETTLE_MS a
    // frame, a timer alone would cut a drag into steps, each reading the positions back (issue 19).
    foldTimer = setTimeout(() => {
      foldTimer = null;
      afterTwoFrames(() => {
        if (useOrigami.getState().foldPercent !== history.current?.foldPercent) void recordUndo('fold');
      });
    }, FOLD_SETTLE_MS);
  }
});

// Grab ends in XR: a released node grab is a grab step, a released model carry a placement step.
xrRuntime.onGrabEnd = (kind) => void recordUndo(kind === 'model' ? 'placement' : 'grab');
