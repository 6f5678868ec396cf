// One-off (issue 19): the cost of one Hessian assembly (app/model/hessian.ts) against the central-difference
// assembly it replaced (kept below as the reference), on the settle's hand-over state; best of `--repeat`, the two
// interleaved, into a sink that only sums (the factor excluded). Prints the largest entry difference, load average.
// `npx tsx bench/experiments/hessianAssembly.ts [--cases miura10,BoxPleatPyramid,crane] [--repeat 20]`
import { loadavg } from 'node:os';
import { parseArgs } from 'node:util';
import { CpuSolver } from '../../app/model/cpuSolver.ts';
import { HessianAssembler, type BlockSink } from '../../app/model/hessian.ts';
import { foldAngle } from '../../app/model/creaseForces.ts';
import { faceStiffness } from '../../app/model/creaseConstants.ts';
import { cornerAngle } from '../../app/model/faceForces.ts';
import { creaseStiffness, creaseTarget, type EvalState } from '../../app/model/forces.ts';
import { CREASE_FREE, DEFAULT_PARAMS, type OrigamiModel } from '../../app/model/types.ts';
import { caseModel } from '../cpu.ts';

const REF = 'tests/fixtures/reference/origamisimulator';
const CASES: Record<string, { file?: string; cells: number }> = {
  miura10: { cells: 10 },
  crane: { file: 'patterns/library/crane.fold', cells: 0 },
  BoxPleatPyramid: { file: `${REF}/Pleating/BoxPleatPyramid.fold`, cells: 0 },
};
const { values } = parseArgs({ options: { cases: { type: 'string' }, repeat: { type: 'string' } } });
const names = values.cases?.split(',') ?? Object.keys(CASES);
const repeat = Number(values.repeat ?? 20);

/** Collects the assembled entries in call order, so two assemblies can be compared entry by entry. */
class ListSink implements BlockSink {
  values: number[] = [];
  record = false;
  sum = 0;
  clear(): void { this.values.length = 0; this.sum = 0; }
  addBlock(_nodes: ArrayLike<number>, count: number, B: Float64Array): void {
    const s = 9 * count * count;
    if (this.record) for (let t = 0; t < s; t++) this.values.push(B[t]);
    else for (let t = 0; t < s; t++) this.sum += B[t];
  }
  addNodeDiagonal(): void {}
  fixNode(): void {}
}

/** The assembly before: creases and corners by central differences of the analytic gradient (bars omitted: unchanged). */
function fdAssemble(model: OrigamiModel, ff: number, x: Float64Array, state: EvalState, sink: BlockSink): void {
  const loc = new Float64Array(12), g = new Float64Array(12), gp = new Float64Array(12), gm = new Float64Array(12);
  const B = new Float64Array(144), nodes = new Int32Array(4);
  const second = (count: number, length: number, k: number, stress: number, phi: (p: Float64Array, o: Float64Array) => number) => {
    const s = 3 * count;
    for (let t = 0; t < count; t++) for (let d = 0; d < 3; d++) loc[3 * t + d] = x[3 * nodes[t] + d];
    phi(loc, g);
    for (let r = 0; r < s; r++) for (let c = 0; c < s; c++) B[r * s + c] = k * g[r] * g[c];
    if (stress === 0) return;
    const h = 1e-5 * length;
    for (let c = 0; c < s; c++) {
      const x0 = loc[c];
      loc[c] = x0 + h; phi(loc, gp);
      loc[c] = x0 - h; phi(loc, gm);
      loc[c] = x0;
      for (let r = 0; r < s; r++) B[r * s + c] += (stress * (gp[r] - gm[r])) / (2 * h);
    }
  };
  const fold = (p: Float64Array, o: Float64Array) => foldAngle(p, 0, 1, 2, 3, o);
  const corner = (p: Float64Array, o: Float64Array) => cornerAngle(p, 0, 1, 2, o);
  for (let c = 0; c < model.creaseCount; c++) {
    if (model.creaseKind[c] === CREASE_FREE) continue;
    const k = creaseStiffness(model, DEFAULT_PARAMS, c);
    if (k === 0) continue;
    for (let t = 0; t < 4; t++) nodes[t] = model.creases[4 * c + t];
    second(4, model.creaseRestLength[c], k, k * (state.creaseAngle[c] - creaseTarget(model, ff, c)), fold);
    sink.addBlock(nodes, 4, B);
  }
  const kFace = faceStiffness(model, DEFAULT_PARAMS);
  for (let f = 0; f < model.faceCount; f++) {
    for (let corner0 = 0; corner0 < 3; corner0++) {
      for (let a = 0; a < 3; a++) nodes[a] = model.faces[3 * f + ((corner0 + a) % 3)];
      const alpha = cornerAngle(x, nodes[0], nodes[1], nodes[2]);
      let lmin = Infinity;
      for (let a = 0; a < 3; a++) {
        const u = nodes[a], v = nodes[(a + 1) % 3];
        lmin = Math.min(lmin, Math.hypot(x[3 * u] - x[3 * v], x[3 * u + 1] - x[3 * v + 1], x[3 * u + 2] - x[3 * v + 2]));
      }
      second(3, lmin, kFace, kFace * (alpha - model.faceRestAngles[3 * f + corner0]), corner);
      sink.addBlock(nodes, 3, B);
    }
  }
}

function handOver(model: OrigamiModel) {
  const e = new CpuSolver();
  e.load(model); e.setParams({ ...DEFAULT_PARAMS, damping: 0.1 });
  for (let f = 0; f < 37; f++) { e.setFoldPercent(Math.min(50, (50 * (f + 1)) / 30)); e.step(50); }
  return { x: Float64Array.from(e.positions), state: { creaseAngle: Float64Array.from(e.creaseAngles) } };
}

console.log('| case | nodes | app assembly ms | central differences ms | ratio | max |Δ| / max |H| | load |');
console.log('|---|---|---|---|---|---|---|');
for (const name of names) {
  const model = caseModel(CASES[name]);
  const { x, state } = handOver(model);
  const asm = new HessianAssembler(model, DEFAULT_PARAMS, 0.5, [], new Uint8Array(model.nodeCount));
  const sink = new ListSink();
  // Bars come first in the app's order and are the same in both: compare creases and faces only.
  const from = model.beamCount;
  const app = () => { sink.clear(); asm.assembleRange(x, state, sink, from, asm.elementCount); };
  const fd = () => { sink.clear(); fdAssemble(model, 0.5, x, state, sink); };
  sink.record = true;
  app(); const a = sink.values.slice();
  fd(); const b = sink.values.slice();
  sink.record = false;
  let dmax = 0, hmax = 0;
  for (let t = 0; t < a.length; t++) { dmax = Math.max(dmax, Math.abs(a[t] - b[t])); hmax = Math.max(hmax, Math.abs(b[t])); }
  let bestA = Infinity, bestF = Infinity;
  for (let r = 0; r < repeat; r++) {
    let t0 = performance.now(); app(); bestA = Math.min(bestA, performance.now() - t0);
    t0 = performance.now(); fd(); bestF = Math.min(bestF, performance.now() - t0);
  }
  console.log(`| ${name} | ${model.nodeCount} | ${bestA.toFixed(3)} | ${bestF.toFixed(3)} | ${(bestF / bestA).toFixed(1)}× | ${a.length === b.length ? (dmax / hmax).toExponential(1) : 'length differs'} | ${loadavg()[0].toFixed(2)} |`);
}
