// Stats, kept apart from stepping: the engine reports steps, frames and render calls here as they happen, and
// stats() is built from these counters plus what the engine and its backend expose. No allocation per report.
import type { ReadbackCounts } from '../gpgpu/readback.ts';
import type { FinishReport } from '../gpgpu/methods/finishHandOver.ts';
import type { SettleMethod } from '../model/settlePolicy.ts';
import type { OrigamiModel } from '../model/types.ts';
import type { SolverBackend } from './backend.ts';
import type { ContactSetting, EngineSettings } from './settings.ts';
import { PerSecondCounter, type RestSample, type RestThresholds, type SleepController, type WakeReason } from './sleep.ts';
import type { SolverId } from './solvers.ts';

export interface SimStats {
  stepsPerSecond: number;
  stepsTotal: number;
  frames: number;
  nodes: number;
  beams: number;
  creases: number;
  faces: number;
  solver: string;
  solverChoice: SolverId;
  foldPercent: number;
  paused: boolean;
  pins: number;
  pattern: string | null;
  lastError: string | null;
  warnings: string[];
  /** GPU solver only: NaN/blow-up checks and recoveries (see app/gpgpu/HealthMonitor.ts). */
  health?: unknown;
  /** GPU solver only: texels it has read back so far, by purpose (app/gpgpu/readback.ts). */
  gpuReadback?: ReadbackCounts;
  /** GPU settle with its float64 finish: the stage now and what the finishes did (app/gpgpu/methods/finishHandOver.ts). */
  gpuFinish?: FinishReport;
  /**
   * Self-contact: the setting (thickness as a fraction of the sheet's largest side) and, while on, the pairs within
   * the thickness and the smallest gap among the listed pairs (pattern units) at the solver's newest state.
   */
  contact: { enabled: boolean; thickness: number; contacts: number | null; minGap: number | null };
  /** Settle solvers: the method now running ('explicit' while the input moves, then 'polish'); null for the others. */
  settle: SettleMethod | null;
  /** The model is at rest (two rest checks in a row, app/engine/sleep.ts): no solver steps, frames only on change. */
  asleep: boolean;
  /** Solver steps (frame loop and step() alike) in the last second; 0 while asleep or paused. */
  stepsLastSecond: number;
  /** Frames drawn in the last second (0 while a desktop scene sleeps and nothing changes). */
  framesLastSecond: number;
  /**
   * Worker solvers only: the worker's own ms spent stepping in the last second (its chunks' timings), near 1000 when
   * it had a core to itself; stepsLastSecond / this is its ms per step.
   */
  workerStepMsLastSecond?: number;
  /** WebGL render() calls in the last second less the frames' scene draws: the solver's GPU passes. */
  solverPassesLastSecond: number;
  /**
   * three's renderer.info.memory: textures (render-target attachments included) and geometries alive on the GPU. A
   * pattern or solver that is no longer shown holds none of them (tests/browser/gpuMemory.test.ts).
   */
  gpuMemory: { textures: number; geometries: number };
  rest: {
    checks: number;
    last: RestSample;
    thresholds: RestThresholds;
    lastWake: WakeReason | null;
    wakes: number;
  };
}

/** What stats() reads besides the counters. */
export interface StatsSources {
  settings: EngineSettings;
  model: OrigamiModel | null;
  backend: SolverBackend | null;
  /** The registry id of the backend running (stats().solver), null when none. */
  solverId: SolverId | null;
  pins: number;
  sleep: SleepController;
  gpuMemory: { textures: number; geometries: number };
}

export class StatsCollector {
  stepsTotal = 0;
  frames = 0;
  private readonly stepCounter = new PerSecondCounter();
  private readonly frameCounter = new PerSecondCounter();
  private readonly passCounter = new PerSecondCounter();
  private readonly workerMsCounter = new PerSecondCounter();
  /** stepsPerSecond: the frame loop's (free-running) steps over windows of at least 500 ms. */
  private windowStart = 0;
  private windowSteps = 0;
  private rate = 0;
  private renderCallsSeen = 0;
  private lastSceneDraws = 0;

  /** Steps taken (any cause); `loop`: by the frame loop or a free-running worker, so they count in stepsPerSecond. */
  steps(now: number, n: number, loop: boolean): void {
    this.stepsTotal += n;
    this.stepCounter.add(now, n);
    if (loop) this.windowSteps += n;
  }

  /** A worker chunk's own stepping time. */
  workerMs(now: number, ms: number): void {
    this.workerMsCounter.add(now, ms);
  }

  /** A frame drawn; closes the stepsPerSecond window once 500 ms have passed. */
  frame(now: number): void {
    this.frames++;
    this.frameCounter.add(now);
    if (this.windowStart === 0) this.windowStart = now;
    if (now - this.windowStart >= 500) {
      this.rate = (this.windowSteps * 1000) / (now - this.windowStart);
      this.windowStart = now;
      this.windowSteps = 0;
    }
  }

  /** The frame loop stopped: no rate to report until it runs again. */
  loopStopped(): void {
    this.rate = 0;
    this.windowStart = 0;
    this.windowSteps = 0;
  }

  /** The render-call count to start from (the renderer's, when it is attached). */
  startPasses(renderCalls: number): void {
    this.renderCallsSeen = renderCalls;
  }

  /** Render calls since the last count, less the `sceneDraws` this frame adds (the scene draws after frame()). */
  passes(now: number, renderCalls: number, sceneDraws: number): void {
    // Calls since the last count include the previous frame's scene draw, counted there as `sceneDraws`.
    this.passCounter.add(now, Math.max(0, renderCalls - this.renderCallsSeen - this.lastSceneDraws));
    this.lastSceneDraws = sceneDraws;
    this.renderCallsSeen = renderCalls;
  }

  build(now: number, src: StatsSources): SimStats {
    const { settings: s, model: m, backend: b, sleep } = src;
    return {
      stepsPerSecond: Math.round(this.rate),
      stepsTotal: this.stepsTotal,
      frames: this.frames,
      nodes: m?.nodeCount ?? 0,
      beams: m?.beamCount ?? 0,
      creases: m?.creaseCount ?? 0,
      faces: m?.faceCount ?? 0,
      solver: src.solverId ?? 'none',
      solverChoice: s.solver,
      foldPercent: s.foldPercent,
      paused: s.paused,
      pins: src.pins,
      pattern: s.current?.name ?? null,
      lastError: s.lastError,
      warnings: s.current?.warnings ?? [],
      ...(b?.diagnostics && m ? b.diagnostics() : {}),
      contact: contactFigures(s.contact, b, m),
      settle: b?.settleMethod ?? null,
      asleep: sleep.asleep,
      stepsLastSecond: this.stepCounter.total(now),
      framesLastSecond: this.frameCounter.total(now),
      ...(b?.backend === 'worker' ? { workerStepMsLastSecond: Math.round(this.workerMsCounter.total(now)) } : {}),
      solverPassesLastSecond: this.passCounter.total(now),
      gpuMemory: src.gpuMemory,
      rest: {
        checks: sleep.checks,
        last: { ...sleep.lastSample },
        thresholds: { ...sleep.thresholds },
        lastWake: sleep.lastWake,
        wakes: sleep.wakes,
      },
    };
  }
}

/** stats().contact: the setting, and with it on the solver's counts (minGap in pattern units; null before a step). */
function contactFigures(c: ContactSetting, b: SolverBackend | null, m: OrigamiModel | null): SimStats['contact'] {
  const counts = c.enabled ? b?.contactStats : null;
  const scale = m?.scale ?? 1;
  return {
    enabled: c.enabled,
    thickness: c.thickness,
    contacts: counts ? counts.contacts : null,
    minGap: counts && Number.isFinite(counts.minGap) ? counts.minGap * scale : null,
  };
}
