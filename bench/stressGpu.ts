// The stress sweep on the GPU solver, driven through the lab page (bench.html, window.lab) from node: the same
// cases as the CPU (bench/stressCases.ts). After every batch the rendered position texture is read back
// asynchronously and scanned: it must never hold a NaN/Inf. Recoveries of the health monitor are counted.
//
// The GPU solver has no setState: a displaced start (perturbed, flipped, collinear) is made through the public
// interface instead, by pinning every node at its start position for one step and then releasing all pins
// (fixed pins snap at once and hold zero velocity), which is the same start the CPU gets from setState.
import type { Page } from 'playwright-core';
import type { CreasePattern } from '../app/fold/types.ts';
import { DEFAULT_PARAMS, type SolverParams } from '../app/model/types.ts';
import {
  BLOWUP_BOUND,
  PATTERNS,
  initialPositions,
  modelOf,
  type PatternKey,
  type RunStats,
  type SolverKind,
  type StressCase,
} from './stressCases.ts';

interface PageCase {
  id: string;
  params: SolverParams;
  /** xyz per node, internal frame; null = the rest state. */
  start: number[] | null;
  schedule: number[];
  batches: number;
  batchSteps: number;
}

/**
 * Runs `cases` on lab.gpu (the paper's explicit scheme) or lab.gpuFire (FIRE, Gershgorin masses, its own step)
 * in an open bench.html page; patterns are loaded once each, in order of first use.
 */
export async function runGpuCases(
  page: Page,
  cases: readonly StressCase[],
  solver: SolverKind = 'explicit',
  /** After each pattern's cases (one page call): how many finished, for progress. */
  onDone?: (n: number, what: string) => void,
): Promise<RunStats[]> {
  const byPattern = new Map<PatternKey, StressCase[]>();
  for (const c of cases) byPattern.set(c.pattern, [...(byPattern.get(c.pattern) ?? []), c]);
  const out = new Map<string, RunStats>();
  for (const [key, group] of byPattern) {
    const pattern: CreasePattern = PATTERNS[key].build();
    const model = modelOf(key);
    const pageCases: PageCase[] = group.map((c) => ({
      id: c.id,
      params: { ...DEFAULT_PARAMS, ...c.params },
      start: c.init.kind === 'rest' ? null : Array.from(initialPositions(model, c.init)),
      schedule: c.schedule,
      batches: c.batches,
      batchSteps: c.batchSteps,
    }));
    const results = await page.evaluate(runInPage, { pattern, cases: pageCases, bound: BLOWUP_BOUND, solver });
    for (const r of results) out.set(r.id, r);
    onDone?.(group.length, `GPU ${solver} ${key} (${group.length} cases)`);
  }
  return cases.map((c) => out.get(c.id)!);
}

/** Runs inside the page (serialised by playwright): only its arguments and window.lab are in scope. */
async function runInPage(arg: { pattern: CreasePattern; cases: PageCase[]; bound: number; solver: SolverKind }): Promise<RunStats[]> {
  const lab = window.lab;
  lab.loadPattern(arg.pattern);
  const gpu = arg.solver === 'fire' ? lab.gpuFire : lab.gpu;
  const results: RunStats[] = [];
  for (const c of arg.cases) {
    gpu.reset();
    gpu.setParams(c.params);
    gpu.setPins([]);
    gpu.setFoldPercent(c.schedule[0]);
    const stats: RunStats = {
      id: c.id, solver: arg.solver, steps: 0, diverged: false, divergedAt: -1,
      nanSolverSteps: 0, nanRenderedSteps: 0, maxAbs: 0, dt: gpu.timeStep, recoveries: 0,
    };
    // The health counters live as long as the loaded model (reset and setParams keep them): count this run's.
    await gpu.settleHealth();
    const before = gpu.health.recoveries;
    if (c.start) {
      const s = c.start;
      const pins = [];
      for (let v = 0; v < s.length / 3; v++) pins.push({ node: v, x: s[3 * v], y: s[3 * v + 1], z: s[3 * v + 2] });
      gpu.setPins(pins);
      gpu.step(1);
      gpu.setPins([]);
      stats.steps++;
    }
    for (let b = 0; b < c.batches; b++) {
      gpu.setFoldPercent(c.schedule[b % c.schedule.length]);
      gpu.step(c.batchSteps);
      stats.steps += c.batchSteps;
      const x = await gpu.readPositions();
      let bad = false, big = false;
      for (let t = 0; t < x.length; t++) {
        const a = Math.abs(x[t]);
        if (!Number.isFinite(a)) bad = true;
        else {
          if (a > arg.bound) big = true;
          if (a > stats.maxAbs) stats.maxAbs = a;
        }
      }
      if (bad) stats.nanRenderedSteps++; // counts batches (readbacks) here, not steps
      if ((bad || big) && !stats.diverged) {
        stats.diverged = true;
        stats.divergedAt = stats.steps;
      }
    }
    await gpu.settleHealth();
    const h = gpu.health;
    stats.recoveries = h.recoveries - before;
    // Each recovery is a NaN/Inf or blow-up the solver saw on the GPU and kept off the screen.
    stats.nanSolverSteps = stats.recoveries;
    stats.dtScaleEnd = h.dtScale;
    results.push(stats);
  }
  return results;
}

/** The reduced GPU sweep for CI: the rule and twice the rule per material axis end, and every geometry case. */
export function gpuQuickCases(all: readonly StressCase[]): StressCase[] {
  return all
    .filter((c) => c.group !== 'material' || /dt×(1|2)$/.test(c.id))
    .map((c) => ({ ...c, batches: 4, batchSteps: 100 }));
}
