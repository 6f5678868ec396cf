// One-off (issue 19): the Hessian factor's cost by storage and node order at 441 / 2,704 / 5,776 nodes: the envelope
// Cholesky in RCM order (the factor before) against the supernodal sparse Cholesky (app/model/sparseCholesky.ts) in
// RCM order and in nested-dissection order (leaf sizes asked). Per row: stored entries, nnz(L), multiply-adds, and
// factor ms (best of `--repeat`, the orders interleaved), on H + σD at the settle's hand-over state, and the
// solve's relative residual ‖(H+σD)x − b‖/‖b‖. Load average beside every row.
// `npx tsx bench/experiments/sparseOrder.ts [--cases miura10,BoxPleatPyramid,BoxPleatTessellation] [--leaf 4,8,16] [--repeat 3]`
import { loadavg } from 'node:os';
import { parseArgs } from 'node:util';
import { CpuSolver } from '../../app/model/cpuSolver.ts';
import { HessianAssembler } from '../../app/model/hessian.ts';
import { gershgorinMasses } from '../../app/model/nodeMasses.ts';
import { EnvelopeSystem } from '../../app/model/staticSolver.ts';
import { flatCoordinates, nestedDissection, SparseSystem } from '../../app/model/sparseCholesky.ts';
import { nodeGraph } from '../../app/model/hessian.ts';
import { DEFAULT_PARAMS, type OrigamiModel } from '../../app/model/types.ts';
import { caseModel } from '../cpu.ts';

const REF = 'tests/fixtures/reference/origamisimulator';
const CASES: Record<string, { file?: string; cells: number }> = {
  miura10: { cells: 10 },
  BoxPleatPyramid: { file: `${REF}/Pleating/BoxPleatPyramid.fold`, cells: 0 },
  BoxPleatTessellation: { file: `${REF}/Pleating/BoxPleatTessellation.fold`, cells: 0 },
};
/** σ tried first, ×10 until H + σD is positive definite (as hessianFactor.ts does). */
const SIGMA0 = 1e-4;
const { values } = parseArgs({ options: { cases: { type: 'string' }, leaf: { type: 'string' }, repeat: { type: 'string' } } });
const names = values.cases?.split(',') ?? Object.keys(CASES);
const leaves = (values.leaf ?? '8').split(',').map(Number);
const repeat = Number(values.repeat ?? 3);
const load = () => loadavg()[0].toFixed(2);

function handOver(model: OrigamiModel) {
  const e = new CpuSolver();
  e.load(model); e.setParams({ ...DEFAULT_PARAMS, damping: 0.1 });
  for (let f = 0; f < 37; f++) { e.setFoldPercent(Math.min(50, (50 * (f + 1)) / 30)); e.step(50); }
  return { x: Float64Array.from(e.positions), state: { creaseAngle: Float64Array.from(e.creaseAngles) } };
}

for (const name of names) {
  const model = caseModel(CASES[name]);
  const n = model.nodeCount;
  const { x, state } = handOver(model);
  const fixed = new Uint8Array(n);
  const asm = new HessianAssembler(model, DEFAULT_PARAMS, 0.5, [], fixed);
  const mass = gershgorinMasses(model, DEFAULT_PARAMS, x);
  const b = Float64Array.from({ length: 3 * n }, (_, i) => Math.sin(i + 1));
  const { start, adj } = nodeGraph(model);
  let SIGMA = SIGMA0;
  for (;;) {
    const probe = new SparseSystem(model);
    asm.assemble(x, state, probe);
    for (let v = 0; v < n; v++) probe.addNodeDiagonal(v, SIGMA * mass[v]);
    probe.load();
    if (probe.chol.factor()) break;
    SIGMA *= 10;
  }
  type Row = { label: string; stored: number; nnz: number; flops: number; setupMs: number; best: number; res: number; factor: () => void; solve: (r: Float64Array, z: Float64Array) => void };
  const rows: Row[] = [];
  {
    const t0 = performance.now();
    const env = new EnvelopeSystem(model);
    const setupMs = performance.now() - t0;
    asm.assemble(x, state, env);
    for (let v = 0; v < n; v++) env.addNodeDiagonal(v, SIGMA * mass[v]);
    let flops = 0;
    for (let r = 0; r < env.L.n; r++) { const w = r - env.L.firstCol[r] + 1; flops += 0.5 * w * w; }
    const tmp = new Float64Array(3 * n);
    rows.push({
      label: 'envelope, RCM', stored: env.L.values.length, nnz: env.L.values.length, flops, setupMs, best: Infinity, res: NaN,
      factor: () => { if (!env.H.factorInto(env.L)) throw new Error('envelope: not positive definite'); },
      solve: (r, z) => {
        for (let v = 0; v < n; v++) for (let d = 0; d < 3; d++) tmp[3 * env.perm[v] + d] = r[3 * v + d];
        env.L.solveFactored(tmp, tmp);
        for (let v = 0; v < n; v++) for (let d = 0; d < 3; d++) z[3 * v + d] = tmp[3 * env.perm[v] + d];
      },
    });
  }
  const sparse = (label: string, order: 'rcm' | 'md' | Int32Array) => {
    const t0 = performance.now();
    const sys = new SparseSystem(model, order);
    const setupMs = performance.now() - t0;
    asm.assemble(x, state, sys);
    for (let v = 0; v < n; v++) sys.addNodeDiagonal(v, SIGMA * mass[v]);
    rows.push({
      label, stored: sys.size, nnz: sys.chol.nnz, flops: sys.chol.flops, setupMs, best: Infinity, res: NaN,
      factor: () => { sys.load(); if (!sys.chol.factor()) throw new Error(`${label}: not positive definite`); },
      solve: (r, z) => sys.solveFactored(r, z),
    });
  };
  sparse('sparse, RCM', 'rcm');
  sparse('sparse, minimum degree', 'md');
  for (const leaf of leaves) sparse(`sparse, ND leaf ${leaf}`, nestedDissection(start, adj, flatCoordinates(model), leaf));
  for (let k = 0; k < repeat; k++) {
    for (const r of rows) { const t = performance.now(); r.factor(); r.best = Math.min(r.best, performance.now() - t); }
  }
  // Residual of the solve against the assembled H + σD (the dense product through a sparse sink).
  const dense = new SparseSystem(model, 'rcm');
  asm.assemble(x, state, dense);
  for (let v = 0; v < n; v++) dense.addNodeDiagonal(v, SIGMA * mass[v]);
  const apply = (z: Float64Array) => {
    const h = (dense as unknown as { h: Float64Array }).h, out = new Float64Array(3 * n);
    for (let v = 0; v < n; v++) {
      for (let a = 0; a < 3; a++) for (let c = 0; c < 3; c++) out[3 * v + a] += h[9 * v + 3 * Math.max(a, c) + Math.min(a, c)] * z[3 * v + c];
      for (let t = start[v]; t < start[v + 1]; t++) {
        const w = adj[t];
        if (dense.perm[w] > dense.perm[v]) continue;
        const o = 9 * (n + t);
        for (let a = 0; a < 3; a++) for (let c = 0; c < 3; c++) { out[3 * v + a] += h[o + 3 * a + c] * z[3 * w + c]; out[3 * w + c] += h[o + 3 * a + c] * z[3 * v + a]; }
      }
    }
    return out;
  };
  const bn = Math.hypot(...b);
  for (const r of rows) {
    const z = new Float64Array(3 * n);
    r.solve(b, z);
    const az = apply(z);
    let e = 0;
    for (let i = 0; i < 3 * n; i++) e += (az[i] - b[i]) ** 2;
    r.res = Math.sqrt(e) / bn;
  }
  console.log(`${name} (${n} nodes), σ ${SIGMA}, best of ${repeat}, load ${load()}`);
  for (const r of rows) console.log(`  ${r.label}: stored ${r.stored}, nnz(L) ${r.nnz}, flops ${(r.flops / 1e6).toFixed(1)} M, set-up ${r.setupMs.toFixed(0)} ms, factor ${r.best.toFixed(1)} ms, residual ${r.res.toExponential(1)}`);
}
