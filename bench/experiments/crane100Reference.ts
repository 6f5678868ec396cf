// One-off (issue 19): a reference for the crane at 100 % (bench/settle.ts's crane100 case). Newton from flat stalls
// near a relative residual of 1e-4; this compares the candidates' residuals and how far apart their shapes are
// (aligned max node distance over the sheet diagonal), to tell a stalled solve from a flat energy valley.
// `npx tsx bench/experiments/crane100Reference.ts`
import { loadavg } from 'node:os';
import { FireSolver } from '../../app/model/fireSolver.ts';
import { LbfgsSolver } from '../../app/model/lbfgs.ts';
import { solveStatic } from '../../app/model/staticSolver.ts';
import { SettleSolver } from '../../app/model/settleSolver.ts';
import { alignedError, residual, sheetDiagonal } from '../../app/model/metrics.ts';
import { DEFAULT_PARAMS } from '../../app/model/types.ts';
import { caseModel } from '../cpu.ts';

const model = caseModel({ cells: 0, file: 'patterns/library/crane.fold' });
const params = DEFAULT_PARAMS;
const P = 100;
const diag = sheetDiagonal(model.restPositions);
const out: Record<string, { x: Float64Array; residual: number; ms: number; note: string }> = {};
// Residual with the solver's unwrapped fold angles: at 100 % the angles sit at ±π, where a fresh unwrap can flip.
const rel = (x: Float64Array, angles: Float64Array) => residual(model, params, P / 100, x, { state: { creaseAngle: angles } }).relative;
function time<T>(f: () => T): [T, number] { const t = performance.now(); const r = f(); return [r, performance.now() - t]; }

{ const [r, ms] = time(() => solveStatic(model, params, P, { maxIter: 2000 }));
  out.newtonFlat = { x: r.positions, residual: r.residual, ms, note: `${r.iterations} it, converged ${r.converged}` }; }
{ const [l, ms] = time(() => { const l = new LbfgsSolver(model, params, P, { tol: 1e-10 }); l.iterate({ iterations: 200_000 }); return l; });
  out.lbfgsFlat = { x: Float64Array.from(l.positions), residual: rel(l.positions, l.creaseAngles), ms, note: JSON.stringify(l.progress) }; }
const fire = new FireSolver({ dtMax: 1 });
fire.load(model); fire.setParams(params); fire.setFoldPercent(P);
{ const [, ms] = time(() => fire.step(50_000));
  out.fire50k = { x: Float64Array.from(fire.positions), residual: rel(fire.positions, fire.creaseAngles), ms, note: '' }; }
{ const [r, ms] = time(() => solveStatic(model, params, P, { maxIter: 2000, initial: fire.positions, initialAngles: fire.creaseAngles }));
  out.newtonFromFire = { x: r.positions, residual: r.residual, ms, note: `${r.iterations} it, converged ${r.converged}` }; }
{ const [l, ms] = time(() => { const l = new LbfgsSolver(model, params, P, { tol: 1e-10, initial: fire.positions, initialAngles: fire.creaseAngles }); l.iterate({ iterations: 200_000 }); return l; });
  out.lbfgsFromFire = { x: Float64Array.from(l.positions), residual: rel(l.positions, l.creaseAngles), ms, note: JSON.stringify(l.progress) }; }
// The bench's default path: ramp 0 → 100 % over 30 frames of 50 steps, then frames until 400 more.
const s = new SettleSolver({ finish: true });
s.load(model); s.setParams({ ...params, damping: 0.1 });
{ const [, ms] = time(() => { for (let f = 0; f < 430; f++) { if (f < 30) s.setFoldPercent((P * (f + 1)) / 30); s.step(50); } });
  out.settle = { x: Float64Array.from(s.positions), residual: NaN, ms, note: `method ${s.method} (residual: its angles are internal)` }; }
console.log(`crane ${model.nodeCount} nodes, 100 %, load ${loadavg()[0].toFixed(2)}`);
for (const [k, v] of Object.entries(out)) console.log(`${k}: residual ${v.residual.toExponential(2)}, ${v.ms.toFixed(0)} ms, ${v.note}`);
const keys = Object.keys(out);
console.log('aligned max distance / diagonal:');
for (const a of keys) console.log(a.padEnd(16), keys.map((b) => (alignedError(out[a].x, out[b].x).max / diag).toExponential(1)).join(' '));
