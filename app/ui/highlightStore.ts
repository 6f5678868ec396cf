// What the crease-pattern view and the 3D view highlight together: the crease or vertex under the pointer in
// either view, the crease clicked for its info box, and whether the 2D view is shown.
import { create } from 'zustand';

export interface HighlightTarget {
  kind: 'edge' | 'vertex';
  /** FOLD edge or vertex index of the loaded pattern. */
  index: number;
  /** Which view the pointer is in: a pointer leaving one view clears only its own hover. */
  from: '2d' | '3d';
}

export interface HighlightState {
  viewOpen: boolean;
  hover: HighlightTarget | null;
  /** FOLD edge whose info box is shown, or null. */
  selected: number | null;
  /** FOLD edge an XR crease grab holds (shown with the 2D view open or not), or null. */
  active: number | null;
  setActive(edge: number | null): void;
  setViewOpen(open: boolean): void;
  setHover(h: HighlightTarget | null): void;
  /** Clears the hover only if it came from `from`. */
  clearHover(from: '2d' | '3d'): void;
  select(edge: number | null): void;
}

const same = (a: HighlightTarget | null, b: HighlightTarget | null) =>
  a === b || (!!a && !!b && a.kind === b.kind && a.index === b.index && a.from === b.from);

export const useHighlight = create<HighlightState>()((set, get) => ({
  viewOpen: false,
  hover: null,
  selected: null,
  active: null,
  setActive: (edge) => {
    if (edge !== null && (!Number.isInteger(edge) || edge < 0)) throw new Error(`crease grab: edge must be a non-negative integer, got ${String(edge)}`);
    if (edge !== get().active) set({ active: edge });
  },
  setViewOpen: (open) => {
    if (open !== get().viewOpen) set(open ? { viewOpen: true } : { viewOpen: false, hover: null, selected: null });
  },
  setHover: (h) => {
    if (h && (!Number.isInteger(h.index) || h.index < 0)) throw new Error(`highlight: index must be a non-negative integer, got ${String(h.index)}`);
    if (!same(h, get().hover)) set({ hover: h });
  },
  clearHover: (from) => {
    if (get().hover?.from === from) set({ hover: null });
  },
  select: (edge) => {
    if (edge !== null && (!Number.isInteger(edge) || edge < 0)) throw new Error(`select: edge must be a non-negative integer, got ${String(edge)}`);
    set({ selected: edge });
  },
}));
