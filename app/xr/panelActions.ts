// What the in-headset panel's buttons do, as plain functions (the panel is only meshes calling these).
import { EXAMPLES } from '../scene/deps';
import { loadExampleById } from '../scene/loadExample';
import { simulation } from '../scene/simulation';
import { useOrigami } from '../store';

/** Fold percent change per press. */
export const FOLD_STEP_PERCENT = 10;

export type PanelAction = 'fold-' | 'fold+' | 'strain' | 'reset' | 'next';

/** Example id after `current` in the catalogue order, wrapping; the first one when current is unknown. */
export function nextExampleId(ids: readonly string[], current: string | null): string {
  if (ids.length === 0) throw new Error('next example: the catalogue is empty');
  const i = current === null ? -1 : ids.indexOf(current);
  return ids[(i + 1) % ids.length];
}

export function runPanelAction(a: PanelAction): void {
  const s = useOrigami.getState();
  switch (a) {
    case 'fold-':
      s.setFoldPercent(s.foldPercent - FOLD_STEP_PERCENT);
      break;
    case 'fold+':
      s.setFoldPercent(s.foldPercent + FOLD_STEP_PERCENT);
      break;
    case 'strain':
      s.setStrain(!s.strain);
      break;
    case 'reset':
      simulation.reset();
      break;
    case 'next': {
      const id = nextExampleId(
        EXAMPLES.map((e) => e.id),
        s.current?.id ?? null,
      );
      loadExampleById(id).catch(() => undefined); // failures are on the error banner already
      break;
    }
  }
}
