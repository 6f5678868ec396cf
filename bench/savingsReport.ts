// The savings benchmark's pure half: per-window figures from two probe snapshots and the frames between them, the
// findings (a saving the numbers say did not happen), and the docs/BENCHMARKS.md section. No browser, no timing.
import type { Machine } from './run.ts';
import type { ProbeCounts, ProbeFrame } from './savingsProbe.ts';
import type { LayoutRow } from './savingsLayout.ts';

/** What the bench reads from the page at each end of a window. */
export interface WindowSample {
  counts: ProbeCounts;
  /** origami.stats() fields used here. */
  stats: { stepsTotal: number; frames: number; asleep: boolean; stepsPerSecond: number; stepsPerFrame?: number };
  /** Main-thread task time of the page so far (CDP Performance TaskDuration), seconds; null where unknown. */
  taskSeconds: number | null;
  /** performance.now() in the page, ms. */
  now: number;
}

export interface WindowFigures {
  seconds: number;
  /** requestAnimationFrame ticks in which the app drew to the canvas. */
  appFrames: number;
  /** Engine frames (stats().frames) over the window: should equal appFrames. */
  simFrames: number;
  framesPerSecond: number;
  /** Draws into offscreen framebuffers (the solver's passes) per app frame; null without frames. */
  solverPassesPerFrame: number | null;
  solverPassesPerSecond: number;
  sceneDrawsPerFrame: number | null;
  readPixelsPerSecond: number;
  /** Texels read back per second (1×1 health and rest checks vs full position reads). */
  readTexelsPerSecond: number;
  uploadBytesPerSecond: number;
  /** Time inside the app's requestAnimationFrame callbacks per app frame (main thread, issuing the work), ms. */
  rafMsPerFrame: number | null;
  /** Median interval between app frames, ms (what a user sees; includes the emulated GPU's work). */
  frameIntervalMs: number | null;
  /** Main-thread busy time per wall second (CDP TaskDuration), ms. */
  mainThreadMsPerSecond: number | null;
  /** Solver steps per second (stats().stepsTotal over the window). */
  stepsPerSecond: number;
  stepsPerFrame: number | null;
  asleepAtStart: boolean;
  asleepAtEnd: boolean;
}

export interface SavingsRow extends WindowFigures {
  pattern: string;
  nodes: number;
  /** Stable id: awake, strain, kface0, readback, asleep, awake-again. */
  config: string;
  label: string;
  /** readPixels calls in the window by size (width×height). */
  readSizes?: Record<string, number>;
  /** 1, 2, …: the awake configurations run in rounds (baseline, strain, kFace 0, readback, again) against drift. */
  round?: number;
  /** 1-minute load average when the row was finished (os.loadavg()[0]): a loaded machine skews its wall times. */
  loadAverage?: number;
}

export type MemoryRow = { step: string; pattern: string; nodes: number; loadAverage?: number } & Pick<ProbeCounts, MemoryKey>;
type MemoryKey = 'liveTextures' | 'textureBytes' | 'liveBuffers' | 'bufferBytes' | 'liveRenderbuffers' | 'renderbufferBytes' | 'liveFramebuffers';
const MEMORY_KEYS: readonly MemoryKey[] = ['liveTextures', 'textureBytes', 'liveBuffers', 'bufferBytes', 'liveRenderbuffers', 'renderbufferBytes', 'liveFramebuffers'];

export interface SavingsResult {
  kind: 'origami-xr-savings';
  version: 1;
  date: string;
  quick: boolean;
  machine: Machine;
  build?: string;
  method: string;
  rows: SavingsRow[];
  memory: MemoryRow[];
  layouts: LayoutRow[];
  findings: string[];
  pageErrors: string[];
}

const round = (x: number, d = 2) => Math.round(x * 10 ** d) / 10 ** d;

function median(xs: number[]): number | null {
  if (xs.length === 0) return null;
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/**
 * Figures of one window. Frames are grouped by their rAF timestamp (all callbacks of one tick share it); a tick
 * counts as an app frame when it drew to the canvas. Per-frame figures divide the window's totals by app frames.
 */
export function summarizeWindow(a: WindowSample, b: WindowSample, frames: readonly ProbeFrame[]): WindowFigures {
  const seconds = Math.max(1e-6, (b.now - a.now) / 1000);
  const ticks = new Map<number, { ms: number; screen: number }>();
  for (const f of frames) {
    const t = ticks.get(f.t) ?? { ms: 0, screen: 0 };
    t.ms += f.ms;
    t.screen += f.screenDraws;
    ticks.set(f.t, t);
  }
  const app = [...ticks.entries()].filter(([, v]) => v.screen > 0).sort((x, y) => x[0] - y[0]);
  const n = app.length;
  const d = (k: keyof ProbeCounts) => b.counts[k] - a.counts[k];
  const intervals = app.slice(1).map(([t], i) => t - app[i][0]);
  const steps = b.stats.stepsTotal - a.stats.stepsTotal;
  return {
    seconds: round(seconds, 3),
    appFrames: n,
    simFrames: b.stats.frames - a.stats.frames,
    framesPerSecond: round(n / seconds, 1),
    solverPassesPerFrame: n > 0 ? round(d('offscreenDraws') / n, 1) : null,
    solverPassesPerSecond: Math.round(d('offscreenDraws') / seconds),
    sceneDrawsPerFrame: n > 0 ? round(d('screenDraws') / n, 1) : null,
    readPixelsPerSecond: round(d('readPixels') / seconds, 1),
    readTexelsPerSecond: Math.round(d('readPixelsTexels') / seconds),
    uploadBytesPerSecond: Math.round(d('bufferUploadBytes') / seconds),
    rafMsPerFrame: n > 0 ? round(app.reduce((s, [, v]) => s + v.ms, 0) / n) : null,
    frameIntervalMs: (() => { const m = median(intervals); return m === null ? null : round(m, 1); })(),
    mainThreadMsPerSecond: a.taskSeconds === null || b.taskSeconds === null ? null : round(((b.taskSeconds - a.taskSeconds) * 1000) / seconds, 1),
    stepsPerSecond: Math.round(steps / seconds),
    stepsPerFrame: n > 0 ? round(steps / n, 1) : null,
    asleepAtStart: a.stats.asleep,
    asleepAtEnd: b.stats.asleep,
  };
}

export function memoryRow(step: string, pattern: string, nodes: number, c: ProbeCounts): MemoryRow {
  const row = { step, pattern, nodes } as MemoryRow;
  for (const k of MEMORY_KEYS) row[k] = c[k];
  return row;
}

/**
 * Savings the numbers say did not happen, in words. Rules (each can be checked from the rows alone):
 * - asleep: any solver pass or frame in the window;
 * - strain hidden: the baseline (strain hidden) has as many passes per frame as strain shown;
 * - readback: the awake baseline reads back more texels per second than its 1×1 checks (one texel per read);
 * - memory: a step that returns to an earlier state (same `step` label prefix before " again") holds more textures,
 *   texture bytes or buffer bytes than it did the first time (a leak per cycle).
 */
export function savingsFindings(rows: readonly SavingsRow[], memory: readonly MemoryRow[]): string[] {
  const out: string[] = [];
  const by = (pattern: string, config: string) => rows.find((r) => r.pattern === pattern && r.config === config);
  for (const pattern of new Set(rows.map((r) => r.pattern))) {
    const sleep = by(pattern, 'asleep');
    if (sleep && (!sleep.asleepAtStart || !sleep.asleepAtEnd)) out.push(`${pattern}: the model was not asleep for the whole sleeping window (start ${sleep.asleepAtStart}, end ${sleep.asleepAtEnd}).`);
    if (sleep && sleep.asleepAtStart && sleep.asleepAtEnd && (sleep.solverPassesPerSecond > 0 || sleep.appFrames > 0)) {
      out.push(`${pattern}: asleep, the scene still issued ${sleep.solverPassesPerSecond} solver passes/s and drew ${sleep.appFrames} frames in ${sleep.seconds} s.`);
    }
    const base = by(pattern, 'awake'), strain = by(pattern, 'strain');
    if (base && strain && base.solverPassesPerFrame !== null && strain.solverPassesPerFrame !== null && !(strain.solverPassesPerFrame > base.solverPassesPerFrame)) {
      out.push(`${pattern}: strain shown costs no more passes per frame than strain hidden (${strain.solverPassesPerFrame} vs ${base.solverPassesPerFrame}): is the strain pass running while hidden?`);
    }
    for (const r of [base, sleep]) {
      if (!r) continue;
      const big = Object.entries(r.readSizes ?? {}).filter(([k]) => k !== '1×1');
      const n = big.reduce((s, [, v]) => s + v, 0);
      // Only the health and rest checks (1×1) may read back while nothing asks for CPU positions.
      if (n > 0) out.push(`${pattern}, ${r.config}: with nothing asking for CPU positions the page still read back ${big.map(([k, v]) => `${v}× ${k}`).join(', ')} in ${r.seconds} s (besides the 1×1 checks).`);
    }
    for (const r of rows.filter((x) => x.pattern === pattern && x.config !== 'asleep')) {
      if (r.asleepAtEnd) out.push(`${pattern}, ${r.config}: the model fell asleep during an awake window; its figures understate the awake cost.`);
    }
  }
  for (const m of memory) {
    const k = m.step.indexOf(' again');
    if (k < 0) continue;
    const first = memory.find((x) => x.step === m.step.slice(0, k));
    if (!first) continue;
    const grew: string[] = [];
    if (m.liveTextures > first.liveTextures) grew.push(`textures ${first.liveTextures} → ${m.liveTextures}`);
    if (m.textureBytes > first.textureBytes) grew.push(`texture bytes ${fmtBytes(first.textureBytes)} → ${fmtBytes(m.textureBytes)}`);
    if (m.bufferBytes > first.bufferBytes) grew.push(`buffer bytes ${fmtBytes(first.bufferBytes)} → ${fmtBytes(m.bufferBytes)}`);
    if (m.liveFramebuffers > first.liveFramebuffers) grew.push(`framebuffers ${first.liveFramebuffers} → ${m.liveFramebuffers}`);
    if (grew.length) out.push(`memory: "${m.step}" holds more than "${first.step}" did: ${grew.join(', ')} (not released in between).`);
  }
  return out;
}

export function fmtBytes(b: number): string {
  if (Math.abs(b) >= 2 ** 20) return `${(b / 2 ** 20).toFixed(2)} MiB`;
  if (Math.abs(b) >= 1024) return `${(b / 1024).toFixed(1)} KiB`;
  return `${b} B`;
}

const fmt = (x: number | null, d = 1) => (x === null ? '—' : x.toLocaleString('en-US', { maximumFractionDigits: d }));

/** The "Skip what a scene doesn't need" section of docs/BENCHMARKS.md. */
export function savingsMarkdown(r: SavingsResult, machineText: string): string[] {
  const L: string[] = [];
  L.push("## Skip what a scene doesn't need", '');
  L.push(`${r.date.slice(0, 10)}${r.quick ? ' (quick)' : ''}: ${machineText}${r.build ? ` Build: ${r.build}.` : ''}`, '');
  L.push(r.method, '');
  table(L, ['pattern', 'configuration', 'frames/s', 'solver passes / frame', 'passes/s', 'scene draws / frame', 'steps/s', 'steps / frame', 'rAF ms / frame', 'frame interval ms (median)', 'main thread ms/s', 'readbacks/s (texels/s)', 'asleep (start, end)'],
    r.rows.map((x) => [`${x.pattern} (${x.nodes} nodes)`, `${x.label}${x.round ? ` (round ${x.round})` : ''}`, fmt(x.framesPerSecond), fmt(x.solverPassesPerFrame), fmt(x.solverPassesPerSecond, 0), fmt(x.sceneDrawsPerFrame), fmt(x.stepsPerSecond, 0), fmt(x.stepsPerFrame), fmt(x.rafMsPerFrame, 2), fmt(x.frameIntervalMs), fmt(x.mainThreadMsPerSecond), `${fmt(x.readPixelsPerSecond)} (${fmt(x.readTexelsPerSecond, 0)})${x.readSizes && Object.keys(x.readSizes).length ? `: ${Object.entries(x.readSizes).map(([k, n]) => `${n}× ${k}`).join(', ')}` : ''}`, `${x.asleepAtStart ? 'yes' : 'no'}, ${x.asleepAtEnd ? 'yes' : 'no'}`]));
  const ratios = savingsRatios(r.rows);
  if (ratios.length) {
    L.push('Each saving against the awake baseline of the same pattern in the same run (the mean of the two baseline windows):', '');
    for (const s of ratios) L.push(`- ${s}`);
    L.push('');
  }
  if (r.memory.length) {
    L.push('**GPU memory** (live WebGL objects and the bytes their storage calls allocated, counted by the probe; the canvas\'s own drawing buffer is not included):', '');
    table(L, ['step', 'pattern', 'nodes', 'textures', 'texture bytes', 'buffers', 'buffer bytes', 'renderbuffers (bytes)', 'framebuffers'],
      r.memory.map((m) => [m.step, m.pattern, m.nodes.toLocaleString('en-US'), String(m.liveTextures), fmtBytes(m.textureBytes), String(m.liveBuffers), fmtBytes(m.bufferBytes), `${m.liveRenderbuffers} (${fmtBytes(m.renderbufferBytes)})`, String(m.liveFramebuffers)]));
  }
  if (r.layouts.length) {
    L.push('**Texture sizes** (app/gpgpu/packModel.ts `layoutFor`: item n at texel (n % w, ⌊n / w⌋), w = ⌈√count⌉, h = ⌈count / w⌉; RGBA32F, 16 bytes a texel). Solver storage = packed inputs, zero textures, state and crease ping-pongs (3 attachments each), health snapshots; the small reduction pyramids and the strain target are left out (the memory rows above include them):', '');
    table(L, ['pattern', 'nodes', 'creases', 'node texture', 'crease texture', 'solver storage', 'unpadded (count texels)', 'square power-of-two per array'],
      r.layouts.map((l) => [l.pattern, l.nodes.toLocaleString('en-US'), l.creases.toLocaleString('en-US'), l.nodeTexture, l.creaseTexture, fmtBytes(l.bytes), `${fmtBytes(l.exactBytes)} (+${pct(l.bytes, l.exactBytes)} padding)`, `${fmtBytes(l.pow2Bytes)} (${(l.pow2Bytes / l.bytes).toFixed(2)}×)`]));
  }
  L.push('**Findings** (a saving the measurement says did not happen):', '');
  if (r.findings.length === 0) L.push('- none: every saving above was seen.');
  for (const f of r.findings) L.push(`- ${f}`);
  L.push('');
  if (r.pageErrors.length) L.push(`Page errors during the run: ${r.pageErrors.slice(0, 5).join('; ')}`, '');
  return L;
}

/** A markdown table and the blank line after it. */
function table(L: string[], head: readonly string[], rows: readonly (readonly string[])[]): void {
  L.push(`| ${head.join(' | ')} |`, `|${head.map(() => '---').join('|')}|`);
  for (const r of rows) L.push(`| ${r.join(' | ')} |`);
  L.push('');
}

function pct(a: number, b: number): string {
  return b > 0 ? `${(((a - b) / b) * 100).toFixed(1)} %` : '—';
}

/** Mean of a figure over rows; null when any row lacks it (a window without frames). */
function meanOf(rows: readonly WindowFigures[], k: keyof WindowFigures): number | null {
  const v = rows.map((x) => x[k]).filter((x): x is number => typeof x === 'number');
  return v.length === rows.length && v.length > 0 ? v.reduce((s, x) => s + x, 0) / v.length : null;
}

/** One line per saving: passes, ms and steps/s against the baseline (pure). */
export function savingsRatios(rows: readonly SavingsRow[]): string[] {
  const out: string[] = [];
  for (const pattern of new Set(rows.map((r) => r.pattern))) {
    const of = (c: string) => rows.filter((r) => r.pattern === pattern && r.config === c);
    const bases = [...of('awake'), ...of('awake-again')];
    if (bases.length === 0) continue;
    const mean = (k: keyof WindowFigures) => meanOf(bases, k);
    const base = { passes: mean('solverPassesPerFrame'), interval: mean('frameIntervalMs'), raf: mean('rafMsPerFrame'), sps: mean('stepsPerSecond'), main: mean('mainThreadMsPerSecond') };
    const vs = (x: SavingsRow) => {
      const p = x.solverPassesPerFrame !== null && base.passes !== null ? `passes/frame ${fmt(x.solverPassesPerFrame)} vs ${fmt(base.passes)}` : `passes/s ${x.solverPassesPerSecond}`;
      const ms = x.frameIntervalMs !== null && base.interval ? `, frame interval ${fmt(x.frameIntervalMs)} vs ${fmt(base.interval)} ms (${(x.frameIntervalMs / base.interval).toFixed(2)}×)` : '';
      const sps = base.sps ? `, steps/s ${fmt(x.stepsPerSecond, 0)} vs ${fmt(base.sps, 0)} (${(x.stepsPerSecond / base.sps).toFixed(2)}×)` : '';
      const main = x.mainThreadMsPerSecond !== null && base.main ? `, main thread ${fmt(x.mainThreadMsPerSecond)} vs ${fmt(base.main)} ms/s` : '';
      return `${p}${ms}${sps}${main}`;
    };
    const configs = [...new Set(rows.filter((r) => r.pattern === pattern && r.config !== 'awake' && r.config !== 'awake-again').map((r) => r.config))];
    for (const config of configs) {
      const xs = of(config);
      const avg = (k: keyof WindowFigures) => meanOf(xs, k);
      const x: SavingsRow = {
        ...xs[0],
        solverPassesPerFrame: avg('solverPassesPerFrame'), frameIntervalMs: avg('frameIntervalMs'),
        stepsPerSecond: avg('stepsPerSecond') ?? 0, mainThreadMsPerSecond: avg('mainThreadMsPerSecond'),
        solverPassesPerSecond: Math.round(avg('solverPassesPerSecond') ?? 0),
      };
      out.push(`${pattern}, ${x.label}${xs.length > 1 ? ` (mean of ${xs.length} rounds)` : ''}: ${vs(x)}.`);
    }
  }
  return out;
}
