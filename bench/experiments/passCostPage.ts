// Page side of bench/experiments/passCost.ts: where a small model's step goes. The same GpuSolver, node pass and targets are
// driven (a) through FullScreenPass.run as it was before the change (renderer.render per pass), (b) through
// FullScreenPass.run as it is now, (c) through renderBufferDirect inside one render() (the floor of three's
// per-draw path), (d) with raw gl calls on three's compiled program (the floor of ANGLE + SwiftShader per
// draw with all state changes), (e) drawArrays alone. Times end in a 1×1 readback whose own cost is subtracted.
// passShare.ts also times each pass of the explicit step alone (`passAlone`), through the method's own pass table.
import { Mesh, OrthographicCamera, Scene, WebGLRenderer, type Texture, type WebGLRenderTarget } from 'three';
import { importPattern } from '../../app/fold/import.ts';
import { compileModel } from '../../app/model/compile.ts';
import type { OrigamiModel } from '../../app/model/types.ts';
import { DEFAULT_PARAMS } from '../../app/model/types.ts';
import { FullScreenPass } from '../../app/gpgpu/FullScreenPass.ts';
import { GpuSolver } from '../../app/gpgpu/GpuSolver.ts';
import { FireMethod } from '../../app/gpgpu/methods/fire.ts';
import { miuraOri } from '../../patterns/generators/miura.ts';
import { LegacyReadbackSolver } from '../../tests/browser/lab/legacy.ts';

const canvas = document.createElement('canvas');
canvas.width = 16;
canvas.height = 16;
const renderer = new WebGLRenderer({ canvas, antialias: false, alpha: false, powerPreference: 'high-performance' });
const gl = renderer.getContext() as WebGL2RenderingContext;
const solver = new GpuSolver(renderer);
const legacySolver = new LegacyReadbackSolver(renderer);
const camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);

// What FullScreenPass.run did before this change, kept here so before/after run in one page.
type PassInternals = { material: FullScreenPass['material']; mesh: Mesh };
const currentRun = FullScreenPass.prototype.run;
function legacyRun(this: FullScreenPass, r: WebGLRenderer, target: WebGLRenderTarget): void {
  const m = this.material;
  m.depthTest = m.depthWrite = false; // as the material was before (not part of the program: no recompile)
  r.setRenderTarget(target);
  r.render((this as unknown as PassInternals).mesh, camera);
  m.depthTest = m.depthWrite = true;
}

// Inside one render() call three has a render state, so renderBufferDirect is legal there.
const batchScene = new Scene();
let batchBody: (() => void) | null = null;
batchScene.onAfterRender = () => batchBody?.();
function directRun(this: FullScreenPass, r: WebGLRenderer, target: WebGLRenderTarget): void {
  const p = this as unknown as PassInternals;
  r.setRenderTarget(target);
  r.renderBufferDirect(camera, null as never, p.mesh.geometry, p.material, p.mesh, null as never);
}
function inOneRender(fn: () => void): void {
  batchBody = fn;
  renderer.render(batchScene, camera);
  batchBody = null;
}

type Internals = {
  loaded: { state: { read: WebGLRenderTarget; write: WebGLRenderTarget; swap(): void } };
  nodePass: FullScreenPass;
  copy3: FullScreenPass;
};
/** The pass timed alone: the node pass, or a trivial one (two fetches, three outputs) on the same targets. */
type Which = 'node' | 'copy';
function passOf(which: Which): FullScreenPass {
  return which === 'node' ? internals().nodePass : internals().copy3;
}
function bindState(which: Which): void {
  const s = internals();
  const u = passOf(which).uniforms, t = s.loaded.state.read.textures;
  if (which === 'node') {
    u.uPos.value = t[0];
    u.uVel.value = t[1];
    u.uLo.value = t[2];
  } else {
    u.uSrc0.value = t[0];
    u.uSrc1.value = t[1];
  }
}
const internals = () => solver as unknown as Internals;

const probe = new Float32Array(4);
async function fence(): Promise<void> {
  await renderer.readRenderTargetPixelsAsync(internals().loaded.state.read, 0, 0, 1, 1, probe, undefined, 0);
}
/** ms of `fn`, up to a 1×1 readback, less the cost of one more; and ms until `fn` returned (issue time). */
async function timed(fn: () => void): Promise<{ ms: number; issueMs: number }> {
  await fence();
  const t0 = performance.now();
  fn();
  const t1 = performance.now();
  await fence();
  const t2 = performance.now();
  await fence();
  const t3 = performance.now();
  return { ms: Math.max(1e-3, t2 - t0 - (t3 - t2)), issueMs: t1 - t0 };
}

/**
 * As `timed`, but up to a synchronous 1×1 readPixels (as the original app syncs), less one such read alone: the async
 * fences poll on timers, which a loaded machine delays by more than a small model's whole run.
 */
function timedSync(fn: () => void): { ms: number; issueMs: number } {
  const read = () => renderer.readRenderTargetPixels(internals().loaded.state.read, 0, 0, 1, 1, probe);
  read();
  const t0 = performance.now();
  fn();
  const t1 = performance.now();
  read();
  const t2 = performance.now();
  read();
  const t3 = performance.now();
  return { ms: Math.max(1e-3, t2 - t0 - (t3 - t2)), issueMs: t1 - t0 };
}

/** A Miura sheet of `cells`² cells, or a file's text through the import pipeline; into both solvers. */
let lastModel: OrigamiModel | null = null;
function load(spec: { cells: number } | { text: string; filename: string }): number {
  const model: OrigamiModel = 'cells' in spec
    ? compileModel(miuraOri({ cellsX: spec.cells, cellsY: spec.cells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern)
    : compileModel(importPattern(spec.text, { filename: spec.filename }).fold);
  lastModel = model;
  for (const s of [solver, legacySolver]) {
    s.load(model);
    s.reset();
    s.setParams({ ...DEFAULT_PARAMS });
    s.setFoldPercent(50);
  }
  return model.nodeCount;
}

/**
 * Back to rest with the health monitor's dt scale cleared: the single-pass timings above alternate the state targets
 * without the crease pass, which can leave a state that a health check rejects until the solver halts (no steps).
 */
function fresh(): void {
  solver.reset();
  solver.setParams({ ...DEFAULT_PARAMS });
}

const RUNS = {
  legacy: legacyRun,
  current: currentRun,
  direct: directRun,
} as const;
type RunName = keyof typeof RUNS;

/** solver.step(n) with FullScreenPass.run swapped; `direct` also wraps the whole call in one render(). */
function stepWith(run: RunName, n: number): void {
  FullScreenPass.prototype.run = RUNS[run];
  try {
    const r = renderer;
    const saved = r.autoClear;
    r.autoClear = false;
    if (run === 'direct') inOneRender(() => solver.step(n));
    else solver.step(n);
    r.autoClear = saved;
  } finally {
    FullScreenPass.prototype.run = currentRun;
  }
}

// ---- raw gl on three's compiled node program ----
interface Raw {
  program: WebGLProgram;
  vao: WebGLVertexArrayObject;
  fbos: [WebGLFramebuffer, WebGLFramebuffer];
  width: number;
  height: number;
  samplers: { loc: WebGLUniformLocation; unit: number; tex: [WebGLTexture, WebGLTexture] }[];
  floats: { loc: WebGLUniformLocation; value: number; int: boolean }[];
}
function rawSetup(which: Which): Raw {
  const s = internals();
  const pass = passOf(which);
  const props = renderer.properties as unknown as { get(o: object): Record<string, unknown> };
  const program = (props.get(pass.material).currentProgram as { program: WebGLProgram }).program;
  const vao = gl.createVertexArray()!;
  gl.bindVertexArray(vao);
  const buf = gl.createBuffer()!;
  gl.bindBuffer(gl.ARRAY_BUFFER, buf);
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]), gl.STATIC_DRAW);
  const loc = gl.getAttribLocation(program, 'position');
  gl.enableVertexAttribArray(loc);
  gl.vertexAttribPointer(loc, 3, gl.FLOAT, false, 0, 0);
  gl.bindVertexArray(null);
  const st = s.loaded.state;
  const fbo = (t: WebGLRenderTarget) => props.get(t).__webglFramebuffer as WebGLFramebuffer;
  const tex = (t: Texture | null) => (t ? (props.get(t).__webglTexture as WebGLTexture) : null);
  // The texture each sampler sees on even passes (writing st.write) and odd ones (writing st.read): state
  // textures swap, the rest stay. The uniform may hold either side, depending on where the last pass stopped.
  const texFor = (value: unknown, parity: 0 | 1): WebGLTexture | null => {
    const src = parity === 0 ? st.read : st.write;
    let idx = st.read.textures.indexOf(value as Texture);
    if (idx < 0) idx = st.write.textures.indexOf(value as Texture);
    return tex(idx >= 0 ? src.textures[idx] : (value as Texture | null));
  };
  const samplers: Raw['samplers'] = [];
  const floats: Raw['floats'] = [];
  let unit = 0;
  const types = new Map<string, number>();
  for (let i = 0, n = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number; i < n; i++) {
    const a = gl.getActiveUniform(program, i);
    if (a) types.set(a.name, a.type);
  }
  for (const [name, u] of Object.entries(pass.uniforms)) {
    const l = gl.getUniformLocation(program, name);
    if (!l) continue;
    const v = u.value as unknown;
    if (v && typeof v === 'object' && (v as Texture).isTexture) {
      const t0 = texFor(v, 0), t1 = texFor(v, 1);
      if (!t0 || !t1) throw new Error(`raw: no gl texture for ${name}`);
      samplers.push({ loc: l, unit: unit++, tex: [t0, t1] });
    } else if (typeof v === 'number') floats.push({ loc: l, value: v, int: types.get(name) === gl.INT });
    else throw new Error(`raw: uniform ${name} holds ${String(v)}`);
  }
  return { program, vao, fbos: [fbo(st.write), fbo(st.read)], width: st.read.width, height: st.read.height, samplers, floats };
}
function rawPasses(r: Raw, n: number, drawOnly: boolean): void {
  gl.useProgram(r.program);
  gl.bindVertexArray(r.vao);
  gl.disable(gl.DEPTH_TEST);
  gl.disable(gl.BLEND);
  gl.viewport(0, 0, r.width, r.height);
  gl.bindFramebuffer(gl.FRAMEBUFFER, r.fbos[0]);
  for (const s of r.samplers) {
    gl.activeTexture(gl.TEXTURE0 + s.unit);
    gl.bindTexture(gl.TEXTURE_2D, s.tex[0]);
    gl.uniform1i(s.loc, s.unit);
  }
  for (let i = 0; i < n; i++) {
    if (!drawOnly) {
      const p = (i & 1) as 0 | 1;
      gl.useProgram(r.program);
      gl.bindFramebuffer(gl.FRAMEBUFFER, r.fbos[p]);
      gl.viewport(0, 0, r.width, r.height);
      for (const s of r.samplers) {
        gl.activeTexture(gl.TEXTURE0 + s.unit);
        gl.bindTexture(gl.TEXTURE_2D, s.tex[p]);
      }
      for (const f of r.floats) {
        if (f.int) gl.uniform1i(f.loc, f.value);
        else gl.uniform1f(f.loc, f.value);
      }
      gl.bindVertexArray(r.vao);
    }
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }
  gl.bindVertexArray(null);
  const err = gl.getError();
  renderer.resetState(); // three's state cache no longer matches gl
  if (err !== gl.NO_ERROR) throw new Error(`raw passes: gl error 0x${err.toString(16)}`);
}

/** One pass alone, `n` times, alternating the state targets as the solver does. */
function nodePasses(kind: 'legacy' | 'current' | 'direct', n: number, which: Which): void {
  const s = internals();
  const pass = passOf(which);
  const run = RUNS[kind];
  const body = () => {
    for (let i = 0; i < n; i++) {
      bindState(which);
      run.call(pass, renderer, s.loaded.state.write);
      s.loaded.state.swap();
    }
  };
  const saved = renderer.autoClear;
  renderer.autoClear = false;
  if (kind === 'direct') inOneRender(body);
  else body();
  renderer.autoClear = saved;
  renderer.setRenderTarget(null);
}

/** gl calls by name while `fn` runs (every WebGL2RenderingContext method wrapped, then restored). */
function countCalls(fn: () => void): Record<string, number> {
  const proto = WebGL2RenderingContext.prototype as unknown as Record<string, unknown>;
  const saved = new Map<string, (...a: unknown[]) => unknown>();
  const counts: Record<string, number> = {};
  for (const k of Object.getOwnPropertyNames(proto)) {
    const d = Object.getOwnPropertyDescriptor(proto, k);
    if (!d || typeof d.value !== 'function' || k === 'constructor') continue;
    const orig = d.value as (...a: unknown[]) => unknown;
    saved.set(k, orig);
    proto[k] = function (this: unknown, ...a: unknown[]) {
      counts[k] = (counts[k] ?? 0) + 1;
      return orig.apply(this, a);
    };
  }
  try {
    fn();
  } finally {
    for (const [k, f] of saved) proto[k] = f;
  }
  return counts;
}

/** The explicit method's pass `name` ('crease', 'node') run alone `n` times, as the step runs it (table entry's run). */
type PassName = 'crease' | 'node';
function passesAlone(name: PassName, n: number): void {
  const l = solver.need();
  const pass = solver.method.passes.find((p) => p.name === name);
  if (!pass) throw new Error(`passAlone: the method has no pass "${name}" (${solver.method.passes.map((p) => p.name).join(', ')})`);
  const saved = renderer.autoClear;
  solver.compute(() => {
    for (let i = 0; i < n; i++) pass.run(solver, l);
  });
  renderer.autoClear = saved;
}

/**
 * The last loaded model stepped `steps` from rest at 50 % by a fresh solver of `method` (the default material, a
 * pull on node 0 and a fixed pin on the last node), positions read back as float32 values: for bit-identity checks
 * of two builds (passShare.ts --before).
 */
async function dump(method: 'explicit' | 'fire', steps: number): Promise<number[]> {
  const m = lastModel;
  if (!m) throw new Error('dump: load a model first');
  const s = method === 'fire' ? new GpuSolver(renderer, {}, new FireMethod()) : new GpuSolver(renderer);
  try {
    s.load(m);
    s.setParams({ ...DEFAULT_PARAMS });
    s.setFoldPercent(50);
    const r = m.restPositions, last = m.nodeCount - 1;
    s.setPins([
      { node: 0, x: r[0] + 0.05, y: r[1], z: r[2] + 0.1, stiffness: 5 },
      { node: last, x: r[3 * last], y: r[3 * last + 1], z: r[3 * last + 2] },
    ]);
    for (let done = 0; done < steps; done += 100) s.step(Math.min(100, steps - done));
    return Array.from(await s.readPositions());
  } finally {
    s.dispose();
  }
}

const passCost = {
  renderer: String(gl.getParameter(gl.RENDERER)),
  load,
  dump,
  async solverSteps(run: RunName, n: number) {
    stepWith(run, 20); // warm
    const t = await timed(() => stepWith(run, n));
    return { msPerStep: t.ms / n, issueMsPerStep: t.issueMs / n };
  },
  async nodePasses(kind: 'legacy' | 'current' | 'direct' | 'raw' | 'raw-draw-only', n: number, which: Which) {
    if (kind === 'raw' || kind === 'raw-draw-only') {
      nodePasses('current', 2, which); // program compiled, textures uploaded
      const r = rawSetup(which);
      rawPasses(r, 10, kind === 'raw-draw-only');
      const t = await timed(() => rawPasses(r, n, kind === 'raw-draw-only'));
      return { msPerPass: t.ms / n, issueMsPerPass: t.issueMs / n };
    }
    nodePasses(kind, 10, which);
    const t = await timed(() => nodePasses(kind, n, which));
    return { msPerPass: t.ms / n, issueMsPerPass: t.issueMs / n };
  },
  /** The original app's pattern of use (tests/browser/lab/legacy.ts): frames of 100 steps, each ending in a sync full readback. */
  legacyFrames(run: RunName, n: number) {
    FullScreenPass.prototype.run = RUNS[run === 'direct' ? 'current' : run];
    try {
      legacySolver.stepFrames(200, 100); // warm
      const t0 = performance.now();
      legacySolver.stepFrames(n, 100); // the last readback blocks: wall time is the whole cost
      return { msPerStep: (performance.now() - t0) / n };
    } finally {
      FullScreenPass.prototype.run = currentRun;
    }
  },
  /**
   * JS time of issuing `n` steps alone (a short burst: the command buffer does not fill, so no waiting), ms/step,
   * over `bursts` bursts each after a fence: performance.now() is coarse (100 µs here), so one burst cannot tell.
   */
  async issueSteps(run: RunName, n: number, bursts = 1) {
    fresh();
    stepWith(run, n);
    let ms = 0;
    for (let b = 0; b < bursts; b++) ms += (await timed(() => stepWith(run, n))).issueMs;
    return ms / (n * bursts);
  },
  /** gl calls per solver step (over `n` steps) with FullScreenPass.run swapped. */
  callsPerStep(run: RunName, n: number) {
    fresh();
    stepWith(run, 5);
    const c = countCalls(() => stepWith(run, n));
    return Object.fromEntries(Object.entries(c).map(([k, v]) => [k, v / n]));
  },
  /** One pass of the step alone, `n` in a row, to the GPU being done: ms per pass; and the JS time issuing them. */
  async passAlone(name: PassName, n: number) {
    fresh();
    passesAlone(name, 10);
    const t = timedSync(() => passesAlone(name, n));
    return { msPerPass: t.ms / n, issueMsPerPass: t.issueMs / n };
  },
  /** solver.step(n) as the app issues it, up to a synchronous 1×1 read: ms per step. */
  stepsSync(n: number) {
    fresh();
    stepWith('current', 20);
    const t = timedSync(() => stepWith('current', n));
    return { msPerStep: t.ms / n, issueMsPerStep: t.issueMs / n };
  },
  /** JS ms per pass issuing bursts of `n` of one pass (mean over `bursts`; see issueSteps). */
  async issuePasses(name: PassName, n: number, bursts: number) {
    fresh();
    passesAlone(name, n);
    let ms = 0;
    for (let b = 0; b < bursts; b++) ms += (await timed(() => passesAlone(name, n))).issueMs;
    return ms / (n * bursts);
  },
  /** gl calls per pass of one pass alone (over `n`). */
  callsPerPass(name: PassName, n: number) {
    fresh();
    passesAlone(name, 4);
    const c = countCalls(() => passesAlone(name, n));
    return Object.fromEntries(Object.entries(c).map(([k, v]) => [k, v / n]));
  },
  callsPerNodePass(kind: 'legacy' | 'current' | 'direct', n: number) {
    nodePasses(kind, 4, 'node');
    const c = countCalls(() => nodePasses(kind, n, 'node'));
    return Object.fromEntries(Object.entries(c).map(([k, v]) => [k, v / n]));
  },
};

declare global {
  interface Window {
    passCost: typeof passCost;
  }
}
window.passCost = passCost;
document.getElementById('status')!.textContent = `ready: ${passCost.renderer}`;
