// Loading a pattern the person gave (drop, open, paste): through the import worker, with progress and a cancel
// (ImportStatus.tsx); a text over the size limit waits for their "Import anyway" instead of starting.
import { create } from 'zustand';
import type { PatternFormat } from '../fold/types.ts';
import { MAX_IMPORT_CHARS } from '../engine/loading.ts';
import { appEngine } from '../scene/engineContext.tsx';

interface LargeImport {
  /** The file waiting for a yes, or null. */
  name: string | null;
  chars: number;
}

export const useLargeImport = create<LargeImport>(() => ({ name: null, chars: 0 }));

/** The text waiting for "Import anyway" (outside the store: React never needs to see megabytes of it). */
let waiting: { text: string; filename: string; format?: PatternFormat } | null = null;

/** Loads the text; resolves true once it shows, false if it failed (the banner says why), was cancelled or waits. */
export function importUserText(text: string, opts: { filename: string; format?: PatternFormat }): Promise<boolean> {
  if (text.length > MAX_IMPORT_CHARS) {
    waiting = { text, ...opts };
    useLargeImport.setState({ name: opts.filename, chars: text.length });
    return Promise.resolve(false);
  }
  return start(text, opts, false);
}

/** "Import anyway": loads the waiting text past the limit. */
export function confirmLargeImport(): Promise<boolean> {
  const w = waiting;
  dismissLargeImport();
  return w ? start(w.text, w, true) : Promise.resolve(false);
}

export function dismissLargeImport(): void {
  waiting = null;
  useLargeImport.setState({ name: null, chars: 0 });
}

function start(text: string, opts: { filename: string; format?: PatternFormat }, allowLarge: boolean): Promise<boolean> {
  return appEngine().loadAsync(text, { ...opts, allowLarge }).then(
    () => true,
    () => false, // on the banner already (a cancel puts nothing there); the previous model stays
  );
}
