// What a GPU method is to the host (GpuSolver.ts): its pass table, the resources it makes per model, and its rule
// for changes of input. The host owns everything else (model textures, state, crease pass, pins, health, strain,
// contact, readback, rest metric). One object per host; it may keep state (FIRE's restart flag, masses).
import type { Texture } from 'three';
import type { Pin } from '../../model/types.ts';
import type { GpuMethod as GpuMethodId } from '../../engine/solvers.ts';
import type { GpuPass } from '../passTable.ts';
import type { GpuSolver, Loaded } from '../GpuSolver.ts';

/** A change the host has applied; the relaxations restart on each (app/model/restartRule.ts). */
export type GpuChange = 'params' | 'fold' | 'pins' | 'contact' | 'plasticity' | 'restore' | 'reset' | 'state';

export type HostPass = GpuPass<GpuSolver, Loaded>;
/** How a landed rest sample counts (GpuMethod.observeRest). */
export type RestVerdict = 'sample' | 'held' | 'steady';

export interface GpuMethod {
  readonly id: GpuMethodId;
  /** Crease pass from positions hi + lo in two-float (crease.frag.glsl PRECISE) on a compensated state. */
  readonly preciseGeometry: boolean;
  /** One step, in order (the host runs it; checkPassTable checks it). */
  readonly passes: readonly HostPass[];
  /** Sources the method holds outside any pass (passTable.ts); `source` resolves them. */
  readonly resources: readonly string[];
  source(name: string): Texture | number | null;
  /** After the host has loaded `l` (textures, state, reset): the method's own per-model resources. */
  load(host: GpuSolver, l: Loaded): void;
  /** The model is going away: drop what load made. */
  unload(): void;
  /** The input filter, asked before the host applies a fold percent / pins: false drops it (a repeated value). */
  acceptFold?(host: GpuSolver, percent: number): boolean;
  acceptPins?(host: GpuSolver, pins: readonly Pin[]): boolean;
  /** After the host applied a change. */
  changed(host: GpuSolver, what: GpuChange, pins?: readonly Pin[]): void;
  /** The step one step() advances by (before the health monitor's scale); `dt` is the paper's rule. */
  timeStep(dt: number): number;
  /** The force of the step just taken, where the method keeps one; null: the rest metric uses F = m Δv / dt. */
  restForceTexture(): Texture | null;
  /** Whether rest checks run now (settle's explicit phase: no, its polish comes to rest). */
  readonly restChecks: boolean;
  /**
   * A rest sample has landed (max ½m|v|², max |F|): 'held' holds it back from the rest rule (reported as not at rest:
   * settle's finish is under way); 'steady' counts it twice, the state being kept fixed (settle's hold: forces only,
   * v = 0), so the rule's next sample would read the same forces; 'sample' as it is. Absent: every sample as it is.
   */
  observeRest?(host: GpuSolver, kinetic: number, residual: number): RestVerdict;
  /** Per step() call, before stepping: the steps this frame runs (settle's policy); absent: n. */
  frame?(host: GpuSolver, n: number): number;
  dispose(): void;
}
