// What the export buttons do: read positions back ASYNCHRONOUSLY from the running solver, turn them into a
// file (app/export) and download it. Failures go to the error banner in plain words.
import { exportFile, type ExportKind } from '../export/exportFile.ts';
import { appEngine } from '../scene/engineContext.tsx';
import { useOrigami } from '../store.ts';
import { captureCanvasPng } from './canvasHandle.ts';
import { downloadFile } from './download.ts';
import { useExportOptions } from './ExportOptionsPanel.tsx';
import { useView } from './viewStore.ts';

/** The loaded pattern's name without extension: the base of every exported file's name. */
export function baseName(): string {
  const c = useOrigami.getState().current;
  return (c?.id ?? c?.name ?? 'origami').replace(/\.[a-z0-9]+$/i, '');
}

export async function exportCurrent(kind: ExportKind): Promise<void> {
  try {
    const c = useOrigami.getState().current;
    if (!c) throw new Error('no pattern is loaded');
    const positions = kind === 'svg' ? undefined : await appEngine().positions();
    const strain = useOrigami.getState().strain ? { clip: useView.getState().strainClip } : undefined;
    const v = useView.getState();
    const colors = { front: v.paperFront, back: v.paperBack };
    const options = useExportOptions.getState().options;
    const f = await exportFile(kind, { pattern: c.pattern, model: c.model, positions, baseName: baseName(), strain, options, colors });
    downloadFile(f.filename, f.data, f.mime);
  } catch (e) {
    appEngine().reportError(`Export ${kind.toUpperCase()} failed: ${(e as Error).message}`);
  }
}

export async function exportScreenshot(): Promise<void> {
  try {
    downloadFile(`${baseName()}.png`, await captureCanvasPng(), 'image/png');
  } catch (e) {
    appEngine().reportError(`Screenshot failed: ${(e as Error).message}`);
  }
}
