// Self-contact on the GPU: the float64 term's energy (app/model/contact.ts, hingeContact.ts) in float32 passes.
// The pair list is built on the CPU by ContactTerm's own broad phase, from positions read back ASYNCHRONOUSLY, and
// uploaded as a texture; per step a pair pass (contactPair.frag.glsl) gives each pair's four node forces and its
// distance, a gather pass (contactGather.frag.glsl) sums them per node, and the integrating pass adds them and bounds
// the node's step (contactLimit.glsl). The hinge barrier joins the crease pass. docs/CONTACT.md §On the GPU.
//
// Why nothing tunnels while a list is on its way: a list built at x_b holds every pair within t + skin of x_b, so it
// stays complete while each node is within skin/2 of x_b. The integrating pass keeps every node within LEASH·skin of
// the active list's build positions AND, while a rebuild is in flight, of the positions that rebuild reads (so the
// new list is complete when it arrives), and no node steps further than CLOSE_SHARE/2 of its smallest listed pair
// distance (so no listed pair closes by more than CLOSE_SHARE of its gap in one step). A 1×1 check every
// CHECK_INTERVAL steps (max distance moved, min pair distance; pairs in contact) says when to rebuild.
//
// Which pairs are drawn (contactLeash.ts): the list is uploaded in order of build distance, and the leash radius L
// (at most LEASH·skin) adapts to the sheet's measured speed; only the prefix of pairs nearer than t + 2 L + spare at
// the build is drawn by the pair pass and read by the gather, since the others cannot be within t.
import type { DataTexture, Texture, WebGLRenderer, WebGLRenderTarget } from 'three';
import { ContactTerm, type ContactOptions, type ContactStats } from '../model/contact.ts';
import { cullBuffers, cullList, type PairList } from './contactCull.ts';
import { ContactListClient, type BuiltList } from '../worker/contactListClient.ts';
import type { OrigamiModel } from '../model/types.ts';
import pairShader from '../shaders/contactPair.frag.glsl?raw';
import gatherShader from '../shaders/contactGather.frag.glsl?raw';
import movedShader from '../shaders/contactMoved.frag.glsl?raw';
import copyShader from '../shaders/copy.frag.glsl?raw';
import limitGlsl from '../shaders/contactLimit.glsl?raw';
import { FullScreenPass } from './FullScreenPass.ts';
import { makeFloatTarget } from './PingPong.ts';
import { Reduction } from './Reduction.ts';
import { dataTexture } from './dataTexture.ts';
import { layoutFor, type TextureLayout } from './textureLayout.ts';
import { AdaptiveLeash, DistanceOrder, LEASH_MIN, SPARE, growthRate } from './contactLeash.ts';
import type { ReadbackCounter } from './readback.ts';

/** Nodes stay within this many skins of the positions a list was built from (< ½: the list stays complete). */
export const LEASH = 0.45;
/** A step may close at most this share of a pair's distance (as ContactTerm's); each node gets half of it. */
export const CLOSE_SHARE = 0.9;
/** Steps between list checks (a 2-pass max pyramid and a 1×1 async read, skipped while one is in flight). */
export const CHECK_INTERVAL = 16;
/** A rebuild is asked for once some node has moved this many skins from the build (half its leash room). */
const REBUILD_AT = LEASH / 2;
/**
 * The GPU list's skin, in thicknesses (as the CPU term's): a node may move LEASH skins per rebuild (a check and a
 * read, a frame or two). The pair and gather passes cost per listed pair, and the list grows about with the
 * reach's square: docs/decisions/gpu-contact-list.md.
 */
export const GPU_SKIN_THICKNESSES = 1;
/**
 * Listed pairs farther than t + CULL_AT·skin at the build are not uploaded: the leash keeps both nodes within
 * LEASH·skin of the build, so such a pair stays beyond t (no force) until the next list (5 % of skin spare for
 * float32 rounding of the leash). With none left, no pair pass runs.
 */
const CULL_AT = 2 * LEASH + 0.05;

const MARKER = '// @contact-limit';

/** `source` with the step-limit functions (contactLimit.glsl) at its `// @contact-limit` line. */
export function withContactLimit(source: string): string {
  if (!source.includes(MARKER)) throw new Error('withContactLimit: the shader has no "// @contact-limit" line');
  return source.replace(MARKER, limitGlsl);
}

/** The uniforms the CONTACT variant of an integrating pass reads (bound by GpuContact.bindStep). */
export function contactStepUniforms(): Record<string, { value: unknown }> {
  return {
    uContact: { value: null }, uBuild: { value: null }, uSnap: { value: null }, uLeash: { value: 0 }, uSnapLeash: { value: 0 },
    uCreaseAngle: { value: null },
  };
}

interface PairResources {
  layout: TextureLayout;
  data: Float32Array;
  pairs: DataTexture;
  forces: WebGLRenderTarget;
  /** Sum over pairs of the force target's attachment 1 (w: pairs in contact). */
  count: Reduction;
}

interface EntryResources {
  layout: TextureLayout;
  data: Float32Array;
  entries: DataTexture;
}

export class GpuContact {
  readonly term: ContactTerm;
  readonly stats: ContactStats = { contacts: 0, minGap: Infinity, candidates: 0, rebuilds: 0 };
  private readonly model: OrigamiModel;
  private readonly renderer: WebGLRenderer;
  private readonly readback: ReadbackCounter;
  private readonly nodeLayout: TextureLayout;
  private readonly kappaPerEA: number;
  private kappa: number;
  private readonly pairPass: FullScreenPass;
  private readonly gatherPass: FullScreenPass;
  private readonly movedPass: FullScreenPass;
  private readonly copyPass: FullScreenPass;
  /** Per crease: the hinge barrier's height h (crease.frag.glsl, CONTACT). */
  readonly hingeHeight: DataTexture;
  /** Per node: entry range of its (pair, role) list. */
  private readonly range: DataTexture;
  private readonly rangeData: Float32Array;
  private pairRes: PairResources | null = null;
  private entryRes: EntryResources | null = null;
  private readonly gather: WebGLRenderTarget;
  /** Zero force, no pair (w 1e30): what the integrating pass reads while the list is empty (no pair passes run). */
  private readonly idle: DataTexture;
  private readonly moved: WebGLRenderTarget;
  private readonly movedMax: Reduction;
  /** Build positions given by the CPU (load, reset, setState). */
  private readonly upload: DataTexture;
  /** Snapshots read back for a rebuild; the active list's build positions are one of them, or `upload`. */
  private readonly snaps: [WebGLRenderTarget, WebGLRenderTarget];
  private center: Texture;
  /** The snapshot a rebuild in flight reads, or null. */
  private pending: WebGLRenderTarget | null = null;
  private readonly snapBuffer: Float32Array;
  private readonly x64: Float64Array;
  private readonly checkBuffer = new Float32Array(4);
  private readonly countBuffer = new Float32Array(4);
  private checkInFlight = false;
  private rebuildDue = false;
  /** Positions unknown to the list (a health restore): nodes held until the rebuild of the current state arrives. */
  private stale = false;
  private nPt = 0;
  private nPairs = 0;
  private disposed = false;
  private entryCount = new Int32Array(0);
  /** Rebuilds read back and uploaded since load (the CPU-side builds at load/reset/setState not included). */
  asyncRebuilds = 0;
  /** Pairs the broad phase listed at the last build, before the cull (CULL_AT). */
  listedAtBuild = 0;
  /** Whether pairs beyond CULL_AT are dropped (bench/gpuContact.ts turns it off to time the list as built). */
  cull = true;
  /**
   * Whether the leash adapts and only the pairs it needs are drawn (contactLeash.ts); off: leash LEASH·skin and every
   * uploaded pair drawn every step (bench/gpuContact.ts's "before"). Takes effect at the next list.
   */
  adaptive = true;
  /** Pair-pass texels drawn, summed over runForces calls, and the calls (bench/gpuContact.ts reads them). */
  drawnTexels = 0;
  forceRuns = 0;
  /**
   * Whether a rebuild's broad phase runs in a worker (contactListClient.ts) rather than on the page's main thread;
   * the lists are the same (the same ContactTerm and cut). Without Worker, or once it failed, the main thread builds.
   */
  inWorker = true;
  /** Lists built by the worker and uploaded. */
  workerBuilds = 0;
  private lists: ContactListClient | null = null;
  private readonly options: ContactOptions;
  private readonly EA0: number;
  private readonly kept = cullBuffers();
  private slot = new Int32Array(0);
  /** The four node ids of each uploaded pair, in upload order (the entries' counting sort). */
  private nodes4 = new Int32Array(0);
  private readonly order = new DistanceOrder();
  /** The leash of the active list, and of the rebuild in flight. */
  private readonly leash: AdaptiveLeash;
  private readonly snapLeash: AdaptiveLeash;
  /** Leash growth per step, from the last check. */
  private rate = 0;
  /** Pairs drawn per step: the order's prefix for the active leash (all of them when not adaptive). */
  private nDrawn = 0;
  /** Rows of the pair texture that prefix covers. */
  private rowsDrawn = 0;
  /** The force target's texels from the previous list are cleared before its first pass. */
  private clearDue = false;
  private stepNow = 0;
  /** Whether the uploaded list is in distance order (adaptive when it was uploaded). */
  private ordered = false;
  /** Counts rebuilds issued and CPU-side builds: a rebuild's list lands only if none came after it. */
  private generation = 0;
  /** Step the active list's build positions were taken at, and the pending snapshot's. */
  private centerStep = 0;
  private snapStep = 0;

  /**
   * `compute` runs passes with the renderer's state saved (GpuSolver.compute): a check that finds the list due issues
   * the rebuild's copy and read from its callback, a frame earlier than the next step would.
   */
  constructor(
    renderer: WebGLRenderer, readback: ReadbackCounter, model: OrigamiModel, EA: number, options: ContactOptions,
    nodeLayout: TextureLayout, creaseLayout: TextureLayout, private readonly compute: (fn: () => void) => void,
    private readonly positions: () => Texture,
  ) {
    this.options = { ...options, skin: options.skin ?? GPU_SKIN_THICKNESSES * options.thickness };
    this.EA0 = EA;
    this.term = new ContactTerm(model, EA, this.options);
    this.model = model;
    this.renderer = renderer;
    this.readback = readback;
    this.nodeLayout = nodeLayout;
    this.kappaPerEA = this.term.kappa / EA;
    this.kappa = this.term.kappa;
    const u = () => ({ value: null as unknown });
    this.pairPass = new FullScreenPass(pairShader, {
      uPos: u(), uPairs: u(), uCount: { value: 0 }, uT: { value: 0 }, uKappa: { value: 0 },
    });
    this.gatherPass = new FullScreenPass(gatherShader, {
      uForce0: u(), uForce1: u(), uForce2: u(), uForce3: u(), uRange: u(), uEntries: u(), uCount: { value: 0 }, uDrawn: { value: 0 },
    });
    this.movedPass = new FullScreenPass(movedShader, { uPos: u(), uBuild: u(), uContact: u(), uCount: { value: 0 } });
    this.copyPass = new FullScreenPass(copyShader, { uSrc0: u(), uSrc1: u() }, { OUTPUTS: 1 });
    const { width: w, height: h } = nodeLayout;
    const hinge = new Float32Array(4 * creaseLayout.width * creaseLayout.height);
    for (let c = 0; c < model.creaseCount; c++) hinge[4 * c] = this.term.hinges.height[c];
    this.hingeHeight = dataTexture(hinge, creaseLayout.width, creaseLayout.height);
    this.rangeData = new Float32Array(4 * w * h);
    this.range = dataTexture(this.rangeData, w, h);
    this.gather = makeFloatTarget(w, h);
    const idle = new Float32Array(4 * w * h);
    for (let i = 0; i < w * h; i++) idle[4 * i + 3] = 1e30;
    this.idle = dataTexture(idle, w, h);
    this.moved = makeFloatTarget(w, h);
    this.movedMax = new Reduction(w, h, 'max');
    this.upload = dataTexture(new Float32Array(4 * w * h), w, h);
    this.snaps = [makeFloatTarget(w, h), makeFloatTarget(w, h)];
    this.center = this.upload;
    this.snapBuffer = new Float32Array(4 * w * h);
    this.x64 = new Float64Array(3 * model.nodeCount);
    const skin = this.term.skin;
    this.leash = new AdaptiveLeash(LEASH_MIN * skin, LEASH * skin);
    this.snapLeash = new AdaptiveLeash(LEASH_MIN * skin, LEASH * skin);
  }

  get thickness(): number {
    return this.term.thickness;
  }
  get skin(): number {
    return this.term.skin;
  }
  get barrierStiffness(): number {
    return this.kappa;
  }
  /** Pairs in the uploaded list. */
  /** A list check or a rebuild is on its way back from the GPU (its result lands on a later frame). */
  get inFlight(): boolean {
    return this.checkInFlight || this.pending !== null;
  }
  get pairCount(): number {
    return this.nPairs;
  }
  /** Pairs the pair pass draws per step now (a prefix of the uploaded ones). */
  get drawnCount(): number {
    return this.nDrawn;
  }
  /** The active list's leash radius. */
  get leashRadius(): number {
    return this.leash.radius;
  }
  /** Grows the active leash to r (at most LEASH·skin), drawing the pairs it needs: tests, at positions r away. */
  leashTo(r: number): void {
    this.leash.start(Math.max(r, this.leash.radius));
    this.updateDrawn();
  }

  /** The barrier's stiffness follows EA (κ = stiffness · EA / mean bar), as a rebuilt CPU term's does. */
  setEA(EA: number): void {
    this.kappa = this.kappaPerEA * EA;
  }

  /** Builds the list at positions the CPU knows (xyz per node): load, reset, setState. Drops a rebuild in flight. */
  buildFrom(x: Float64Array): void {
    const data = this.upload.image.data as Float32Array;
    for (let v = 0; v < this.model.nodeCount; v++) {
      data[4 * v] = x[3 * v];
      data[4 * v + 1] = x[3 * v + 1];
      data[4 * v + 2] = x[3 * v + 2];
    }
    this.upload.needsUpdate = true;
    // The float32 positions the GPU holds: the list is built where the shaders will measure from.
    for (let v = 0; v < this.model.nodeCount; v++) {
      this.x64[3 * v] = data[4 * v];
      this.x64[3 * v + 1] = data[4 * v + 1];
      this.x64[3 * v + 2] = data[4 * v + 2];
    }
    this.pending = null;
    this.generation++;
    this.stale = false;
    this.rebuildDue = false;
    this.center = this.upload;
    this.centerStep = this.stepNow;
    this.leash.start(this.startRadius());
    this.uploadList(this.x64);
  }

  /** Positions changed in a way the CPU does not know (a health restore): hold every node until a rebuild lands. */
  invalidate(): void {
    this.stale = true;
    this.rebuildDue = true;
  }

  /**
   * Per step, before the integrating pass: the pair and gather passes at `pos` (none while the list is empty).
   * Returns the per-node contact texture (force xyz, smallest pair distance w).
   */
  runForces(pos: Texture): Texture {
    const p = this.pairRes;
    if (!p || this.nDrawn === 0) return this.idle;
    const pu = this.pairPass.uniforms;
    pu.uPos.value = pos;
    pu.uPairs.value = p.pairs;
    pu.uT.value = this.term.thickness;
    pu.uKappa.value = this.kappa;
    const vp = p.forces.viewport, w = p.layout.width;
    if (this.clearDue) {
      // The rows no pass of this list has drawn yet hold the last list's values: zero force, out of contact.
      pu.uCount.value = 0;
      vp.set(0, 0, w, p.layout.height);
      this.pairPass.run(this.renderer, p.forces);
      this.clearDue = false;
    }
    pu.uCount.value = this.nDrawn;
    vp.set(0, 0, w, this.rowsDrawn);
    this.pairPass.run(this.renderer, p.forces);
    this.drawnTexels += w * this.rowsDrawn;
    this.forceRuns++;
    const e = this.entryRes as EntryResources;
    const gu = this.gatherPass.uniforms;
    gu.uForce0.value = p.forces.textures[0];
    gu.uForce1.value = p.forces.textures[1];
    gu.uForce2.value = p.forces.textures[2];
    gu.uForce3.value = p.forces.textures[3];
    gu.uRange.value = this.range;
    gu.uEntries.value = e.entries;
    gu.uCount.value = this.model.nodeCount;
    gu.uDrawn.value = this.nDrawn;
    this.gatherPass.run(this.renderer, this.gather);
    return this.gather.texture;
  }

  /**
   * The pair forces per node at `pos` (xyz per node; the hinge barrier, in the crease pass, not included), read back
   * asynchronously: for tests and diagnostics, never on the step path. `compute` runs the passes (GpuSolver.compute).
   */
  async readForces(pos: Texture): Promise<Float64Array> {
    let tex: Texture = this.idle;
    this.compute(() => {
      tex = this.runForces(pos);
    });
    const n = this.model.nodeCount;
    const out = new Float64Array(3 * n);
    if (tex === this.idle) return out;
    const { width, height } = this.nodeLayout;
    const buf = new Float32Array(4 * width * height);
    await this.readback.read(this.gather, width, height, buf, 'contact');
    for (let v = 0; v < n; v++) {
      out[3 * v] = buf[4 * v];
      out[3 * v + 1] = buf[4 * v + 1];
      out[3 * v + 2] = buf[4 * v + 2];
    }
    return out;
  }

  /** The CONTACT uniforms of an integrating pass: the contact texture, the leash centres and radius, the crease rooms. */
  bindStep(u: Record<string, { value: unknown }>, contact: Texture, creaseAngle: Texture | null): void {
    u.uContact.value = contact;
    u.uBuild.value = this.center;
    u.uSnap.value = this.pending ? this.pending.texture : this.center;
    u.uLeash.value = this.stale ? 0 : this.leash.radius;
    u.uSnapLeash.value = this.stale ? 0 : this.pending ? this.snapLeash.radius : this.leash.radius;
    u.uCreaseAngle.value = creaseAngle;
  }

  /** After a step: the list check every CHECK_INTERVAL steps, and a rebuild's snapshot and read when one is due. */
  afterStep(pos: Texture, steps: number): void {
    this.stepNow = steps;
    if (this.rate > 0) {
      // Both leashes grow before the next step's pair pass, which draws the pairs the grown one needs.
      const before = this.leash.radius;
      this.leash.grow(this.rate);
      this.snapLeash.grow(this.rate);
      if (this.leash.radius !== before) this.updateDrawn();
    }
    if (this.rebuildDue && !this.pending) this.issueRebuild(pos);
    if (steps % CHECK_INTERVAL !== 0 || this.checkInFlight || this.pending) return;
    this.listClient()?.warm();
    const mu = this.movedPass.uniforms;
    mu.uPos.value = pos;
    mu.uBuild.value = this.center;
    mu.uContact.value = this.nDrawn > 0 ? this.gather.texture : this.idle;
    mu.uCount.value = this.model.nodeCount;
    this.movedPass.run(this.renderer, this.moved);
    this.movedMax.run(this.renderer, this.moved.texture);
    const p = this.pairRes;
    const counting = p !== null && this.nDrawn > 0;
    const radius = this.leash.radius, since = steps - this.centerStep;
    if (counting) p.count.run(this.renderer, p.forces.textures[1]);
    this.checkInFlight = true;
    const center = this.center;
    const reads: Promise<unknown>[] = [this.readback.read(this.movedMax.resultTarget, 1, 1, this.checkBuffer, 'contact')];
    if (counting) reads.push(this.readback.read(p.count.resultTarget, 1, 1, this.countBuffer, 'contact'));
    Promise.all(reads)
      .then(() => {
        this.checkInFlight = false;
        if (this.disposed || this.center !== center) return; // a newer list since: this check measured the old one
        this.stats.minGap = counting ? -this.checkBuffer[1] : Infinity;
        this.stats.contacts = counting ? Math.round(this.countBuffer[3]) : 0;
        if (this.adaptive) this.rate = growthRate(this.checkBuffer[0], since, radius, CHECK_INTERVAL);
        if (this.checkBuffer[0] > REBUILD_AT * this.term.skin && !this.pending) {
          this.compute(() => this.issueRebuild(this.positions()));
        }
      })
      .catch(() => {
        this.checkInFlight = false;
      });
  }

  /** Copies the positions into a free snapshot and reads it back; the list built from it replaces the active one. */
  private issueRebuild(pos: Texture): void {
    const snap = this.center === this.snaps[0].texture ? this.snaps[1] : this.snaps[0];
    this.copyPass.uniforms.uSrc0.value = pos;
    this.copyPass.uniforms.uSrc1.value = pos;
    this.copyPass.run(this.renderer, snap);
    this.pending = snap;
    const generation = ++this.generation;
    this.snapStep = this.stepNow;
    this.snapLeash.start(this.startRadius());
    this.rebuildDue = false;
    const { width, height } = this.nodeLayout;
    this.readback
      .read(snap, width, height, this.snapBuffer, 'contact')
      .then(async () => {
        // A CPU-side build since (reset, setState), or a later rebuild (which may reuse this snapshot target).
        if (this.disposed || this.generation !== generation) return;
        const b = this.snapBuffer;
        for (let v = 0; v < this.model.nodeCount; v++) {
          this.x64[3 * v] = b[4 * v];
          this.x64[3 * v + 1] = b[4 * v + 1];
          this.x64[3 * v + 2] = b[4 * v + 2];
        }
        const fromWorker = await this.workerList(this.x64).catch(() => null);
        if (this.disposed || this.generation !== generation) return;
        this.center = snap.texture;
        this.centerStep = this.snapStep;
        // Every node is within the snapshot's leash of it: the new list goes on from that radius.
        this.leash.start(this.snapLeash.radius);
        if (fromWorker) {
          this.workerBuilds++;
          this.uploadPairs(fromWorker, fromWorker.listed);
        } else {
          this.uploadList(this.x64);
        }
        this.pending = null;
        this.stale = false;
        this.asyncRebuilds++;
      })
      .catch(() => {
        if (this.generation === generation) {
          this.pending = null;
          this.rebuildDue = true;
        }
      });
  }

  /**
   * The list at x built by the worker (as uploadList would build it on this thread), or null where there is none:
   * no Worker, inWorker off, or it failed. Rebuilds and tests.
   */
  workerList(x: Float64Array): Promise<BuiltList | null> {
    const lists = this.listClient();
    if (!lists) return Promise.resolve(null);
    const reach = this.cull ? this.term.thickness + CULL_AT * this.term.skin : 0;
    return lists.build(Float64Array.from(x), reach).catch(() => null);
  }

  /** The worker's client (started on the first list check, so its term is ready by the first rebuild), or null. */
  private listClient(): ContactListClient | null {
    if (!this.inWorker || typeof Worker === 'undefined') return null;
    this.lists ??= new ContactListClient(this.model, this.EA0, this.options);
    return this.lists.failure ? null : this.lists;
  }

  /** The list at x as this thread builds it for upload (fresh arrays): tests, against workerList. */
  mainList(x: Float64Array): BuiltList {
    const built = this.term.buildAt(x);
    const listed = built.nPt + built.nEe;
    if (!this.cull) return { pt: built.pt.slice(0, 2 * built.nPt), nPt: built.nPt, ee: built.ee.slice(0, 2 * built.nEe), nEe: built.nEe, dist: null, listed };
    return { ...cullList(this.model, x, built, this.term.thickness + CULL_AT * this.term.skin, cullBuffers()), listed };
  }

  /** A new list's leash radius: the smallest when adaptive, else the full LEASH·skin. */
  private startRadius(): number {
    return (this.adaptive ? LEASH_MIN : LEASH) * this.term.skin;
  }

  /** The pairs the active leash needs drawn (a prefix of the distance order), and the rows that covers. */
  private updateDrawn(): void {
    const skin = this.term.skin;
    this.nDrawn = this.ordered ? this.order.drawnFor(this.term.thickness + 2 * this.leash.radius + SPARE * skin) : this.nPairs;
    const p = this.pairRes;
    this.rowsDrawn = p ? Math.ceil(this.nDrawn / p.layout.width) : 0;
  }

  /**
   * ContactTerm's broad phase at x, then the pair texture (in order of build distance when adaptive) and each node's
   * (pair, role) list, uploaded. Edge–edge pairs are told from node–triangle ones by their first id, stored −1 − id.
   */
  private uploadList(x: Float64Array): void {
    const built = this.term.buildAt(x);
    const reach = this.term.thickness + CULL_AT * this.term.skin;
    this.uploadPairs(this.cull ? cullList(this.model, x, built, reach, this.kept) : { ...built, dist: null }, built.nPt + built.nEe);
  }

  /** A built list (cut, with distances, when `cull`) uploaded: see uploadList. */
  private uploadPairs(list: PairList, listed: number): void {
    this.listedAtBuild = listed;
    const { pt, nPt, ee, nEe, dist } = list;
    const { faces, beams, nodeCount } = this.model;
    const n = nPt + nEe;
    this.nPt = nPt;
    this.nPairs = n;
    this.stats.candidates = n;
    this.stats.rebuilds = this.term.stats.rebuilds + this.workerBuilds;
    if (n === 0) {
      this.nDrawn = 0;
      this.rowsDrawn = 0;
      this.stats.contacts = 0;
      this.stats.minGap = Infinity;
      return;
    }
    const p = this.pairsFor(n);
    const d = p.data;
    if (this.slot.length < n) this.slot = new Int32Array(capacity(n));
    if (this.nodes4.length < 4 * n) this.nodes4 = new Int32Array(4 * capacity(n));
    const slot = this.slot, ids = this.nodes4;
    this.ordered = this.adaptive && dist !== null;
    if (this.ordered && dist) {
      this.order.order(dist, n, this.term.thickness, CULL_AT * this.term.skin, slot);
    } else {
      for (let k = 0; k < n; k++) slot[k] = k;
    }
    for (let k = 0; k < nPt; k++) {
      const tri = pt[2 * k + 1], o = 4 * slot[k];
      ids[o] = pt[2 * k];
      ids[o + 1] = faces[3 * tri];
      ids[o + 2] = faces[3 * tri + 1];
      ids[o + 3] = faces[3 * tri + 2];
      d[o] = ids[o];
    }
    for (let k = 0; k < nEe; k++) {
      const e1 = ee[2 * k], e2 = ee[2 * k + 1], o = 4 * slot[nPt + k];
      ids[o] = beams[2 * e1];
      ids[o + 1] = beams[2 * e1 + 1];
      ids[o + 2] = beams[2 * e2];
      ids[o + 3] = beams[2 * e2 + 1];
      d[o] = -1 - ids[o];
    }
    for (let i = 0; i < n; i++) {
      d[4 * i + 1] = ids[4 * i + 1];
      d[4 * i + 2] = ids[4 * i + 2];
      d[4 * i + 3] = ids[4 * i + 3];
    }
    p.pairs.needsUpdate = true;
    this.clearDue = true;
    this.updateDrawn();
    // Counting sort of the 4n (pair, role) entries by node; each node's entries in ascending pair order (the gather
    // stops at the first pair not drawn).
    if (this.entryCount.length < nodeCount + 1) this.entryCount = new Int32Array(nodeCount + 1);
    const count = this.entryCount;
    count.fill(0);
    for (let i = 0; i < 4 * n; i++) count[ids[i] + 1]++;
    for (let v = 0; v < nodeCount; v++) count[v + 1] += count[v];
    const r = this.rangeData;
    for (let v = 0; v < nodeCount; v++) {
      r[4 * v] = count[v];
      r[4 * v + 1] = count[v + 1];
    }
    this.range.needsUpdate = true;
    const e = this.entriesFor(4 * n);
    for (let i = 0; i < 4 * n; i++) {
      const at = count[ids[i]]++;
      e.data[4 * at] = i >> 2;
      e.data[4 * at + 1] = i & 3;
    }
    e.entries.needsUpdate = true;
  }

  /** Pair texture and force target holding at least n pairs (grown by doubling; never per step). */
  private pairsFor(n: number): PairResources {
    const have = this.pairRes;
    if (have && have.layout.count >= n) return have;
    this.disposePairs();
    const layout = layoutFor(capacity(n));
    const data = new Float32Array(4 * layout.width * layout.height);
    this.pairRes = {
      layout, data,
      pairs: dataTexture(data, layout.width, layout.height),
      forces: makeFloatTarget(layout.width, layout.height, 4),
      count: new Reduction(layout.width, layout.height, 'sum'),
    };
    return this.pairRes;
  }

  private entriesFor(n: number): EntryResources {
    const have = this.entryRes;
    if (have && have.layout.count >= n) return have;
    have?.entries.dispose();
    const layout = layoutFor(capacity(n));
    const data = new Float32Array(4 * layout.width * layout.height);
    this.entryRes = { layout, data, entries: dataTexture(data, layout.width, layout.height) };
    return this.entryRes;
  }

  private disposePairs(): void {
    const p = this.pairRes;
    if (!p) return;
    p.pairs.dispose();
    p.forces.dispose();
    p.count.dispose();
    this.pairRes = null;
  }

  dispose(): void {
    this.disposed = true;
    this.lists?.dispose();
    this.lists = null;
    this.disposePairs();
    this.entryRes?.entries.dispose();
    this.entryRes = null;
    for (const p of [this.pairPass, this.gatherPass, this.movedPass, this.copyPass]) p.dispose();
    for (const t of [this.hingeHeight, this.range, this.idle, this.upload]) t.dispose();
    for (const t of [this.gather, this.moved, ...this.snaps]) t.dispose();
    this.movedMax.dispose();
  }
}

/** The next power of two at or above n (at least 256): list sizes change by doubling, not on every rebuild. */
function capacity(n: number): number {
  let c = 256;
  while (c < n) c *= 2;
  return c;
}
