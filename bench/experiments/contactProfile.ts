// `npx tsx bench/experiments/contactProfile.ts [box|miura] [--steps N] [--warm N]`: where a CPU contact step goes, on the
// bench/contact.ts state (the pattern folded to 50 % with contact). Prints CPU ms (process.cpuUsage, which a shared
// machine disturbs less than wall time) per part: list builds (node–triangle and edge–edge passes apart), the pair
// loop, the step bound, the hinge barrier, against the step with contact off. The warmed state is cached in
// /tmp/contact-profile-<case>.bin so that a rerun after a code change starts from the same positions.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { importPattern } from '../../app/fold/import.ts';
import { compileModel } from '../../app/model/compile.ts';
import { ContactTerm, defaultThickness } from '../../app/model/contact.ts';
import { CpuSolver } from '../../app/model/cpuSolver.ts';
import { HingeBarrier } from '../../app/model/hingeContact.ts';
import { alignedError } from '../../app/model/kabsch.ts';
import type { OrigamiModel } from '../../app/model/types.ts';
import { APP_DEFAULT_PARAMS } from '../../app/store.ts';
import { miuraOri } from '../../patterns/generators/miura.ts';

const which = process.argv[2] === 'box' ? 'box' : 'miura';
const stepsAt = process.argv.indexOf('--steps');
const steps = stepsAt > 0 ? Number(process.argv[stepsAt + 1]) : which === 'box' ? 600 : 60;
const model: OrigamiModel = which === 'box'
  ? compileModel(importPattern(readFileSync('tests/fixtures/reference/origamisimulator/Pleating/BoxPleatPyramid.fold', 'utf8'), { filename: 'BoxPleatPyramid.fold' }).fold)
  : compileModel(miuraOri({ cellsX: 50, cellsY: 50, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
// `--warm N`: the state N steps after the jump to 50 % instead (e.g. the Miura opening again at 1,500).
const warmAt = process.argv.indexOf('--warm');
const warm = warmAt > 0 ? Number(process.argv[warmAt + 1]) : which === 'box' ? 3000 : 1000;
const thickness = defaultThickness(model);

const make = (contact: boolean) => {
  const s = new CpuSolver();
  s.load(model);
  s.setParams({ ...APP_DEFAULT_PARAMS });
  if (contact) s.setContact({ thickness });
  s.setFoldPercent(50);
  return s;
};
const cache = warmAt > 0 ? `/tmp/contact-profile-${which}-${warm}.bin` : `/tmp/contact-profile-${which}.bin`;
let state: Float64Array;
if (existsSync(cache)) {
  state = new Float64Array(readFileSync(cache).buffer.slice(0));
} else {
  const s = make(true);
  s.step(warm);
  state = new Float64Array([...s.positions, ...s.velocities]);
  writeFileSync(cache, Buffer.from(state.buffer));
}
const n3 = 3 * model.nodeCount;
const start = (contact: boolean) => {
  const s = make(contact);
  s.setState(state.slice(0, n3), state.slice(n3));
  return s;
};

const cpuMs = () => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
};
const spent: Record<string, number> = {};
const calls: Record<string, number> = {};
/** Wraps proto[name] so that its CPU time adds into spent[label]. */
function time(proto: object, name: string, label: string): void {
  const p = proto as Record<string, (...a: unknown[]) => unknown>;
  const f = p[name];
  if (typeof f !== 'function') throw new Error(`no method ${name}`);
  p[name] = function (this: unknown, ...a: unknown[]) {
    const t0 = cpuMs();
    const out = f.apply(this, a);
    spent[label] = (spent[label] ?? 0) + cpuMs() - t0;
    calls[label] = (calls[label] ?? 0) + 1;
    return out;
  };
}

// Contact off first (no wrappers yet).
const off = start(false);
off.step(5);
let t0 = cpuMs();
off.step(steps);
const msOff = (cpuMs() - t0) / steps;

const ct = ContactTerm.prototype as unknown as object;
time(ct, 'addForces', 'addForces (incl. builds, hinges)');
time(ct, 'limit', 'limit (incl. hinges)');
time(ct, 'build', 'build');
for (const [name, label] of [['sortNodesIntoBuckets', 'build: node sort'], ['nodeTrianglePass', 'build: node–triangle'], ['sortEdgesIntoCells', 'build: edge sort'], ['edgeEdgePass', 'build: edge–edge']]) {
  if (typeof (ct as Record<string, unknown>)[name] === 'function') time(ct, name, label);
}
time(HingeBarrier.prototype, 'addForces', 'hinge addForces');
time(HingeBarrier.prototype, 'limit', 'hinge limit');
// Builds are rare in the timed steps: warm the JIT up on a few first, as the bench's warm-up steps do.
{
  const warmTerm = new ContactTerm(model, APP_DEFAULT_PARAMS.EA, { thickness });
  for (let k = 0; k < 10; k++) warmTerm.buildAt(state.slice(0, n3));
}
const on = start(true);
on.step(5);
for (const k of Object.keys(spent)) spent[k] = calls[k] = 0;
const r0 = on.contactStats!.rebuilds;
t0 = cpuMs();
on.step(steps);
const msOn = (cpuMs() - t0) / steps;
const c = on.contactStats!;
console.log(`${which}: ${model.nodeCount} nodes, t ${thickness}, ${steps} steps, load ${loadavg()[0].toFixed(1)}`);
console.log(`  CPU ms/step: off ${msOff.toFixed(3)}, on ${msOn.toFixed(3)} (${(msOn / msOff).toFixed(2)}×); rebuilds ${c.rebuilds - r0}, listed ${c.candidates}, in contact ${c.contacts}`);
for (const k of Object.keys(spent)) {
  console.log(`  ${k}: ${(spent[k] / steps).toFixed(3)} ms/step, ${calls[k]} calls, ${(spent[k] / Math.max(1, calls[k])).toFixed(2)} ms/call`);
}

// How the motion since a build splits: the largest displacement less the common translation (the rebuild rule's
// measure) against the largest left after the best rigid motion (Kabsch), in thicknesses, over the next steps.
{
  const s = start(true);
  s.step(5);
  const x0 = Float64Array.from(s.positions);
  const rows: string[] = [];
  for (let k = 1; k <= 40; k++) {
    s.step(1);
    const x = s.positions;
    let lx = Infinity, ly = Infinity, lz = Infinity, hx = -Infinity, hy = -Infinity, hz = -Infinity;
    for (let o = 0; o < n3; o += 3) {
      const ex = x[o] - x0[o], ey = x[o + 1] - x0[o + 1], ez = x[o + 2] - x0[o + 2];
      lx = Math.min(lx, ex); hx = Math.max(hx, ex); ly = Math.min(ly, ey); hy = Math.max(hy, ey); lz = Math.min(lz, ez); hz = Math.max(hz, ez);
    }
    let most = 0, raw = 0;
    for (let o = 0; o < n3; o += 3) {
      const ex = x[o] - x0[o], ey = x[o + 1] - x0[o + 1], ez = x[o + 2] - x0[o + 2];
      raw = Math.max(raw, Math.hypot(ex, ey, ez));
      most = Math.max(most, Math.hypot(ex - (lx + hx) / 2, ey - (ly + hy) / 2, ez - (lz + hz) / 2));
    }
    const rigid = alignedError(x0, x).max;
    if (k % 5 === 0) rows.push(`${k}: raw ${(raw / thickness).toFixed(3)} t, less translation ${(most / thickness).toFixed(3)} t, less rigid ${(rigid / thickness).toFixed(3)} t`);
  }
  console.log(`  motion since step 0 (rebuild at 0.5 t):\n    ${rows.join('\n    ')}`);
}
