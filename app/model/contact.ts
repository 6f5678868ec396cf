// Self-contact with thickness for the float64 solvers: a barrier energy on node–triangle and edge–edge pairs closer
// than the thickness t, a hashed-grid broad phase kept as a pair list with a skin, and a conservative step bound
// so that no pair's distance can reach zero within a step (no tunnelling at any speed). docs/NUMERICS.md §Contact.
import { pointTriangle, segmentSegment } from './contactGeometry.ts';
import { barrier, REST_NEIGHBOUR_THICKNESSES, stepLength } from './contactBarrier.ts';
import { HingeBarrier } from './hingeContact.ts';
import type { OrigamiModel } from './types.ts';

export interface ContactOptions {
  /** Thickness t, internal units (the sheet's largest extent is 1): pairs closer than this repel. */
  thickness: number;
  /** Barrier stiffness κ as a multiple of EA / (mean beam rest length); default 1. */
  stiffness?: number;
  /** Skin of the pair list, internal units (see SKIN_THICKNESSES); default SKIN_THICKNESSES × t. */
  skin?: number;
  /** Whether the broad phase may use dense grids over the occupied cells (default true; false: hashed buckets only). */
  denseGrids?: boolean;
}

export interface ContactStats {
  /** Pairs closer than the thickness at the last force evaluation, and hinges within their barrier (hingeContact.ts). */
  contacts: number;
  /** Smallest distance among the listed pairs: exact below t, a lower bound at or above it (Infinity: none listed). */
  minGap: number;
  /** Pairs in the current list (within t + skin at its last build). */
  candidates: number;
  /** Broad-phase rebuilds since load. */
  rebuilds: number;
}

/** A step may close at most this share of a pair's gap (conservative advancement). */
const CLOSE_SHARE = 0.9;
/**
 * The pair list's skin, in thicknesses: pairs within t + skin are listed, and nodes may move up to skin/2 between
 * builds relative to the sheet's common affine motion, less what that motion's shrinking takes (room()): a
 * translation or a small rotation of the whole sheet never rebuilds.
 * Tied to t, not to the bars: a flat region then lists only its pairs between 1.5 t and 2 t apart at rest.
 */
export const SKIN_THICKNESSES = 1;
/** A rebuild is due once some node could leave the skin within this many more steps of the same length. */
export const REBUILD_STEPS = 2;
/** Grid cell size, in mean bar lengths (at least t + skin): a triangle or bar then spans about two cells a side. */
const CELL_BARS = 1;
/** The dense grids (nodes, short beams) are used while they have at most this many cells per item (+ DENSE_CELLS_MIN). */
const DENSE_CELLS_PER_ITEM = 32;
const DENSE_CELLS_MIN = 4096;
/** Default thickness, in mean bar lengths, capped at DEFAULT_THICKNESS_SHEET of the sheet: docs/CONTACT.md. */
export const DEFAULT_THICKNESS_BARS = 0.25;
export const DEFAULT_THICKNESS_SHEET = 0.005;

/** Mean beam rest length of a model (1 with no beams). */
function meanBar(model: OrigamiModel): number {
  let sum = 0;
  for (let b = 0; b < model.beamCount; b++) sum += model.beamRestLength[b];
  return model.beamCount > 0 ? sum / model.beamCount : 1;
}

/**
 * The default paper thickness for a model, internal units: a quarter of the mean bar, at most 0.5 % of the sheet.
 * Thicker than a quarter bar, a fine mesh lists every in-plane neighbour of each node as a candidate.
 */
export function defaultThickness(model: OrigamiModel): number {
  return Math.min(DEFAULT_THICKNESS_SHEET, DEFAULT_THICKNESS_BARS * meanBar(model));
}

export class ContactTerm {
  readonly thickness: number;
  readonly kappa: number;
  /** Skin of the pair list: pairs within t + skin are listed (see SKIN_THICKNESSES). */
  readonly skin: number;
  private readonly model: OrigamiModel;
  private readonly n: number;
  // Pair lists: node–triangle (p, face) and edge–edge (beam, beam), with the exact distance at the build and a
  // lower bound on the gap at the last evaluation (exact where it was below t).
  private readonly pt = new PairList();
  private readonly ee = new PairList();
  /** The largest entry of `moved` at the last evaluation (0 just after a build). */
  private most = 0;
  /**
   * A lower bound on how much the affine part of the motion since the build can have shrunk any distance (1 just
   * after a build): a pair d apart at the build is at least sigma·d less its nodes' residuals apart now.
   */
  private sigma = 1;
  /** At the build: the positions' centroid (3) and the inverse of their regularised second moment (9, row-major). */
  private readonly fit = new Float64Array(12);
  /** The last affine fit (fitAffine): A (9, row-major), then the middle of its residuals' box (3). */
  private readonly affine = new Float64Array(12);
  // Broad phase: positions at the last build and each node's distance from them, per-node cell, hashed buckets.
  private readonly xBuild: Float64Array;
  private readonly moved: Float64Array;
  /** Each node's displacement since the build (updateMoved's scratch). */
  private readonly disp: Float64Array;
  private readonly stepLen: Float64Array;
  private readonly cell: Int32Array;
  private readonly bucketStart: Int32Array;
  private readonly bucketItems: Int32Array;
  // Short beams (box at most 2 cells wide on every axis: 2 h) sit in the cell of their box's middle, sorted by bucket:
  // per slot, the beam, its cell key and its box. Long beams sit in every cell their box overlaps: cell ranges per
  // beam, and (beam, cell) entries sorted by bucket.
  private readonly midStart: Int32Array;
  private readonly midItems: Int32Array;
  private readonly midKey: Float64Array;
  private readonly midBox: Float64Array;
  /** Per axis, the largest half-width of a short beam's box at the build. */
  private readonly midHalf = new Float64Array(3);
  /** The cell ranges (lo xyz, hi xyz) holding nodes, and holding short beams' middles, at the build. */
  private readonly occupied = new Int32Array(6);
  private readonly midOccupied = new Int32Array(6);
  private nShort = 0;
  private nLong = 0;
  /** Per beam, the cell of its box's middle (short beams); the dense grid's size per axis and its slot starts. */
  private readonly midCell: Int32Array;
  private readonly midDim = new Int32Array(3);
  private denseStart: Int32Array<ArrayBuffer> = new Int32Array(0);
  /** Whether the nodes sit in a dense grid over `occupied` (else in hashed buckets), and its slot starts. */
  private nodesDense = false;
  private nodeStart: Int32Array<ArrayBuffer> = new Int32Array(0);
  /** Whether the short beams sit in the dense grid (else in hashed buckets) at the last build. */
  private dense = false;
  private readonly denseGrids: boolean;
  private readonly edgeRange: Int32Array;
  private readonly edgeBucketStart: Int32Array;
  private edgeEntry: Int32Array<ArrayBuffer> = new Int32Array(0);
  private edgeEntryKey: Float64Array<ArrayBuffer> = new Float64Array(0);
  /** Per entry, along which axes its cell is the first of its beam's range (bits x, y, z). */
  private edgeEntryFirst: Uint8Array<ArrayBuffer> = new Uint8Array(0);
  /** Per beam, its box at the build (lo xyz, hi xyz). */
  private readonly edgeBox: Float64Array;
  /** Per bucket slot (bucketItems order): the node's cell key and position, read in order by the triangle pass. */
  private readonly slotKey: Float64Array;
  private readonly slotPos: Float64Array;
  /**
   * Rest neighbours (sharing no node, nearer than REST_NEIGHBOUR_THICKNESSES·t at rest), found once by the broad phase
   * at rest: per node its triangles, per beam the later beams (CSR). A build then needs no exact test at rest.
   */
  private readonly restPtStart: Int32Array;
  private readonly restPtTri: Int32Array;
  private readonly restEeStart: Int32Array;
  private readonly restEeOther: Int32Array;
  /** While the constructor collects the rest neighbours (search lists pairs nearer than `exclude`, with d²). */
  private collectingRest = false;
  private readonly exclude: number;
  private readonly exclude2: number;
  private readonly tableSize: number;
  private readonly hashShift: number;
  private h = 1;
  private needBuild = true;
  private readonly scale: Float64Array;
  private readonly w = new Float64Array(3);
  private readonly rep = new Float64Array(1);
  private readonly box = new Int32Array(6);
  private readonly bounds = new Float64Array(6);
  private readonly fillCursor: Int32Array;
  readonly stats: ContactStats = { contacts: 0, minGap: Infinity, candidates: 0, rebuilds: 0 };
  /** The crease hinges' own barrier (their two triangles are rest neighbours, left out of the pair lists). */
  readonly hinges: HingeBarrier;

  constructor(model: OrigamiModel, EA: number, opts: ContactOptions) {
    if (!(opts.thickness > 0) || !Number.isFinite(opts.thickness)) {
      throw new Error(`contact thickness must be a positive number, got ${String(opts.thickness)}`);
    }
    const stiffness = opts.stiffness ?? 1;
    if (!(stiffness > 0) || !Number.isFinite(stiffness)) throw new Error(`contact stiffness must be a positive number, got ${String(stiffness)}`);
    this.model = model;
    this.n = model.nodeCount;
    this.thickness = opts.thickness;
    const mean = meanBar(model);
    const skin = opts.skin ?? SKIN_THICKNESSES * opts.thickness;
    if (!(skin > 0) || !Number.isFinite(skin)) throw new Error(`contact skin must be a positive number, got ${String(skin)}`);
    this.skin = skin;
    this.denseGrids = opts.denseGrids ?? true;
    this.kappa = (stiffness * EA) / mean;
    this.h = Math.max(this.thickness + this.skin, CELL_BARS * mean);
    // A power of two, so that a hash is the top bits of a 32-bit product (integer arithmetic throughout).
    const bits = Math.ceil(Math.log2(Math.max(16, 2 * Math.max(this.n, model.beamCount))));
    this.tableSize = 2 ** bits;
    this.hashShift = 32 - bits;
    this.xBuild = new Float64Array(3 * this.n);
    this.moved = new Float64Array(this.n);
    this.disp = new Float64Array(3 * this.n);
    this.stepLen = new Float64Array(this.n);
    this.cell = new Int32Array(3 * this.n);
    this.bucketStart = new Int32Array(this.tableSize + 1);
    this.bucketItems = new Int32Array(this.n);
    this.edgeRange = new Int32Array(6 * model.beamCount);
    this.edgeBox = new Float64Array(6 * model.beamCount);
    this.midStart = new Int32Array(this.tableSize + 1);
    this.midItems = new Int32Array(model.beamCount);
    this.midKey = new Float64Array(model.beamCount);
    this.midBox = new Float64Array(6 * model.beamCount);
    this.midCell = new Int32Array(3 * model.beamCount);
    this.slotKey = new Float64Array(this.n);
    this.slotPos = new Float64Array(3 * this.n);
    this.exclude = REST_NEIGHBOUR_THICKNESSES * this.thickness;
    this.exclude2 = this.exclude * this.exclude;
    this.edgeBucketStart = new Int32Array(this.tableSize + 1);
    this.scale = new Float64Array(this.n);
    this.fillCursor = new Int32Array(this.tableSize);
    this.hinges = new HingeBarrier(model, this.thickness, this.kappa);
    // The search reaches a hair past `exclude`, so that no rounding of its boxes drops a pair nearer than it.
    this.collectingRest = true;
    this.search(model.restPositions, this.exclude * (1 + 1e-9));
    this.collectingRest = false;
    [this.restPtStart, this.restPtTri] = this.pt.byFirst(this.n);
    [this.restEeStart, this.restEeOther] = this.ee.byFirst(model.beamCount);
    this.pt.count = 0;
    this.ee.count = 0;
  }

  /**
   * Barrier energy at x, its forces added into f (the exact negative gradient). Rebuilds the pair list if due, or if
   * a node has left its room since the last build (x set from outside). A pair whose bound (sigma times its distance
   * at the build, less its nodes' residuals from the common affine motion) is still at least t contributes nothing
   * and skips the closest-point test.
   */
  addForces(x: Float64Array, f: Float64Array): number {
    let most = 0;
    if (!this.needBuild) most = this.updateMoved(x);
    if (most > this.room()) this.needBuild = true;
    if (this.needBuild) {
      this.build(x);
      most = 0;
    }
    this.most = most;
    const moved = this.moved, w = this.w, t = this.thickness, sigma = this.sigma;
    // Past its cut, a list's pairs were at least (t + 2·most) / sigma apart at the build: none can be within t now.
    const cut = (t + 2 * most) / sigma;
    const pt = this.pt, ee = this.ee, ptEnd = pt.cutAt(cut), eeEnd = ee.cutAt(cut);
    let energy = 0, contacts = 0;
    let minGap = sigma * Math.min(pt.tail, ee.tail) - 2 * most;
    // Node–triangle pairs first (p; a, b, c), then edge–edge ones (p0, p1; q0, q1): nodes n0..n3 either way.
    for (let kind = 0; kind < 2; kind++) {
      const list = kind === 0 ? pt : ee, end = kind === 0 ? ptEnd : eeEnd, nodes = list.nodes, isPt = kind === 0;
      for (let k = 0; k < end; k++) {
        const n0 = nodes[4 * k], n1 = nodes[4 * k + 1], n2 = nodes[4 * k + 2], n3 = nodes[4 * k + 3];
        const bound = sigma * list.built[k] - relativeMotion(moved, isPt, n0, n1, n2, n3);
        if (bound >= t) {
          list.gap[k] = bound;
          if (bound < minGap) minGap = bound;
          continue;
        }
        const d = Math.sqrt(isPt ? pointTriangle(x, n0, n1, n2, n3, w) : segmentSegment(x, n0, n1, n2, n3, w));
        list.gap[k] = d;
        if (d < minGap) minGap = d;
        if (d >= t || d <= 0) continue;
        contacts++;
        // The closest points' difference: p − (w_a a + w_b b + w_c c), or (p0 + u (p1 − p0)) − (q0 + v (q1 − q0)).
        const u = w[0], v = w[1];
        energy += isPt ? this.repel(x, f, d, n0, n1, n2, n3, 1, -u, -v, -w[2]) : this.repel(x, f, d, n0, n1, n2, n3, 1 - u, u, v - 1, -v);
      }
    }
    energy += this.hinges.addForces(x, f);
    this.stats.contacts = contacts + this.hinges.active;
    this.stats.minGap = minGap;
    return energy;
  }

  /**
   * One pair's barrier at distance d: returns its energy and adds its forces into f. The closest points' difference
   * is Σ c_i x_i over the pair's nodes i0..i3, so node i gets c_i times the repulsion along it (its exact gradient).
   */
  private repel(x: Float64Array, f: Float64Array, d: number, i0: number, i1: number, i2: number, i3: number, c0: number, c1: number, c2: number, c3: number): number {
    const energy = barrier(d, this.thickness, this.kappa, this.rep);
    const s = this.rep[0] / d;
    for (let ax = 0; ax < 3; ax++) {
      const o0 = 3 * i0 + ax, o1 = 3 * i1 + ax, o2 = 3 * i2 + ax, o3 = 3 * i3 + ax;
      const fc = s * (c0 * x[o0] + c1 * x[o1] + c2 * x[o2] + c3 * x[o3]);
      f[o0] += c0 * fc;
      f[o1] += c1 * fc;
      f[o2] += c2 * fc;
      f[o3] += c3 * fc;
    }
    return energy;
  }

  /**
   * Scales the step `delta` (xyz per node, the displacement about to be applied at x) per node so that no listed pair
   * closes more than CLOSE_SHARE of its gap and no node leaves the skin: then no pair, listed or not, reaches zero
   * distance (an unlisted pair was farther than t + skin at the build, so it is at least sigma·(t + skin) less its
   * nodes' residuals from the common affine motion apart, and each residual stays within room(): at least t).
   * Call after addForces at the same x. Returns the per-node factors (1: unchanged), valid until the next call.
   */
  limit(x: Float64Array, delta: Float64Array): Float64Array {
    const alpha = this.scale, len = this.stepLen, moved = this.moved;
    alpha.fill(1);
    let longest = 0;
    for (let i = 0; i < this.n; i++) {
      const l = stepLength(delta, i);
      len[i] = l;
      if (l > longest) longest = l;
    }
    // Pairs past a list's cut have a gap of at least tail − 2·most and a reach of at most 2·longest: none of them can
    // need a cap while 2·longest is within half their room (the half covers the rounding of their own bounds).
    const pt = this.pt, ee = this.ee, t = this.thickness, most = this.most, sigma = this.sigma;
    const cut = (t + 2 * most) / sigma;
    const ptEnd = pt.cutAt(cut), eeEnd = ee.cutAt(cut);
    const ptAll = 2 * longest > 0.5 * CLOSE_SHARE * (sigma * pt.tail - 2 * most) ? pt.count : ptEnd;
    const eeAll = 2 * longest > 0.5 * CLOSE_SHARE * (sigma * ee.tail - 2 * most) ? ee.count : eeEnd;
    for (let kind = 0; kind < 2; kind++) {
      const list = kind === 0 ? pt : ee, end = kind === 0 ? ptEnd : eeEnd, all = kind === 0 ? ptAll : eeAll;
      const nodes = list.nodes, isPt = kind === 0;
      for (let k = 0; k < all; k++) {
        const n0 = nodes[4 * k], n1 = nodes[4 * k + 1], n2 = nodes[4 * k + 2], n3 = nodes[4 * k + 3];
        const reach = relativeMotion(len, isPt, n0, n1, n2, n3);
        // Past the cut addForces wrote no gap: its bound, as addForces would have.
        const gap = k < end ? list.gap[k] : sigma * list.built[k] - relativeMotion(moved, isPt, n0, n1, n2, n3);
        const room = CLOSE_SHARE * gap;
        if (reach > room) this.capAll(room / reach, n0, n1, n2, n3);
      }
    }
    this.hinges.limit(x, delta, alpha, len, longest);
    // Where the step is mostly a common affine motion, its residual keeps every node within the room: no cap.
    if (this.stepFits(delta, alpha)) return alpha;
    const half = this.room();
    for (let i = 0; i < this.n; i++) {
      const l = len[i], m = moved[i];
      if (m + alpha[i] * l > half) alpha[i] = Math.min(alpha[i], Math.max(0, half - m) / l);
      // Due for a rebuild once a node's room is less than REBUILD_STEPS more steps like this one: the next
      // evaluation starts with a fresh list (before the cap above has to slow anything down).
      if (m + (1 + REBUILD_STEPS) * alpha[i] * l > half) this.needBuild = true;
    }
    return alpha;
  }

  /**
   * Whether the step (delta scaled by alpha) keeps every unlisted pair at least t apart with no cap, counting each
   * node's step less a common affine step y ↦ c_B + B y (least squares, as updateMoved): along the step the sheet's
   * map is I + A + sB, so sigma falls by at most ‖B‖_F, and a node's residual grows by at most
   * |α δ − c_B − B y| ≤ α |δ − c_B − B y| + (1 − α) |c_B + B y|. If so, the rebuild is due as in limit, with these
   * residual steps; if not, limit caps by the whole steps (always enough).
   */
  private stepFits(delta: Float64Array, alpha: Float64Array): boolean {
    const xb = this.xBuild, moved = this.moved, n = this.n, fit = this.fit, B = this.affine;
    const mx = fit[0], my = fit[1], mz = fit[2];
    const norm = this.fitAffine(delta) * (1 + 1e-12);
    const t = this.thickness, r = t + this.skin;
    const half = ((this.sigma - norm) * r - t) / 2, halfLater = ((this.sigma - (1 + REBUILD_STEPS) * norm) * r - t) / 2;
    if (!(half > 0)) return false;
    this.centreAffine(delta);
    const b0 = B[0], b1 = B[1], b2 = B[2], b3 = B[3], b4 = B[4], b5 = B[5], b6 = B[6], b7 = B[7], b8 = B[8];
    const cx = B[9], cy = B[10], cz = B[11];
    let due = false;
    for (let i = 0; i < n; i++) {
      const o = 3 * i;
      const yx = xb[o] - mx, yy = xb[o + 1] - my, yz = xb[o + 2] - mz;
      const wx = cx + b0 * yx + b1 * yy + b2 * yz, wy = cy + b3 * yx + b4 * yy + b5 * yz, wz = cz + b6 * yx + b7 * yy + b8 * yz;
      const a = alpha[i];
      let need = Math.sqrt((delta[o] - wx) ** 2 + (delta[o + 1] - wy) ** 2 + (delta[o + 2] - wz) ** 2);
      if (a < 1) need = a * need + (1 - a) * Math.sqrt(wx * wx + wy * wy + wz * wz);
      const m = moved[i];
      if (m + need > half) return false;
      if (m + (1 + REBUILD_STEPS) * need > halfLater) due = true;
    }
    if (due) this.needBuild = true;
    return true;
  }

  private capAll(s: number, a: number, b: number, c: number, d: number): void {
    const alpha = this.scale;
    if (s < alpha[a]) alpha[a] = s;
    if (s < alpha[b]) alpha[b] = s;
    if (s < alpha[c]) alpha[c] = s;
    if (s < alpha[d]) alpha[d] = s;
  }

  /**
   * Rebuilds the pair list at x now and returns it (views into the term's arrays, valid until the next build): the
   * GPU solvers build from positions read back asynchronously and upload the list (app/gpgpu/GpuContact.ts).
   * pt: (node, face) per pair; ee: (beam, beam) per pair.
   */
  buildAt(x: Float64Array): { pt: Int32Array; nPt: number; ee: Int32Array; nEe: number } {
    this.build(x);
    this.most = 0;
    this.sigma = 1;
    return { pt: this.pt.ids, nPt: this.pt.count, ee: this.ee.ids, nEe: this.ee.count };
  }

  /** The list is rebuilt at the next evaluation (after positions were set from outside: reset, setState, pins). */
  invalidate(): void {
    this.needBuild = true;
  }

  /**
   * How far each node may be from the common affine motion while every unlisted pair stays at least t apart:
   * (sigma·(t + skin) − t) / 2, which is skin/2 just after a build.
   */
  private room(): number {
    return (this.sigma * (this.thickness + this.skin) - this.thickness) / 2;
  }

  /**
   * Each node's residual from the sheet's common motion since the last build, its length into this.moved; returns
   * the largest, and sets sigma (see room()). Two fits are tried: an affine map y ↦ c + A y (least squares for A,
   * then c the middle of the residuals' box), with sigma = 1 − ‖A‖_F, a lower bound on the smallest singular value of
   * I + A; and a translation alone (the middle of the displacements' box), with sigma = 1. Either bounds every pair
   * (a pair d apart at the build is at least sigma·d less its nodes' residuals apart), so the one leaving the more
   * room is kept: a thin sheet whose thickness grows fits badly by an affine map, a turning or breathing one well.
   */
  private updateMoved(x: Float64Array): number {
    const xb = this.xBuild, moved = this.moved, n = this.n, fit = this.fit, u = this.disp, A = this.affine;
    const mx = fit[0], my = fit[1], mz = fit[2];
    for (let o = 0; o < 3 * n; o++) u[o] = x[o] - xb[o];
    // The translation: the middle of the displacements' box (the centre of the fit with A = 0).
    A.fill(0);
    this.centreAffine(u);
    const tx = A[9], ty = A[10], tz = A[11];
    const norm = this.fitAffine(u);
    // A hair below 1 − ‖A‖_F, so that its rounding cannot make it an overestimate.
    const sigma = Math.max(0, 1 - norm * (1 + 1e-12) - 1e-15);
    // The largest residual from the translation.
    let mostT = 0;
    for (let o = 0; o < 3 * n; o += 3) {
      const dx = u[o] - tx, dy = u[o + 1] - ty, dz = u[o + 2] - tz, m = dx * dx + dy * dy + dz * dz;
      if (m > mostT) mostT = m;
    }
    mostT = Math.sqrt(mostT);
    this.centreAffine(u);
    const a0 = A[0], a1 = A[1], a2 = A[2], a3 = A[3], a4 = A[4], a5 = A[5], a6 = A[6], a7 = A[7], a8 = A[8];
    const cx = A[9], cy = A[10], cz = A[11];
    let most = 0;
    for (let i = 0; i < n; i++) {
      const o = 3 * i;
      const yx = xb[o] - mx, yy = xb[o + 1] - my, yz = xb[o + 2] - mz;
      const ex = u[o] - (a0 * yx + a1 * yy + a2 * yz) - cx;
      const ey = u[o + 1] - (a3 * yx + a4 * yy + a5 * yz) - cy;
      const ez = u[o + 2] - (a6 * yx + a7 * yy + a8 * yz) - cz;
      const m = Math.sqrt(ex * ex + ey * ey + ez * ez);
      moved[i] = m;
      if (m > most) most = m;
    }
    const t = this.thickness, r = t + this.skin;
    if ((sigma * r - t) / 2 - most >= this.skin / 2 - mostT) {
      this.sigma = sigma;
      return most;
    }
    // The translation leaves more room: its residuals instead.
    this.sigma = 1;
    for (let i = 0; i < n; i++) {
      const o = 3 * i;
      const ex = u[o] - tx, ey = u[o + 1] - ty, ez = u[o + 2] - tz;
      moved[i] = Math.sqrt(ex * ex + ey * ey + ez * ez);
    }
    return mostT;
  }

  /**
   * The least-squares A of displacements u ≈ c + A y (y the build positions less their centroid): A = (Σ u yᵀ) S⁻¹,
   * S⁻¹ from setFit, into this.affine[0 … 9); returns ‖A‖_F.
   */
  private fitAffine(u: Float64Array): number {
    const xb = this.xBuild, n = this.n, fit = this.fit, A = this.affine;
    const mx = fit[0], my = fit[1], mz = fit[2];
    let uxx = 0, uxy = 0, uxz = 0, uyx = 0, uyy = 0, uyz = 0, uzx = 0, uzy = 0, uzz = 0;
    for (let o = 0; o < 3 * n; o += 3) {
      const ex = u[o], ey = u[o + 1], ez = u[o + 2];
      const yx = xb[o] - mx, yy = xb[o + 1] - my, yz = xb[o + 2] - mz;
      uxx += ex * yx; uxy += ex * yy; uxz += ex * yz;
      uyx += ey * yx; uyy += ey * yy; uyz += ey * yz;
      uzx += ez * yx; uzy += ez * yy; uzz += ez * yz;
    }
    const s0 = fit[3], s1 = fit[4], s2 = fit[5], s3 = fit[6], s4 = fit[7], s5 = fit[8], s6 = fit[9], s7 = fit[10], s8 = fit[11];
    A[0] = uxx * s0 + uxy * s3 + uxz * s6; A[1] = uxx * s1 + uxy * s4 + uxz * s7; A[2] = uxx * s2 + uxy * s5 + uxz * s8;
    A[3] = uyx * s0 + uyy * s3 + uyz * s6; A[4] = uyx * s1 + uyy * s4 + uyz * s7; A[5] = uyx * s2 + uyy * s5 + uyz * s8;
    A[6] = uzx * s0 + uzy * s3 + uzz * s6; A[7] = uzx * s1 + uzy * s4 + uzz * s7; A[8] = uzx * s2 + uzy * s5 + uzz * s8;
    let sq = 0;
    for (let k = 0; k < 9; k++) sq += A[k] * A[k];
    return Math.sqrt(sq);
  }

  /** c of the last fitAffine: the middle of the box of u − A y, into this.affine[9 … 12) (0 with no nodes). */
  private centreAffine(u: Float64Array): void {
    const xb = this.xBuild, n = this.n, fit = this.fit, A = this.affine;
    const mx = fit[0], my = fit[1], mz = fit[2];
    let lx = Infinity, ly = Infinity, lz = Infinity, hx = -Infinity, hy = -Infinity, hz = -Infinity;
    for (let o = 0; o < 3 * n; o += 3) {
      const yx = xb[o] - mx, yy = xb[o + 1] - my, yz = xb[o + 2] - mz;
      const ex = u[o] - (A[0] * yx + A[1] * yy + A[2] * yz);
      const ey = u[o + 1] - (A[3] * yx + A[4] * yy + A[5] * yz);
      const ez = u[o + 2] - (A[6] * yx + A[7] * yy + A[8] * yz);
      if (ex < lx) lx = ex;
      if (ex > hx) hx = ex;
      if (ey < ly) ly = ey;
      if (ey > hy) hy = ey;
      if (ez < lz) lz = ez;
      if (ez > hz) hz = ez;
    }
    A[9] = n > 0 ? (lx + hx) / 2 : 0;
    A[10] = n > 0 ? (ly + hy) / 2 : 0;
    A[11] = n > 0 ? (lz + hz) / 2 : 0;
  }

  /**
   * The fit's constants at the build positions: their centroid, and the inverse of Σ y yᵀ + λ I (y the positions less
   * the centroid; λ a millionth of the trace, so that a flat sheet's moment is invertible). Any A bounds correctly;
   * the least-squares one makes the residuals small.
   */
  private setFit(xb: Float64Array): void {
    const n = this.n, fit = this.fit;
    fit.fill(0);
    if (n === 0) return;
    let mx = 0, my = 0, mz = 0;
    for (let o = 0; o < 3 * n; o += 3) {
      mx += xb[o];
      my += xb[o + 1];
      mz += xb[o + 2];
    }
    mx /= n; my /= n; mz /= n;
    let sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
    for (let o = 0; o < 3 * n; o += 3) {
      const yx = xb[o] - mx, yy = xb[o + 1] - my, yz = xb[o + 2] - mz;
      sxx += yx * yx; sxy += yx * yy; sxz += yx * yz; syy += yy * yy; syz += yy * yz; szz += yz * yz;
    }
    fit[0] = mx; fit[1] = my; fit[2] = mz;
    const lambda = 1e-6 * (sxx + syy + szz);
    if (!(lambda > 0) || !Number.isFinite(lambda)) return; // coincident nodes: A = 0, translation only
    sxx += lambda; syy += lambda; szz += lambda;
    // Inverse of the symmetric 3 × 3 matrix by cofactors.
    const c00 = syy * szz - syz * syz, c01 = sxz * syz - sxy * szz, c02 = sxy * syz - sxz * syy;
    const c11 = sxx * szz - sxz * sxz, c12 = sxy * sxz - sxx * syz, c22 = sxx * syy - sxy * sxy;
    const det = sxx * c00 + sxy * c01 + sxz * c02;
    if (!(det > 0) || !Number.isFinite(det)) return;
    fit[3] = c00 / det; fit[4] = c01 / det; fit[5] = c02 / det;
    fit[6] = c01 / det; fit[7] = c11 / det; fit[8] = c12 / det;
    fit[9] = c02 / det; fit[10] = c12 / det; fit[11] = c22 / det;
  }

  private cellOf(v: number): number {
    return Math.floor(v / this.h);
  }

  /** Multiplicative hashing, the top bits of the product: neighbouring cells spread over the whole table. */
  private hash(ix: number, iy: number, iz: number): number {
    return Math.imul(Math.imul(Math.imul(ix, 0x9e3779b1) + iy, 0x85ebca77) + iz, 0xc2b2ae3d) >>> this.hashShift;
  }

  /** Pair list from scratch: node–triangle and edge–edge pairs within t + skin, neighbours excluded. */
  private build(x: Float64Array): void {
    const r = this.thickness + this.skin;
    this.xBuild.set(x);
    this.moved.fill(0);
    this.sigma = 1;
    this.setFit(x);
    this.search(x, r);
    this.pt.sortByBuilt(r);
    this.ee.sortByBuilt(r);
    this.pt.expand(true, this.model.faces, this.model.beams);
    this.ee.expand(false, this.model.faces, this.model.beams);
    this.stats.candidates = this.pt.count + this.ee.count;
    this.stats.rebuilds++;
    this.needBuild = false;
  }

  /**
   * Every node–triangle and edge–edge pair within r at x that shares no node, into pt and ee: those that are not
   * rest neighbours with their distance, or (collectingRest) those nearer than the rest-neighbour distance with d².
   */
  private search(x: Float64Array, r: number): void {
    // Cell ranges are clamped to the occupied range (`occupied`: lo xyz, hi xyz), which skips the empty cells above
    // and below a flat stack.
    const occ = this.occupied;
    occ.fill(2 ** 30, 0, 3);
    occ.fill(-(2 ** 30), 3, 6);
    for (let i = 0; i < this.n; i++) {
      const o = 3 * i;
      for (let k = 0; k < 3; k++) {
        const c = this.cellOf(x[o + k]);
        this.cell[o + k] = c;
        if (c < occ[k]) occ[k] = c;
        if (c > occ[3 + k]) occ[3 + k] = c;
      }
    }
    this.sortNodesIntoBuckets(x);
    this.nodeTrianglePass(x, r);
    this.sortEdgesIntoCells(x);
    this.edgeEdgePass(x, r);
  }

  /** Whether (i, j) is among i's rest neighbours (CSR lists, usually empty). */
  private static restPair(start: Int32Array, other: Int32Array, i: number, j: number): boolean {
    for (let k = start[i]; k < start[i + 1]; k++) if (other[k] === j) return true;
    return false;
  }

  /** Node–triangle pairs within r at x (the nodes sorted into buckets first). */
  private nodeTrianglePass(x: Float64Array, r: number): void {
    const { faces, faceCount } = this.model, occ = this.occupied;
    this.pt.count = 0;
    for (let tri = 0; tri < faceCount; tri++) {
      const a = faces[3 * tri], b = faces[3 * tri + 1], c = faces[3 * tri + 2];
      this.boxOf(x, a, b, c, r);
      this.boundsOf(x, a, b, c, r);
      const box = this.box;
      const x1 = Math.min(box[3], occ[3]), y0 = Math.max(box[1], occ[1]), y1 = Math.min(box[4], occ[4]);
      const z0 = Math.max(box[2], occ[2]), z1 = Math.min(box[5], occ[5]);
      const x0 = Math.max(box[0], occ[0]);
      if (this.nodesDense) {
        if (z0 > z1) continue;
        const ny = occ[4] - occ[1] + 1, nz = occ[5] - occ[2] + 1, ds = this.nodeStart;
        for (let cx = x0; cx <= x1; cx++) {
          for (let cy = y0; cy <= y1; cy++) {
            const base = ((cx - occ[0]) * ny + (cy - occ[1])) * nz - occ[2];
            this.nodesNearTriangleIn(x, tri, ds[base + z0], ds[base + z1 + 1], r);
          }
        }
        continue;
      }
      for (let cx = x0; cx <= x1; cx++) {
        for (let cy = y0; cy <= y1; cy++) for (let cz = z0; cz <= z1; cz++) this.nodesNearTriangle(x, tri, cx, cy, cz, r);
      }
    }
  }

  /** Lists the nodes of slots [from, to) (dense grid) within r of triangle `tri`, as nodesNearTriangle. */
  private nodesNearTriangleIn(x: Float64Array, tri: number, from: number, to: number, r: number): void {
    const { faces } = this.model;
    const a = faces[3 * tri], b = faces[3 * tri + 1], c = faces[3 * tri + 2];
    for (let k = from; k < to; k++) this.nodeSlotNearTriangle(x, k, tri, a, b, c, r);
  }

  /** Lists the node in slot k if it is within r of triangle `tri` (corners a, b, c): not a corner, not a rest neighbour. */
  private nodeSlotNearTriangle(x: Float64Array, k: number, tri: number, a: number, b: number, c: number, r: number): void {
    const lo = this.bounds, pos = this.slotPos;
    const px = pos[3 * k], py = pos[3 * k + 1], pz = pos[3 * k + 2];
    if (px < lo[0] || py < lo[1] || pz < lo[2] || px > lo[3] || py > lo[4] || pz > lo[5]) return;
    const p = this.bucketItems[k];
    if (p === a || p === b || p === c) return;
    const d2 = pointTriangle(x, p, a, b, c, this.w);
    if (!(d2 > r * r)) this.listPair(this.pt, this.restPtStart, this.restPtTri, p, tri, d2);
  }

  /** Edge–edge pairs within r at x (the beams sorted into cells first). */
  private edgeEdgePass(x: Float64Array, r: number): void {
    const m = this.model;
    this.ee.count = 0;
    if (this.dense) {
      this.denseEdgePass(x, r);
      return;
    }
    const { beams } = m;
    const lo = this.bounds, half = this.midHalf;
    for (let e1 = 0; e1 < m.beamCount; e1++) {
      const p0 = beams[2 * e1], p1 = beams[2 * e1 + 1];
      this.boundsOf(x, p0, p1, p1, r);
      // A short beam whose box meets e1's grown by r has its middle within that box grown by its half-width.
      if (this.nShort > 0) {
        const mo = this.midOccupied;
        const x1 = Math.min(mo[3], this.cellOf(lo[3] + half[0])), y0 = Math.max(mo[1], this.cellOf(lo[1] - half[1]));
        const y1 = Math.min(mo[4], this.cellOf(lo[4] + half[1])), z0 = Math.max(mo[2], this.cellOf(lo[2] - half[2]));
        const z1 = Math.min(mo[5], this.cellOf(lo[5] + half[2]));
        for (let cx = Math.max(mo[0], this.cellOf(lo[0] - half[0])); cx <= x1; cx++) {
          for (let cy = y0; cy <= y1; cy++) for (let cz = z0; cz <= z1; cz++) this.shortEdgesNear(x, e1, cx, cy, cz, r);
        }
      }
      if (this.nLong === 0) continue;
      this.boxOf(x, p0, p1, p1, r);
      const box = this.box;
      for (let cx = box[0]; cx <= box[3]; cx++) {
        for (let cy = box[1]; cy <= box[4]; cy++) {
          for (let cz = box[2]; cz <= box[5]; cz++) {
            const first = (cx === box[0] ? 1 : 0) | (cy === box[1] ? 2 : 0) | (cz === box[2] ? 4 : 0);
            this.edgesNearEdge(x, e1, cx, cy, cz, first, r);
          }
        }
      }
    }
  }

  /**
   * Edge–edge pairs with the short beams in the dense grid. A pair of short beams is found from its lower slot: the
   * other's middle lies in that one's query cells, and a column's run is tested from the next slot on. A pair with a
   * long beam is found from the long one (the short grid, then the long entries after it).
   */
  private denseEdgePass(x: Float64Array, r: number): void {
    const { beams, beamCount } = this.model;
    const mb = this.midBox, lo = this.bounds, range = this.edgeRange, items = this.midItems;
    for (let s = 0; s < this.nShort; s++) {
      const o = 6 * s;
      lo[0] = mb[o] - r; lo[1] = mb[o + 1] - r; lo[2] = mb[o + 2] - r;
      lo[3] = mb[o + 3] + r; lo[4] = mb[o + 4] + r; lo[5] = mb[o + 5] + r;
      this.shortEdgesInGrid(x, items[s], s + 1, r);
    }
    if (this.nLong === 0) return;
    for (let e1 = 0; e1 < beamCount; e1++) {
      if (range[6 * e1] > range[6 * e1 + 3]) continue; // short
      const p0 = beams[2 * e1], p1 = beams[2 * e1 + 1];
      this.boundsOf(x, p0, p1, p1, r);
      this.shortEdgesInGrid(x, e1, 0, r);
      this.boxOf(x, p0, p1, p1, r);
      const box = this.box;
      for (let cx = box[0]; cx <= box[3]; cx++) {
        for (let cy = box[1]; cy <= box[4]; cy++) {
          for (let cz = box[2]; cz <= box[5]; cz++) {
            const first = (cx === box[0] ? 1 : 0) | (cy === box[1] ? 2 : 0) | (cz === box[2] ? 4 : 0);
            this.edgesNearEdge(x, e1, cx, cy, cz, first, r);
          }
        }
      }
    }
  }

  /**
   * Lists beam e1 with the short beams in dense-grid slots `from` on whose box meets this.bounds (e1's box grown by
   * r). Their middles lie within those bounds grown by the largest half-width: per column, one run of slots.
   */
  private shortEdgesInGrid(x: Float64Array, e1: number, from: number, r: number): void {
    const lo = this.bounds, half = this.midHalf, mo = this.midOccupied, dim = this.midDim;
    const ds = this.denseStart, mb = this.midBox, items = this.midItems;
    const x0 = Math.max(0, this.cellOf(lo[0] - half[0]) - mo[0]), x1 = Math.min(dim[0] - 1, this.cellOf(lo[3] + half[0]) - mo[0]);
    const y0 = Math.max(0, this.cellOf(lo[1] - half[1]) - mo[1]), y1 = Math.min(dim[1] - 1, this.cellOf(lo[4] + half[1]) - mo[1]);
    const z0 = Math.max(0, this.cellOf(lo[2] - half[2]) - mo[2]), z1 = Math.min(dim[2] - 1, this.cellOf(lo[5] + half[2]) - mo[2]);
    if (z0 > z1) return;
    for (let cx = x0; cx <= x1; cx++) {
      for (let cy = y0; cy <= y1; cy++) {
        const base = (cx * dim[1] + cy) * dim[2], end = ds[base + z1 + 1];
        for (let k = Math.max(from, ds[base + z0]); k < end; k++) {
          const o = 6 * k;
          if (mb[o + 3] < lo[0] || mb[o + 4] < lo[1] || mb[o + 5] < lo[2] || mb[o] > lo[3] || mb[o + 1] > lo[4] || mb[o + 2] > lo[5]) continue;
          const e2 = items[k];
          if (e2 < e1) this.edgePair(x, e2, e1, r);
          else this.edgePair(x, e1, e2, r);
        }
      }
    }
  }

  /** Lists the nodes of cell (cx, cy, cz) within r of triangle `tri` (not its own corners, not rest neighbours). */
  private nodesNearTriangle(x: Float64Array, tri: number, cx: number, cy: number, cz: number, r: number): void {
    const { faces } = this.model;
    const a = faces[3 * tri], b = faces[3 * tri + 1], c = faces[3 * tri + 2];
    const key = cellKey(cx, cy, cz), keys = this.slotKey;
    const bucket = this.hash(cx, cy, cz);
    for (let k = this.bucketStart[bucket]; k < this.bucketStart[bucket + 1]; k++) {
      // Hash collisions share a bucket: only the nodes of this very cell (each node is then seen once).
      if (keys[k] === key) this.nodeSlotNearTriangle(x, k, tri, a, b, c, r);
    }
  }

  /** Lists the short beams after e1 with their middle in cell (cx, cy, cz), within r of it, sharing no node. */
  private shortEdgesNear(x: Float64Array, e1: number, cx: number, cy: number, cz: number, r: number): void {
    const key = cellKey(cx, cy, cz), lo = this.bounds, keys = this.midKey, mb = this.midBox, items = this.midItems;
    const bucket = this.hash(cx, cy, cz);
    // A bucket's slots are in beam order (a stable counting sort): walk down from the top to e1.
    for (let k = this.midStart[bucket + 1] - 1; k >= this.midStart[bucket]; k--) {
      const e2 = items[k];
      if (e2 <= e1) break;
      if (keys[k] !== key) continue;
      const o = 6 * k;
      if (mb[o + 3] < lo[0] || mb[o + 4] < lo[1] || mb[o + 5] < lo[2] || mb[o] > lo[3] || mb[o + 1] > lo[4] || mb[o + 2] > lo[5]) continue;
      this.edgePair(x, e1, e2, r);
    }
  }

  /**
   * Lists the long beams after e1 in cell (cx, cy, cz) within r of it, sharing no node. Each sits in every cell its
   * box overlaps, so a pair is taken only in the first cell its two cell ranges share (e1's grown by r): along each
   * axis, the first of e1's (bit set in `first`) or the first of e2's (bit set in its entry).
   */
  private edgesNearEdge(x: Float64Array, e1: number, cx: number, cy: number, cz: number, first: number, r: number): void {
    const key = cellKey(cx, cy, cz), lo = this.bounds, keys = this.edgeEntryKey, firsts = this.edgeEntryFirst, eb = this.edgeBox;
    const bucket = this.hash(cx, cy, cz);
    // A bucket's entries are in beam order (a stable counting sort): walk down from the top to e1.
    for (let k = this.edgeBucketStart[bucket + 1] - 1; k >= this.edgeBucketStart[bucket]; k--) {
      const e2 = this.edgeEntry[k];
      if (e2 <= e1) break;
      if (keys[k] !== key || (first | firsts[k]) !== 7) continue;
      // Boxes first: the other edge's box must meet this one's grown by r.
      const o = 6 * e2;
      if (eb[o + 3] < lo[0] || eb[o + 4] < lo[1] || eb[o + 5] < lo[2] || eb[o] > lo[3] || eb[o + 1] > lo[4] || eb[o + 2] > lo[5]) continue;
      this.edgePair(x, e1, e2, r);
    }
  }

  /** Lists beams e1 and e2 if they share no node, are within r, and are not rest neighbours. */
  private edgePair(x: Float64Array, e1: number, e2: number, r: number): void {
    const { beams } = this.model;
    const p0 = beams[2 * e1], p1 = beams[2 * e1 + 1], q0 = beams[2 * e2], q1 = beams[2 * e2 + 1];
    if (q0 === p0 || q0 === p1 || q1 === p0 || q1 === p1) return;
    const d2 = segmentSegment(x, p0, p1, q0, q1, this.w);
    if (!(d2 > r * r)) this.listPair(this.ee, this.restEeStart, this.restEeOther, e1, e2, d2);
  }

  /**
   * Lists pair (i, j) at squared distance d2 (within reach): while the rest neighbours are collected (at load), the
   * pairs under the exclusion distance, by d2; at a build, the pairs that are not rest neighbours, by distance.
   */
  private listPair(list: PairList, restStart: Int32Array, restOther: Int32Array, i: number, j: number, d2: number): void {
    if (this.collectingRest) {
      if (d2 < this.exclude2) list.push(i, j, d2);
      return;
    }
    if (ContactTerm.restPair(restStart, restOther, i, j)) return;
    list.push(i, j, Math.sqrt(d2));
  }

  /** Counting sort of the nodes into hashed buckets by their cells, with each slot's cell key and position. */
  private sortNodesIntoBuckets(x: Float64Array): void {
    const start = this.bucketStart, cell = this.cell, fill = this.fillCursor, occ = this.occupied, n = this.n;
    // A dense grid over the occupied cells (z fastest) where it is small enough, as for the short beams.
    const nx = n > 0 ? occ[3] - occ[0] + 1 : 0, ny = n > 0 ? occ[4] - occ[1] + 1 : 0, nz = n > 0 ? occ[5] - occ[2] + 1 : 0;
    const cells = nx * ny * nz;
    this.nodesDense = this.denseGrids && n > 0 && cells <= DENSE_CELLS_PER_ITEM * n + DENSE_CELLS_MIN;
    if (this.nodesDense) {
      if (this.nodeStart.length < cells + 1) this.nodeStart = new Int32Array(Math.ceil(1.5 * cells) + 1);
      const ds = this.nodeStart;
      ds.fill(0, 0, cells + 1);
      const idx = (o: number) => ((cell[o] - occ[0]) * ny + (cell[o + 1] - occ[1])) * nz + (cell[o + 2] - occ[2]);
      for (let i = 0; i < n; i++) ds[idx(3 * i) + 1]++;
      for (let c = 0; c < cells; c++) ds[c + 1] += ds[c];
      for (let i = 0; i < n; i++) {
        const o = 3 * i, k = ds[idx(o)]++;
        this.bucketItems[k] = i;
        this.slotPos[3 * k] = x[o];
        this.slotPos[3 * k + 1] = x[o + 1];
        this.slotPos[3 * k + 2] = x[o + 2];
      }
      for (let c = cells; c > 0; c--) ds[c] = ds[c - 1];
      ds[0] = 0;
      return;
    }
    start.fill(0);
    for (let i = 0; i < n; i++) start[this.hash(cell[3 * i], cell[3 * i + 1], cell[3 * i + 2]) + 1]++;
    for (let b = 0; b < this.tableSize; b++) start[b + 1] += start[b];
    fill.set(start.subarray(0, this.tableSize));
    for (let i = 0; i < n; i++) {
      const o = 3 * i;
      const k = fill[this.hash(cell[o], cell[o + 1], cell[o + 2])]++;
      this.bucketItems[k] = i;
      this.slotKey[k] = cellKey(cell[o], cell[o + 1], cell[o + 2]);
      this.slotPos[3 * k] = x[o];
      this.slotPos[3 * k + 1] = x[o + 1];
      this.slotPos[3 * k + 2] = x[o + 2];
    }
  }

  /**
   * Each short beam into the cell of its box's middle, each long one into every cell its box overlaps (as (beam, cell)
   * entries, counting-sorted by bucket). The short beams are counting-sorted by cell over a dense grid of their
   * middles' cell range (z fastest, so a column's cells are one run of slots) where that grid has at most
   * DENSE_CELLS_PER_ITEM cells per beam, else by hashed bucket (a sheet flung far apart).
   */
  private sortEdgesIntoCells(x: Float64Array): void {
    const { beams, beamCount } = this.model;
    const start = this.edgeBucketStart, range = this.edgeRange, fill = this.fillCursor, mid = this.midStart;
    const box = this.edgeBox, half = this.midHalf, wide = 2 * this.h, midCell = this.midCell, mo = this.midOccupied;
    start.fill(0);
    half.fill(0);
    mo.fill(2 ** 30, 0, 3);
    mo.fill(-(2 ** 30), 3, 6);
    let total = 0, nShort = 0;
    for (let e = 0; e < beamCount; e++) {
      const p = beams[2 * e], q = beams[2 * e + 1], o = 6 * e;
      this.boundsOf(x, p, q, q, 0);
      box.set(this.bounds, o);
      const hx = (box[o + 3] - box[o]) / 2, hy = (box[o + 4] - box[o + 1]) / 2, hz = (box[o + 5] - box[o + 2]) / 2;
      if (hx <= wide / 2 && hy <= wide / 2 && hz <= wide / 2) {
        nShort++;
        if (hx > half[0]) half[0] = hx;
        if (hy > half[1]) half[1] = hy;
        if (hz > half[2]) half[2] = hz;
        for (let k = 0; k < 3; k++) {
          const c = this.cellOf((box[o + k] + box[o + 3 + k]) / 2);
          midCell[3 * e + k] = c;
          if (c < mo[k]) mo[k] = c;
          if (c > mo[3 + k]) mo[3 + k] = c;
        }
        range[o] = 1; // empty range: not in the long beams' entries
        range[o + 3] = 0;
        continue;
      }
      this.boxOf(x, p, q, q, 0);
      range.set(this.box, o);
      total += this.forEachCell(e, false);
    }
    this.nShort = nShort;
    this.nLong = beamCount - nShort;
    if (total > this.edgeEntry.length) {
      this.edgeEntry = new Int32Array(2 * total);
      this.edgeEntryKey = new Float64Array(2 * total);
      this.edgeEntryFirst = new Uint8Array(2 * total);
    }
    for (let b = 0; b < this.tableSize; b++) start[b + 1] += start[b];
    fill.set(start.subarray(0, this.tableSize));
    for (let e = 0; e < beamCount; e++) this.forEachCell(e, true);
    const dim = this.midDim;
    for (let k = 0; k < 3; k++) dim[k] = nShort > 0 ? mo[3 + k] - mo[k] + 1 : 0;
    const cells = dim[0] * dim[1] * dim[2];
    this.dense = this.denseGrids && nShort > 0 && cells <= DENSE_CELLS_PER_ITEM * nShort + DENSE_CELLS_MIN;
    if (this.dense) {
      if (this.denseStart.length < cells + 1) this.denseStart = new Int32Array(Math.ceil(1.5 * cells) + 1);
      const ds = this.denseStart;
      ds.fill(0, 0, cells + 1);
      for (let e = 0; e < beamCount; e++) if (range[6 * e] > range[6 * e + 3]) ds[this.denseCell(e) + 1]++;
      for (let c = 0; c < cells; c++) ds[c + 1] += ds[c];
      for (let e = 0; e < beamCount; e++) {
        const o = 6 * e;
        if (range[o] <= range[o + 3]) continue;
        const k = ds[this.denseCell(e)]++;
        this.midItems[k] = e;
        for (let i = 0; i < 6; i++) this.midBox[6 * k + i] = box[o + i];
      }
      // ds[c] is now the end of cell c: shift back to starts.
      for (let c = cells; c > 0; c--) ds[c] = ds[c - 1];
      ds[0] = 0;
      return;
    }
    mid.fill(0);
    for (let e = 0; e < beamCount; e++) {
      const o = 3 * e;
      if (range[6 * e] <= range[6 * e + 3]) continue;
      mid[this.hash(midCell[o], midCell[o + 1], midCell[o + 2]) + 1]++;
    }
    for (let b = 0; b < this.tableSize; b++) mid[b + 1] += mid[b];
    fill.set(mid.subarray(0, this.tableSize));
    for (let e = 0; e < beamCount; e++) {
      const o = 6 * e, c = 3 * e;
      if (range[o] <= range[o + 3]) continue;
      const k = fill[this.hash(midCell[c], midCell[c + 1], midCell[c + 2])]++;
      this.midItems[k] = e;
      this.midKey[k] = cellKey(midCell[c], midCell[c + 1], midCell[c + 2]);
      for (let i = 0; i < 6; i++) this.midBox[6 * k + i] = box[o + i];
    }
  }

  /** Index of short beam e's middle cell in the dense grid (z fastest). */
  private denseCell(e: number): number {
    const mc = this.midCell, mo = this.midOccupied, dim = this.midDim, o = 3 * e;
    return ((mc[o] - mo[0]) * dim[1] + (mc[o + 1] - mo[1])) * dim[2] + (mc[o + 2] - mo[2]);
  }

  /** Visits the cells of beam e's range: counts them into their buckets, or (place) writes its entries. */
  private forEachCell(e: number, place: boolean): number {
    const r = this.edgeRange, o = 6 * e;
    let count = 0;
    for (let cx = r[o]; cx <= r[o + 3]; cx++) {
      for (let cy = r[o + 1]; cy <= r[o + 4]; cy++) {
        for (let cz = r[o + 2]; cz <= r[o + 5]; cz++) {
          const b = this.hash(cx, cy, cz);
          count++;
          if (!place) {
            this.edgeBucketStart[b + 1]++;
            continue;
          }
          const k = this.fillCursor[b]++;
          this.edgeEntry[k] = e;
          this.edgeEntryKey[k] = cellKey(cx, cy, cz);
          this.edgeEntryFirst[k] = (cx === r[o] ? 1 : 0) | (cy === r[o + 1] ? 2 : 0) | (cz === r[o + 2] ? 4 : 0);
        }
      }
    }
    return count;
  }

  /** The box around nodes a, b, c grown by `pad`, into this.bounds (lo xyz, hi xyz). */
  private boundsOf(x: Float64Array, a: number, b: number, c: number, pad: number): void {
    for (let axis = 0; axis < 3; axis++) {
      const va = x[3 * a + axis], vb = x[3 * b + axis], vc = x[3 * c + axis];
      this.bounds[axis] = Math.min(va, vb, vc) - pad;
      this.bounds[3 + axis] = Math.max(va, vb, vc) + pad;
    }
  }

  /** Cell range of the box around nodes a, b, c grown by `pad`, into this.box (lo xyz, hi xyz). */
  private boxOf(x: Float64Array, a: number, b: number, c: number, pad: number): void {
    for (let axis = 0; axis < 3; axis++) {
      const va = x[3 * a + axis], vb = x[3 * b + axis], vc = x[3 * c + axis];
      this.box[axis] = this.cellOf(Math.min(va, vb, vc) - pad);
      this.box[3 + axis] = this.cellOf(Math.max(va, vb, vc) + pad);
    }
  }

  /** Which grid each pass used at the last build: dense over the occupied cells, or hashed buckets (for tests). */
  gridsUsed(): { nodes: 'dense' | 'hashed'; beams: 'dense' | 'hashed' } {
    return { nodes: this.nodesDense ? 'dense' : 'hashed', beams: this.dense ? 'dense' : 'hashed' };
  }

  /** The listed pairs as sorted keys ('p:tri' and 'e1:e2'), for tests against a brute-force list. */
  listedPairs(): { pt: string[]; ee: string[] } {
    const pt: string[] = [], ee: string[] = [];
    for (let k = 0; k < this.pt.count; k++) pt.push(`${this.pt.ids[2 * k]}:${this.pt.ids[2 * k + 1]}`);
    for (let k = 0; k < this.ee.count; k++) ee.push(`${this.ee.ids[2 * k]}:${this.ee.ids[2 * k + 1]}`);
    return { pt: pt.sort(), ee: ee.sort() };
  }
}

/** One number per cell (exact in float64 for cells within ±2^17 of the origin; beyond, keys may alias, listing
 * nothing wrong: a pair is still tested exactly, only a node may then be met in two aliased cells). */
function cellKey(cx: number, cy: number, cz: number): number {
  return ((cx + CELL_KEY_OFFSET) * CELL_KEY_SPAN + (cy + CELL_KEY_OFFSET)) * CELL_KEY_SPAN + (cz + CELL_KEY_OFFSET);
}
const CELL_KEY_SPAN = 2 ** 18;
const CELL_KEY_OFFSET = 2 ** 17;

/**
 * A bound on how far a pair's closest points can have moved towards each other, from per-node motions m: node n0
 * against the triangle n1 n2 n3, or edge n0 n1 against edge n2 n3 (a closest point moves at most its nodes' most).
 */
function relativeMotion(m: Float64Array, isPt: boolean, n0: number, n1: number, n2: number, n3: number): number {
  return isPt ? m[n0] + Math.max(m[n1], m[n2], m[n3]) : Math.max(m[n0], m[n1]) + Math.max(m[n2], m[n3]);
}

/** Bins of a pair list's build distance over [0, t + skin]: the pairs beyond t + 2·(largest motion) are skipped. */
const BINS = 16;

/**
 * One pair list: two ids per pair, its distance at the build and its gap at the last evaluation (a lower bound, exact
 * below t). After a build its pairs are counting-sorted by build distance into BINS bins.
 */
class PairList {
  ids: Int32Array<ArrayBuffer> = new Int32Array(1024);
  built: Float64Array<ArrayBuffer> = new Float64Array(512);
  gap: Float64Array<ArrayBuffer> = new Float64Array(512);
  count = 0;
  /** The least build distance of the pairs from the last cutAt on (Infinity: none). */
  tail = Infinity;
  private sortedIds: Int32Array<ArrayBuffer> = new Int32Array(0);
  private sortedBuilt: Float64Array<ArrayBuffer> = new Float64Array(0);
  /** Per bin: its first pair, and the least build distance of it and the bins after it (Infinity: none). */
  private readonly binStart = new Int32Array(BINS + 1);
  private readonly tailMin = new Float64Array(BINS + 1);

  push(i: number, j: number, d: number): void {
    if (this.count === this.built.length) {
      const ids = new Int32Array(2 * this.ids.length), built = new Float64Array(2 * this.built.length);
      ids.set(this.ids);
      built.set(this.built);
      this.ids = ids;
      this.built = built;
      this.gap = new Float64Array(built.length);
    }
    this.ids[2 * this.count] = i;
    this.ids[2 * this.count + 1] = j;
    this.built[this.count] = d;
    this.count++;
  }

  /** The pairs grouped by their first id (0 ≤ id < n): CSR starts, and the second ids in that order. */
  byFirst(n: number): [Int32Array, Int32Array] {
    const start = new Int32Array(n + 1), other = new Int32Array(this.count), ids = this.ids;
    for (let k = 0; k < this.count; k++) start[ids[2 * k] + 1]++;
    for (let i = 0; i < n; i++) start[i + 1] += start[i];
    const fill = start.slice(0, n);
    for (let k = 0; k < this.count; k++) other[fill[ids[2 * k]]++] = ids[2 * k + 1];
    return [start, other];
  }

  /** Per pair, its four nodes (node–triangle: p, a, b, c; edge–edge: p0, p1, q0, q1), read by every step's loops. */
  nodes: Int32Array<ArrayBuffer> = new Int32Array(0);

  /** Fills `nodes` from the ids: node–triangle pairs (isPt) through the faces, edge–edge pairs through the beams. */
  expand(isPt: boolean, faces: ArrayLike<number>, beams: ArrayLike<number>): void {
    if (this.nodes.length < 4 * this.count) this.nodes = new Int32Array(2 * this.ids.length);
    const ids = this.ids, nodes = this.nodes;
    for (let k = 0; k < this.count; k++) {
      const i = ids[2 * k], j = ids[2 * k + 1], o = 4 * k;
      if (isPt) {
        nodes[o] = i; nodes[o + 1] = faces[3 * j]; nodes[o + 2] = faces[3 * j + 1]; nodes[o + 3] = faces[3 * j + 2];
      } else {
        nodes[o] = beams[2 * i]; nodes[o + 1] = beams[2 * i + 1]; nodes[o + 2] = beams[2 * j]; nodes[o + 3] = beams[2 * j + 1];
      }
    }
  }

  /** Counting sort by build distance (all within r), stable within a bin. */
  sortByBuilt(r: number): void {
    const n = this.count, start = this.binStart, built = this.built, ids = this.ids;
    if (this.sortedBuilt.length < built.length) {
      this.sortedIds = new Int32Array(ids.length);
      this.sortedBuilt = new Float64Array(built.length);
    }
    const toIds = this.sortedIds, toBuilt = this.sortedBuilt, perBin = BINS / r;
    start.fill(0);
    for (let k = 0; k < n; k++) start[Math.min(BINS - 1, Math.floor(built[k] * perBin)) + 1]++;
    for (let b = 0; b < BINS; b++) start[b + 1] += start[b];
    const tailMin = this.tailMin;
    tailMin.fill(Infinity);
    for (let k = 0; k < n; k++) {
      const d = built[k], b = Math.min(BINS - 1, Math.floor(d * perBin));
      const to = start[b]++;
      toIds[2 * to] = ids[2 * k];
      toIds[2 * to + 1] = ids[2 * k + 1];
      toBuilt[to] = d;
      if (d < tailMin[b]) tailMin[b] = d;
    }
    // start[b] is now the end of bin b: shift back to starts.
    for (let b = BINS; b > 0; b--) start[b] = start[b - 1];
    start[0] = 0;
    for (let b = BINS - 1; b >= 0; b--) tailMin[b] = Math.min(tailMin[b], tailMin[b + 1]);
    this.sortedIds = ids;
    this.sortedBuilt = built;
    this.ids = toIds;
    this.built = toBuilt;
    if (this.gap.length < toBuilt.length) this.gap = new Float64Array(toBuilt.length);
  }

  /** Number of leading pairs to visit: all pairs after them were at least `d` apart at the build (sets tail). */
  cutAt(d: number): number {
    let b = 0;
    while (b < BINS && this.tailMin[b] < d) b++;
    this.tail = this.tailMin[b];
    return b < BINS ? this.binStart[b] : this.count;
  }
}
