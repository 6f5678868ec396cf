// Frame-exact recording of the fold: per output frame, set that frame's fold percent, take a fixed number of solver
// steps (awaited: appEngine().step's promise), render one frame at the asked size and encode it. So the file
// holds one solver state per frame however slow the machine, unlike a real-time MediaRecorder capture.
// While it runs the solver is paused and the renderer drawn at the output size; everything is restored at the end
// or on cancel, and a cancelled recording downloads nothing.
import { advance } from '@react-three/fiber';
import { PerspectiveCamera, Vector2 } from 'three';
import { createGifWriter } from '../../export/gif.ts';
import { framePlan, type RecordSettings } from '../../export/recordPlan.ts';
import { appEngine } from '../../scene/engineContext.tsx';
import { useOrigami } from '../../store.ts';
import { canvasHandle } from '../canvasHandle.ts';
import { downloadFile } from '../download.ts';
import { useRecord } from './recordStore.ts';
import { createWebmWriter } from './webm.ts';

export type RecordResult = 'done' | 'cancelled';

/** Records with `settings` and downloads `<baseName>-fold.gif|webm`; 'cancelled' when useRecord's cancel() was called. */
export async function recordFold(settings: RecordSettings, baseName: string): Promise<RecordResult> {
  const rec = useRecord.getState();
  if (rec.active) throw new Error('a recording is already running');
  const plan = framePlan(settings);
  const { gl, scene, camera } = canvasHandle();
  if (gl.xr.isPresenting) throw new Error('recording is not available in an immersive (XR) session');
  const { width, height } = settings;
  const frameCanvas = document.createElement('canvas');
  frameCanvas.width = width;
  frameCanvas.height = height;
  const ctx = frameCanvas.getContext('2d', { willReadFrequently: settings.format === 'gif' });
  if (!ctx) throw new Error('the browser gave no 2D canvas to copy frames into');
  const gif = settings.format === 'gif' ? createGifWriter(width, height) : null;
  const webm = settings.format === 'webm' ? await createWebmWriter(frameCanvas, settings.fps) : null;

  const st = useOrigami.getState();
  const before = { foldPercent: st.foldPercent, paused: st.paused };
  const cssSize = gl.getSize(new Vector2());
  const pixelRatio = gl.getPixelRatio();
  const cam = camera instanceof PerspectiveCamera ? camera : null;
  const aspect = cam?.aspect ?? 1;
  const view = cam?.view?.enabled ? { ...cam.view } : null;
  rec.start(settings.format, plan.frames);
  let finished = false;
  try {
    st.setPaused(true);
    await appEngine().settled();
    // The drawing buffer at the output size (CSS size untouched), the camera's aspect to match, no panel offset.
    gl.setPixelRatio(1);
    gl.setSize(width, height, false);
    if (cam) {
      cam.aspect = width / height;
      cam.clearViewOffset();
      cam.updateProjectionMatrix();
    }
    appEngine().reset();
    for (let i = 0; i < plan.frames; i++) {
      if (useRecord.getState().cancelRequested) break;
      useOrigami.getState().setFoldPercent(plan.percentAt(i));
      await appEngine().step(settings.stepsPerFrame);
      // One full R3F frame (the simulation's frame hook uploads the new positions), then copied in the same task,
      // while the WebGL drawing buffer still holds it.
      advance(performance.now());
      ctx.drawImage(gl.domElement, 0, 0, width, height);
      if (gif) gif.addFrame(ctx.getImageData(0, 0, width, height).data, plan.gifDelayMs);
      else await webm!.addFrame(plan.timestampAt(i), plan.frameDuration);
      useRecord.getState().progress(i + 1);
      // A task boundary: the indicator repaints and a Cancel click is handled between frames.
      await new Promise<void>((r) => setTimeout(r, 0));
    }
    finished = !useRecord.getState().cancelRequested;
    if (!finished) return 'cancelled';
    const data = gif ? gif.finish() : await webm!.finish();
    const mime = gif ? 'image/gif' : 'video/webm';
    downloadFile(`${baseName}-fold.${settings.format}`, new Blob([data as BlobPart], { type: mime }), mime);
    return 'done';
  } finally {
    if (!finished) await webm?.cancel().catch(() => undefined);
    gl.setPixelRatio(pixelRatio);
    gl.setSize(cssSize.x, cssSize.y, false);
    if (cam) {
      cam.aspect = aspect;
      if (view) cam.setViewOffset(view.fullWidth, view.fullHeight, view.offsetX, view.offsetY, view.width, view.height);
      cam.updateProjectionMatrix();
    }
    const s = useOrigami.getState();
    s.setFoldPercent(before.foldPercent);
    s.setPaused(before.paused);
    appEngine().requestRender();
    useRecord.getState().stop();
  }
}
