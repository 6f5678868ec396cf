// What the in-headset panel's controls do, as plain functions (XrPanel.tsx is only uikit components calling these),
// and the panel's own setting: attached to the left wrist or standing in the world.
import { create } from 'zustand';
import { EXAMPLES } from '../../patterns/exampleLibrary.ts';
import { loadExampleById } from '../ui/loadExample.ts';
import { appEngine } from '../scene/engineContext.tsx';
import { useOrigami } from '../store.ts';
import { recordUndo, redo, undo } from '../ui/undo.ts';

export type PanelAction = 'prev' | 'next' | 'mode' | 'contact' | 'strain' | 'reset' | 'undo' | 'redo' | 'attach';
export type PanelAttach = 'world' | 'wrist';

export const usePanelSettings = create<{ attach: PanelAttach; setAttach(a: PanelAttach): void }>()((set) => ({
  attach: 'world',
  setAttach: (a) => set({ attach: a }),
}));

/** Example id `step` places after `current` in the catalogue order, wrapping; the first one when current is unknown. */
export function nextExampleId(ids: readonly string[], current: string | null, step: 1 | -1 = 1): string {
  if (ids.length === 0) throw new Error('next example: the catalogue is empty');
  const i = current === null ? -1 : ids.indexOf(current);
  if (i < 0) return ids[0];
  return ids[(i + step + ids.length) % ids.length];
}

/** The fold slider: a fraction of the track (0 left end … 1 right end, clamped) → fold percent −100 … 100, whole. */
export function sliderPercent(fraction: number): number {
  if (!Number.isFinite(fraction)) throw new Error(`fold slider: fraction must be a finite number, got ${String(fraction)}`);
  return Math.round(-100 + 200 * Math.max(0, Math.min(1, fraction))) + 0; // + 0: never −0 (a hair left of the middle)
}

/** Fold percent → where the slider's knob sits on its track (0 … 1). */
export function sliderFraction(percent: number): number {
  return (Math.max(-100, Math.min(100, percent)) + 100) / 200;
}

/** The slider was dragged to `fraction` of its track. */
export function setFoldFromSlider(fraction: number): void {
  useOrigami.getState().setFoldPercent(sliderPercent(fraction));
}

/** The slider was let go: one undo step for the whole drag. */
export function endFoldSlider(): void {
  void recordUndo('fold');
}

export function runPanelAction(a: PanelAction): void {
  const s = useOrigami.getState();
  switch (a) {
    case 'prev':
    case 'next': {
      const id = nextExampleId(
        EXAMPLES.map((e) => e.id),
        s.current?.id ?? null,
        a === 'next' ? 1 : -1,
      );
      loadExampleById(id).catch(() => undefined); // failures are on the error banner already
      break;
    }
    case 'mode': {
      // Hand folding is plastic hand mode (creases free, keeping what the hands make past the yield); pattern is the
      // elastic fold-percent drive. The yield is the store's (the default unless the API changed it).
      const hand = s.plasticity.mode !== 'hand';
      s.setPlasticity({ mode: hand ? 'hand' : 'off', yieldDeg: s.plasticity.yieldDeg });
      s.setFoldMode(hand ? 'hand' : 'pattern');
      break;
    }
    case 'contact':
      s.setContact({ enabled: !s.contact.enabled });
      break;
    case 'strain':
      s.setStrain(!s.strain);
      break;
    case 'reset':
      appEngine().reset();
      break;
    case 'undo':
      undo();
      break;
    case 'redo':
      redo();
      break;
    case 'attach': {
      const p = usePanelSettings.getState();
      p.setAttach(p.attach === 'world' ? 'wrist' : 'world');
      break;
    }
  }
}
