// Plastic creases (paper memory, docs/NUMERICS.md §Plastic creases): each M/V crease keeps a plastic rest angle
// θ_p, and after every step an elastic–perfectly-plastic return map moves θ_p so that the spring's stretch
// |θ − θ*| stays within the yield angle. Within a step θ_p is fixed, so the crease energy is a plain quadratic and
// the forces its exact gradient. F/J (facet) and U creases stay elastic.
import { CREASE_FOLD, type OrigamiModel } from './types.ts';

/** 'off': today's elastic creases; 'pattern': fold-percent drive plus plastic set; 'hand': no drive, θ* = θ_p. */
export type PlasticityMode = 'off' | 'pattern' | 'hand';

export interface PlasticityOptions {
  mode: PlasticityMode;
  /** Yield angle in degrees, > 0 and ≤ 180 (bending in the assigned M/V direction yields at half of it). */
  yieldDeg: number;
}

/** The default yield: a hand fold springs back by at most this on release (half of it the assigned way), within
 * the 2° a user should see kept; docs/decisions/plastic-creases.md §Default yield. */
export const DEFAULT_YIELD_DEG = 2;

export const PLASTICITY_OFF: Readonly<PlasticityOptions> = Object.freeze({ mode: 'off', yieldDeg: DEFAULT_YIELD_DEG });

/**
 * Per-crease plastic state, carried in EvalState next to the unwrapped angle. `rest` is θ_p (starts at
 * creaseRestAngle); `hand` drops the fold-percent drive; `yieldRad` is the yield angle.
 */
export interface PlasticState {
  readonly rest: Float64Array;
  hand: boolean;
  yieldRad: number;
}

/** Share of the yield angle at which a crease yields in its assigned direction (sign of its target angle). */
export const EASY_YIELD = 0.5;

/** Throws a clear error for bad options; returns them normalised (null for 'off'). */
export function checkPlasticity(options: PlasticityOptions | null | undefined): PlasticityOptions | null {
  if (options === null || options === undefined) return null;
  const { mode, yieldDeg } = options;
  if (mode !== 'off' && mode !== 'pattern' && mode !== 'hand') {
    throw new Error(`plasticity.mode must be 'off', 'pattern' or 'hand', got ${JSON.stringify(mode)}`);
  }
  if (mode === 'off') return null;
  if (typeof yieldDeg !== 'number' || !Number.isFinite(yieldDeg) || yieldDeg <= 0 || yieldDeg > 180) {
    throw new Error(`plasticity.yieldDeg must be a number in (0, 180], got ${String(yieldDeg)}`);
  }
  return { mode, yieldDeg };
}

/** A fresh plastic state for `model` (θ_p = rest angle) under `options` (not 'off'). */
export function createPlasticState(model: OrigamiModel, options: PlasticityOptions): PlasticState {
  return {
    rest: Float64Array.from(model.creaseRestAngle),
    hand: options.mode === 'hand',
    yieldRad: (options.yieldDeg * Math.PI) / 180,
  };
}

/**
 * The spring's target θ* of a plastic (M/V) crease: θ_p in hand mode, else the drive f·T plus the plastic set
 * θ_p − θ_rest. `driven` is f·T (the elastic target). The one formula the kernels (CPU and crease.frag.glsl) use.
 */
export function plasticTarget(p: PlasticState, c: number, driven: number, restAngle: number): number {
  return p.hand ? p.rest[c] : driven + (p.rest[c] - restAngle);
}

/**
 * The return map, after a step: for every M/V crease whose angle θ (state.creaseAngle, the step's) is past the
 * yield from θ*, θ_p moves by the excess, leaving |θ − θ*| at the yield. Hand mode yields at EASY_YIELD × the yield
 * in the crease's assigned direction. Idempotent at fixed angles.
 */
export function plasticReturn(model: OrigamiModel, foldFraction: number, angles: Float64Array, p: PlasticState): void {
  const { creaseKind, creaseTargetAngle, creaseRestAngle } = model;
  const rest = p.rest;
  for (let c = 0; c < model.creaseCount; c++) {
    if (creaseKind[c] !== CREASE_FOLD) continue;
    const T = creaseTargetAngle[c];
    const e = angles[c] - plasticTarget(p, c, foldFraction * T, creaseRestAngle[c]);
    const up = p.hand && T > 0 ? EASY_YIELD * p.yieldRad : p.yieldRad;
    const down = p.hand && T < 0 ? EASY_YIELD * p.yieldRad : p.yieldRad;
    if (e > up) rest[c] += e - up;
    else if (e < -down) rest[c] += e + down;
  }
}
