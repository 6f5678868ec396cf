// `npm run cli -- simulate IN --fold-percent P …`: folds a pattern with the float64 CPU solvers and writes the
// folded state as FOLD (pattern units and frame, input vertex order) plus an optional JSON report.

import { FoldError } from '../fold/types.ts';
import { importPattern } from '../fold/import.ts';
import { foldedStateToFold, stringifyFold } from '../fold/exportFold.ts';
import { compileModel } from '../model/compile.ts';
import { CpuSolver } from '../model/cpuSolver.ts';
import { solveStatic } from '../model/staticSolver.ts';
import { beamStrain, creaseAngles, foldAngleErrors, maxMean, residual } from '../model/metrics.ts';
import { DEFAULT_PARAMS, type SolverParams } from '../model/types.ts';
import { processIo, type CliIo } from './args.ts';
import { checkOutputs, fail, parseCommandArgs, readInput, runCommand, writeOutput, type RunContext } from './command.ts';

const HELP = `usage: npm run cli -- simulate IN --fold-percent P --out OUT.fold [options]
  Folds IN (.fold, .svg, .cp or .opx) with the CPU solver (float64) and writes the crease pattern with its
  folded state as file_frames[0] (pattern units, input vertex order).
  --fold-percent P     -100 … 100 (negative swaps mountains and valleys)
  --out OUT.fold       where the folded FOLD goes
  --report R.json      also write {steps, wallTimeMs, converged, residual, maxStrain, meanStrain,
                       maxFoldAngleErrorDeg, …}
  --solver S           explicit (the paper's dynamics, default) or static (Newton on the same energy)
  --steps N            explicit: exactly N steps; static: at most N Newton iterations
  --until-converged    run until the relative residual is ≤ --tol (the default without --steps)
  --tol T              relative residual (default 1e-6 explicit, 1e-9 static)
  --max-steps N        explicit --until-converged gives up after N steps (default 2000000)
  --ea --k-fold --k-facet --k-face --damping --dt-factor   material and integration (defaults: EA 20,
                       kFold 0.7, kFacet 0.7, kFace 0.2, damping 0.45, dtFactor 1)
  --debug              print the stack of an internal error
OUT and R.json are checked before the run and each replaced atomically (never left partial).
Exit status: 0 ok (also when not converged: see the report), 2 bad input or arguments,
1 diverged or internal error (one line naming the file).`;

const SPEC = {
  'fold-percent': 'number',
  out: 'string',
  report: 'string',
  solver: 'string',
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
  debug: 'boolean',
  help: 'boolean',
} as const;

/** Residual is checked every this many explicit steps (a residual costs about two steps). */
const CHECK_EVERY = 100;

export function run(args: string[], io: CliIo = processIo): Promise<number> {
  return runCommand('simulate', io, args, (ctx) => simulate(args, io, ctx));
}

async function simulate(args: string[], io: CliIo, ctx: RunContext): Promise<number> {
  const parsed = parseCommandArgs('simulate', args, SPEC, HELP, io);
  if (!parsed) return 0;
  const { flags, positional } = parsed;
  if (positional.length !== 1) fail(`expected one input file, got ${positional.length} (see simulate --help)`);
  const percent = flags['fold-percent'];
  if (percent === undefined) fail('--fold-percent is required (-100 … 100)');
  if (!(percent >= -100 && percent <= 100)) fail(`--fold-percent must be in -100 … 100, got ${percent}`);
  if (flags.out === undefined) fail('--out OUT.fold is required');
  const solverName = flags.solver ?? 'explicit';
  if (solverName !== 'explicit' && solverName !== 'static') {
    fail(`--solver must be explicit or static, got "${solverName}"`);
  }
  if (flags.steps !== undefined && flags['until-converged']) fail('give --steps or --until-converged, not both');
  if (flags.steps !== undefined && !(Number.isInteger(flags.steps) && flags.steps >= 0)) {
    fail(`--steps must be a whole number ≥ 0, got ${flags.steps}`);
  }
  const maxSteps = flags['max-steps'] ?? 2_000_000;
  if (!(Number.isInteger(maxSteps) && maxSteps > 0)) fail(`--max-steps must be a whole number > 0, got ${maxSteps}`);
  const tol = flags.tol ?? (solverName === 'static' ? 1e-9 : 1e-6);
  if (!(tol > 0)) fail(`--tol must be > 0, got ${tol}`);
  const params: SolverParams = { ...DEFAULT_PARAMS };
  const numeric: [keyof typeof SPEC, keyof SolverParams, boolean][] = [
    ['ea', 'EA', true],
    ['k-fold', 'kFold', false],
    ['k-facet', 'kFacet', false],
    ['k-face', 'kFace', false],
    ['damping', 'damping', false],
    ['dt-factor', 'dtFactor', true],
  ];
  for (const [flag, key, positive] of numeric) {
    const v = flags[flag] as number | undefined;
    if (v === undefined) continue;
    if (positive ? !(v > 0) : !(v >= 0)) fail(`--${flag} must be ${positive ? '> 0' : '≥ 0'}, got ${v}`);
    params[key] = v;
  }

  // Both outputs are checked before the (maybe long) run and before either is written.
  await checkOutputs(io, [['--out', flags.out], ['--report', flags.report]]);

  const { filename, text } = await readInput(io, positional[0], ctx);
  let cp, model;
  try {
    cp = importPattern(text, { filename }).fold;
    model = compileModel(cp);
  } catch (e) {
    if (e instanceof FoldError) fail(e.message.startsWith(filename) ? e.message : `${filename}: ${e.message}`);
    throw e;
  }

  const ff = percent / 100;
  const t0 = performance.now();
  let positions: Float64Array;
  let angles: Float64Array;
  let steps: number;
  let converged: boolean;
  let rel: number;
  if (solverName === 'static') {
    const r = solveStatic(model, params, percent, { tol, maxIter: flags.steps ?? 2000 });
    positions = r.positions;
    angles = r.creaseAngles;
    steps = r.iterations;
    converged = r.converged;
    rel = r.residual;
  } else {
    const s = new CpuSolver();
    s.load(model);
    s.setParams(params);
    s.setFoldPercent(percent);
    const res = () => residual(model, params, ff, s.positions, { state: { creaseAngle: s.creaseAngles } }).relative;
    if (flags.steps !== undefined) {
      s.step(flags.steps);
      rel = res();
      converged = rel <= tol;
    } else {
      rel = res();
      while (rel > tol && s.steps < maxSteps && Number.isFinite(rel)) {
        s.step(Math.min(CHECK_EVERY, maxSteps - s.steps));
        rel = res();
      }
      converged = rel <= tol;
    }
    positions = s.positions;
    angles = creaseAngles(model, positions, s.creaseAngles);
    steps = s.steps;
  }
  const wallTimeMs = performance.now() - t0;
  if (!positions.every(Number.isFinite)) {
    fail(`${filename}: the simulation diverged (non-finite positions after ${steps} steps); try a smaller --dt-factor`, 1);
  }

  const strain = maxMean(beamStrain(model, positions));
  const angleErr = maxMean(foldAngleErrors(model, ff, angles));
  const coords = new Float64Array(positions.length);
  for (let v = 0; v < model.nodeCount; v++) {
    for (let d = 0; d < 3; d++) coords[3 * v + d] = positions[3 * v + d] * model.scale + model.center[d];
  }
  await writeOutput(io, flags.out, stringifyFold(foldedStateToFold(cp, coords)));
  const report = {
    file: filename,
    out: flags.out,
    solver: solverName,
    foldPercent: percent,
    params,
    steps,
    wallTimeMs: Math.round(wallTimeMs * 10) / 10,
    converged,
    residual: rel,
    tol,
    maxStrain: strain.max,
    meanStrain: strain.mean,
    maxFoldAngleErrorDeg: (angleErr.max * 180) / Math.PI,
    vertices: model.nodeCount,
    beams: model.beamCount,
    creases: model.creaseCount,
    faces: model.faceCount,
  };
  if (flags.report !== undefined) await writeOutput(io, flags.report, JSON.stringify(report, null, 2) + '\n');
  io.stdout(JSON.stringify(report) + '\n');
  return 0;
}
