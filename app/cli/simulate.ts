// `npm run cli -- simulate IN --fold-percent P …`: folds a pattern with the float64 CPU solvers and writes the
// folded state as FOLD (pattern units and frame, input vertex order) plus an optional JSON report.

import { FoldError } from '../fold/types.ts';
import { importPattern } from '../fold/import.ts';
import { foldedStatesToFold, stringifyFold, type FoldedState } from '../fold/exportFold.ts';
import { isNumber } from '../fold/number.ts';
import { compileModel } from '../model/compile.ts';
import { CpuSolver } from '../model/cpuSolver.ts';
import { solveStatic } from '../model/staticSolver.ts';
import { beamStrain, creaseAngles, edgeFoldAnglesDeg, foldAngleErrors, maxMean, residual } from '../model/metrics.ts';
import { labelWithUnit, PARAM_SPECS, paramProblem, rangeText, UNIT_SYMBOLS } from '../model/paramSpec.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type SolverParams } from '../model/types.ts';
import { defaultThickness, type ContactOptions } from '../model/contact.ts';
import { intersectingPairs } from '../model/selfIntersection.ts';
import { CLI_SOLVERS, isCliSolver } from '../engine/solvers.ts';
import type { CliIo, ParsedArgs } from './args.ts';
import { cliTriangulation } from './convert.ts';
import { checkOutputs, fail, inputCommand, readInput, writeOutput, type RunContext } from './command.ts';

/**
 * --linear default: Newton–Krylov from this many nodes. docs/BENCHMARKS.md §Static solvers at scale: Cholesky is
 * 2× faster on the 93- and 156-node patterns; CG is 1.6× faster on the 2,704-node box pleat and lands on FIRE's
 * branch there (0.005 of the diagonal), where Cholesky's steps from flat reach another (0.27). 1,000 lies between.
 * A separate run (not in the table, load 4–6): Cholesky took 493 s on the 5,776-node tessellation, CG 256 s there.
 */
export const LINEAR_CG_FROM_NODES = 1000;

const HELP = `usage: npm run cli -- simulate IN (--fold-percent P | --frames P1,P2,…) --out OUT.fold [options]
  Folds IN (.fold, .svg, .cp or .opx) with the CPU solver (float64) and writes the crease pattern with its
  folded state as file_frames[0] (foldedForm, 3D, measured edges_foldAngle; pattern units, input vertex order).
  --fold-percent P     -100 … 100 (negative swaps mountains and valleys)
  --frames P1,P2,…     fold to each percent in turn, each from the state before: one file frame per state
                       (the report then has a row per frame)
  --out OUT.fold       where the folded FOLD goes
  --report R.json      also write {steps, wallTimeMs, converged, residual, maxStrain, meanStrain,
                       maxFoldAngleErrorDeg, …}
  --solver S           explicit (the paper's dynamics, default) or static (Newton on the same energy)
  --linear L           static: the Newton step's solve, cholesky (sparse, exact) or cg (Newton–Krylov);
                       default cg from ${LINEAR_CG_FROM_NODES} nodes (docs/BENCHMARKS.md §Static solvers at scale)
  --steps N            explicit: exactly N steps; static: at most N Newton iterations
  --until-converged    run until the relative residual is ≤ --tol (the default without --steps)
  --tol T              relative residual (default 1e-6 explicit, 1e-9 static)
  --max-steps N        explicit --until-converged gives up after N steps (default 2000000)
  material and integration (app/model/paramSpec.ts; [unit]: range, default), whatever the file's units:
${PARAM_SPECS.map((p) => `  --${p.flag.padEnd(18)} ${labelWithUnit(p)}: ${rangeText(p)}, default ${p.default}`).join('\n')}
                       ${UNIT_SYMBOLS}
  --contact            self-contact: the paper never passes through itself (explicit solver only)
  --thickness T        paper thickness for --contact, as a fraction of the pattern's largest side
                       (default: a quarter of the mean bar, at most 0.005)
                       (default 0.005)
  --triangulation R    conditioned (default) or original (Origami Simulator's rule): see convert --help
  --debug              print the stack of an internal error
Each folded frame says in frame_attributes whether two of its faces intersect (exact test):
nonSelfIntersecting or selfIntersecting; the report gives selfIntersectingPairs, and with --contact,
contacts and minGap (pattern units).
OUT and R.json are checked before the run and each replaced atomically (never left partial).
Exit status: 0 ok (also when not converged: see the report), 2 bad input or arguments,
1 diverged or internal error (one line naming the file).`;

const SPEC = {
  'fold-percent': 'number',
  frames: 'string',
  out: 'string',
  report: 'string',
  solver: 'string',
  linear: 'string',
  steps: 'number',
  'until-converged': 'boolean',
  tol: 'number',
  'max-steps': 'number',
  ea: 'number',
  'k-fold': 'number',
  'k-facet': 'number',
  'k-face': 'number',
  damping: 'number',
  'dt-factor': 'number',
  contact: 'boolean',
  thickness: 'number',
  triangulation: 'string',
  debug: 'boolean',
  help: 'boolean',
} as const;

/** Residual is checked every this many explicit steps (a residual costs about two steps). */
const CHECK_EVERY = 100;

export const run = inputCommand('simulate', SPEC, HELP, simulate);

async function simulate(flags: ParsedArgs<typeof SPEC>['flags'], input: string, io: CliIo, ctx: RunContext): Promise<number> {
  const percents = foldPercents(flags['fold-percent'], flags.frames);
  if (flags.out === undefined) fail('--out OUT.fold is required');
  const solverName = flags.solver ?? 'explicit';
  if (!isCliSolver(solverName)) fail(`--solver must be ${Object.keys(CLI_SOLVERS).join(' or ')}, got "${solverName}"`);
  if (flags.linear !== undefined && flags.linear !== 'cg' && flags.linear !== 'cholesky') {
    fail(`--linear must be cg or cholesky, got "${flags.linear}"`);
  }
  if (flags.linear !== undefined && solverName !== 'static') fail('--linear goes with --solver static');
  if (flags.steps !== undefined && flags['until-converged']) fail('give --steps or --until-converged, not both');
  if (flags.steps !== undefined && !(Number.isInteger(flags.steps) && flags.steps >= 0)) {
    fail(`--steps must be a whole number ≥ 0, got ${flags.steps}`);
  }
  const maxSteps = flags['max-steps'] ?? 2_000_000;
  if (!(Number.isInteger(maxSteps) && maxSteps > 0)) fail(`--max-steps must be a whole number > 0, got ${maxSteps}`);
  const tol = flags.tol ?? (solverName === 'static' ? 1e-9 : 1e-6);
  if (!(tol > 0)) fail(`--tol must be > 0, got ${tol}`);
  const params: SolverParams = { ...DEFAULT_PARAMS };
  for (const p of PARAM_SPECS) {
    const v = flags[p.flag as keyof typeof SPEC] as number | undefined;
    if (v === undefined) continue;
    const problem = paramProblem(p.key, v, `--${p.flag}`);
    if (problem) fail(problem);
    params[p.key] = v;
  }

  // Both outputs are checked before the (maybe long) run and before either is written.
  if (flags.thickness !== undefined && !flags.contact) fail('--thickness needs --contact');
  if (flags.thickness !== undefined && !(flags.thickness > 0 && flags.thickness < 1)) {
    fail(`--thickness must be a fraction of the sheet between 0 and 1, got ${flags.thickness}`);
  }
  if (flags.contact && solverName === 'static') fail('--contact works with --solver explicit (the Newton solver has no contact term)');
  const triangulation = cliTriangulation(flags.triangulation);
  await checkOutputs(io, [['--out', flags.out], ['--report', flags.report]]);

  const { filename, text } = await readInput(io, input, ctx);
  let cp, model;
  try {
    cp = importPattern(text, { filename, triangulation }).fold;
    model = compileModel(cp);
  } catch (e) {
    if (e instanceof FoldError) fail(e.message.startsWith(filename) ? e.message : `${filename}: ${e.message}`);
    throw e;
  }

  // Without --thickness: the mesh's default (a quarter of the mean bar, at most 0.5 % of the sheet).
  const thickness = flags.thickness ?? defaultThickness(model);
  const contact = flags.contact ? { thickness } : null;
  const linear = (flags.linear as 'cg' | 'cholesky' | undefined) ?? (model.nodeCount >= LINEAR_CG_FROM_NODES ? 'cg' : 'cholesky');
  const solver = solverName === 'static' ? staticFolder(model, params, tol, flags.steps, linear) : explicitFolder(model, params, tol, flags.steps, maxSteps, contact);
  const rows: FrameRow[] = [];
  const states: FoldedState[] = [];
  for (const [k, percent] of percents.entries()) {
    const label = percents.length > 1 ? `frame ${k + 1}/${percents.length} (${percent} %)` : `${percent} %`;
    const t0 = performance.now();
    const r = solver(percent, (steps, rel) => io.progress?.(`simulate: ${label}: ${steps} steps, residual ${rel.toExponential(1)}`));
    const wallTimeMs = performance.now() - t0;
    if (!r.positions.every(Number.isFinite)) {
      fail(`${filename}: the simulation diverged (non-finite positions after ${r.steps} steps); try a smaller --dt-factor`, 1);
    }
    const strain = maxMean(beamStrain(model, r.positions));
    const coords = new Float64Array(r.positions.length);
    for (let v = 0; v < model.nodeCount; v++) {
      for (let d = 0; d < 3; d++) coords[3 * v + d] = r.positions[3 * v + d] * model.scale + model.center[d];
    }
    // Judged on the coordinates the frame carries, as the app's export does (selfIntersects).
    const selfIntersectingPairs = intersectingPairs(coords, model.faces).length;
    const angleErr = maxMean(foldAngleErrors(model, percent / 100, r.angles));
    rows.push({
      foldPercent: percent,
      steps: r.steps,
      wallTimeMs: Math.round(wallTimeMs * 10) / 10,
      converged: r.converged,
      residual: r.residual,
      maxStrain: strain.max,
      meanStrain: strain.mean,
      maxFoldAngleErrorDeg: (angleErr.max * 180) / Math.PI,
      selfIntersectingPairs,
      ...(r.contact ? { contacts: r.contact.contacts, minGap: r.contact.minGap * model.scale } : {}),
    });
    const title = percents.length > 1 ? `folded ${percent} %` : undefined;
    states.push({ coords, edgesFoldAngle: edgeFoldAnglesDeg(model, cp.edges_vertices.length, r.angles), title, selfIntersecting: selfIntersectingPairs > 0 });
  }
  if (io.progress) io.stderr('\n');
  await writeOutput(io, flags.out, stringifyFold(foldedStatesToFold(cp, states)));
  const last = rows[rows.length - 1];
  const report = {
    file: filename,
    out: flags.out,
    solver: solverName,
    ...(solverName === 'static' ? { linear } : {}),
    ...last,
    steps: rows.reduce((n, r) => n + r.steps, 0),
    wallTimeMs: Math.round(rows.reduce((t, r) => t + r.wallTimeMs, 0) * 10) / 10,
    converged: rows.every((r) => r.converged),
    params,
    ...(contact ? { contact: { thickness, thicknessPatternUnits: thickness * model.scale } } : {}),
    tol,
    vertices: model.nodeCount,
    beams: model.beamCount,
    creases: model.creaseCount,
    faces: model.faceCount,
    ...(percents.length > 1 ? { frames: rows } : {}),
  };
  if (flags.report !== undefined) await writeOutput(io, flags.report, JSON.stringify(report, null, 2) + '\n');
  io.stdout(JSON.stringify(report) + '\n');
  return 0;
}

interface FrameRow {
  foldPercent: number;
  steps: number;
  wallTimeMs: number;
  converged: boolean;
  residual: number;
  maxStrain: number;
  meanStrain: number;
  maxFoldAngleErrorDeg: number;
  selfIntersectingPairs: number;
  contacts?: number;
  minGap?: number;
}

/** One fold to `percent` from where the last one ended; `onProgress` is told now and then (steps, residual). */
type Folder = (percent: number, onProgress: (steps: number, residual: number) => void) => {
  positions: Float64Array;
  angles: Float64Array;
  steps: number;
  converged: boolean;
  residual: number;
  /** With contact: its counts at the end (internal units). */
  contact?: { contacts: number; minGap: number };
};

/** The fold percents asked for: --fold-percent P, or --frames P1,P2,… (one of the two). */
function foldPercents(single: number | undefined, frames: string | undefined): number[] {
  if (single !== undefined && frames !== undefined) fail('give --fold-percent or --frames, not both');
  if (single === undefined && frames === undefined) fail('--fold-percent is required (-100 … 100), or --frames P1,P2,…');
  const list = frames === undefined ? [single!] : frames.split(',').map((t) => t.trim());
  return list.map((p, i) => {
    const v = typeof p === 'number' ? p : isNumber(p) ? Number(p) : NaN;
    const what = frames === undefined ? '--fold-percent' : `--frames entry ${i + 1}`;
    if (!(v >= -100 && v <= 100)) fail(`${what} must be a number in -100 … 100, got ${JSON.stringify(p)}`);
    return v;
  });
}

/** The paper's explicit dynamics, one solver carried from frame to frame. */
function explicitFolder(
  model: OrigamiModel, params: SolverParams, tol: number, steps: number | undefined, maxSteps: number, contact: ContactOptions | null,
): Folder {
  const s = new CpuSolver();
  s.load(model);
  s.setParams(params);
  s.setContact(contact);
  const contactForces = new Float64Array(3 * model.nodeCount);
  let lastReport = 0;
  return (percent, onProgress) => {
    s.setFoldPercent(percent);
    const start = s.steps;
    // With contact its forces are part of the balance: they enter the residual as loads.
    const loads = () => (s.contactForcesAt(contactForces) ? contactForces : undefined);
    const res = () => residual(model, params, percent / 100, s.positions, { state: { creaseAngle: s.creaseAngles }, loads: loads() }).relative;
    let rel: number;
    if (steps !== undefined) {
      s.step(steps);
      rel = res();
    } else {
      rel = res();
      while (rel > tol && s.steps - start < maxSteps && Number.isFinite(rel)) {
        s.step(Math.min(CHECK_EVERY, maxSteps - (s.steps - start)));
        rel = res();
        const now = performance.now();
        if (now - lastReport > 250) {
          lastReport = now;
          onProgress(s.steps - start, rel);
        }
      }
    }
    const c = s.contactStats;
    return {
      positions: s.positions, angles: creaseAngles(model, s.positions, s.creaseAngles), steps: s.steps - start, converged: rel <= tol, residual: rel,
      ...(c ? { contact: { contacts: c.contacts, minGap: c.minGap } } : {}),
    };
  };
}

/** Newton on the same energy, each frame started from the state before (so it stays on the branch it follows). */
function staticFolder(model: OrigamiModel, params: SolverParams, tol: number, maxIter: number | undefined, linear: 'cg' | 'cholesky'): Folder {
  let initial: Float64Array | undefined;
  let initialAngles: Float64Array | undefined;
  return (percent, onProgress) => {
    const r = solveStatic(model, params, percent, { tol, maxIter: maxIter ?? 2000, initial, initialAngles, linear });
    initial = r.positions;
    initialAngles = r.creaseAngles;
    onProgress(r.iterations, r.residual);
    return { positions: r.positions, angles: r.creaseAngles, steps: r.iterations, converged: r.converged, residual: r.residual };
  };
}
