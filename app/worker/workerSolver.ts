// The main thread's side of the solver worker: a Solver (app/model/types.ts) whose steps run in a Web Worker, so the
// page renders and takes input while the other core steps. Commands are posted in order and never awaited; the
// worker answers with frames (newest positions, steps taken, a rest sample), which this class filters (a stale load
// or reset is dropped) and keeps only the newest of, handing older buffers straight back for reuse.
import type { ContactOptions, ContactStats } from '../model/contact.ts';
import type { OrigamiModel, Pin, Solver, SolverParams } from '../model/types.ts';
import type { FromWorker, ToWorker, WorkerFrame, WorkerKind } from './protocol.ts';
import { checkPlasticity, type PlasticityOptions } from '../model/plasticity.ts';
import type { SettleMethod } from '../model/settlePolicy.ts';

export interface WorkerSolverHooks {
  /**
   * Every frame as it arrives. `current`: of the load/reset now shown (its rest sample counts); a stale one still
   * reports its steps (they were taken: step(n) before a load counts its n).
   */
  onFrame(f: WorkerFrame, current: boolean): void;
  /** The worker failed (an exception in it, or it could not start): plain words. */
  onFailure(message: string): void;
}

type Pending = { resolve: (v: Float64Array | undefined) => void; reject: (e: Error) => void };

export class WorkerSolver implements Solver {
  private readonly worker: Worker;
  private gen = 0;
  private nextId = 1;
  private readonly pending = new Map<number, Pending>();
  /** Ids of pending requests that are step commands. */
  private readonly steps = new Set<number>();
  /** The newest frame with positions not yet taken by the main thread. */
  private newest: WorkerFrame | null = null;
  private failed: string | null = null;
  private run = { on: false, maxSteps: 0, epoch: -1 };
  private readonly bufferMsg: { type: 'buffer'; buf: Float64Array | null } = { type: 'buffer', buf: null };
  private readonly bufferTransfer: Transferable[] = [];
  private contactOn = false;
  /** The settle kind's method as of the newest current frame (null for the other kinds, and before one). */
  settleMethod: SettleMethod | null = null;
  /** Candidates and rebuilds are the worker's business: only contacts and minGap come across. */
  private readonly contact: ContactStats = { contacts: 0, minGap: Infinity, candidates: 0, rebuilds: 0 };

  /** `kind`: which solver the worker hosts, told in the first message (one worker script for both). */
  constructor(private readonly hooks: WorkerSolverHooks, worker?: Worker, readonly kind: WorkerKind = 'explicit') {
    this.worker = worker ?? new Worker(new URL('./cpuSolver.worker.ts', import.meta.url), { type: 'module' });
    this.worker.onmessage = (ev: MessageEvent<FromWorker>) => this.receive(ev.data);
    this.worker.onerror = (ev: ErrorEvent) => {
      ev.preventDefault();
      this.fail(ev.message || 'the worker script failed to load or threw');
    };
    this.worker.onmessageerror = () => this.fail('a message from the worker could not be read');
    this.send({ type: 'solver', kind });
  }

  load(model: OrigamiModel): void {
    this.gen++;
    this.dropNewest();
    // Structured clone copies the model's typed arrays once per load; the main thread keeps its own.
    this.send({ type: 'load', gen: this.gen, model });
  }

  setParams(params: Partial<SolverParams>): void {
    this.send({ type: 'params', params });
  }

  setFoldPercent(percent: number): void {
    this.send({ type: 'fold', percent });
  }

  /** Plastic creases on or off (plasticity.ts); bad options throw here, on the main thread. */
  setPlasticity(options: PlasticityOptions | null): void {
    this.send({ type: 'plasticity', options: checkPlasticity(options) });
  }

  setPins(pins: readonly Pin[]): void {
    this.send({ type: 'pins', pins: pins as Pin[] });
  }

  setContact(options: ContactOptions | null): void {
    this.contactOn = options !== null;
    this.contact.contacts = 0;
    this.contact.minGap = Infinity;
    this.send({ type: 'contact', options });
  }

  /** Contact counts of the newest frame with steps; null while contact is off. */
  get contactStats(): Readonly<ContactStats> | null {
    return this.contactOn ? this.contact : null;
  }

  /** Solver.step: posts n steps and returns at once; stepAndWait(n) resolves when they are taken. */
  step(n: number): void {
    void this.stepAndWait(n).catch(() => undefined);
  }

  stepAndWait(n: number): Promise<void> {
    return this.request((id) => ({ type: 'step', id, n }), true).then(() => undefined);
  }

  async readPositions(): Promise<Float64Array> {
    return (await this.request((id) => ({ type: 'read', id }))) as Float64Array;
  }

  reset(): void {
    this.gen++;
    this.dropNewest();
    this.send({ type: 'reset', gen: this.gen });
  }

  /** Solver.setState: the worker starts from these positions (a copy is sent); frames before it are stale. */
  setState(positions: Float64Array): void {
    this.gen++;
    this.dropNewest();
    this.send({ type: 'state', gen: this.gen, positions: Float64Array.from(positions) });
  }

  /** Free-running on or off (posts only a change): at most `maxSteps` steps a frame period; samples tagged `epoch`. */
  setRunning(on: boolean, maxSteps: number, epoch: number): void {
    const r = this.run;
    if (r.on === on && r.maxSteps === maxSteps && r.epoch === epoch) return;
    r.on = on;
    r.maxSteps = maxSteps;
    r.epoch = epoch;
    this.send({ type: 'run', on, maxSteps, epoch });
  }

  /** The newest positions of the current load/reset not yet taken, or null; give the frame back with recycle(). */
  take(): WorkerFrame | null {
    const f = this.newest;
    this.newest = null;
    return f;
  }

  /** Hands a taken frame's buffer back to the worker (transferred, so the main thread no longer holds it). */
  recycle(f: WorkerFrame): void {
    const buf = f.buf;
    f.buf = null;
    if (!buf || this.failed !== null) return;
    this.bufferMsg.buf = buf;
    this.bufferTransfer[0] = buf.buffer;
    this.worker.postMessage(this.bufferMsg, this.bufferTransfer);
    this.bufferMsg.buf = null;
  }

  /**
   * Stops the worker. A step(n) still running settles (resolves: its solver and model are gone, nothing to wait for)
   * and a read rejects; Engine.positions() then reads the solver that replaced it.
   */
  dispose(): void {
    this.worker.terminate();
    for (const [id, p] of this.pending) {
      if (this.steps.has(id)) p.resolve(undefined);
      else p.reject(new Error('the worker solver was replaced'));
    }
    this.pending.clear();
    this.steps.clear();
    this.newest = null;
    this.failed = 'the worker solver was replaced';
  }

  private send(m: ToWorker): void {
    if (this.failed === null) this.worker.postMessage(m);
  }

  /** `step`: a step command, which dispose() resolves rather than rejects. */
  private request(make: (id: number) => ToWorker, step = false): Promise<Float64Array | undefined> {
    if (this.failed !== null) return Promise.reject(new Error(this.failed));
    const id = this.nextId++;
    if (step) this.steps.add(id);
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.worker.postMessage(make(id));
    });
  }

  private receive(m: FromWorker): void {
    switch (m.type) {
      case 'frame': {
        if (m.gen !== this.gen) {
          this.hooks.onFrame(m, false);
          this.recycle(m); // a stale load or reset: never shown (the worker drops a buffer of another model's size)
          return;
        }
        this.hooks.onFrame(m, true);
        if (m.method) this.settleMethod = m.method;
        if (m.steps > 0 && this.contactOn && !Number.isNaN(m.contacts)) {
          this.contact.contacts = m.contacts;
          this.contact.minGap = m.minGap;
        }
        if (m.buf) {
          if (this.newest) this.recycle(this.newest);
          this.newest = m;
        }
        return;
      }
      case 'done':
      case 'positions': {
        const p = this.pending.get(m.id);
        if (!p) return;
        this.pending.delete(m.id);
        this.steps.delete(m.id);
        p.resolve(m.type === 'positions' ? m.positions : undefined);
        return;
      }
      case 'error':
        this.fail(m.message);
        return;
    }
  }

  private fail(message: string): void {
    if (this.failed !== null) return;
    this.failed = message;
    this.worker.terminate();
    this.rejectAll(`the worker solver failed: ${message}`);
    this.hooks.onFailure(message);
  }

  private rejectAll(message: string): void {
    for (const p of this.pending.values()) p.reject(new Error(message));
    this.pending.clear();
    this.steps.clear();
  }

  private dropNewest(): void {
    if (this.newest) this.recycle(this.newest);
    this.newest = null;
  }
}
