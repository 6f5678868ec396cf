// What the export buttons do: read positions back ASYNCHRONOUSLY from the running solver, turn them into a
// file (app/export) and download it. Failures go to the error banner in plain words.
import { exportFile, type ExportKind } from '../export/exportFile';
import { simulation } from '../scene/simulation';
import { useOrigami } from '../store';
import { captureCanvasPng, canvasHandle } from './canvasHandle';
import { downloadFile } from './download';
import { useView } from './viewStore';

function baseName(): string {
  const c = useOrigami.getState().current;
  return (c?.id ?? c?.name ?? 'origami').replace(/\.[a-z0-9]+$/i, '');
}

export async function exportCurrent(kind: ExportKind): Promise<void> {
  try {
    const c = useOrigami.getState().current;
    if (!c) throw new Error('no pattern is loaded');
    const positions = kind === 'svg' ? undefined : await simulation.positions();
    const strain = useOrigami.getState().strain ? { clip: useView.getState().strainClip } : undefined;
    const v = useView.getState();
    const colors = { front: v.paperFront, back: v.paperBack };
    const f = await exportFile(kind, { pattern: c.pattern, model: c.model, positions, baseName: baseName(), strain, colors });
    downloadFile(f.filename, f.data, f.mime);
  } catch (e) {
    simulation.reportError(`Export ${kind.toUpperCase()} failed: ${(e as Error).message}`);
  }
}

export async function exportScreenshot(): Promise<void> {
  try {
    downloadFile(`${baseName()}.png`, await captureCanvasPng(), 'image/png');
  } catch (e) {
    simulation.reportError(`Screenshot failed: ${(e as Error).message}`);
  }
}

let recording = false;

/**
 * Records the fold as WebM: back to rest, then the fold percent swept from 0 to the current value over
 * `seconds` while the solver runs, plus a short hold at the end. MediaRecorder on canvas.captureStream.
 */
export async function recordFoldAnimation(seconds = 4): Promise<void> {
  if (recording) return;
  try {
    if (typeof MediaRecorder === 'undefined') throw new Error('this browser has no MediaRecorder');
    const canvas = canvasHandle().gl.domElement;
    const mime = ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm'].find((m) => MediaRecorder.isTypeSupported(m));
    if (!mime) throw new Error('this browser cannot record WebM');
    recording = true;
    const st = useOrigami.getState();
    const target = st.foldPercent;
    const wasPaused = st.paused;
    st.setFoldPercent(0);
    simulation.reset();
    st.setPaused(false);
    const stream = canvas.captureStream(30);
    const rec = new MediaRecorder(stream, { mimeType: mime });
    const chunks: Blob[] = [];
    rec.ondataavailable = (e) => {
      if (e.data.size > 0) chunks.push(e.data);
    };
    const stopped = new Promise<void>((res) => (rec.onstop = () => res()));
    rec.start(250);
    const t0 = performance.now();
    await new Promise<void>((res) => {
      const tick = () => {
        const t = Math.min(1, (performance.now() - t0) / (seconds * 1000));
        useOrigami.getState().setFoldPercent(Math.round(target * t * 10) / 10);
        if (t < 1) requestAnimationFrame(tick);
        else setTimeout(res, 700); // hold the final shape a moment
      };
      requestAnimationFrame(tick);
    });
    rec.stop();
    await stopped;
    stream.getTracks().forEach((tr) => tr.stop());
    useOrigami.getState().setPaused(wasPaused);
    downloadFile(`${baseName()}-fold.webm`, new Blob(chunks, { type: 'video/webm' }), 'video/webm');
  } catch (e) {
    simulation.reportError(`Recording failed: ${(e as Error).message}`);
  } finally {
    recording = false;
  }
}
