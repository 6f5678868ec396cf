// WebM (VP9, else VP8) from a canvas through mediabunny and the browser's WebCodecs VideoEncoder. Loaded on
// demand: the muxer is only fetched when someone records a WebM.

export interface WebmWriter {
  /** Encodes what `canvas` shows now as the frame at `timestamp` s lasting `duration` s; resolves when it may take the next. */
  addFrame(timestamp: number, duration: number): Promise<void>;
  finish(): Promise<ArrayBuffer>;
  cancel(): Promise<void>;
}

export async function createWebmWriter(canvas: HTMLCanvasElement, fps: number): Promise<WebmWriter> {
  if (typeof VideoEncoder === 'undefined') throw new Error('this browser has no WebCodecs VideoEncoder, so it cannot write a WebM');
  // Destructured so the bundler keeps only these parts of the muxer in the lazily loaded chunk.
  const { BufferTarget, CanvasSource, Output, QUALITY_HIGH, WebMOutputFormat, canEncodeVideo } = await import('mediabunny');
  const size = { width: canvas.width, height: canvas.height };
  let codec: 'vp9' | 'vp8' | null = null;
  if (await canEncodeVideo('vp9', size)) codec = 'vp9';
  else if (await canEncodeVideo('vp8', size)) codec = 'vp8';
  if (!codec) throw new Error(`this browser cannot encode VP9 or VP8 at ${size.width}×${size.height}`);
  const target = new BufferTarget();
  const output = new Output({ format: new WebMOutputFormat(), target });
  const source = new CanvasSource(canvas, { codec, bitrate: QUALITY_HIGH });
  output.addVideoTrack(source, { frameRate: fps });
  await output.start();
  return {
    addFrame: (timestamp, duration) => source.add(timestamp, duration),
    async finish() {
      await output.finalize();
      if (!target.buffer) throw new Error('WebM: the muxer wrote no data');
      return target.buffer;
    },
    cancel: () => output.cancel(),
  };
}

