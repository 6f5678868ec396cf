// The stability stress sweep: patterns, runs and the CPU runner, shared by `npm run stress` (bench/stress.ts),
// the CI short form (tests/unit/stress/stress.test.ts) and the GPU sweep (bench/stressGpu.ts, which runs the same
// case definitions in the lab page). Pure: no three.js, no DOM, so node runs it.
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Assignment, CreasePattern } from '../app/fold/types.ts';
import { importPattern } from '../app/fold/import.ts';
import { compileModel } from '../app/model/compile.ts';
import type { ContactOptions } from '../app/model/contact.ts';
import { CpuSolver } from '../app/model/cpuSolver.ts';
import { FireSolver } from '../app/model/fireSolver.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type SolverParams } from '../app/model/types.ts';
import { miuraOri } from '../patterns/generators/miura.ts';
import { rng } from '../tests/unit/model/rng.ts'; // the tests' seeded PRNG (mulberry32): reproducible noise

const repoRoot = resolve(dirname(fileURLToPath(import.meta.url)), '..');

// ---------------------------------------------------------------------------------------------------------------
// Patterns

/** Builds a CreasePattern from CCW triangles; every side is an edge, B unless `creases` names it ("a-b", a < b). */
function fromTriangles(
  coords: number[][],
  faces: number[][],
  creases: (a: number, b: number) => { assignment: Assignment; angle: number } | null,
): CreasePattern {
  const edges: [number, number][] = [];
  const seen = new Set<string>();
  for (const f of faces) {
    for (let c = 0; c < 3; c++) {
      const a = Math.min(f[c], f[(c + 1) % 3]), b = Math.max(f[c], f[(c + 1) % 3]);
      if (seen.has(`${a}-${b}`)) continue;
      seen.add(`${a}-${b}`);
      edges.push([a, b]);
    }
  }
  // An edge used by one face only is the boundary, whatever `creases` says.
  const uses = new Map<string, number>();
  for (const f of faces) for (let c = 0; c < 3; c++) {
    const a = Math.min(f[c], f[(c + 1) % 3]), b = Math.max(f[c], f[(c + 1) % 3]);
    uses.set(`${a}-${b}`, (uses.get(`${a}-${b}`) ?? 0) + 1);
  }
  const info = edges.map(([a, b]) => (uses.get(`${a}-${b}`) === 2 ? creases(a, b) : null));
  return {
    vertices_coords: coords,
    edges_vertices: edges,
    edges_assignment: info.map((c) => c?.assignment ?? 'B'),
    edges_foldAngle: info.map((c) => c?.angle ?? 0),
    faces_vertices: faces,
  };
}

/**
 * A unit square with a valley along x = ½ whose right flap next to the hinge is a sliver: the hinge (½,0)–(½,1)
 * and an apex at (½ + h, ½), so that triangle has aspect ratio 1 : h. The rest of the right half fans from the
 * apex. The hinge spring acts on the sliver apex as k/h² (docs/NUMERICS.md §Slivers).
 */
export function sliverHinge(h: number): CreasePattern {
  const coords = [[0, 0], [0.5, 0], [1, 0], [1, 1], [0.5, 1], [0, 1], [0.5 + h, 0.5]];
  const faces = [[0, 1, 4], [0, 4, 5], [1, 6, 4], [1, 2, 6], [2, 3, 6], [3, 4, 6]];
  return fromTriangles(coords, faces, (a, b) =>
    a === 1 && b === 4 ? { assignment: 'V', angle: 180 } : { assignment: 'J', angle: 0 });
}

/**
 * An n×n grid of unit squares with the middle square (n odd) left out, so the sheet has a hole; valleys of 90° on
 * the vertical grid lines that do not touch the hole's sides, the diagonals J.
 */
export function holeGrid(n = 3): CreasePattern {
  const coords: number[][] = [];
  for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) coords.push([i, j]);
  const id = (i: number, j: number) => j * (n + 1) + i;
  const mid = (n - 1) / 2;
  const faces: number[][] = [];
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
    if (i === mid && j === mid) continue;
    const [a, b, c, d] = [id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)];
    faces.push(...((i + j) % 2 ? [[a, b, c], [a, c, d]] : [[a, b, d], [b, c, d]]));
  }
  return fromTriangles(coords, faces, (a, b) => {
    const vertical = coords[a][0] === coords[b][0];
    return vertical ? { assignment: 'V', angle: 90 } : { assignment: 'J', angle: 0 };
  });
}

export type PatternKey =
  | 'miura2'
  | 'miura-thin-b1e-3'
  | 'miura-skew-g1e-3'
  | 'sliver-hinge-1e-2'
  | 'sliver-hinge-1e-3'
  | 'hole-grid'
  | 'kirigami-lattice'
  | 'popup-box';

export const PATTERNS: Readonly<Record<PatternKey, { what: string; build: () => CreasePattern }>> = {
  miura2: {
    what: 'Miura-ori 2×2 cells (4×4 panels), a = b = 1, γ 60°, targets ±180°',
    build: () => miuraOri({ cellsX: 2, cellsY: 2, a: 1, b: 1, gamma: Math.PI / 3 }).pattern,
  },
  'miura-thin-b1e-3': {
    // Panels 1 × 0.001: each triangle (half a panel) has aspect ratio ~1:1000.
    what: 'Miura-ori 2×2 cells, a = 1, b = 0.001 (sliver panels 1:1000), γ 60°',
    build: () => miuraOri({ cellsX: 2, cellsY: 2, a: 1, b: 1e-3, gamma: Math.PI / 3 }).pattern,
  },
  'miura-skew-g1e-3': {
    // γ = 0.001 rad: parallelograms of height sin γ ≈ 1e-3 over unit sides; the diagonals make 1:1000 slivers.
    what: 'Miura-ori 2×2 cells, a = b = 1, γ 0.001 rad (skewed slivers 1:1000)',
    build: () => miuraOri({ cellsX: 2, cellsY: 2, a: 1, b: 1, gamma: 1e-3 }).pattern,
  },
  'sliver-hinge-1e-2': { what: 'unit square, valley on a sliver flap of height 0.01 (1:100)', build: () => sliverHinge(1e-2) },
  'sliver-hinge-1e-3': { what: 'unit square, valley on a sliver flap of height 0.001 (1:1000)', build: () => sliverHinge(1e-3) },
  'hole-grid': { what: '3×3 grid of squares with the middle one missing (a hole), valleys 90°', build: () => holeGrid(3) },
  'kirigami-lattice': {
    what: 'patterns/library/kirigami-lattice.fold through importPattern (cuts)',
    build: () => libraryPattern('kirigami-lattice.fold'),
  },
  'popup-box': {
    what: 'patterns/library/popup-box.fold through importPattern (cuts, M/V)',
    build: () => libraryPattern('popup-box.fold'),
  },
};

function libraryPattern(file: string): CreasePattern {
  const text = readFileSync(resolve(repoRoot, 'patterns/library', file), 'utf8');
  return importPattern(text, { filename: file }).fold;
}

const models = new Map<PatternKey, OrigamiModel>();
/** Compiled once per process. */
export function modelOf(key: PatternKey): OrigamiModel {
  let m = models.get(key);
  if (!m) {
    m = compileModel(PATTERNS[key].build());
    models.set(key, m);
  }
  return m;
}

// ---------------------------------------------------------------------------------------------------------------
// Initial states

/** How the run's initial positions differ from the rest state (internal frame). */
export type InitialState =
  | { kind: 'rest' }
  /** Every coordinate of every node moved by uniform noise in ±amplitude × the shortest beam (seeded). */
  | { kind: 'perturb'; amplitude: number; seed: number }
  /**
   * The node of `face` at `corner` reflected across the line of the opposite side (in the sheet's plane): that
   * triangle starts inverted (`depth` 1) or, with `depth` 0, with the node on the opposite side (zero area).
   */
  | { kind: 'flip'; face: number; corner: number; depth: number };

export function initialPositions(model: OrigamiModel, init: InitialState): Float64Array {
  const x = Float64Array.from(model.restPositions);
  if (init.kind === 'perturb') {
    let lmin = Infinity;
    for (let b = 0; b < model.beamCount; b++) lmin = Math.min(lmin, model.beamRestLength[b]);
    const r = rng(init.seed);
    for (let t = 0; t < x.length; t++) x[t] += (2 * r() - 1) * init.amplitude * lmin;
  } else if (init.kind === 'flip') {
    const f = model.faces;
    const p = f[3 * init.face + init.corner], a = f[3 * init.face + ((init.corner + 1) % 3)];
    const b = f[3 * init.face + ((init.corner + 2) % 3)];
    // Foot of the perpendicular from p onto line a–b (3D), then p' = foot + depth·(foot − p).
    const ax = x[3 * a], ay = x[3 * a + 1], az = x[3 * a + 2];
    const ux = x[3 * b] - ax, uy = x[3 * b + 1] - ay, uz = x[3 * b + 2] - az;
    const px = x[3 * p] - ax, py = x[3 * p + 1] - ay, pz = x[3 * p + 2] - az;
    const s = (px * ux + py * uy + pz * uz) / (ux * ux + uy * uy + uz * uz);
    const fx = ax + s * ux, fy = ay + s * uy, fz = az + s * uz;
    x[3 * p] = fx + init.depth * (fx - x[3 * p]);
    x[3 * p + 1] = fy + init.depth * (fy - x[3 * p + 1]);
    x[3 * p + 2] = fz + init.depth * (fz - x[3 * p + 2]);
  }
  return x;
}

// ---------------------------------------------------------------------------------------------------------------
// Runs

export type SolverKind = 'explicit' | 'fire';

export interface StressCase {
  id: string;
  group: string;
  pattern: PatternKey;
  /** Overrides of DEFAULT_PARAMS. */
  params: Partial<SolverParams>;
  init: InitialState;
  /** Fold percent set before each batch, cycled: [100, −100] is a ±100 % jump every batch, i.e. 200 % in one frame. */
  schedule: number[];
  batches: number;
  batchSteps: number;
}

/** |coordinate| beyond this (internal frame, where the sheet spans ~1) is a blow-up: folding or pulling stays < 2. */
export const BLOWUP_BOUND = 10;

export interface RunStats {
  id: string;
  solver: SolverKind;
  steps: number;
  /** Non-finite value or |x| > BLOWUP_BOUND at some step. */
  diverged: boolean;
  /** First step (1-based) at which it diverged; −1 if never. */
  divergedAt: number;
  /** A non-finite force or velocity seen by the solver (count of steps). */
  nanSolverSteps: number;
  /** Steps whose positions, the array a renderer draws, held a non-finite value. */
  nanRenderedSteps: number;
  /** Largest |coordinate| seen (finite values only). */
  maxAbs: number;
  /** The solver's time step (explicit: the paper's rule × dtFactor). */
  dt: number;
  /** Recoveries (GPU health monitor only). */
  recoveries?: number;
  /** The GPU health monitor's dt scale at the end of the run (halved per recovery). */
  dtScaleEnd?: number;
  /** With contact on: the most pairs in contact at any step. */
  maxContacts?: number;
}

const solvers = { explicit: new CpuSolver(), fire: new FireSolver() };

/** The contact-on sweep's thickness (`npm run stress -- --contact`): the CLI's default, of the sheet's largest side. */
export const STRESS_CONTACT: ContactOptions = { thickness: 0.005 };

/**
 * Runs one case on a float64 CPU solver, checking every step (the checks are O(n), the force pass far more); with
 * `contact`, self-contact on (app/model/contact.ts).
 */
export function runCpu(c: StressCase, solverKind: SolverKind = 'explicit', stopOnDiverge = true, contact: ContactOptions | null = null): RunStats {
  const model = modelOf(c.pattern);
  const solver = solvers[solverKind];
  solver.load(model);
  solver.setParams({ ...DEFAULT_PARAMS, ...c.params });
  solver.setContact(contact); // the solvers are shared: a run without contact turns it off
  solver.setPins([]);
  solver.setState(initialPositions(model, c.init));
  const x = solver.positions, v = solver.velocities;
  const f = solverKind === 'explicit' ? (solver as CpuSolver).forces : null;
  const stats: RunStats = {
    id: c.id, solver: solverKind, steps: 0, diverged: false, divergedAt: -1,
    nanSolverSteps: 0, nanRenderedSteps: 0, maxAbs: 0, dt: solver.timeStep,
  };
  outer: for (let batch = 0; batch < c.batches; batch++) {
    solver.setFoldPercent(c.schedule[batch % c.schedule.length]);
    for (let s = 0; s < c.batchSteps; s++) {
      solver.step(1);
      stats.steps++;
      const cs = solver.contactStats;
      if (cs) stats.maxContacts = Math.max(stats.maxContacts ?? 0, cs.contacts);
      let badSolver = !allFinite(v) || (f !== null && !allFinite(f));
      let badX = false, big = false;
      for (let t = 0; t < x.length; t++) {
        const a = Math.abs(x[t]);
        if (!(a <= BLOWUP_BOUND)) {
          if (Number.isFinite(a)) { big = true; stats.maxAbs = Math.max(stats.maxAbs, a); } else badX = true;
        } else if (a > stats.maxAbs) stats.maxAbs = a;
      }
      if (badX) stats.nanRenderedSteps++;
      if (badSolver) stats.nanSolverSteps++;
      if ((badX || big || badSolver) && !stats.diverged) {
        stats.diverged = true;
        stats.divergedAt = stats.steps;
      }
      badSolver = false;
      if (stats.diverged && stopOnDiverge) break outer;
    }
  }
  return stats;
}

function allFinite(a: Float64Array): boolean {
  for (let t = 0; t < a.length; t++) if (!Number.isFinite(a[t])) return false;
  return true;
}

/**
 * Largest dtFactor (of the paper's rule) at which the case still runs without diverging on the explicit solver:
 * doubling from 1 until it diverges, then bisection to `tol` relative. Returns [stable, unstable] brackets;
 * stable = 0 if even dtFactor `lo` diverges, unstable = Infinity if `hi` still holds.
 */
export function largestStableDtFactor(c: StressCase, lo = 0.5, hi = 64, tol = 0.02, contact: ContactOptions | null = null): { stable: number; unstable: number } {
  const ok = (dtFactor: number) => !runCpu({ ...c, params: { ...c.params, dtFactor } }, 'explicit', true, contact).diverged;
  if (!ok(lo)) return { stable: 0, unstable: lo };
  let a = lo, b = Math.min(1, hi);
  while (ok(b)) {
    a = b;
    if (b >= hi) return { stable: hi, unstable: Infinity };
    b = Math.min(2 * b, hi);
  }
  while ((b - a) / a > tol) {
    const m = Math.sqrt(a * b);
    if (ok(m)) a = m;
    else b = m;
  }
  return { stable: a, unstable: b };
}

// ---------------------------------------------------------------------------------------------------------------
// Sweeps

const JUMP = [100, -100]; // ±100 % every batch: the largest target change one frame can ask for

function base(id: string, group: string, pattern: PatternKey, params: Partial<SolverParams>, extra: Partial<StressCase> = {}): StressCase {
  return { id, group, pattern, params, init: { kind: 'rest' }, schedule: JUMP, batches: 4, batchSteps: 500, ...extra };
}

export interface Sweep {
  /** Runs at the given dtFactor values (the rule is 1). */
  cases: StressCase[];
  /** Cases whose largest stable dtFactor is searched (one per material). */
  materials: StressCase[];
}

/** Material axes of the issue: EA 1…1e6 (log), kFace 0…5, ζ 0.001…1. */
export function materialAxes(quick: boolean): Partial<SolverParams>[] {
  const ea = quick ? [1, 1e2, 1e4, 1e6] : [1, 10, 1e2, 1e3, 1e4, 1e5, 1e6];
  const kFace = quick ? [0, 5] : [0, 0.2, 1, 5];
  const zeta = quick ? [0.001, 1] : [0.001, 0.01, 0.1, 0.45, 1];
  const out: Partial<SolverParams>[] = [];
  for (const EA of ea) out.push({ EA });
  for (const k of kFace) out.push({ kFace: k });
  for (const z of zeta) out.push({ damping: z });
  // Corners of the box: the softest bars with the stiffest face springs, the stiffest bars with no damping.
  out.push({ EA: 1, kFace: 5 }, { EA: 1e6, damping: 0.001 }, { EA: 1, damping: 1 });
  return out;
}

export function paramLabel(p: Partial<SolverParams>): string {
  const parts = Object.entries(p).map(([k, v]) => `${k === 'damping' ? 'ζ' : k}=${v}`);
  return parts.length ? parts.join(',') : 'default';
}

/** The whole sweep; `quick` is the CI-sized one. */
export function buildSweep(quick: boolean): Sweep {
  const cases: StressCase[] = [];
  const dtFactors = quick ? [0.5, 1, 2] : [0.5, 1, 1.5, 2];
  const steps = quick ? { batches: 4, batchSteps: 250 } : { batches: 6, batchSteps: 500 };
  const materials = materialAxes(quick).map((p) => base(`material ${paramLabel(p)}`, 'material', 'miura2', p, steps));

  for (const m of materials) {
    for (const dtFactor of dtFactors) {
      cases.push({ ...m, id: `${m.id} dt×${dtFactor}`, params: { ...m.params, dtFactor } });
    }
  }
  // Geometry stress at the default material and at two corners, at the rule and at 0.5.
  const geoParams: Partial<SolverParams>[] = quick ? [{}, { EA: 1e4 }] : [{}, { EA: 1e4 }, { EA: 1, kFace: 5 }];
  const geo: { pattern: PatternKey; group: string; init?: InitialState }[] = [
    { pattern: 'miura-thin-b1e-3', group: 'sliver' },
    { pattern: 'miura-skew-g1e-3', group: 'sliver' },
    { pattern: 'sliver-hinge-1e-2', group: 'sliver' },
    { pattern: 'sliver-hinge-1e-3', group: 'sliver' },
    { pattern: 'miura2', group: 'flipped', init: { kind: 'flip', face: 5, corner: 0, depth: 1 } },
    { pattern: 'miura2', group: 'degenerate', init: { kind: 'flip', face: 5, corner: 0, depth: 0 } },
    { pattern: 'miura2', group: 'perturbed', init: { kind: 'perturb', amplitude: 0.1, seed: 1 } },
    { pattern: 'miura2', group: 'perturbed', init: { kind: 'perturb', amplitude: 0.5, seed: 2 } },
    { pattern: 'hole-grid', group: 'holes/cuts' },
    { pattern: 'kirigami-lattice', group: 'holes/cuts' },
    { pattern: 'popup-box', group: 'holes/cuts' },
  ];
  if (!quick) geo.push({ pattern: 'miura2', group: 'perturbed', init: { kind: 'perturb', amplitude: 1, seed: 3 } });
  for (const g of geo) {
    for (const p of geoParams) {
      for (const dtFactor of quick ? [1] : [0.5, 1]) {
        const init = g.init ?? { kind: 'rest' };
        const initLabel = init.kind === 'rest' ? '' : init.kind === 'perturb' ? ` perturb ${init.amplitude}` : init.depth ? ' flipped' : ' collinear';
        cases.push(base(`${g.pattern}${initLabel} ${paramLabel(p)} dt×${dtFactor}`, g.group, g.pattern,
          { ...p, dtFactor }, { ...steps, init }));
      }
    }
  }
  return { cases, materials };
}

/**
 * Divergences beyond the rule (dtFactor > 1) that are a documented limit of the explicit scheme, not a bug: each
 * entry says which cases it covers and why, with the measured figure (docs/STRESS.md, bench/results/stress.json).
 */
export const KNOWN_LIMITS: readonly { applies: (c: StressCase) => boolean; why: string }[] = [
  {
    // Symplectic Euler with explicit damping is stable while (ω dt)² + 2 λ_C dt / m < 4: damping eats the margin.
    applies: (c) => (c.params.dtFactor ?? 1) > 1.3 && (c.params.damping ?? DEFAULT_PARAMS.damping) >= 0.45,
    why: 'explicit beam damping: at ζ 0.45 the largest stable dtFactor is 1.38–1.64 (EA 1…1e6, kFace 0…5), at ζ 1 0.75',
  },
  {
    applies: (c) => (c.params.dtFactor ?? 1) > 3,
    why: 'undamped, linear limit ω_max dt < 2 at rest: dtFactor 5.17 on miura2; with the fold target jumping ±100 % the nonlinear limit is lower (3.3 in 2000 steps at ζ 0.001)',
  },
];

export function isKnownLimit(c: StressCase): string | null {
  for (const l of KNOWN_LIMITS) if (l.applies(c)) return l.why;
  return null;
}
