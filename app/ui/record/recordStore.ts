// Whether a recording runs, how far it is (frame i of N), and the Cancel request the recorder checks between frames.
import { create } from 'zustand';
import type { RecordFormat } from '../../export/recordPlan.ts';

interface RecordState {
  active: boolean;
  format: RecordFormat;
  frame: number;
  frames: number;
  cancelRequested: boolean;
  start(format: RecordFormat, frames: number): void;
  progress(frame: number): void;
  cancel(): void;
  stop(): void;
}

export const useRecord = create<RecordState>((set, get) => ({
  active: false,
  format: 'gif',
  frame: 0,
  frames: 0,
  cancelRequested: false,
  start: (format, frames) => set({ active: true, format, frame: 0, frames, cancelRequested: false }),
  progress: (frame) => set({ frame }),
  cancel: () => {
    if (get().active) set({ cancelRequested: true });
  },
  stop: () => set({ active: false, cancelRequested: false }),
}));
