// Which endpoint survives a merged vertex cluster in the original Origami Simulator: fits its recorded rest
// vertices (tests/fixtures/original-equilibria.json) to ours in px on the vertices no merge decides, then checks
// the rule "last drawn of the lines in type order B, M, V, F, C, U" cluster by cluster.
//
//   npx tsx bench/experiments/mergeRule.ts [-v] [--axes] [--res]
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { svgToFold } from '../../app/fold/svg.ts';
import { importPattern } from '../../app/fold/import.ts';
import { FIXTURE, REFERENCE_DIR, matchRest, type OriginalCase } from '../../tests/unit/model/originalCompare.ts';
const doc = JSON.parse(readFileSync(FIXTURE, 'utf8')) as { cases: OriginalCase[] };
for (const c of doc.cases) {
  const text = readFileSync(join(REFERENCE_DIR, c.file), 'utf8');
  const raw = svgToFold(text).fold;
  const cp = importPattern(text, { filename: c.file, triangulation: 'original' }).fold;
  const { map, mirror } = matchRest(cp.vertices_coords, c.rest);
  const V0 = svgToFold(text).fold.vertices_coords!;
  const plain = cp.vertices_coords.map((p, i) => i).filter((i) => {
    const p = cp.vertices_coords[i];
    const mem = V0.filter((q) => Math.hypot(q[0] - p[0], q[1] - p[1]) < 3);
    return new Set(mem.map((q) => `${q[0]},${q[1]}`)).size === 1;
  });
  // px = s * (mirror * orig) + t, one scale for both axes, fitted on vertices no merge decides
  const P = plain.map((i) => cp.vertices_coords[i]), O = plain.map((i) => [mirror[0] * c.rest[map[i]][0], mirror[1] * c.rest[map[i]][2]]);
  const n = P.length, m = (a: number[][], k: number) => a.reduce((s, q) => s + q[k], 0) / n;
  const px = [m(P, 0), m(P, 1)], po = [m(O, 0), m(O, 1)];
  const scs = [0, 1].map((a) => {
    let sxy = 0, sxx = 0; for (let k = 0; k < n; k++) for (const b of (process.argv.includes('--axes') ? [a] : [0, 1])) { sxy += (O[k][b] - po[b]) * (P[k][b] - px[b]); sxx += (O[k][b] - po[b]) ** 2; }
    return sxy / sxx;
  });
  const fx = (o: number) => px[0] + scs[0] * (mirror[0] * o - po[0]), fy = (o: number) => px[1] + scs[1] * (mirror[1] * o - po[1]);
  let res = 0; for (let k = 0; k < n; k++) res = Math.max(res, Math.hypot(px[0] + scs[0] * (O[k][0] - po[0]) - P[k][0], px[1] + scs[1] * (O[k][1] - po[1]) - P[k][1]));
  if (process.argv.includes('--axes')) console.log('scales', scs);
  if (process.argv.includes('--res')) for (let k = 0; k < n; k++) { const r = [px[0] + scs[0] * (O[k][0] - po[0]) - P[k][0], px[1] + scs[1] * (O[k][1] - po[1]) - P[k][1]]; if (Math.hypot(r[0], r[1]) > 5e-4) console.log('res', P[k], r); }
  console.log(c.file, 'fit on', n, 'plain vertices, worst residual px', res.toExponential(2));
  const V = raw.vertices_coords!; const ev = raw.edges_vertices!; const asg = raw.edges_assignment!;
  const vEdge: number[] = []; ev.forEach((e, k) => { vEdge[e[0]] = k; vEdge[e[1]] = k; });
  const eps = 3;
  // clusters around each cp vertex
  const counts: Record<string, number> = {};
  let clusters = 0;
  const rc: Record<string, number> = {};
  cp.vertices_coords.forEach((p, i) => {
    const mem = V.map((q, j) => j).filter((j) => Math.hypot(V[j][0] - p[0], V[j][1] - p[1]) < eps);
    const distinct = new Set(mem.map((j) => `${V[j][0]},${V[j][1]}`));
    if (distinct.size < 2) return;
    clusters++;
    const o = [fx(c.rest[map[i]][0]), fy(c.rest[map[i]][2])];
    const d = mem.map((j) => Math.hypot(V[j][0] - o[0], V[j][1] - o[1]));
    const best = d.indexOf(Math.min(...d));
    const mean = [mem.reduce((a, j) => a + V[j][0], 0) / mem.length, mem.reduce((a, j) => a + V[j][1], 0) / mem.length];
    const dm = Math.hypot(mean[0] - o[0], mean[1] - o[1]);
    const tag = (k: number) => `${k === 0 ? 'first' : k === mem.length - 1 ? 'last' : 'mid'}:${asg[vEdge[mem[k]]]}`;
    const key = `${tag(best)} (closest ${Math.min(...d).toExponential(1)} vs mean ${dm.toExponential(1)}) spread ${Math.max(...d).toExponential(1)}`;
    if (process.argv.includes('-v')) console.log(c.file, i, mem.map((j) => `${j}${asg[vEdge[j]]}(${V[j][0]},${V[j][1]})`).join(' '), 'orig', o.map((x) => x.toFixed(4)).join(','), key);
    const rank = (j: number) => 'BMVFCU'.indexOf(asg[vEdge[j]]);
    const pred = mem.reduce((a, j) => (rank(j) > rank(a) || (rank(j) === rank(a) && j > a) ? j : a), mem[0]);
    const dp = Math.hypot(V[pred][0] - o[0], V[pred][1] - o[1]);
    const ok = dp <= Math.min(...d) + 1e-9 ? 'RULE-OK' : dp < 3e-4 ? 'RULE-near' : 'RULE-MISS';
    rc[ok] = (rc[ok] ?? 0) + 1;
    if (ok === 'RULE-MISS') console.log('MISS', c.file, i, mem.map((j) => `${j}${asg[vEdge[j]]}(${V[j][0]},${V[j][1]})`).join(' '), 'orig', o.map((x) => x.toFixed(4)).join(','), dp.toExponential(1), Math.min(...d).toExponential(1));
    const k2 = tag(best) + (Math.min(...d) < dm ? '' : ' MEAN');
    counts[k2] = (counts[k2] ?? 0) + 1;
  });
  console.log(c.file, 'clusters with distinct coords', clusters, rc);
}
