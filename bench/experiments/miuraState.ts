// `npx tsx bench/experiments/miuraState.ts [--steps N,N,...] [--off]`: what state bench/contact.ts times on the
// 50 × 50 Miura. After each listed total of explicit steps from flat at 50 %: the thickness against the panel, the
// creases' angles against their targets, the largest and mean node step (in t), the sheet's extent, and with contact
// on the pair list and contacts; with --off, the intersecting triangle pairs (exact test) instead.
import { loadavg } from 'node:os';
import { compileModel } from '../../app/model/compile.ts';
import { defaultThickness } from '../../app/model/contact.ts';
import { CpuSolver } from '../../app/model/cpuSolver.ts';
import { creaseAngles } from '../../app/model/metrics.ts';
import { intersectingPairs } from '../../app/model/selfIntersection.ts';
import { CREASE_FOLD } from '../../app/model/types.ts';
import { APP_DEFAULT_PARAMS } from '../../app/store.ts';
import { miuraOri } from '../../patterns/generators/miura.ts';

const off = process.argv.includes('--off');
const at = process.argv.indexOf('--steps');
const marks = (at > 0 ? process.argv[at + 1] : '1000,2000,4000').split(',').map(Number);
const model = compileModel(miuraOri({ cellsX: 50, cellsY: 50, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
const t = defaultThickness(model);
let shortest = Infinity, longest = 0, sum = 0;
for (let b = 0; b < model.beamCount; b++) {
  const l = model.beamRestLength[b];
  sum += l; shortest = Math.min(shortest, l); longest = Math.max(longest, l);
}
console.log(`Miura 50×50: ${model.nodeCount} nodes, t ${t.toPrecision(3)}; bars ${(shortest / t).toFixed(2)}–${(longest / t).toFixed(2)} t, mean ${(sum / model.beamCount / t).toFixed(2)} t; contact ${off ? 'off' : 'on'}; load ${loadavg()[0].toFixed(1)}`);
const s = new CpuSolver();
s.load(model);
s.setParams({ ...APP_DEFAULT_PARAMS });
if (!off) s.setContact({ thickness: t });
s.setFoldPercent(50);
const n = model.nodeCount;
let done = 0;
for (const mark of marks) {
  s.step(mark - done - 1);
  const x0 = Float64Array.from(s.positions);
  s.step(1);
  done = mark;
  const x = s.positions;
  let most = 0, mean = 0;
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < n; i++) {
    const d = Math.hypot(x[3 * i] - x0[3 * i], x[3 * i + 1] - x0[3 * i + 1], x[3 * i + 2] - x0[3 * i + 2]);
    most = Math.max(most, d); mean += d / n;
    for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], x[3 * i + k]); hi[k] = Math.max(hi[k], x[3 * i + k]); }
  }
  const rho = creaseAngles(model, x);
  // Fold creases only (target ±90° at 50 %): share of the target reached; facet creases (target 0): largest |ρ|.
  let reached = 0, folds = 0, facetMax = 0, over = 0;
  for (let c = 0; c < model.creaseCount; c++) {
    const target = model.creaseTargetAngle[c] * 0.5;
    if (model.creaseKind[c] === CREASE_FOLD) { reached += rho[c] / target; folds++; if (Math.abs(rho[c]) > Math.abs(target) + 0.2) over++; }
    else facetMax = Math.max(facetMax, Math.abs(rho[c]));
  }
  const c = s.contactStats;
  const tail = off ? `intersecting pairs ${intersectingPairs(x, model.faces).length}` : `listed ${c!.candidates}, in contact ${c!.contacts}, min gap ${(c!.minGap / t).toFixed(2)} t, rebuilds ${c!.rebuilds}`;
  console.log(`  step ${mark}: node step max ${(most / t).toFixed(4)} t, mean ${(mean / t).toFixed(4)} t; folds at ${(100 * reached / folds).toFixed(1)} % of target (${over} past it by 0.2 rad), facets up to ${(facetMax * 180 / Math.PI).toFixed(1)}°; extent ${hi.map((h, k) => (h - lo[k]).toFixed(4)).join(' × ')} (z ${((hi[2] - lo[2]) / t).toFixed(1)} t); ${tail}; load ${loadavg()[0].toFixed(1)}`);
}
