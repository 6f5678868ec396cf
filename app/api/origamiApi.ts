// The automation API: `window.origami` for scripts and tests in the page, and the same methods over
// postMessage for the page that frames or opens the app, under the origin policy of embedPolicy.ts.
// Vertices and coordinates are FOLD vertex indices and pattern coordinates (the file's own units and
// frame); conversion to the solver's internal frame happens in the engine. Documented in app/api/README.md.
import { Matrix4 } from 'three';
import type { ImportSettings } from '../fold/import.ts';
import type { PatternFormat } from '../fold/types.ts';
import { MAX_STEPS_PER_FRAME, paramProblem } from '../model/paramSpec.ts';
import type { SolverParams } from '../model/types.ts';
import type { PlasticityOptions } from '../model/plasticity.ts';
import type { Engine } from '../engine/engine.ts';
import type { SimStats } from '../engine/stats.ts';
import { sheetWorldMatrix } from '../xr/modelTransform.ts';
import { xrRuntime, type XrStats } from '../xr/xrRuntime.ts';
import { useUndo, type UndoState } from '../ui/undo.ts';
import { SOLVERS } from '../engine/solvers.ts';
import { useOrigami, type ContactSetting, type SolverChoice } from '../store.ts';
import {
  ALLOW_META_NAME,
  ALLOW_URL_PARAM,
  MAX_MESSAGE_TEXT,
  MESSAGE_STEP_CHUNK,
  MESSAGE_STEP_MAX,
  OPEN_METHODS,
  mayCallAll,
  refusal,
  resolveOriginPolicy,
  type OriginPolicy,
} from './embedPolicy.ts';
import { LEGACY_METHOD, parseLegacyMessage, READY_MESSAGE } from './legacyProtocol.ts';

export interface LoadSummary {
  nodes: number;
  faces: number;
  creases: number;
  warnings: string[];
}

export interface OrigamiApi {
  /** Resolves when the app has a renderer, a model, and has drawn a frame. */
  ready(): Promise<void>;
  /** Imports in a Web Worker; `allowLarge` lifts the size limit (app/engine/loading.ts MAX_IMPORT_CHARS). */
  load(text: string, format?: PatternFormat, options?: { allowLarge?: boolean; filename?: string }): Promise<LoadSummary>;
  /** An example of the built-in library by id (patterns/index.ts). */
  loadExample(id: string): Promise<LoadSummary>;
  /** Import settings for this and later loads (any subset; null: back to the default); resolves to all of them. */
  setImportSettings(s: ImportSettingsPatch): Promise<ImportSettings>;
  /** The loaded pattern's triangles: three FOLD vertex indices each (the same numbering as positions()). */
  faces(): Promise<number[][]>;
  setFoldPercent(p: number): Promise<void>;
  setParams(p: Partial<SolverParams>): Promise<SolverParams>;
  /** Plastic creases: mode 'off' | 'pattern' | 'hand' and the yield angle in degrees; resolves to the setting. */
  setPlasticity(p: PlasticityOptions): Promise<PlasticityOptions>;
  pause(): Promise<void>;
  resume(): Promise<void>;
  reset(): Promise<void>;
  step(n: number): Promise<void>;
  positions(): Promise<number[][]>;
  pin(vertex: number, xyz: [number, number, number]): Promise<void>;
  pull(vertex: number, xyz: [number, number, number], stiffness: number): Promise<void>;
  unpin(vertex: number): Promise<boolean>;
  /** xr: immersive-mode state (presenting, views, hands, grabs); xrStepsPerFrame: steps chosen per XR frame (0 outside XR). */
  stats(): Promise<SimStats & { xrStepsPerFrame: number; xr: XrStats; history: UndoState }>;
  worldMatrix(): Promise<number[]>;
  /** Extras for tests and tools: which solver runs (the model restarts from rest), strain colouring. */
  setSolver(solver: SolverChoice): Promise<void>;
  setStrain(on: boolean): Promise<void>;
  /** Self-contact on/off and the paper thickness (fraction of the sheet's largest side); resolves to the setting. */
  setContact(c: Partial<ContactSetting>): Promise<ContactSetting>;
  setStepsPerFrame(n: number): Promise<void>;
  /** Page coordinates (CSS px) of a vertex in the desktop view, from positions last read for picking. */
  screenPoint(vertex: number): Promise<[number, number]>;
}

declare global {
  interface Window {
    origami?: OrigamiApi;
  }
}

const FORMATS: readonly PatternFormat[] = ['fold', 'svg', 'cp', 'opx'];

/** setImportSettings' argument: a key left out keeps its value, null restores the importer's default. */
export type ImportSettingsPatch = { [K in keyof ImportSettings]?: ImportSettings[K] | null };
const IMPORT_KEYS: readonly (keyof ImportSettings)[] = ['epsilon', 'curveTolerance', 'triangulation'];

export function createOrigamiApi(sim: Engine, loadExample: (id: string) => Promise<void>): OrigamiApi {
  const summary = (): LoadSummary => {
    const c = useOrigami.getState().current;
    const m = c?.model;
    return { nodes: m?.nodeCount ?? 0, faces: m?.faceCount ?? 0, creases: m?.creaseCount ?? 0, warnings: c?.warnings ?? [] };
  };
  return {
    ready: () => sim.ready,
    async load(text, format, options) {
      if (format !== undefined && !FORMATS.includes(format)) {
        throw new Error(`load: format must be one of ${FORMATS.join(', ')}, got ${JSON.stringify(format)}`);
      }
      const name = options?.filename;
      if (name !== undefined && (typeof name !== 'string' || name === '')) throw new Error(`load: filename must be a non-empty string, got ${JSON.stringify(name)}`);
      await sim.loadAsync(text, { format, filename: name ?? (format ? `pattern.${format}` : undefined), allowLarge: options?.allowLarge === true });
      return summary();
    },
    async loadExample(id) {
      await loadExample(id);
      return summary();
    },
    async setImportSettings(patch) {
      if (typeof patch !== 'object' || patch === null) throw new Error("setImportSettings: expected an object like { triangulation: 'original' }");
      const unknown = Object.keys(patch).filter((k) => !IMPORT_KEYS.includes(k as keyof ImportSettings));
      if (unknown.length > 0) throw new Error(`setImportSettings: unknown key ${unknown.map((k) => JSON.stringify(k)).join(', ')}; known: ${IMPORT_KEYS.join(', ')}`);
      const next: ImportSettings = { ...sim.currentImportSettings };
      for (const [k, v] of Object.entries(patch) as [keyof ImportSettings, unknown][]) (next as Record<string, unknown>)[k] = v ?? undefined;
      try {
        // Checks every value before anything changes, then imports the pattern shown again.
        await sim.setImportSettings(next);
      } catch (e) {
        throw new Error(`setImportSettings: ${e instanceof Error ? e.message : String(e)}`);
      }
      return sim.currentImportSettings;
    },
    async faces() {
      return useOrigami.getState().current?.pattern.faces_vertices.map((f) => [...f]) ?? [];
    },
    async setFoldPercent(p) {
      if (typeof p !== 'number' || !Number.isFinite(p)) throw new Error(`setFoldPercent: expected a number −100…100, got ${String(p)}`);
      useOrigami.getState().setFoldPercent(p);
    },
    async setParams(p) {
      if (typeof p !== 'object' || p === null) throw new Error('setParams: expected an object like { EA: 20 }');
      // Every value is checked before any is applied: a rejected call changes nothing.
      for (const [k, v] of Object.entries(p)) {
        const problem = paramProblem(k, v);
        if (problem) throw new Error(`setParams: ${problem}`);
      }
      useOrigami.getState().setParams(p);
      return { ...useOrigami.getState().params };
    },
    async setPlasticity(p) {
      if (typeof p !== 'object' || p === null) throw new Error("setPlasticity: expected an object like { mode: 'hand', yieldDeg: 10 }");
      try {
        useOrigami.getState().setPlasticity(p);
      } catch (e) {
        throw new Error(`setPlasticity: ${e instanceof Error ? e.message : String(e)}`);
      }
      return { ...useOrigami.getState().plasticity };
    },
    async pause() {
      useOrigami.getState().setPaused(true);
      await sim.settled();
    },
    async resume() {
      useOrigami.getState().setPaused(false);
    },
    async reset() {
      sim.reset();
      await sim.settled();
    },
    async step(n) {
      await sim.step(n);
    },
    positions: () => sim.positions(),
    async pin(vertex, xyz) {
      sim.pin(vertex, xyz);
    },
    async pull(vertex, xyz, stiffness) {
      if (typeof stiffness !== 'number') throw new Error('pull: stiffness (a positive number) is required; use pin() to hold a vertex exactly');
      sim.pin(vertex, xyz, stiffness);
    },
    async unpin(vertex) {
      return sim.unpin(vertex);
    },
    async stats() {
      const xr = xrRuntime.stats();
      return { ...sim.stats(), xrStepsPerFrame: xr.stepsPerFrame, xr, history: { ...useUndo.getState() } };
    },
    async setSolver(solver) {
      if (!SOLVERS.some((e) => e.id === solver)) {
        throw new Error(`setSolver: expected one of ${SOLVERS.map((e) => `'${e.id}'`).join(', ')}, got ${JSON.stringify(solver)}`);
      }
      useOrigami.getState().setSolver(solver);
      sim.syncSolver(); // now, so the next call already talks to the new solver
    },
    async setStrain(on) {
      useOrigami.getState().setStrain(Boolean(on));
    },
    async setContact(c) {
      if (typeof c !== 'object' || c === null) throw new Error('setContact: expected an object like { enabled: true, thickness: 0.005 }');
      const unknown = Object.keys(c).filter((k) => k !== 'enabled' && k !== 'thickness');
      if (unknown.length > 0) throw new Error(`setContact: unknown key ${unknown.map((k) => JSON.stringify(k)).join(', ')}; known: enabled, thickness`);
      try {
        useOrigami.getState().setContact(c);
      } catch (e) {
        throw new Error(`setContact: ${(e as Error).message}`);
      }
      return { ...useOrigami.getState().contact };
    },
    async setStepsPerFrame(n) {
      if (typeof n !== 'number' || !Number.isFinite(n) || n < 0 || n > MAX_STEPS_PER_FRAME) {
        throw new Error(`setStepsPerFrame: expected a number in 0 … ${MAX_STEPS_PER_FRAME}, got ${String(n)}`);
      }
      useOrigami.getState().setStepsPerFrame(n);
    },
    async screenPoint(vertex) {
      return sim.screenPoint(vertex);
    },
    async worldMatrix() {
      const m = sim.currentModel;
      if (!m) throw new Error('worldMatrix: no model loaded yet');
      // Includes the XR model transform (the model carried/scaled by the hands; identity on the desktop).
      return Array.from(sheetWorldMatrix(m, useOrigami.getState().placement, new Matrix4()).elements);
    },
  };
}

interface ApiRequest {
  id: unknown;
  method: string;
  args?: unknown[];
}

function isRequest(d: unknown): d is ApiRequest {
  return typeof d === 'object' && d !== null && 'id' in d && typeof (d as ApiRequest).method === 'string';
}

/**
 * The policy of this page: the build's VITE_ORIGAMI_ALLOWED_ORIGINS and the served page's meta tag allow origins to
 * call every method; `?allowOrigin=` can only narrow that (the framing page chooses the URL). Read once, at install.
 */
export function pageOriginPolicy(): OriginPolicy {
  const meta = document.querySelector<HTMLMetaElement>(`meta[name="${ALLOW_META_NAME}"]`)?.content ?? null;
  const params = new URLSearchParams(window.location.search);
  const url = params.has(ALLOW_URL_PARAM) ? params.getAll(ALLOW_URL_PARAM).join(',') : null;
  const build = import.meta.env.VITE_ORIGAMI_ALLOWED_ORIGINS as string | undefined;
  const policy = resolveOriginPolicy({ self: window.location.origin, build, meta, url });
  if (policy.ignored.length) console.warn(`origami: ignored allowed-origin entries (not origins): ${policy.ignored.join(', ')}`);
  return policy;
}

/** Resolves in a new task: other messages, input and frames get their turn (a MessageChannel, never throttled like timers). */
function nextTask(): Promise<void> {
  return new Promise((resolve) => {
    const ch = new MessageChannel();
    ch.port1.onmessage = () => {
      ch.port1.close();
      resolve();
    };
    ch.port2.postMessage(null);
  });
}

/**
 * `step(n)` for a message: at most MESSAGE_STEP_CHUNK steps per task, fewer when a chunk kept the main thread busy
 * over ~20 ms (a big model on the main-thread CPU solver), so no message freezes the page. The same steps as one call.
 */
async function stepInChunks(api: OrigamiApi, n: unknown): Promise<void> {
  if (typeof n !== 'number' || !Number.isInteger(n) || n < 0) throw new Error(`step: n must be a non-negative integer, got ${String(n)}`);
  if (n > MESSAGE_STEP_MAX) {
    throw new Error(`step: a message may ask for at most ${MESSAGE_STEP_MAX} steps, got ${n}; send several (each waits for the one before)`);
  }
  if (n === 0) return api.step(0);
  let chunk = MESSAGE_STEP_CHUNK;
  for (let done = 0; done < n; ) {
    const k = Math.min(chunk, n - done);
    // Main-thread solvers do their work inside the call, a worker solver only posts: time that part alone.
    const t0 = performance.now();
    const pending = api.step(k);
    const busyMs = performance.now() - t0;
    await pending;
    done += k;
    chunk = busyMs > 20 ? Math.max(1, Math.floor((k * 20) / busyMs)) : Math.min(MESSAGE_STEP_CHUNK, chunk * 2);
    if (done < n) await nextTask();
  }
}

/** Message calls that later messages wait for, so calls still take effect in the order they were sent. */
const SERIAL_METHODS: ReadonlySet<string> = new Set(['step', 'load', 'loadExample']);

/**
 * Installs the API on window.origami and answers postMessage requests `{ id, method, args }` with `{ id, result }`
 * or `{ id, error }` (error: the message string). Only messages from this window, its parent and its opener are
 * read; a method outside OPEN_METHODS answers only the origins `policy` allows. Returns an uninstall function.
 */
export function installOrigamiApi(api: OrigamiApi, policy: OriginPolicy = pageOriginPolicy()): () => void {
  window.origami = api;
  // Message calls run in arrival order; a chunked step (or a load) holds the ones after it until it is done.
  let queue: Promise<unknown> = Promise.resolve();
  const onMessage = (ev: MessageEvent) => {
    const legacy = parseLegacyMessage(ev.data);
    if (!legacy && !isRequest(ev.data)) return;
    const source = ev.source;
    // Any other window (a sibling or child frame, a window that only holds a reference) is ignored.
    const known = source !== null && (source === window || source === window.parent || source === window.opener);
    if (!known) return;
    if (legacy) {
      // The original app's protocol has no replies: what goes wrong is shown on the error banner.
      const banner = (msg: string) => useOrigami.getState().setError(msg);
      if (!OPEN_METHODS.has(LEGACY_METHOD) && !mayCallAll(policy, ev.origin)) banner(refusal(LEGACY_METHOD, ev.origin, policy.self));
      else if ('error' in legacy) banner(legacy.error);
      else {
        const done = queue.then(() => api.load(legacy.text, legacy.format, { filename: legacy.filename }));
        queue = done.catch(() => undefined); // a failed load is on the banner already (Engine.loadAsync)
      }
      return;
    }
    const { id, method } = ev.data;
    const target = source as Window;
    const targetOrigin = ev.origin && ev.origin !== 'null' ? ev.origin : '*';
    const reply = (msg: { id: unknown; result?: unknown; error?: string }) => {
      try {
        target.postMessage(msg, targetOrigin);
      } catch (e) {
        // A result that cannot be cloned still gets an answer.
        target.postMessage({ id, error: `${method}: the result could not be sent: ${(e as Error).message}` }, targetOrigin);
      }
    };
    const fn = (api as unknown as Record<string, unknown>)[method];
    if (typeof fn !== 'function' || !Object.prototype.hasOwnProperty.call(api, method)) {
      reply({ id, error: `unknown method "${method}"; known: ${Object.keys(api).join(', ')}` });
      return;
    }
    if (!OPEN_METHODS.has(method) && !mayCallAll(policy, ev.origin)) {
      reply({ id, error: refusal(method, ev.origin, policy.self) });
      return;
    }
    const args = Array.isArray(ev.data.args) ? ev.data.args : [];
    if (method === 'load' && typeof args[0] === 'string' && args[0].length > MAX_MESSAGE_TEXT) {
      const mb = (n: number) => `${(n / 2 ** 20).toFixed(1)} MiB`;
      reply({
        id,
        error: `load: the pattern text is ${mb(args[0].length)} (${args[0].length} characters); a message may carry at most ${mb(MAX_MESSAGE_TEXT)}. Open a bigger file in the app itself`,
      });
      return;
    }
    const run = method === 'step' ? () => stepInChunks(api, args[0]) : () => (fn as (...a: unknown[]) => unknown).apply(api, args);
    const result = queue.then(run);
    if (SERIAL_METHODS.has(method)) queue = result.catch(() => undefined);
    result.then(
      (r) => reply({ id, result: r }),
      (e: unknown) => reply({ id, error: e instanceof Error ? e.message : String(e) }),
    );
  };
  window.addEventListener('message', onMessage);
  // As the original app does, tell the framing (else the opening) page that messages are read now; only once a
  // pattern shows, so a pattern pushed in answer is not replaced by the start pattern. It carries nothing else.
  const host = window.parent !== window ? window.parent : (window.opener as Window | null);
  if (host) void api.ready().then(() => host.postMessage({ ...READY_MESSAGE }, '*'), () => undefined);
  return () => {
    window.removeEventListener('message', onMessage);
    if (window.origami === api) delete window.origami;
  };
}
