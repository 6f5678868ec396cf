// CI short form of the GPU stress sweep (bench/stressGpu.ts) in the lab page: every case of the reduced sweep
// (materials at the rule and at twice it, slivers, flipped/collinear/perturbed starts, holes and cuts, the fold
// target jumping ±100 % every batch) — the rendered position texture, read back after each batch, holds no NaN/Inf
// in any run. Recoveries by the health monitor are allowed and counted; a blow-up past the bound inside the rule
// is allowed nowhere (the dt rule accounts for the explicit damping since the ζ > 0.7 finding, app/model/dt.ts).
import { afterAll, beforeAll, expect, test } from 'vitest';
import type { Page } from 'playwright-core';
import { startHarness, type Harness } from './harness.ts';
import { buildSweep, runCpu } from '../../bench/stressCases.ts';
import { gpuQuickCases, runGpuCases } from '../../bench/stressGpu.ts';
import type { RunStats } from '../../bench/stressCases.ts';

let h: Harness;
let page: Page;
let errors: string[];
const cases = gpuQuickCases(buildSweep(true).cases);
let results: RunStats[] = [];
// GPU FIRE has its own step rule (Gershgorin masses, dt ≤ 1): run it where the explicit scheme runs at the rule.
// Two batches (one ±100 % jump between them) keep the file short on a shared CPU.
const fireCases = cases.filter((c) => (c.params.dtFactor ?? 1) === 1).map((c) => ({ ...c, batches: 2 }));
let fire: RunStats[] = [];

beforeAll(async () => {
  h = await startHarness();
  ({ page, errors } = await h.openPage('/bench.html'));
  await page.waitForFunction(() => !!window.lab);
  results = await runGpuCases(page, cases);
  fire = await runGpuCases(page, fireCases, 'fire');
});
afterAll(async () => {
  await h?.close();
});

test('the reduced sweep ran every case to the end', () => {
  expect(results.map((r) => r.id)).toEqual(cases.map((c) => c.id));
  for (let i = 0; i < cases.length; i++) expect(results[i].steps).toBeGreaterThanOrEqual(cases[i].batches * cases[i].batchSteps);
});

test('0 NaN/Inf in the rendered positions, in every run', () => {
  const bad = results.filter((r) => r.nanRenderedSteps > 0).map((r) => r.id);
  expect(bad).toEqual([]);
});

const insideRule = (i: number) => (cases[i].params.dtFactor ?? 1) <= 1;

test('inside the rule (dtFactor ≤ 1, any damping) no run needed a recovery or left the bound', () => {
  const inside = results.filter((r, i) => insideRule(i) && !r.id.includes('collinear'));
  expect(inside.length).toBeGreaterThan(10);
  expect(inside.filter((r) => r.recoveries! > 0 || r.diverged).map((r) => r.id)).toEqual([]);
});

// A start with one node exactly on its opposite side (zero-area triangle, miura2 face 5 corner 0, default material,
// dtFactor 1, fold target 100 %). With the float64 flap-height floor (1e-8 of the hinge, creaseForces.ts) in the
// float32 shader, a flap of rounding-noise height got |∇ρ| ~ 1e8 and the GPU health monitor had to recover (dt
// halved; GPU FIRE blew up to |x| ≈ 100 first). crease.frag.glsl now floors at 1e-4, above float32's noise: both
// tests below failed with 1e-8 and pass with 1e-4.
test('a collinear (zero-area) start needs no recovery on the GPU', () => {
  const r = results.filter((x, i) => insideRule(i) && x.id.includes('collinear'));
  expect(r.length).toBeGreaterThan(0);
  expect(r.filter((x) => x.recoveries! > 0).map((x) => x.id)).toEqual([]);
});

test('beyond the rule, every run the float64 CPU sees diverge is caught by the GPU health monitor, never drawn', () => {
  // Which runs blow up past the rule depends on the material (docs/STRESS.md); the CPU run of the same case says.
  const beyond = cases.map((c, i) => ({ c, r: results[i] })).filter(({ c }) => (c.params.dtFactor ?? 1) > 1);
  const diverging = beyond.filter(({ c }) => runCpu({ ...c }, 'explicit').diverged);
  expect(diverging.length).toBeGreaterThan(0);
  for (const { r } of diverging) {
    expect(r.recoveries, r.id).toBeGreaterThan(0);
    expect(r.nanRenderedSteps, r.id).toBe(0);
  }
});

test('GPU FIRE: 0 NaN/Inf in the rendered positions in every run; no recovery or blow-up but the collinear start', () => {
  expect(fire.length).toBe(fireCases.length);
  expect(fire.filter((r) => r.nanRenderedSteps > 0).map((r) => r.id)).toEqual([]);
  const clean = fire.filter((r) => !r.id.includes('collinear'));
  expect(clean.filter((r) => r.diverged || r.recoveries! > 0).map((r) => r.id)).toEqual([]);
});

// The same collinear start on GPU FIRE (the float64 CPU FIRE runs clean).
test('GPU FIRE: a collinear (zero-area) start needs no recovery or blow-up', () => {
  const r = fire.filter((x) => x.id.includes('collinear'));
  expect(r.length).toBeGreaterThan(0);
  expect(r.filter((x) => x.recoveries! > 0 || x.diverged).map((x) => x.id)).toEqual([]);
});

test('no page errors', () => {
  expect(errors).toEqual([]);
});
