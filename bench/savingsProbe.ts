// The savings benchmark's in-page probe: wraps WebGL2RenderingContext.prototype so that the real app (dist/index.html)
// can be measured without touching its code — draw calls split by target (offscreen framebuffer: solver passes;
// the canvas: scene draws), readPixels, buffer uploads, and the GPU memory it holds (live textures, buffers,
// renderbuffers and the bytes their storage calls allocated). requestAnimationFrame is wrapped too, to time each
// frame's callbacks and attribute draws to frames. installProbe is self-contained (it is serialised into the page as
// an init script) and takes the prototype and window as arguments, so node tests drive it with fakes.

/** Running totals; `live*` and `*Bytes` of storage go down again on delete. */
export interface ProbeCounts {
  screenDraws: number;
  offscreenDraws: number;
  readPixels: number;
  /** Texels those reads asked for (width × height). */
  readPixelsTexels: number;
  /** bufferData / bufferSubData calls and the bytes they sent. */
  bufferUploads: number;
  bufferUploadBytes: number;
  /** texImage* / texSubImage* calls that carried data (uploads), and texel storage calls in all. */
  textureUploads: number;
  liveTextures: number;
  textureBytes: number;
  liveBuffers: number;
  bufferBytes: number;
  liveRenderbuffers: number;
  renderbufferBytes: number;
  liveFramebuffers: number;
  /** Storage calls whose internal format the byte table does not know (counted at 4 bytes a texel). */
  unknownFormats: number;
}

/** One requestAnimationFrame callback: its timestamp, how long it ran, what it drew. */
export interface ProbeFrame {
  t: number;
  ms: number;
  screenDraws: number;
  offscreenDraws: number;
  readPixels: number;
}

export interface Probe {
  counts: ProbeCounts;
  /** Filled while `recording`; the bench empties it at the start of each window. */
  frames: ProbeFrame[];
  recording: boolean;
  /** readPixels calls by size, e.g. { "1×1": 40, "11×11": 2 }: which readbacks happen. */
  reads: Record<string, number>;
  /** The page's own requestAnimationFrame, for drivers that must not count as app frames. */
  rawRaf: (cb: FrameRequestCallback) => number;
}

/**
 * Bytes per texel of a storage call's internal format (WebGL2 sized formats; for unsized ones, components times the
 * type's size). null: not in the table.
 */
export function bytesPerTexel(internalFormat: number, type: number): number | null {
  const sized: Record<number, number> = {
    0x8229: 1, 0x822b: 2, 0x8051: 3, 0x8058: 4, 0x8c41: 3, 0x8c43: 4, // R8 RG8 RGB8 RGBA8 SRGB8 SRGB8_ALPHA8
    0x822d: 2, 0x822f: 4, 0x881b: 6, 0x881a: 8, // R16F RG16F RGB16F RGBA16F
    0x822e: 4, 0x8230: 8, 0x8815: 12, 0x8814: 16, // R32F RG32F RGB32F RGBA32F
    0x8232: 1, 0x8236: 4, 0x8235: 4, 0x8d7c: 4, 0x8d70: 16, 0x8d82: 16, // R8UI R32UI R32I RGBA8UI RGBA32UI RGBA32I
    0x8056: 2, 0x8d62: 2, 0x8057: 2, 0x8059: 4, 0x8c3a: 4, // RGBA4 RGB565 RGB5_A1 RGB10_A2 R11F_G11F_B10F
    0x81a5: 2, 0x81a6: 4, 0x8cac: 4, 0x88f0: 4, 0x8cad: 8, 0x8d48: 1, // depth/stencil formats (24-bit ones pad to 4)
  };
  if (sized[internalFormat] !== undefined) return sized[internalFormat];
  // Packed types carry the whole texel.
  const packed: Record<number, number> = { 0x8363: 2, 0x8033: 2, 0x8034: 2, 0x84fa: 4 };
  if (packed[type] !== undefined) return packed[type];
  const components: Record<number, number> = { 0x1908: 4, 0x1907: 3, 0x190a: 2, 0x1909: 1, 0x1906: 1, 0x1902: 1, 0x1903: 1, 0x8227: 2 };
  const typeBytes: Record<number, number> = { 0x1401: 1, 0x1400: 1, 0x1403: 2, 0x1402: 2, 0x1405: 4, 0x1404: 4, 0x1406: 4, 0x140b: 2, 0x8d61: 2 };
  const c = components[internalFormat], b = typeBytes[type];
  return c !== undefined && b !== undefined ? c * b : null;
}

type Fn = (...args: unknown[]) => unknown;
type Sized = { width?: number; height?: number; videoWidth?: number; videoHeight?: number; displayWidth?: number; displayHeight?: number };

/**
 * Wraps the drawing, readback, upload and storage methods of `proto` (WebGL2RenderingContext.prototype in the page)
 * and `win.requestAnimationFrame`; installs and returns the probe as `win.__probe`. Self-contained: no outer names.
 */
export function installProbe(proto: Record<string, unknown>, win: Record<string, unknown>, texelBytes: typeof bytesPerTexel): Probe {
  const counts: ProbeCounts = {
    screenDraws: 0, offscreenDraws: 0, readPixels: 0, readPixelsTexels: 0, bufferUploads: 0, bufferUploadBytes: 0, textureUploads: 0,
    liveTextures: 0, textureBytes: 0, liveBuffers: 0, bufferBytes: 0, liveRenderbuffers: 0, renderbufferBytes: 0,
    liveFramebuffers: 0, unknownFormats: 0,
  };
  const rawRaf = (win.requestAnimationFrame as (cb: FrameRequestCallback) => number).bind(win);
  const probe: Probe = { counts, frames: [], recording: false, reads: {}, rawRaf };
  // Per context: bound draw framebuffer, active unit, bound textures/buffers/renderbuffer.
  type State = { drawFb: unknown; unit: number; tex: Map<string, object>; buf: Map<number, object>; rb: object | null };
  const states = new WeakMap<object, State>();
  const st = (gl: object): State => {
    let s = states.get(gl);
    if (!s) states.set(gl, (s = { drawFb: null, unit: 0, tex: new Map(), buf: new Map(), rb: null }));
    return s;
  };
  const texStore = new WeakMap<object, Map<string, number>>();
  const bufStore = new WeakMap<object, number>();
  const rbStore = new WeakMap<object, number>();
  const CUBE = 0x8513;
  const bindTarget = (target: number) => (target >= 0x8515 && target <= 0x851a ? CUBE : target);
  const setTexBytes = (gl: object, target: number, key: string, bytes: number) => {
    const tex = st(gl).tex.get(`${st(gl).unit}:${bindTarget(target)}`);
    const m = tex && texStore.get(tex);
    if (!m) return;
    counts.textureBytes += bytes - (m.get(key) ?? 0);
    m.set(key, bytes);
  };
  const texel = (ifmt: number, type: number) => {
    const b = texelBytes(ifmt, type);
    if (b === null) counts.unknownFormats++;
    return b ?? 4;
  };
  const wrap = (name: string, before: (gl: object, args: unknown[], ret?: unknown) => void, after = false) => {
    const orig = proto[name] as Fn | undefined;
    if (typeof orig !== 'function') return;
    proto[name] = function (this: object, ...args: unknown[]) {
      if (!after) before(this, args);
      const ret = orig.apply(this, args);
      if (after) before(this, args, ret);
      return ret;
    };
  };
  const draw = (gl: object) => {
    if (st(gl).drawFb) counts.offscreenDraws++;
    else counts.screenDraws++;
  };
  for (const n of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements']) wrap(n, draw);
  wrap('readPixels', (_gl, a) => {
    counts.readPixels++;
    counts.readPixelsTexels += (a[2] as number) * (a[3] as number);
    const key = `${a[2] as number}×${a[3] as number}`;
    probe.reads[key] = (probe.reads[key] ?? 0) + 1;
  });
  wrap('bindFramebuffer', (gl, a) => {
    if (a[0] === 0x8d40 || a[0] === 0x8ca9) st(gl).drawFb = a[1] ?? null; // FRAMEBUFFER, DRAW_FRAMEBUFFER
  });
  wrap('createFramebuffer', (_gl, _a, fb) => { if (fb) counts.liveFramebuffers++; }, true);
  wrap('deleteFramebuffer', (_gl, a) => { if (a[0]) counts.liveFramebuffers--; });
  // Textures
  wrap('createTexture', (_gl, _a, t) => {
    if (!t) return;
    texStore.set(t as object, new Map());
    counts.liveTextures++;
  }, true);
  wrap('deleteTexture', (_gl, a) => {
    const m = a[0] ? texStore.get(a[0] as object) : undefined;
    if (!m) return;
    for (const b of m.values()) counts.textureBytes -= b;
    texStore.delete(a[0] as object);
    counts.liveTextures--;
  });
  wrap('activeTexture', (gl, a) => { st(gl).unit = (a[0] as number) - 0x84c0; });
  wrap('bindTexture', (gl, a) => {
    const key = `${st(gl).unit}:${a[0] as number}`;
    if (a[1]) st(gl).tex.set(key, a[1] as object);
    else st(gl).tex.delete(key);
  });
  wrap('texImage2D', (gl, a) => {
    const [target, level, ifmt] = a as number[];
    let w: number, h: number, type: number, data: unknown;
    if (a.length >= 8) {
      w = a[3] as number; h = a[4] as number; type = a[7] as number; data = a[8];
    } else {
      const src = a[5] as Sized;
      w = src?.width ?? src?.videoWidth ?? src?.displayWidth ?? 0;
      h = src?.height ?? src?.videoHeight ?? src?.displayHeight ?? 0;
      type = a[4] as number; data = src;
    }
    if (data !== null && data !== undefined) counts.textureUploads++;
    setTexBytes(gl, target, `${target}:${level}`, w * h * texel(ifmt, type));
  });
  wrap('texImage3D', (gl, a) => {
    const [target, level, ifmt, w, h, d] = a as number[];
    if (a[9] !== null && a[9] !== undefined) counts.textureUploads++;
    setTexBytes(gl, target, `${target}:${level}`, w * h * d * texel(ifmt, a[8] as number));
  });
  wrap('texStorage2D', (gl, a) => {
    const [target, levels, ifmt, w, h] = a as number[];
    let bytes = 0;
    for (let l = 0; l < levels; l++) bytes += Math.max(1, w >> l) * Math.max(1, h >> l) * texel(ifmt, 0);
    setTexBytes(gl, target, 'storage', bytes * (target === CUBE ? 6 : 1));
  });
  wrap('texStorage3D', (gl, a) => {
    const [target, levels, ifmt, w, h, d] = a as number[];
    let bytes = 0;
    for (let l = 0; l < levels; l++) bytes += Math.max(1, w >> l) * Math.max(1, h >> l) * d * texel(ifmt, 0);
    setTexBytes(gl, target, 'storage', bytes);
  });
  for (const n of ['texSubImage2D', 'texSubImage3D']) wrap(n, () => { counts.textureUploads++; });
  // Buffers and renderbuffers: live objects and the bytes their storage calls gave them.
  const tracked = (create: string, del: string, store: WeakMap<object, number>, live: 'liveBuffers' | 'liveRenderbuffers', bytes: 'bufferBytes' | 'renderbufferBytes') => {
    wrap(create, (_gl, _a, o) => {
      if (!o) return;
      store.set(o as object, 0);
      counts[live]++;
    }, true);
    wrap(del, (_gl, a) => {
      const o = a[0] as object | null;
      if (!o || !store.has(o)) return;
      counts[bytes] -= store.get(o) ?? 0;
      store.delete(o);
      counts[live]--;
    });
  };
  tracked('createBuffer', 'deleteBuffer', bufStore, 'liveBuffers', 'bufferBytes');
  tracked('createRenderbuffer', 'deleteRenderbuffer', rbStore, 'liveRenderbuffers', 'renderbufferBytes');
  wrap('bindBuffer', (gl, a) => {
    if (a[1]) st(gl).buf.set(a[0] as number, a[1] as object);
    else st(gl).buf.delete(a[0] as number);
  });
  const byteSize = (data: unknown, srcOffset: unknown, length: unknown): number => {
    if (typeof data === 'number') return data;
    const v = data as { byteLength?: number; BYTES_PER_ELEMENT?: number } | null;
    const total = v?.byteLength ?? 0;
    const per = v?.BYTES_PER_ELEMENT ?? 1;
    if (typeof length === 'number' && length > 0) return length * per;
    return Math.max(0, total - (typeof srcOffset === 'number' ? srcOffset * per : 0));
  };
  wrap('bufferData', (gl, a) => {
    const bytes = byteSize(a[1], a[3], a[4]);
    if (typeof a[1] !== 'number') { counts.bufferUploads++; counts.bufferUploadBytes += bytes; }
    const b = st(gl).buf.get(a[0] as number);
    if (!b || !bufStore.has(b)) return;
    counts.bufferBytes += bytes - (bufStore.get(b) ?? 0);
    bufStore.set(b, bytes);
  });
  wrap('bufferSubData', (_gl, a) => {
    counts.bufferUploads++;
    counts.bufferUploadBytes += byteSize(a[2], a[3], a[4]);
  });
  wrap('bindRenderbuffer', (gl, a) => { st(gl).rb = (a[1] as object | null) ?? null; });
  const rbSet = (gl: object, bytes: number) => {
    const r = st(gl).rb;
    if (!r || !rbStore.has(r)) return;
    counts.renderbufferBytes += bytes - (rbStore.get(r) ?? 0);
    rbStore.set(r, bytes);
  };
  wrap('renderbufferStorage', (gl, a) => rbSet(gl, (a[2] as number) * (a[3] as number) * texel(a[1] as number, 0)));
  wrap('renderbufferStorageMultisample', (gl, a) =>
    rbSet(gl, Math.max(1, a[1] as number) * (a[3] as number) * (a[4] as number) * texel(a[2] as number, 0)));
  // Frames: time each rAF callback and attribute its draws to it.
  win.requestAnimationFrame = (cb: FrameRequestCallback) =>
    rawRaf((t: number) => {
      const s = counts.screenDraws, o = counts.offscreenDraws, r = counts.readPixels;
      const perf = win.performance as { now(): number };
      const t0 = perf.now();
      try {
        cb(t);
      } finally {
        if (probe.recording) {
          probe.frames.push({ t, ms: perf.now() - t0, screenDraws: counts.screenDraws - s, offscreenDraws: counts.offscreenDraws - o, readPixels: counts.readPixels - r });
        }
      }
    });
  win.__probe = probe;
  return probe;
}

/**
 * The init script: both functions' source, run on WebGL2RenderingContext.prototype before any page script. esbuild
 * (tsx) may wrap inner functions in its `__name` helper for kept names; the page gets a no-op one.
 */
export function probeScript(): string {
  return [
    'var __name = globalThis.__name || ((f) => f); globalThis.__name = __name;',
    `(${installProbe.toString()})(WebGL2RenderingContext.prototype, window, ${bytesPerTexel.toString()});`,
  ].join('\n');
}
