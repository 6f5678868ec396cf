// One-off (issue 19): which equilibrium branch the dynamics follows on a multistable pattern from the settle bench's
// input (the fold slider 0 → 50 % over 30 frames of 50 steps, then still). Subcommands, each one process on one core,
// states written as raw float64 (positions, then unwrapped crease angles) under --dir:
//   explicit --damping Z --checkpoints 5000,10000,… : the explicit scheme (CpuSolver), checkpoints counted in steps
//            after the slider stops, progress logged every 1,000 steps (kinetic energy, residual, move).
//   settle   : the default path (SettleSolver({ finish: true }), the bench's row `settle`) until the app's rest rule.
//   reference: the bench's reference (Newton from 12,000 FIRE steps from flat).
//   polish --from NAME [--method newton|lbfgs][-uncapped]: NAME polished to a relative residual of 1e-9 (uncapped:
//            no per-node step cap, the branch rule off).
//   --crop i0,j0,size: a piece of the tessellation (tests/fixtures/boxPleatCrop.ts) instead of --case;
//   settle --finish-min-nodes N: the large-pattern path (L-BFGS polish) from N nodes; --quiet-frames Q: the polish
//            after Q still frames (the app's DEFAULT_QUIET_FRAMES otherwise), saved as settle-qQ.
//   compare NAME… : pairwise aligned distance over the diagonal, energies, creases that differ (count, where).
// `npx tsx bench/experiments/tessBranch.ts <sub> [--case BoxPleatTessellation] [--dir /tmp/tess-branch] …`
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { loadavg } from 'node:os';
import { parseArgs } from 'node:util';
import { CpuSolver } from '../../app/model/cpuSolver.ts';
import { FireSolver } from '../../app/model/fireSolver.ts';
import { LbfgsSolver } from '../../app/model/lbfgs.ts';
import { SettleSolver } from '../../app/model/settleSolver.ts';
import { solveStatic } from '../../app/model/staticSolver.ts';
import { createEvalState, evaluate } from '../../app/model/forces.ts';
import { alignedError, kineticEnergy, maxNodeMove, residual, sheetDiagonal } from '../../app/model/metrics.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../../app/model/types.ts';
import { cpuRestSample, isAtRest, restThresholds } from '../../app/engine/sleep.ts';
import { caseModel } from '../cpu.ts';
import { boxPleatCrop } from '../../tests/fixtures/boxPleatCrop.ts';

const REF = 'tests/fixtures/reference/origamisimulator';
const FILES: Record<string, string> = {
  BoxPleatTessellation: `${REF}/Pleating/BoxPleatTessellation.fold`,
  BoxPleatPyramid: `${REF}/Pleating/BoxPleatPyramid.fold`,
};
const PERCENT = 50, RAMP_FRAMES = 30, STEPS_PER_FRAME = 50;
const params = DEFAULT_PARAMS;
const ff = PERCENT / 100;

const [sub, ...rest] = process.argv.slice(2);
const { values, positionals } = parseArgs({
  args: rest, allowPositionals: true,
  options: { case: { type: 'string' }, dir: { type: 'string' }, damping: { type: 'string' }, checkpoints: { type: 'string' }, from: { type: 'string' }, method: { type: 'string' }, tag: { type: 'string' }, crop: { type: 'string' }, 'finish-min-nodes': { type: 'string' }, perturb: { type: 'string' }, 'quiet-frames': { type: 'string' } },
});
const crop = values.crop?.split(',').map(Number);
const caseName = crop ? `crop${crop.join('-')}` : values.case ?? 'BoxPleatTessellation';
if (!crop && !FILES[caseName]) throw new Error(`tessBranch: unknown --case "${caseName}" (known: ${Object.keys(FILES).join(', ')})`);
const dir = values.dir ?? `/tmp/tess-branch/${caseName}`;
mkdirSync(dir, { recursive: true });
const model = crop ? boxPleatCrop(crop[0], crop[1], crop[2]) : caseModel({ cells: 0, file: FILES[caseName] });
const diag = sheetDiagonal(model.restPositions);
const load = () => loadavg()[0].toFixed(2);
const cpuS = () => { const u = process.cpuUsage(); return ((u.user + u.system) / 1e6).toFixed(1); };
const log = (s: string) => console.log(`${new Date().toISOString().slice(11, 19)} ${s}; cpu ${cpuS()} s, load ${load()}`);

function save(name: string, x: Float64Array, angles: Float64Array): void {
  const buf = new Float64Array(x.length + angles.length);
  buf.set(x); buf.set(angles, x.length);
  writeFileSync(join(dir, `${name}.f64`), new Uint8Array(buf.buffer));
}
function read(name: string): { x: Float64Array; angles: Float64Array } {
  const file = join(dir, `${name}.f64`);
  if (!existsSync(file)) throw new Error(`tessBranch: no state "${name}" in ${dir}`);
  const b = readFileSync(file);
  const all = new Float64Array(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength));
  const n3 = 3 * model.nodeCount;
  if (all.length !== n3 + model.creaseCount) throw new Error(`tessBranch: ${file} has ${all.length} values, expected ${n3 + model.creaseCount}`);
  return { x: all.slice(0, n3), angles: all.slice(n3) };
}
function energyOf(x: Float64Array, angles: Float64Array): number {
  const st = createEvalState(model);
  st.creaseAngle.set(angles);
  return evaluate(model, params, ff, x, null, st);
}
function relResidual(x: Float64Array, angles: Float64Array): number {
  const st = createEvalState(model);
  st.creaseAngle.set(angles);
  return residual(model, params, ff, x, { state: st }).relative;
}

function explicit(): void {
  const damping = Number(values.damping ?? 0.45);
  const checkpoints = (values.checkpoints ?? '5000,10000,20000,40000').split(',').map(Number);
  const last = Math.max(...checkpoints);
  const tag = values.tag ?? `explicit-z${damping}`;
  const s = new CpuSolver();
  s.load(model);
  s.setParams({ ...params, damping });
  for (let f = 0; f < RAMP_FRAMES; f++) { s.setFoldPercent((PERCENT * (f + 1)) / RAMP_FRAMES); s.step(STEPS_PER_FRAME); }
  log(`${caseName} ${tag}: ramp done (${RAMP_FRAMES * STEPS_PER_FRAME} steps)`);
  save(`${tag}-0`, s.positions, s.creaseAngles);
  const prev = Float64Array.from(s.positions);
  for (let k = 1000; k <= last; k += 1000) {
    s.step(1000);
    const move = maxNodeMove(prev, s.positions) / diag;
    prev.set(s.positions);
    log(`${tag} +${k}: kinetic ${kineticEnergy(model, s.velocities).toExponential(2)}, residual ${relResidual(s.positions, s.creaseAngles).toExponential(2)}, energy ${energyOf(s.positions, s.creaseAngles).toFixed(6)}, move/1000 steps ${move.toExponential(2)}`);
    if (!s.positions.every(Number.isFinite)) throw new Error(`${tag}: not finite at +${k}`);
    if (checkpoints.includes(k)) save(`${tag}-${k}`, s.positions, s.creaseAngles);
  }
}

function settle(): void {
  const quietFrames = values['quiet-frames'] ? Number(values['quiet-frames']) : undefined;
  const tag = quietFrames === undefined ? 'settle' : `settle-q${quietFrames}`;
  const s = new SettleSolver({ finish: true, finishMinNodes: values['finish-min-nodes'] ? Number(values['finish-min-nodes']) : undefined, quietFrames });
  s.load(model);
  s.setParams({ ...params, damping: 0.1 });
  const thresholds = restThresholds(model, params);
  const sample = { kinetic: 0, residual: 0 };
  let streak = 0;
  for (let frame = 0; frame < 20_000; frame++) {
    if (frame < RAMP_FRAMES) s.setFoldPercent((PERCENT * (frame + 1)) / RAMP_FRAMES);
    s.step(STEPS_PER_FRAME);
    const angles = (s.method === 'polish' ? s.fire : s.explicit).creaseAngles;
    if (frame === RAMP_FRAMES - 1 && quietFrames === undefined) save('settle-ramp', s.positions, angles);
    cpuRestSample(model.nodeMass, s.velocities, s.forces, null, sample);
    streak = isAtRest(sample, thresholds) ? streak + 1 : 0;
    if (frame % 10 === 0) log(`settle frame ${frame}: ${s.method}, residual ${relResidual(s.positions, angles).toExponential(2)}`);
    if (frame >= RAMP_FRAMES && streak >= 2) {
      log(`settle at rest after ${frame + 1 - RAMP_FRAMES} frames; L-BFGS ${JSON.stringify(s.lastLbfgs)}`);
      save(tag, s.positions, angles);
      return;
    }
  }
  throw new Error('settle: not at rest in 20,000 frames');
}

function reference(): void {
  const f = new FireSolver({ dtMax: 1 });
  f.load(model); f.setParams(params); f.setFoldPercent(PERCENT); f.step(12_000);
  save('fire12000', f.positions, f.creaseAngles);
  log('FIRE 12,000 steps done');
  const r = solveStatic(model, params, PERCENT, { initial: Float64Array.from(f.positions), initialAngles: Float64Array.from(f.creaseAngles) });
  log(`reference: Newton ${r.iterations} it, residual ${r.residual.toExponential(2)}, converged ${r.converged}, energy ${r.energy.toFixed(6)}`);
  save('reference', r.positions, r.creaseAngles);
}

function polish(): void {
  const from = values.from;
  if (!from) throw new Error('tessBranch polish: --from NAME is required');
  const method = values.method ?? 'newton';
  const s = read(from);
  // --perturb A: each node moved by A × the diagonal along a fixed pseudo-random direction (a probe for other minima).
  const amp = Number(values.perturb ?? 0) * diag;
  for (let i = 0; i < s.x.length; i++) s.x[i] += amp * Math.sin(12.9898 * i + 78.233 * (i % 3));
  const e0 = energyOf(s.x, s.angles);
  let x: Float64Array, angles: Float64Array, what: string;
  if (method === 'newton' || method === 'newton-uncapped') {
    const maxStep = method === 'newton' ? undefined : Infinity; // uncapped: the branch rule's per-node cap off
    const r = solveStatic(model, params, PERCENT, { initial: Float64Array.from(s.x), initialAngles: Float64Array.from(s.angles), maxStep });
    x = r.positions; angles = r.creaseAngles; what = `Newton ${r.iterations} it, converged ${r.converged}, residual ${r.residual.toExponential(2)}`;
  } else if (method === 'lbfgs' || method === 'lbfgs-uncapped') {
    const maxMove = method === 'lbfgs' ? undefined : Infinity;
    const l = new LbfgsSolver(model, params, PERCENT, { initial: Float64Array.from(s.x), initialAngles: Float64Array.from(s.angles), preconditioner: 'hessian', refreshEvery: 50, tol: 1e-9, maxMove });
    let p = l.progress;
    while (!l.done && p.iterations < 20_000) p = l.iterate({ iterations: 50 });
    x = Float64Array.from(l.positions); angles = Float64Array.from(l.creaseAngles);
    what = `L-BFGS ${p.iterations} it, converged ${p.converged}${p.stalled ? ' (stalled)' : ''}, residual ${p.residual.toExponential(2)}, ${p.factorizations} factors`;
  } else throw new Error(`tessBranch polish: --method must be newton, newton-uncapped, lbfgs or lbfgs-uncapped, got "${method}"`);
  const name = `${from}.${method}${amp ? `.p${values.perturb}` : ''}`;
  save(name, x, angles);
  log(`${name}: ${what}; energy ${e0.toFixed(6)} → ${energyOf(x, angles).toFixed(6)}, moved ${(alignedError(x, s.x).max / diag).toExponential(2)} of the diagonal (aligned)`);
}

/**
 * Where on the flat sheet (its x–z plane) a set of creases lies: the range of their hinge midpoints in fractions of the
 * sheet, and a 4 × 4 map of how many fall in each cell (rows from z = 0 up, columns from x = 0).
 */
function region(creases: number[]): string {
  const r = model.restPositions;
  let X0 = Infinity, X1 = -Infinity, Z0 = Infinity, Z1 = -Infinity;
  for (let v = 0; v < model.nodeCount; v++) {
    X0 = Math.min(X0, r[3 * v]); X1 = Math.max(X1, r[3 * v]); Z0 = Math.min(Z0, r[3 * v + 2]); Z1 = Math.max(Z1, r[3 * v + 2]);
  }
  let x0 = Infinity, x1 = -Infinity, z0 = Infinity, z1 = -Infinity;
  const grid = Array.from({ length: 4 }, () => new Array(4).fill(0));
  for (const c of creases) {
    const j = model.creases[4 * c + 1], k = model.creases[4 * c + 2];
    const mx = ((r[3 * j] + r[3 * k]) / 2 - X0) / (X1 - X0), mz = ((r[3 * j + 2] + r[3 * k + 2]) / 2 - Z0) / (Z1 - Z0);
    x0 = Math.min(x0, mx); x1 = Math.max(x1, mx); z0 = Math.min(z0, mz); z1 = Math.max(z1, mz);
    grid[Math.min(3, Math.floor(mz * 4))][Math.min(3, Math.floor(mx * 4))]++;
  }
  return `x ${x0.toFixed(2)}–${x1.toFixed(2)}, z ${z0.toFixed(2)}–${z1.toFixed(2)} of the sheet; 4×4 cells (rows z↑): ${grid.map((g) => g.join(' ')).join(' / ')}`;
}

function compare(): void {
  const names = positionals;
  const states = names.map((n) => ({ n, ...read(n) }));
  for (const s of states) log(`${s.n}: energy ${energyOf(s.x, s.angles).toFixed(6)}, residual ${relResidual(s.x, s.angles).toExponential(2)}`);
  for (let a = 0; a < states.length; a++) {
    for (let b = a + 1; b < states.length; b++) {
      const A = states[a], B = states[b];
      const d = alignedError(A.x, B.x).max / diag;
      const sign: number[] = [], big: number[] = [];
      let maxDiff = 0;
      for (let c = 0; c < model.creaseCount; c++) {
        const ta = A.angles[c], tb = B.angles[c], dd = Math.abs(ta - tb);
        maxDiff = Math.max(maxDiff, dd);
        if (Math.sign(ta) !== Math.sign(tb) && Math.max(Math.abs(ta), Math.abs(tb)) > 0.05) sign.push(c);
        if (dd > 0.1) big.push(c);
      }
      console.log(`${A.n} vs ${B.n}: ${d.toExponential(2)} of the diagonal; crease angles differ by up to ${maxDiff.toFixed(3)} rad; ${sign.length} creases change sign (|θ| > 0.05), ${big.length} differ by > 0.1 rad`);
      if (big.length > 0) console.log(`  the > 0.1 rad creases: ${region(big)}`);
      if (sign.length > 0) console.log(`  the sign changes: ${region(sign)}`);
    }
  }
}

const subs: Record<string, () => void> = { explicit, settle, reference, polish, compare };
if (!subs[sub]) throw new Error(`tessBranch: subcommand must be one of ${Object.keys(subs).join(', ')}, got "${sub}"`);
log(`${caseName}: ${model.nodeCount} nodes, ${model.creaseCount} creases; ${sub}`);
subs[sub]();
