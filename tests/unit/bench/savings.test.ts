// The savings benchmark's pure parts: the in-page probe driven with a fake WebGL2 prototype (its counts are known
// from the calls made), the byte table, per-window figures, findings, and the texture-size table. No timing.
import { describe, expect, it } from 'vitest';
import { bytesPerTexel, installProbe, probeScript, type Probe, type ProbeCounts } from '../../../bench/savingsProbe.ts';
import { memoryRow, savingsFindings, savingsRatios, summarizeWindow, type SavingsRow, type WindowSample } from '../../../bench/savingsReport.ts';
import { layoutRow, pow2Side, TEXEL_BYTES } from '../../../bench/savingsLayout.ts';
import { compileModel } from '../../../app/model/compile.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';

const GL = {
  TEXTURE_2D: 0x0de1, TEXTURE_CUBE_MAP: 0x8513, TEXTURE_CUBE_MAP_POSITIVE_X: 0x8515, TEXTURE0: 0x84c0,
  RGBA: 0x1908, RGB: 0x1907, RGBA8: 0x8058, RGBA32F: 0x8814, FLOAT: 0x1406, UNSIGNED_BYTE: 0x1401,
  UNSIGNED_SHORT_5_6_5: 0x8363, DEPTH24_STENCIL8: 0x88f0, FRAMEBUFFER: 0x8d40, ARRAY_BUFFER: 0x8892,
  RENDERBUFFER: 0x8d41,
};

const METHODS = [
  'drawArrays', 'drawElements', 'readPixels', 'bindFramebuffer', 'createFramebuffer', 'deleteFramebuffer',
  'createTexture', 'deleteTexture', 'activeTexture', 'bindTexture', 'texImage2D', 'texImage3D', 'texStorage2D',
  'texStorage3D', 'texSubImage2D', 'createBuffer', 'deleteBuffer', 'bindBuffer', 'bufferData', 'bufferSubData',
  'createRenderbuffer', 'deleteRenderbuffer', 'bindRenderbuffer', 'renderbufferStorage', 'renderbufferStorageMultisample',
];

/** A prototype whose create* return fresh objects and whose other methods do nothing; a window with a manual rAF. */
function fakes() {
  const proto: Record<string, unknown> = {};
  for (const m of METHODS) proto[m] = m.startsWith('create') ? () => ({ made: m }) : () => undefined;
  const queue: FrameRequestCallback[] = [];
  let clock = 0;
  const win: Record<string, unknown> = {
    requestAnimationFrame: (cb: FrameRequestCallback) => queue.push(cb),
    performance: { now: () => clock },
  };
  const gl = Object.create(proto) as Record<string, (...a: unknown[]) => unknown>;
  const tick = (t: number, advance = 0) => {
    const cbs = queue.splice(0);
    for (const cb of cbs) { cb(t); clock += advance; }
  };
  return { proto, win, gl, tick, advanceClock: (ms: number) => { clock += ms; } };
}

describe('bytesPerTexel', () => {
  it('knows the sized formats the app uses and composes unsized ones from components × type', () => {
    expect(bytesPerTexel(GL.RGBA32F, GL.FLOAT)).toBe(16);
    expect(bytesPerTexel(GL.RGBA8, GL.UNSIGNED_BYTE)).toBe(4);
    expect(bytesPerTexel(GL.DEPTH24_STENCIL8, 0)).toBe(4);
    expect(bytesPerTexel(GL.RGBA, GL.FLOAT)).toBe(16);
    expect(bytesPerTexel(GL.RGB, GL.UNSIGNED_BYTE)).toBe(3);
    expect(bytesPerTexel(GL.RGB, GL.UNSIGNED_SHORT_5_6_5)).toBe(2); // packed: the type is the whole texel
    expect(bytesPerTexel(0x1234, GL.FLOAT)).toBeNull();
  });
});

describe('installProbe', () => {
  it('charges texture storage to the texture bound on the active unit, replaces re-specified levels, frees on delete', () => {
    const { proto, win, gl } = fakes();
    const p = installProbe(proto, win, bytesPerTexel);
    const a = gl.createTexture(), b = gl.createTexture();
    gl.activeTexture(GL.TEXTURE0);
    gl.bindTexture(GL.TEXTURE_2D, a);
    gl.activeTexture(GL.TEXTURE0 + 1);
    gl.bindTexture(GL.TEXTURE_2D, b);
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA32F, 4, 2, 0, GL.RGBA, GL.FLOAT, null); // b: 4·2·16 = 128
    expect(p.counts.textureBytes).toBe(128);
    expect(p.counts.textureUploads).toBe(0); // no data: storage only
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA32F, 8, 8, 0, GL.RGBA, GL.FLOAT, new Float32Array(256)); // replaces level 0
    expect(p.counts.textureBytes).toBe(1024);
    gl.texImage2D(GL.TEXTURE_2D, 1, GL.RGBA32F, 4, 4, 0, GL.RGBA, GL.FLOAT, null); // adds level 1: 256
    expect(p.counts.textureBytes).toBe(1280);
    gl.activeTexture(GL.TEXTURE0);
    gl.texImage2D(GL.TEXTURE_2D, 0, GL.RGBA, GL.RGBA, GL.UNSIGNED_BYTE, { width: 3, height: 5 }); // a, image form: 60
    expect(p.counts.textureBytes).toBe(1340);
    expect(p.counts.liveTextures).toBe(2);
    gl.deleteTexture(b);
    expect(p.counts.textureBytes).toBe(60);
    expect(p.counts.liveTextures).toBe(1);
    gl.deleteTexture(b); // twice: no double count
    expect(p.counts.liveTextures).toBe(1);
    const cube = gl.createTexture();
    gl.bindTexture(GL.TEXTURE_CUBE_MAP, cube);
    gl.texStorage2D(GL.TEXTURE_CUBE_MAP, 2, GL.RGBA8, 4, 4); // (16 + 4) · 4 bytes · 6 faces
    expect(p.counts.textureBytes).toBe(60 + 480);
    expect(p.counts.unknownFormats).toBe(0);
  });

  it('splits draws by framebuffer, counts reads, buffers and renderbuffers, and times frames while recording', () => {
    const { proto, win, gl, tick } = fakes();
    const p = installProbe(proto, win, bytesPerTexel);
    const fb = gl.createFramebuffer();
    gl.bindFramebuffer(GL.FRAMEBUFFER, fb);
    gl.drawArrays(4, 0, 3);
    gl.drawArrays(4, 0, 3);
    gl.bindFramebuffer(GL.FRAMEBUFFER, null);
    gl.drawElements(4, 6, 0x1403, 0);
    gl.readPixels(0, 0, 4, 2, GL.RGBA, GL.FLOAT, null);
    expect([p.counts.offscreenDraws, p.counts.screenDraws, p.counts.readPixels, p.counts.readPixelsTexels]).toEqual([2, 1, 1, 8]);
    const buf = gl.createBuffer();
    gl.bindBuffer(GL.ARRAY_BUFFER, buf);
    gl.bufferData(GL.ARRAY_BUFFER, new Float32Array(10), 0x88e4);
    expect([p.counts.bufferBytes, p.counts.bufferUploads, p.counts.bufferUploadBytes]).toEqual([40, 1, 40]);
    gl.bufferData(GL.ARRAY_BUFFER, 100, 0x88e4); // size only: storage, no upload
    expect([p.counts.bufferBytes, p.counts.bufferUploads]).toEqual([100, 1]);
    gl.deleteBuffer(buf);
    expect([p.counts.bufferBytes, p.counts.liveBuffers]).toEqual([0, 0]);
    const rb = gl.createRenderbuffer();
    gl.bindRenderbuffer(GL.RENDERBUFFER, rb);
    gl.renderbufferStorageMultisample(GL.RENDERBUFFER, 4, GL.DEPTH24_STENCIL8, 10, 10);
    expect(p.counts.renderbufferBytes).toBe(1600);
    gl.deleteRenderbuffer(rb);
    expect([p.counts.renderbufferBytes, p.counts.liveRenderbuffers]).toEqual([0, 0]);
    gl.deleteFramebuffer(fb);
    expect(p.counts.liveFramebuffers).toBe(0);
    // Frames: one callback that draws twice offscreen and once to the canvas, 5 ms long.
    const raf = win.requestAnimationFrame as (cb: FrameRequestCallback) => number;
    p.recording = true;
    raf(() => {
      gl.bindFramebuffer(GL.FRAMEBUFFER, fb);
      gl.drawArrays(4, 0, 3);
      gl.drawArrays(4, 0, 3);
      gl.bindFramebuffer(GL.FRAMEBUFFER, null);
      gl.drawArrays(4, 0, 3);
      (win.__advance as (ms: number) => void)?.(0);
    });
    tick(16, 5);
    expect(p.frames).toHaveLength(1);
    expect(p.frames[0]).toMatchObject({ t: 16, offscreenDraws: 2, screenDraws: 1, readPixels: 0 });
    p.recording = false;
    raf(() => undefined);
    tick(32);
    expect(p.frames).toHaveLength(1);
  });

  it('serialises: the init script runs with nothing but the page globals', () => {
    const { proto, win } = fakes();
    // The script names only WebGL2RenderingContext, window and globalThis: a reference to anything imported here would throw.
    new Function('WebGL2RenderingContext', 'window', probeScript())({ prototype: proto }, win);
    const p = win.__probe as Probe;
    expect(p).toBeDefined();
    const gl = Object.create(proto) as Record<string, (...a: unknown[]) => unknown>;
    gl.drawArrays(4, 0, 3);
    expect(p.counts.screenDraws).toBe(1);
  });
});

const zero = (): ProbeCounts => ({
  screenDraws: 0, offscreenDraws: 0, readPixels: 0, readPixelsTexels: 0, bufferUploads: 0, bufferUploadBytes: 0,
  textureUploads: 0, liveTextures: 0, textureBytes: 0, liveBuffers: 0, bufferBytes: 0, liveRenderbuffers: 0,
  renderbufferBytes: 0, liveFramebuffers: 0, unknownFormats: 0,
});
const at = (now: number, c: Partial<ProbeCounts>, stepsTotal: number, taskSeconds: number | null = null, asleep = false): WindowSample => ({
  counts: { ...zero(), ...c }, now, taskSeconds, stats: { stepsTotal, frames: 0, asleep, stepsPerSecond: 0 },
});

describe('summarizeWindow', () => {
  it('groups callbacks of one tick, counts ticks that drew to the canvas as frames, divides totals by them', () => {
    const a = at(1000, { offscreenDraws: 100, screenDraws: 10 }, 5000, 1.0);
    const b = at(3000, { offscreenDraws: 100 + 4 * 402, screenDraws: 10 + 4 * 3, readPixels: 8, readPixelsTexels: 8 }, 5000 + 800, 1.5);
    // Ticks at 1100, 1200, 1300, 1500 drew; 1400 had only a non-drawing callback. Two callbacks share tick 1100.
    const frames = [
      { t: 1100, ms: 4, screenDraws: 3, offscreenDraws: 402, readPixels: 0 },
      { t: 1100, ms: 1, screenDraws: 0, offscreenDraws: 0, readPixels: 0 },
      { t: 1200, ms: 5, screenDraws: 3, offscreenDraws: 402, readPixels: 0 },
      { t: 1300, ms: 5, screenDraws: 3, offscreenDraws: 402, readPixels: 0 },
      { t: 1400, ms: 2, screenDraws: 0, offscreenDraws: 0, readPixels: 0 },
      { t: 1500, ms: 5, screenDraws: 3, offscreenDraws: 402, readPixels: 0 },
    ];
    const f = summarizeWindow(a, b, frames);
    expect(f.seconds).toBe(2);
    expect(f.appFrames).toBe(4);
    expect(f.framesPerSecond).toBe(2);
    expect(f.solverPassesPerFrame).toBe(402);
    expect(f.solverPassesPerSecond).toBe(804);
    expect(f.sceneDrawsPerFrame).toBe(3);
    expect(f.rafMsPerFrame).toBe(5); // (4 + 1) + 5 + 5 + 5 over 4 frames
    expect(f.frameIntervalMs).toBe(100); // intervals 100, 100, 200: median 100
    expect(f.stepsPerSecond).toBe(400);
    expect(f.stepsPerFrame).toBe(200);
    expect(f.mainThreadMsPerSecond).toBe(250);
    expect(f.readPixelsPerSecond).toBe(4);
  });

  it('a window with no frames has no per-frame figures', () => {
    const f = summarizeWindow(at(0, {}, 0, null, true), at(1000, {}, 0, null, true), []);
    expect([f.appFrames, f.solverPassesPerFrame, f.rafMsPerFrame, f.frameIntervalMs, f.mainThreadMsPerSecond]).toEqual([0, null, null, null, null]);
  });
});

const row = (config: string, o: Partial<SavingsRow> = {}): SavingsRow => ({
  pattern: 'p', nodes: 10, config, label: config, seconds: 1, appFrames: 10, simFrames: 10, framesPerSecond: 10, solverPassesPerFrame: 400,
  solverPassesPerSecond: 4000, sceneDrawsPerFrame: 3, readPixelsPerSecond: 6, readTexelsPerSecond: 6, uploadBytesPerSecond: 0,
  rafMsPerFrame: 2, frameIntervalMs: 100, mainThreadMsPerSecond: 500, stepsPerSecond: 2000, stepsPerFrame: 200,
  asleepAtStart: false, asleepAtEnd: false, ...o,
});

describe('savingsFindings', () => {
  const clean = [
    row('awake', { readSizes: { '1×1': 6 } }), row('strain', { solverPassesPerFrame: 401 }), row('kface0'), row('readback', { readSizes: { '11×11': 10 } }),
    row('asleep', { appFrames: 0, solverPassesPerSecond: 0, asleepAtStart: true, asleepAtEnd: true }),
  ];
  const mem = (step: string, liveTextures: number, textureBytes: number) => ({ ...memoryRow(step, 'p', 10, { ...zero(), liveTextures, textureBytes }) });

  it('finds nothing when every saving happened', () => {
    expect(savingsFindings(clean, [mem('a', 10, 1000), mem('b', 20, 5000), mem('a again', 10, 1000)])).toEqual([]);
  });

  it('reports a sleeping scene that still draws, a strain pass while hidden, full reads nobody asked for, a leak', () => {
    const bad = clean.map((r) =>
      r.config === 'asleep' ? { ...r, solverPassesPerSecond: 12, appFrames: 3 }
        : r.config === 'strain' ? { ...r, solverPassesPerFrame: 400 }
          : r.config === 'awake' ? { ...r, readSizes: { '1×1': 5, '11×11': 3 } } : r);
    const f = savingsFindings(bad, [mem('a', 10, 1000), mem('b', 20, 5000), mem('a again', 12, 1500)]);
    expect(f).toHaveLength(4);
    expect(f[0]).toMatch(/asleep, the scene still issued 12 solver passes/);
    expect(f[1]).toMatch(/strain shown costs no more passes/);
    expect(f[2]).toMatch(/awake: .*read back 3× 11×11 in 1 s/);
    expect(f[3]).toMatch(/"a again" holds more than "a".*textures 10 → 12/);
  });

  it('ratios compare each configuration with the mean of the two baselines', () => {
    const r = savingsRatios([row('awake', { stepsPerSecond: 1000 }), row('awake-again', { stepsPerSecond: 3000 }), row('kface0', { stepsPerSecond: 2200 })]);
    expect(r).toHaveLength(1);
    expect(r[0]).toMatch(/steps\/s 2,200 vs 2,000 \(1\.10×\)/);
  });
});

describe('layoutRow', () => {
  it('node and crease textures are the near-square ones that hold the items; storage adds up; padding is small', () => {
    const model = compileModel(miuraOri({ cellsX: 10, cellsY: 10, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
    const l = layoutRow('miura10', model);
    expect(l.nodes).toBe(441);
    expect(l.nodeTexture).toBe('21×21'); // 441 = 21²: no padding at all
    for (const t of l.textures) {
      expect(t.width * t.height).toBeGreaterThanOrEqual(t.count);
      // Near-square and tight: one row fewer would not hold the items.
      expect(t.width * (t.height - 1)).toBeLessThan(Math.max(1, t.count));
      expect(t.width - t.height).toBeLessThanOrEqual(1);
    }
    expect(l.bytes).toBe(l.textures.reduce((s, t) => s + t.width * t.height * TEXEL_BYTES * t.copies, 0));
    expect(l.exactBytes).toBeLessThanOrEqual(l.bytes);
    expect(l.pow2Bytes).toBeGreaterThanOrEqual(l.bytes);
    const state = l.textures.find((t) => t.name.startsWith('state'))!;
    expect(state.bytes).toBe(6 * 441 * 16);
  });

  it('pow2Side is the smallest power of two whose square holds the count', () => {
    expect([0, 1, 2, 4, 5, 16, 17, 2704].map(pow2Side)).toEqual([1, 1, 2, 2, 4, 4, 8, 64]);
  });
});
