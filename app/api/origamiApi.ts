// The automation API: `window.origami` for scripts and tests in the page, and the same methods over
// postMessage for a parent page embedding the app in an iframe. Vertices and coordinates are FOLD vertex
// indices and pattern coordinates (the file's own units and frame); conversion to the solver's internal
// frame happens in Simulation. Documented in app/api/README.md.
import { Matrix4 } from 'three';
import type { PatternFormat } from '../fold/types';
import { DEFAULT_PARAMS, type SolverParams } from '../model/types';
import type { SimStats, Simulation } from '../scene/simulation';
import { sheetWorldMatrix } from '../xr/modelTransform';
import { xrRuntime, type XrStats } from '../xr/xrRuntime';
import { SOLVERS } from '../scene/deps';
import { useOrigami, type SolverChoice } from '../store';

export interface LoadSummary {
  nodes: number;
  faces: number;
  creases: number;
  warnings: string[];
}

export interface OrigamiApi {
  /** Resolves when the app has a renderer, a model, and has drawn a frame. */
  ready(): Promise<void>;
  /** Imports in a Web Worker; `allowLarge` lifts the size limit (Simulation.MAX_IMPORT_CHARS). */
  load(text: string, format?: PatternFormat, options?: { allowLarge?: boolean }): Promise<LoadSummary>;
  /** An example of the built-in library by id (patterns/index.ts). */
  loadExample(id: string): Promise<LoadSummary>;
  setFoldPercent(p: number): Promise<void>;
  setParams(p: Partial<SolverParams>): Promise<SolverParams>;
  pause(): Promise<void>;
  resume(): Promise<void>;
  reset(): Promise<void>;
  step(n: number): Promise<void>;
  positions(): Promise<number[][]>;
  pin(vertex: number, xyz: [number, number, number]): Promise<void>;
  pull(vertex: number, xyz: [number, number, number], stiffness: number): Promise<void>;
  unpin(vertex: number): Promise<boolean>;
  /** xr: immersive-mode state (presenting, views, hands, grabs); xrStepsPerFrame: steps chosen per XR frame (0 outside XR). */
  stats(): Promise<SimStats & { xrStepsPerFrame: number; xr: XrStats }>;
  worldMatrix(): Promise<number[]>;
  /** Extras for tests and tools: which solver runs (the model restarts from rest), strain colouring. */
  setSolver(solver: SolverChoice): Promise<void>;
  setStrain(on: boolean): Promise<void>;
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

export function createOrigamiApi(sim: Simulation, loadExample: (id: string) => Promise<void>): OrigamiApi {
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
      await sim.loadAsync(text, { format, filename: format ? `pattern.${format}` : undefined, allowLarge: options?.allowLarge === true });
      return summary();
    },
    async loadExample(id) {
      await loadExample(id);
      return summary();
    },
    async setFoldPercent(p) {
      if (typeof p !== 'number' || !Number.isFinite(p)) throw new Error(`setFoldPercent: expected a number −100…100, got ${String(p)}`);
      useOrigami.getState().setFoldPercent(p);
    },
    async setParams(p) {
      if (typeof p !== 'object' || p === null) throw new Error('setParams: expected an object like { EA: 20 }');
      for (const [k, v] of Object.entries(p)) {
        if (!(k in DEFAULT_PARAMS)) throw new Error(`setParams: unknown parameter "${k}"; known: ${Object.keys(DEFAULT_PARAMS).join(', ')}`);
        if (typeof v !== 'number' || !Number.isFinite(v) || v < 0) throw new Error(`setParams: ${k} must be a non-negative number, got ${String(v)}`);
      }
      useOrigami.getState().setParams(p);
      return { ...useOrigami.getState().params };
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
      return { ...sim.stats(), xrStepsPerFrame: xr.stepsPerFrame, xr };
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
    async setStepsPerFrame(n) {
      if (typeof n !== 'number' || !Number.isFinite(n) || n < 0) throw new Error(`setStepsPerFrame: expected a non-negative number, got ${String(n)}`);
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
 * Installs the API on window.origami and answers postMessage requests `{ id, method, args }` with
 * `{ id, result }` or `{ id, error }` (error: the message string). Any origin may call: the API exposes
 * nothing but the simulation the embedding page is showing. Returns an uninstall function.
 */
export function installOrigamiApi(api: OrigamiApi): () => void {
  window.origami = api;
  const onMessage = (ev: MessageEvent) => {
    if (!isRequest(ev.data)) return;
    const { id, method } = ev.data;
    const args = Array.isArray(ev.data.args) ? ev.data.args : [];
    const reply = (msg: { id: unknown; result?: unknown; error?: string }) => {
      const target = ev.source as WindowProxy | MessagePort | null;
      if (!target) return;
      if ('window' in target) target.postMessage(msg, ev.origin && ev.origin !== 'null' ? ev.origin : '*');
      else target.postMessage(msg);
    };
    const fn = (api as unknown as Record<string, unknown>)[method];
    if (typeof fn !== 'function' || !Object.prototype.hasOwnProperty.call(api, method)) {
      reply({ id, error: `unknown method "${method}"; known: ${Object.keys(api).join(', ')}` });
      return;
    }
    Promise.resolve()
      .then(() => (fn as (...a: unknown[]) => unknown).apply(api, args))
      .then(
        (result) => reply({ id, result }),
        (e: unknown) => reply({ id, error: e instanceof Error ? e.message : String(e) }),
      );
  };
  window.addEventListener('message', onMessage);
  return () => {
    window.removeEventListener('message', onMessage);
    if (window.origami === api) delete window.origami;
  };
}
