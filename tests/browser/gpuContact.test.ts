// Self-contact on the GPU (app/gpgpu/GpuContact.ts), in the solver lab page under SwiftShader: the pair forces
// against the float64 CPU term (app/model/contact.ts) at the very positions the GPU holds, and a single crease
// folded to 180° judged by the exact triangle–triangle test (app/model/selfIntersection.ts) on read-back positions.
import { expect, test } from 'vitest';
import { useLabPage } from './labPage.ts';
import { compileModel } from '../../app/model/compile.ts';
import { ContactTerm } from '../../app/model/contact.ts';
import { barrier } from '../../app/model/contactBarrier.ts';
import { intersectingPairs } from '../../app/model/selfIntersection.ts';
import { DEFAULT_PARAMS } from '../../app/model/types.ts';
import { creasedSheet, halvesGap as sheetHalvesGap, valleyAngleDeg } from '../unit/model/creasedSheet.ts';

const t = useLabPage();

const T = 0.02;
const SHEET = creasedSheet(4, 4, 180);
const model = compileModel(SHEET);
const DEG = Math.PI / 180;
/** float32 unit roundoff. */
const EPS32 = 2 ** -24;

interface Folded {
  positions: number[];
  forces: number[] | null;
  rebuilds: number;
  /** Of the rebuilds, lists the worker built (the broad phase off the page's main thread). */
  workerBuilds: number;
  reads: { positions: number; contact: number };
  finite: boolean;
}

const folds = new Map<string, Promise<Folded>>();
/** Loads the sheet, folds it to 100 % on a GPU solver (contact on or off) in chunks of 200 steps (an app frame's). */
function fold(solver: 'gpu' | 'gpuFire', steps: number, contact: boolean): Promise<Folded> {
  const key = `${solver} ${steps} ${contact}`;
  let f = folds.get(key);
  if (!f) folds.set(key, (f = foldNow(solver, steps, contact)));
  return f;
}
async function foldNow(solver: 'gpu' | 'gpuFire', steps: number, contact: boolean): Promise<Folded> {
  return t.page.evaluate(async ({ sheet, solver, steps, contact, t }) => {
    const lab = window.lab;
    lab.loadPattern(sheet);
    const s = lab[solver];
    s.setContact(contact ? { thickness: t } : null);
    s.setFoldPercent(100);
    const before = s.readback.snapshot();
    for (let k = 0; k < steps; k += 200) {
      s.step(200);
      // Every chunk ends with its list check and any rebuild landed, so the fold made in a chunk does not depend on
      // how fast this machine answers a read (under load a list came a chunk later, and the fold fell short).
      let fences = 0;
      do {
        await s.fence();
        if (++fences > 50) throw new Error(`contact list still in flight after ${fences} fences at step ${k + 200}`);
      } while (s.contact?.inFlight);
    }
    const after = s.readback.snapshot();
    const positions = Array.from(await s.readPositions());
    const forces = await s.readContactForces();
    const rebuilds = s.contactRebuilds;
    const workerBuilds = s.contact?.workerBuilds ?? 0;
    s.setContact(null);
    return {
      positions, forces: forces ? Array.from(forces) : null, rebuilds, workerBuilds,
      reads: {
        positions: after.byPurpose.positions - before.byPurpose.positions,
        contact: after.byPurpose.contact - before.byPurpose.contact,
      },
      finite: positions.every(Number.isFinite),
    };
  }, { sheet: SHEET, solver, steps, contact, t: T });
}

const halvesGap = (x: Float64Array) => sheetHalvesGap(model, x, T);
const creaseAngleDeg = (x: Float64Array) => valleyAngleDeg(model, x);

/** The sheet folded rigidly about its crease to `deg`, every coordinate then moved by up to ±`noise` (seeded). */
function foldedState(deg: number, noise: number): Float64Array {
  const x = Float64Array.from(model.restPositions);
  const phi = deg * DEG;
  let seed = 7;
  const r = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
  for (let v = 0; v < model.nodeCount; v++) {
    const y = x[3 * v + 1];
    if (y > 0) {
      x[3 * v + 1] = y * Math.cos(phi);
      x[3 * v + 2] = y * Math.sin(phi);
    }
    for (let k = 0; k < 3; k++) x[3 * v + k] += noise * r();
  }
  return x;
}

/**
 * The sheet at x with its two halves moved apart by `d` each along z (the upper, folded half up, the lower down):
 * every node within d of x, so a list built there must still hold every pair within t at x.
 */
function parted(x: Float64Array, d: number): Float64Array {
  const out = Float64Array.from(x);
  for (let v = 0; v < model.nodeCount; v++) {
    const y = model.restPositions[3 * v + 1];
    if (y !== 0) out[3 * v + 2] += y > 0 ? d : -d;
  }
  return out;
}

// The list either built at the very positions, or at positions as far off as the GPU's leash lets a node get from
// its list's build: the full leash (LEASH · skin = 0.45 t: 0.44 t here), or a leash grown to 0.2 t (the adaptive
// leash, contactLeash.ts: only pairs nearer than t + 2 L + spare at the build are drawn). Then most pairs within t
// at x were beyond t at the build, and a list that dropped them (a cull too tight, a reach too short, a drawn prefix
// too short: drawing t + L instead of t + 2 L fails the 0.2 t case) loses their force.
const LIST_AT = { 'the same positions': 0, 'positions the full leash away': 0.44, 'positions a grown leash away': 0.2 } as const;
for (const [listAt, away] of Object.entries(LIST_AT)) {
  test(`the GPU pair forces match the float64 term, with pairs in contact, the list built at ${listAt}`, async () => {
    // 176°: the nodes a quarter from the crease sit ≈ 0.017 < t from the other half; the noise makes the closest
    // features generic (faces, edges, corners; crossing diagonals give edge–edge pairs).
    const x32 = Float64Array.from(Float32Array.from(foldedState(176, 0.002)));
    const build = away === 0 ? x32 : Float64Array.from(Float32Array.from(parted(x32, away * T)));
    const { forces: gpu, drawn, uploaded } = await t.page.evaluate(async ({ sheet, x, build, t, leash }) => {
      const lab = window.lab;
      lab.loadPattern(sheet);
      lab.gpu.setContact({ thickness: t });
      lab.gpu.setState(Float64Array.from(x));
      const c = lab.gpu.contact!;
      c.buildFrom(Float64Array.from(build));
      // The leash the nodes are that far from the build within (as the integrating pass would have kept them).
      if (leash > 0) c.leashTo(leash);
      const drawn = c.drawnCount, uploaded = c.pairCount;
      const f = await lab.gpu.readContactForces();
      lab.gpu.setContact(null);
      return { forces: Array.from(f as Float64Array), drawn, uploaded };
    }, { sheet: SHEET, x: Array.from(x32), build: Array.from(build), t: T, leash: away * T });
    // A list just built draws only the pairs its smallest leash needs (the parity below still holds: all within t).
    if (away === 0) expect(drawn).toBeLessThan(uploaded);
    // The oracle: the CPU term at the same (float32-valued) positions, its hinge part (the GPU's is in the crease pass)
    // taken out.
    const term = new ContactTerm(model, DEFAULT_PARAMS.EA, { thickness: T });
    const all = new Float64Array(x32.length), hinge = new Float64Array(x32.length);
    term.addForces(x32, all);
    term.hinges.addForces(x32, hinge);
    expect(term.stats.contacts - term.hinges.active).toBeGreaterThanOrEqual(8);
    let fmax = 0, err = 0;
    for (let i = 0; i < x32.length; i++) {
      const want = all[i] - hinge[i];
      fmax = Math.max(fmax, Math.abs(want));
      err = Math.max(err, Math.abs(gpu[i] - want));
    }
    expect(fmax).toBeGreaterThan(0);
    // float32 bound, from the oracle's own numbers. Coordinates ≤ 1 carry ε32 each, so a pair's distance d
    // (differences of coordinates, weights from ratios of dot products) carries ≲ 16 ε32 absolute, and its force
    // −b'(d) then errs by |b''(d)|·16 ε32, plus ~8 ε32 relative for the force's own products; a node sums at most
    // `perNode` pairs. A wrong weight, sign or role errs by the order of |F|, far above this.
    const perNode = new Map<number, number>();
    const { pt, ee } = term.listedPairs();
    const bump = (v: number) => perNode.set(v, (perNode.get(v) ?? 0) + 1);
    for (const k of pt) {
      const [p, tri] = k.split(':').map(Number);
      [p, ...[0, 1, 2].map((c) => model.faces[3 * tri + c])].forEach(bump);
    }
    for (const k of ee) for (const e of k.split(':').map(Number)) [model.beams[2 * e], model.beams[2 * e + 1]].forEach(bump);
    const most = Math.max(...perNode.values());
    const out = new Float64Array(1);
    const rep = (d: number) => (barrier(d, T, term.kappa, out), out[0]);
    let curvature = 0;
    const dMin = term.stats.minGap;
    expect(dMin).toBeGreaterThan(0);
    for (let k = 0; k <= 1000; k++) {
      const d = dMin + ((T - dMin) * k) / 1000, h = 1e-4 * dMin;
      curvature = Math.max(curvature, Math.abs(rep(d + h) - rep(Math.max(d - h, dMin / 2))) / (d + h - Math.max(d - h, dMin / 2)));
    }
    const bound = most * (curvature * 16 * EPS32 + 8 * EPS32 * fmax);
    expect(bound).toBeLessThan(0.05 * fmax); // the bound is tight enough to tell a wrong force
    expect(err).toBeLessThanOrEqual(bound);
    expect(t.errors).toEqual([]);
  }, 120_000);
}

test('the list worker builds the very list the main thread would, pairs and distances, at the same positions', async () => {
  const x32 = Float64Array.from(Float32Array.from(foldedState(176, 0.002)));
  const r = await t.page.evaluate(async ({ sheet, x, t }) => {
    const lab = window.lab;
    lab.loadPattern(sheet);
    lab.gpu.setContact({ thickness: t });
    const c = lab.gpu.contact!;
    const key = (l: { pt: Int32Array; nPt: number; ee: Int32Array; nEe: number; dist: Float64Array | null }) => {
      const rows: string[] = [];
      for (let k = 0; k < l.nPt; k++) rows.push(`pt ${l.pt[2 * k]} ${l.pt[2 * k + 1]} ${l.dist?.[k]}`);
      for (let k = 0; k < l.nEe; k++) rows.push(`ee ${l.ee[2 * k]} ${l.ee[2 * k + 1]} ${l.dist?.[l.nPt + k]}`);
      return rows.sort();
    };
    const xs = Float64Array.from(x);
    const main = c.mainList(xs);
    const worker = await c.workerList(xs);
    lab.gpu.setContact(null);
    return { main: key(main), worker: worker ? key(worker) : null, listed: [main.listed, worker?.listed] };
  }, { sheet: SHEET, x: Array.from(x32), t: T });
  // The oracle is the main thread's build (ContactTerm.buildAt and the cut, as uploaded); some pairs are listed.
  expect(r.main.length).toBeGreaterThan(8);
  expect(r.worker).toEqual(r.main);
  expect(r.listed[1]).toBe(r.listed[0]);
  expect(t.errors).toEqual([]);
}, 60_000);

for (const solver of ['gpu', 'gpuFire'] as const) {
  test(`${solver}: a single crease folded to 180° keeps its halves ≥ 0.9 t apart, no triangles intersecting; without contact they close`, async () => {
    const on = await fold(solver, 30_000, true);
    expect(on.finite).toBe(true);
    const x = Float64Array.from(on.positions);
    expect(intersectingPairs(x, model.faces)).toEqual([]);
    expect(halvesGap(x)).toBeGreaterThanOrEqual(0.9 * T);
    // It did fold (contact.test.ts: rigid flaps t apart are ≈ 4.6° short of flat): contact stops it there, not before.
    expect(creaseAngleDeg(x)).toBeGreaterThan(170);
    // No synchronous position reads on the step path: the lists came from 'contact' reads, and there were rebuilds.
    expect(on.reads.positions).toBe(0);
    expect(on.reads.contact).toBeGreaterThan(0);
    expect(on.rebuilds).toBeGreaterThan(0);
    // Every one of them built in the worker (contactListClient.ts), none on the page's main thread.
    expect(on.workerBuilds).toBe(on.rebuilds);
    const off = await fold(solver, 30_000, false);
    expect(halvesGap(Float64Array.from(off.positions))).toBeLessThan(0.1 * T);
    expect(t.errors).toEqual([]);
  }, 280_000);
}

for (const solver of ['gpu', 'gpuFire'] as const) {
  test(`${solver}: contact turned on and off again leaves the trajectory bit for bit as never having had it`, async () => {
    const r = await t.page.evaluate(async ({ sheet, t, solver }) => {
      const lab = window.lab;
      lab.loadPattern(sheet);
      const s = lab[solver];
      const run = async () => {
        s.reset();
        s.setFoldPercent(100);
        s.step(300);
        return Array.from(await s.readPositions());
      };
      const never = await run();
      s.setContact({ thickness: t });
      const on = await run();
      s.setContact(null);
      const after = await run();
      return { never, on, after };
    }, { sheet: SHEET, t: T, solver });
    expect(r.after).toEqual(r.never);
    // …and contact did change it while on (the comparison can tell a difference).
    expect(r.on).not.toEqual(r.never);
  }, 60_000);
}
