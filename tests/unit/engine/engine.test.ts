// The engine against a fake backend, in node: loading (and keeping the previous model when a load fails, in the
// import or in the backend), fold percent, pins and pulls, sleep and wake, switching and falling back, and stats.
// The fake records what the engine tells it, so each oracle is the call sequence the engine's rules imply.
import { readFileSync } from 'node:fs';
import { beforeEach, describe, expect, it } from 'vitest';
import type { BackendFactories, BackendHooks, SolverBackend } from '../../../app/engine/backend.ts';
import { createEngine, type Engine } from '../../../app/engine/engine.ts';
import type { EngineSettings, SettingsStore } from '../../../app/engine/settings.ts';
import type { Backend, Method, SolverId } from '../../../app/engine/solvers.ts';
import type { ContactOptions } from '../../../app/model/contact.ts';
import { PLASTICITY_OFF } from '../../../app/model/plasticity.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type Pin } from '../../../app/model/types.ts';
import { ImportClient } from '../../../app/worker/importClient.ts';

const library = (f: string) => readFileSync(new URL(`../../../patterns/library/${f}`, import.meta.url), 'utf8');
const MIURA = library('miura-ori.fold');
const VALLEY = library('valley-fold.fold');

/** A settings store with zustand's (next, prev) subscription, setters making a new state object. */
function makeSettings(): SettingsStore & { set(p: Partial<EngineSettings>): void } {
  const listeners = new Set<(n: EngineSettings, p: EngineSettings) => void>();
  let state: EngineSettings;
  const set = (p: Partial<EngineSettings>) => {
    const prev = state;
    state = { ...state, ...p };
    for (const l of listeners) l(state, prev);
  };
  state = {
    foldPercent: 0,
    params: DEFAULT_PARAMS,
    contact: { enabled: false, thickness: 0.005 },
    paused: false,
    solver: 'cpu',
    strain: false,
    stepsPerFrame: 10,
    current: null,
    lastError: null,
    plasticity: PLASTICITY_OFF,
    setError: (lastError) => set({ lastError }),
    setSolver: (solver) => set({ solver }),
    setPaused: (paused) => set({ paused }),
    setCurrent: (current) => set({ current }),
    setImporting: () => undefined,
  };
  return {
    getState: () => state,
    subscribe: (l) => {
      listeners.add(l);
      return () => listeners.delete(l);
    },
    set,
  };
}

/** A backend that records calls; its state is the rest shape with every z set to the fold percent / 100. */
class FakeBackend implements SolverBackend {
  readonly float32 = false;
  readonly textures = null;
  readonly loads: OrigamiModel[] = [];
  readonly folds: number[] = [];
  pins: readonly Pin[] = [];
  steps = 0;
  resets = 0;
  disposed = false;
  /** The next load of a model with this many nodes throws (a backend that cannot take it). */
  refuseNodes = -1;
  /** What restSample reports; the fixed mask it was last given. */
  kinetic = 0;
  lastFixed: Uint8Array | null = null;
  contactStats: { contacts: number; minGap: number; candidates: number; rebuilds: number } | null = null;
  readonly settleMethod = null;
  private p = new Float64Array(0);
  private model: OrigamiModel | null = null;
  private fold = 0;

  constructor(
    readonly backend: Backend,
    readonly method: Method,
    readonly hooks: BackendHooks,
  ) {}

  /** Which factory made it, by method. */
  get made(): string {
    return `${this.backend}-${this.method}`;
  }
  load(model: OrigamiModel): void {
    this.loads.push(model);
    if (model.nodeCount === this.refuseNodes) throw new Error('the backend refused it');
    this.model = model;
    this.p = Float64Array.from(model.restPositions);
  }
  setParams(): void {}
  setFoldPercent(percent: number): void {
    this.folds.push(percent);
    this.fold = percent;
  }
  setPins(pins: readonly Pin[]): void {
    this.pins = pins;
  }
  /** Every contact setting the engine passed on, in order. */
  contacts: (ContactOptions | null)[] = [];
  setContact(options: ContactOptions | null): void {
    this.contacts.push(options);
  }
  setPlasticity(): void {}
  setStrain(): void {}
  step(n: number): void {
    this.steps += n;
    for (let i = 2; i < this.p.length; i += 3) this.p[i] = this.fold / 100;
  }
  reset(): void {
    this.resets++;
    if (this.model) this.p.set(this.model.restPositions);
  }
  setState(positions: Float64Array): void {
    this.p.set(positions);
  }
  readPositions(): Promise<Float64Array> {
    return Promise.resolve(Float64Array.from(this.p));
  }
  positions(): Float64Array {
    return this.p;
  }
  restSample(fixed: Uint8Array, out: { kinetic: number; residual: number }): boolean {
    this.lastFixed = Uint8Array.from(fixed);
    out.kinetic = this.kinetic;
    out.residual = 0;
    return true;
  }
  /** Breaks the state (as a blow-up would). */
  poison(): void {
    this.p[0] = NaN;
  }
  dispose(): void {
    this.disposed = true;
  }
}

/** An off-thread backend: it runs free on its own (run) and answers step(n) asynchronously. */
class FakeWorker extends FakeBackend {
  readonly runs: boolean[] = [];
  run(on: boolean): void {
    this.runs.push(on);
  }
  stepAsync(n: number): Promise<void> {
    this.steps += n;
    return Promise.resolve();
  }
  takeArrived(): Float64Array | null {
    return null;
  }
}

interface Rig {
  engine: Engine;
  settings: ReturnType<typeof makeSettings>;
  made: FakeBackend[];
  /** The clock the engine reads (ms). */
  clock: { t: number };
  failGpu: { message: string | null };
}

function rig(): Rig {
  const settings = makeSettings();
  const made: FakeBackend[] = [];
  const failGpu = { message: null as string | null };
  const factory = (backend: Backend) => (method: Method, hooks: BackendHooks) => {
    if (backend === 'gpu' && failGpu.message) throw new Error(failGpu.message);
    const b = backend === 'worker' ? new FakeWorker(backend, method, hooks) : new FakeBackend(backend, method, hooks);
    made.push(b);
    return b;
  };
  const backends: BackendFactories = { cpu: factory('cpu'), gpu: factory('gpu'), worker: factory('worker') };
  const clock = { t: 1000 };
  const engine = createEngine({ backends, settings, importer: new ImportClient(null), now: () => clock.t });
  engine.attach();
  return { engine, settings, made, clock, failGpu };
}

const current = (r: Rig) => r.made[r.made.length - 1];

let r: Rig;
beforeEach(() => {
  r = rig();
});

describe('engine: loading', () => {
  it('a load reaches the backend and the settings', () => {
    const m = r.engine.load(MIURA, { filename: 'miura-ori.fold' });
    expect(r.engine.currentModel).toBe(m);
    expect(current(r).loads).toEqual([m]);
    expect(r.settings.getState().current?.name).toBe('miura-ori.fold');
    expect(r.settings.getState().current?.model).toBe(m);
  });

  it('a bad file keeps the previous model and names the file, sync and async', async () => {
    const m = r.engine.load(MIURA, { filename: 'miura-ori.fold' });
    const bad = '{"file_spec": 1.1, "vertices_coords": [[0,0]], "edges_vertices": [[0, 9]]}';
    expect(() => r.engine.load(bad, { filename: 'bad.fold' })).toThrow(/bad\.fold/);
    await expect(r.engine.loadAsync(bad, { filename: 'bad2.fold' })).rejects.toThrow(/bad2\.fold/);
    expect(r.engine.currentModel).toBe(m);
    expect(r.settings.getState().current?.name).toBe('miura-ori.fold');
    expect(r.settings.getState().lastError).toMatch(/bad2\.fold/);
    expect(current(r).loads).toEqual([m]); // a file that fails to import never reaches the backend
  });

  it('a model the backend refuses leaves the previous one shown and loaded in the backend again', async () => {
    const miura = r.engine.load(MIURA, { filename: 'miura-ori.fold' });
    const b = current(r);
    const valleyNodes = (JSON.parse(VALLEY) as { vertices_coords: unknown[] }).vertices_coords.length;
    expect(valleyNodes).not.toBe(miura.nodeCount);
    b.refuseNodes = valleyNodes;
    expect(() => r.engine.load(VALLEY, { filename: 'valley-fold.fold' })).toThrow(/valley-fold\.fold: the backend refused it/);
    expect(r.engine.currentModel).toBe(miura);
    expect(b.loads.map((m) => m.nodeCount)).toEqual([miura.nodeCount, valleyNodes, miura.nodeCount]);
    expect(b.loads[2]).toBe(miura);
    await expect(r.engine.loadAsync(VALLEY, { filename: 'v.fold' })).rejects.toThrow(/the backend refused it/);
    expect(r.engine.currentModel).toBe(miura);
    expect(r.settings.getState().current?.name).toBe('miura-ori.fold');
    // It still steps the previous model.
    await r.engine.step(5);
    expect(b.steps).toBe(5);
  });

  it('step and positions before any load are refused by name', async () => {
    expect(() => r.engine.step(1)).toThrow(/step: no model loaded yet/);
    await expect(r.engine.positions()).rejects.toThrow(/positions: no model loaded yet/);
    r.engine.load(MIURA);
    expect(() => r.engine.step(-1)).toThrow(/step: n must be a non-negative integer, got -1/);
  });
});

describe('engine: fold percent, pins and pulls', () => {
  it('fold percent reaches the backend once per change, and the positions follow', async () => {
    const m = r.engine.load(MIURA);
    const b = current(r);
    expect(b.folds).toEqual([0]);
    r.settings.set({ foldPercent: 60 });
    r.engine.frame();
    r.engine.frame();
    expect(b.folds).toEqual([0, 60]);
    const p = await r.engine.positions();
    // The fake sets every internal z to 0.6; pattern z is internal · scale + center.
    expect(p[0][2]).toBeCloseTo(0.6 * m.scale + m.center[2], 12);
  });

  it('pins convert to the internal frame and reach the backend; pulls keep their stiffness', () => {
    const m = r.engine.load(MIURA);
    const b = current(r);
    r.engine.pin(3, [m.center[0] + 2 * m.scale, m.center[1], m.center[2] - m.scale]);
    r.engine.pin(4, [m.center[0], m.center[1], m.center[2]], 50);
    r.engine.frame();
    expect(b.pins).toEqual([
      { node: 3, x: 2, y: 0, z: -1 },
      { node: 4, x: 0, y: 0, z: 0, stiffness: 50 },
    ]);
    // Only the hard pin holds its node fixed in the rest sample.
    expect(b.lastFixed?.[3]).toBe(1);
    expect(b.lastFixed?.[4]).toBe(0);
    expect(r.engine.unpin(3)).toBe(true);
    expect(r.engine.unpin(3)).toBe(false);
    r.engine.frame();
    expect(b.pins.map((p) => p.node)).toEqual([4]);
    expect(r.engine.stats().pins).toBe(1);
  });

  it('bad pin input is refused by name and changes nothing', () => {
    const m = r.engine.load(MIURA);
    expect(() => r.engine.pin(m.nodeCount, [0, 0, 0])).toThrow(`pin: vertex must be an integer index 0…${m.nodeCount - 1}, got ${m.nodeCount}`);
    expect(() => r.engine.pin(1.5, [0, 0, 0])).toThrow(/pin: vertex must be an integer index/);
    expect(() => r.engine.pin(0, [0, 0])).toThrow(/pin: target must be \[x, y, z\] finite numbers, got \[0,0\]/);
    expect(() => r.engine.pin(0, [0, NaN, 0])).toThrow(/pin: target must be/);
    expect(() => r.engine.pin(0, [0, 0, 0], -1)).toThrow(/pull: stiffness must be a positive number, got -1/);
    expect(() => r.engine.unpin(-1)).toThrow(/unpin: vertex must be an integer index/);
    expect(r.engine.stats().pins).toBe(0);
  });

  it('a new model drops the pins', () => {
    r.engine.load(MIURA);
    r.engine.pin(0, [0, 0, 0]);
    r.engine.load(VALLEY);
    r.engine.frame();
    expect(current(r).pins).toEqual([]);
  });
});

describe('engine: sleep and wake', () => {
  it('two rest samples in a row put it to sleep; a change wakes it and it steps again', () => {
    r.engine.load(MIURA);
    const b = current(r);
    b.kinetic = 1e9; // moving
    r.engine.frame();
    r.engine.frame();
    expect(r.engine.asleep).toBe(false);
    expect(b.steps).toBe(20);
    b.kinetic = 0; // at rest
    r.engine.frame();
    expect(r.engine.asleep).toBe(false);
    r.engine.frame();
    expect(r.engine.asleep).toBe(true);
    expect(b.steps).toBe(40);
    r.engine.frame(); // asleep: no steps
    expect(b.steps).toBe(40);
    expect(r.engine.stats().asleep).toBe(true);
    r.settings.set({ foldPercent: 30 });
    expect(r.engine.asleep).toBe(false);
    expect(r.engine.stats().rest.lastWake).toBe('fold');
    r.engine.frame();
    expect(b.steps).toBe(50);
    r.engine.frame();
    r.engine.frame();
    expect(r.engine.asleep).toBe(true);
    r.engine.pin(0, [0, 0, 0]);
    expect(r.engine.asleep).toBe(false);
    expect(r.engine.stats().rest.lastWake).toBe('pins');
  });

  it('paused: no steps in the frame loop, and the loop stops asking for frames', () => {
    r.engine.load(MIURA);
    let asked = 0;
    r.engine.setFrameRequester(() => asked++);
    r.settings.set({ paused: true });
    asked = 0;
    r.engine.frame();
    expect(current(r).steps).toBe(0);
    expect(asked).toBe(0);
    r.settings.set({ paused: false });
    expect(asked).toBe(1); // resume wakes and asks for a frame
    r.engine.frame();
    expect(current(r).steps).toBe(10);
    expect(asked).toBe(2); // stepping: the loop asks for the next frame
  });

  it('a blown-up state is never drawn: paused, reset to rest, said', () => {
    r.engine.load(MIURA);
    const b = current(r);
    b.poison();
    r.engine.frame();
    expect(r.settings.getState().paused).toBe(true);
    expect(b.resets).toBe(1);
    expect(r.settings.getState().lastError).toMatch(/non-finite positions/);
  });
});

describe('engine: switching and falling back', () => {
  it('a new choice disposes the old backend and loads the model into the new one', () => {
    const m = r.engine.load(MIURA);
    r.settings.set({ foldPercent: 40 });
    const cpu = current(r);
    r.settings.set({ solver: 'gpu-fire' satisfies SolverId });
    expect(r.engine.syncSolver()).toBe('gpu-fire');
    const gpu = current(r);
    expect(cpu.disposed).toBe(true);
    expect(gpu.loads).toEqual([m]);
    expect(gpu.folds).toEqual([40]);
    expect(r.engine.stats().solver).toBe('gpu-fire');
    expect(gpu.made).toBe('gpu-fire');
    expect(r.engine.stats().rest.lastWake).toBe('solver');
  });

  it('a backend that cannot start: the error says so and the main-thread CPU runs', () => {
    const m = r.engine.load(MIURA);
    r.failGpu.message = 'no float render targets';
    r.settings.set({ solver: 'gpu' });
    expect(r.engine.syncSolver()).toBe('cpu');
    expect(current(r).made).toBe('cpu-explicit');
    expect(r.settings.getState().solver).toBe('cpu');
    expect(r.settings.getState().lastError).toBe('The GPU solver could not start (no float render targets); using the CPU solver.');
    expect(current(r).loads).toEqual([m]);
  });

  it('a backend that fails while running: the error says so and the main-thread CPU takes over', () => {
    const m = r.engine.load(MIURA);
    r.settings.set({ solver: 'cpu-fire-worker' });
    r.engine.frame();
    const worker = current(r);
    expect(worker.made).toBe('worker-fire');
    worker.hooks.failed('it threw');
    expect(worker.disposed).toBe(true);
    expect(r.settings.getState().solver).toBe('cpu');
    expect(r.settings.getState().lastError).toBe('The worker solver failed (it threw); using the main-thread CPU solver.');
    expect(current(r).made).toBe('cpu-explicit');
    expect(r.engine.stats().solver).toBe('cpu');
    expect(current(r).loads).toEqual([m]);
    // A replaced backend's calls are dropped.
    worker.hooks.failed('again');
    expect(r.settings.getState().lastError).toMatch(/it threw/);
  });

  it('self-contact on a GPU choice keeps the GPU backend and hands it the thickness, once per change', () => {
    r.engine.load(MIURA);
    r.settings.set({ solver: 'gpu' });
    r.engine.frame();
    const gpu = current(r);
    expect(gpu.made).toBe('gpu-explicit');
    r.settings.set({ contact: { enabled: true, thickness: 0.005 } });
    r.engine.frame();
    r.engine.frame();
    r.settings.set({ contact: { enabled: false, thickness: 0.005 } });
    r.engine.frame();
    expect(r.settings.getState().solver).toBe('gpu');
    expect(current(r)).toBe(gpu);
    expect(gpu.contacts.slice(-2)).toEqual([{ thickness: 0.005 }, null]);
    expect(gpu.contacts.filter((c) => c !== null)).toHaveLength(1);
  });
});

describe('engine: stats', () => {
  it('counts steps, frames and the per-second rates by the clock it is given', async () => {
    const m = r.engine.load(MIURA);
    const b = current(r);
    b.kinetic = 1e9;
    // Six frames 100 ms apart, 10 steps each: the 500 ms window closes on the sixth with 60 loop steps in it. A
    // step(7) inside the window counts in the totals, not in the loop's rate.
    for (let i = 0; i < 5; i++) {
      r.engine.frame();
      r.clock.t += 100;
    }
    await r.engine.step(7);
    r.engine.frame();
    let s = r.engine.stats();
    expect(s.stepsTotal).toBe(67);
    expect(s.frames).toBe(6);
    expect(s.framesLastSecond).toBe(6);
    expect(s.stepsLastSecond).toBe(67);
    expect(s.stepsPerSecond).toBe((60 * 1000) / 500);
    expect(s.nodes).toBe(m.nodeCount);
    expect(s.solver).toBe('cpu');
    expect(s.workerStepMsLastSecond).toBeUndefined();
    // A second later the per-second counts are empty.
    r.clock.t += 1100;
    s = r.engine.stats();
    expect(s.stepsLastSecond).toBe(0);
    expect(s.framesLastSecond).toBe(0);
    expect(s.stepsTotal).toBe(67);
  });

  it('an off-thread backend reports its steps and ms; contact gaps come in pattern units', () => {
    const m = r.engine.load(MIURA);
    r.settings.set({ solver: 'cpu-worker' });
    r.engine.frame();
    const w = current(r) as FakeWorker;
    // The frame loop only tells it to run; it steps on its own.
    expect(w.steps).toBe(0);
    expect(w.runs.at(-1)).toBe(true);
    w.hooks.stepped(30, 12, true);
    w.hooks.stepped(5, 2, false);
    let s = r.engine.stats();
    expect(s.stepsTotal).toBe(35);
    expect(s.workerStepMsLastSecond).toBe(14);
    expect(s.contact).toEqual({ enabled: false, thickness: 0.005, contacts: null, minGap: null });
    r.settings.set({ contact: { enabled: true, thickness: 0.01 } });
    w.contactStats = { contacts: 3, minGap: 0.002, candidates: 9, rebuilds: 1 };
    s = r.engine.stats();
    expect(s.contact.contacts).toBe(3);
    expect(s.contact.minGap).toBeCloseTo(0.002 * m.scale, 15);
  });
});
