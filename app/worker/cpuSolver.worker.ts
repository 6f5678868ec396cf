// The solver worker: owns a CpuSolver (float64, the same code as the main-thread 'cpu' choice) or, when its first
// message says so, a FireSolver ('cpu-fire-worker') or a SettleSolver ('cpu-settle-worker'), and steps it off the main thread. Commands are handled strictly in the order sent; between chunks of steps the worker yields, so new
// commands (pins from a drag, fold %, params) get in within about one time slice. See app/worker/README.md.
/// <reference lib="webworker" />
import { CpuSolver } from '../model/cpuSolver.ts';
import { FireSolver } from '../model/fireSolver.ts';
import { SettleSolver } from '../model/settleSolver.ts';
import type { ContactOptions } from '../model/contact.ts';
import type { Pin } from '../model/types.ts';
import { cpuRestSample, type RestSample } from '../engine/sleep.ts';
import { ChunkSizer, pauseBeforeNext } from './chunkSizer.ts';
import { enqueue, isToWorker, type FromWorker, type ToWorker, type WorkerFrame, type WorkerKind } from './protocol.ts';

/** Position buffers in circulation: one the main thread holds, one in flight, one free to fill. */
const POOL_SIZE = 3;

const scope = self as unknown as DedicatedWorkerGlobalScope;
// FireSolver: the rest sample's residual is FIRE's force array at the start of its last step (elastic +
// pulls, fixed nodes zeroed), the same residual CpuSolver's `forces` holds (that one with damping, which FIRE has not).
type HostedSolver = CpuSolver | FireSolver | SettleSolver;

/** The solver of each kind: a worker method added to the registry fails to compile until it is built here. */
const BUILD: Record<WorkerKind, () => HostedSolver> = {
  explicit: () => new CpuSolver(),
  fire: () => new FireSolver(),
  // The worker's settle solver: from 1,000 nodes an L-BFGS polish, a chunk's steps as its iterations (no long block).
  settle: () => new SettleSolver({ finish: true }),
};

let solver: HostedSolver = new CpuSolver();
const sizer = new ChunkSizer();
const queue: ToWorker[] = [];
const pool: Float64Array[] = [];
const rest: RestSample = { kinetic: 0, residual: 0 };
const transfer: Transferable[] = [];
const frame: WorkerFrame = {
  type: 'frame', gen: 0, epoch: 0, buf: null, steps: 0, explicit: false, kinetic: NaN, residual: NaN, ms: 0, contacts: NaN, minGap: NaN,
};
/** Contact options as last set: kept across a 'solver' change (the new solver gets them too). */
let contactOptions: ContactOptions | null = null;

let loaded = false;
let nodeCount = 0;
let gen = 0;
let epoch = 0;
let running = false;
let maxSteps = 0;
let fixed = new Uint8Array(0);
/** Nodes moved since the last frame was posted (a command, or a post skipped for want of a free buffer). */
let unsent = false;
let scheduled = false;
let timer: ReturnType<typeof setTimeout> | null = null;
/** The step command at the head of the queue: steps still to take. */
let stepLeft = -1;
/** Free-running: no chunk before this time (performance.now()), the pacing of a chunk that took its full cap. */
let nextChunkAt = 0;
let mass: Float64Array = new Float64Array(0);

// A zero-delay yield: a MessageChannel task, not setTimeout(0) (clamped to 4 ms once nested). Every FAIR_YIELD_MS of
// back-to-back chunks the yield is a timer instead: a host that runs a busy port ahead of other tasks (node does) still
// delivers the main thread's commands. A timer set from a port task is not nested, so it is not clamped.
const FAIR_YIELD_MS = 50;
let lastTimerYield = 0;
const tick = new MessageChannel();
const onTick = (): void => {
  scheduled = false;
  pump();
};
tick.port1.onmessage = onTick;

scope.onmessage = (ev: MessageEvent) => {
  if (!isToWorker(ev.data)) return;
  if (ev.data.type === 'buffer') {
    takeBuffer(ev.data.buf);
    return;
  }
  // A new model makes the old one's pending steps pointless: they end now (answered at once, in order) rather than
  // holding the load back for as long as they would take (a step(100000) on a big model is minutes).
  if (ev.data.type === 'load') abandonSteps();
  enqueue(queue, ev.data);
  schedule(0);
};

function abandonSteps(): void {
  if (stepLeft > 0) stepLeft = 0;
  for (const m of queue) if (m.type === 'step') m.n = 0;
}

/** Runs pump() after `delayMs` (0: as the next task); a sooner request replaces a later one. */
function schedule(delayMs: number): void {
  if (delayMs > 0) {
    if (timer !== null || scheduled) return;
    timer = setTimeout(() => {
      timer = null;
      pump();
    }, delayMs);
    return;
  }
  if (timer !== null) {
    clearTimeout(timer);
    timer = null;
  }
  if (scheduled) return;
  scheduled = true;
  const now = performance.now();
  if (now - lastTimerYield >= FAIR_YIELD_MS) {
    lastTimerYield = now;
    setTimeout(onTick, 0);
  } else tick.port2.postMessage(0);
}

function post(m: FromWorker, t: Transferable[] = []): void {
  scope.postMessage(m, t);
}

/** Handles queued commands in order; runs at most one chunk of steps, then yields. */
function pump(): void {
  try {
    while (queue.length > 0) {
      const m = queue[0];
      if (m.type === 'step') {
        if (stepLeft < 0) stepLeft = loaded ? m.n : 0;
        if (stepLeft > 0) {
          stepLeft -= chunk(stepLeft, true);
          if (stepLeft > 0) {
            schedule(0);
            return;
          }
        }
        stepLeft = -1;
        queue.shift();
        post({ type: 'done', id: m.id });
        continue;
      }
      queue.shift();
      if (m.type !== 'buffer') apply(m);
    }
    if (running && loaded && maxSteps > 0) {
      // A command that arrived during the pacing wait is handled at once, but the next chunk keeps its time.
      const now = performance.now();
      if (now < nextChunkAt) {
        schedule(nextChunkAt - now);
        return;
      }
      const n = chunk(maxSteps, false);
      const wait = pauseBeforeNext(n, maxSteps, now, performance.now());
      nextChunkAt = performance.now() + wait;
      schedule(wait);
      return;
    }
    if (unsent) postFrame(0, false, 0);
  } catch (e) {
    post({ type: 'error', message: e instanceof Error ? e.message : String(e) });
  }
}

/** A queued command other than a step (buffers never queue: onmessage takes them at once). */
function apply(m: Exclude<ToWorker, { type: 'step' | 'buffer' }>): void {
  switch (m.type) {
    case 'solver':
      // Sent first, before any load; a later one would drop the model (the main side never sends one).
      solver = BUILD[m.kind]();
      solver.setContact(contactOptions);
      loaded = false;
      break;
    case 'load':
      solver.load(m.model);
      loaded = true;
      gen = m.gen;
      nodeCount = m.model.nodeCount;
      mass = m.model.nodeMass;
      fixed = new Uint8Array(nodeCount);
      sizer.forget();
      pool.length = 0;
      for (let i = 0; i < POOL_SIZE; i++) pool.push(new Float64Array(3 * nodeCount));
      unsent = true;
      break;
    case 'params':
      solver.setParams(m.params);
      break;
    case 'fold':
      solver.setFoldPercent(m.percent);
      break;
    case 'plasticity':
      solver.setPlasticity(m.options);
      break;
    case 'pins':
      setPins(m.pins);
      break;
    case 'contact':
      contactOptions = m.options;
      solver.setContact(m.options);
      break;
    case 'reset':
      solver.reset();
      gen = m.gen;
      unsent = true;
      break;
    case 'state':
      solver.setState(m.positions);
      gen = m.gen;
      unsent = true;
      break;
    case 'run':
      running = m.on;
      maxSteps = m.maxSteps;
      epoch = m.epoch;
      break;
    case 'read': {
      const p = loaded ? Float64Array.from(solver.positions) : new Float64Array(0);
      post({ type: 'positions', id: m.id, gen, positions: p }, [p.buffer]);
      break;
    }
  }
}

function setPins(pins: Pin[]): void {
  solver.setPins(pins);
  fixed.fill(0);
  for (const p of pins) {
    if (!Number.isFinite(p.stiffness ?? Infinity) && p.node >= 0 && p.node < nodeCount) fixed[p.node] = 1;
  }
  unsent = true; // fixed pins move their nodes at once
}

/** Up to `cap` steps, as many as fit the time slice; posts the frame; returns the steps taken. */
function chunk(cap: number, explicit: boolean): number {
  const n = sizer.next(cap);
  const t0 = performance.now();
  solver.step(n);
  const ms = performance.now() - t0;
  sizer.record(n, solver instanceof SettleSolver ? ms - solver.finishMs : ms); // a finish is no step cost
  postFrame(n, explicit, ms);
  return n;
}

function postFrame(steps: number, explicit: boolean, ms: number): void {
  if (!loaded) return;
  const f = frame;
  f.gen = gen;
  f.epoch = epoch;
  f.steps = steps;
  f.explicit = explicit;
  f.ms = ms;
  if (steps > 0) {
    cpuRestSample(mass, solver.velocities, solver.forces, fixed, rest);
    f.kinetic = rest.kinetic;
    f.residual = rest.residual;
  } else {
    f.kinetic = NaN;
    f.residual = NaN;
  }
  const c = solver.contactStats;
  f.contacts = c ? c.contacts : NaN;
  f.minGap = c ? c.minGap : NaN;
  if (solver instanceof SettleSolver) f.method = solver.method;
  const buf = pool.pop() ?? null;
  f.buf = buf;
  transfer.length = 0;
  if (buf) {
    buf.set(solver.positions);
    transfer.push(buf.buffer);
    unsent = false;
  } else {
    unsent = true; // posted when a buffer comes back
  }
  // Steps are reported even without a buffer: the main thread counts them.
  if (buf || steps > 0) post(f, transfer);
}

function takeBuffer(buf: Float64Array): void {
  // A buffer of an earlier model (another size) is dropped; this model's pool was made at load.
  if (buf.length !== 3 * nodeCount || pool.length >= POOL_SIZE) return;
  pool.push(buf);
  if (unsent && !running && queue.length === 0) postFrame(0, false, 0);
}
