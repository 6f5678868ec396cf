// Why GPU FIRE stalls on the stiff 10×10 Miura, and what fixes it: app/model/fireSolver.ts's FIRE with the GPU's
// float32 storage (RGBA32F positions and velocities) and, optionally, its float32 force arithmetic
// (bench/experiments/f32Forces.ts), emulated with Math.fround. Modes (storage / forces):
//   f64             float64 / float64 (the CPU FIRE itself)
//   store32         float32 x += dt·v / float64 from the stored x
//   kahan-hi64      compensated x (hi, lo) / float64 from hi only
//   kahan-full64    compensated x / float64 from hi + lo
//   gpu-hi          float32 x += dt·v / float32 from hi (the GPU FIRE before the compensated state)
//   kahan-f32-hi    compensated x / float32 from hi only
//   kahan-f32-lo    compensated x / float32, edge vectors (x_j.hi − x_i.hi) + (x_j.lo − x_i.lo)
//   kahan-two-float compensated x / as kahan-f32-lo, beam stretch |d| − L0 in two-float arithmetic
//   kahan-two-float-all  as kahan-two-float, and the crease's sin/cos parts in two-float (f32Forces.ts)
//   kahan-two-float-facets  as kahan-two-float-all for facet creases only (what the GPU does at stiff material)
// Velocities are float32 in every mode but f64. FIRE's decisions use float64 sums of the float32 terms (the GPU
// sums them in float32; the sign of P is what matters). Prints steps to 1e-2 / 1e-3 of the Newton reference
// (max node distance after rigid alignment, panel lengths), the error at 25,000 steps and at the end.
//   npx tsx bench/experiments/f32Fire.ts [modes=kahan-two-float,...] [steps=30000] [cells=10] [dashpot ζ=0]
import { compileModel } from '../../app/model/compile.ts';
import { solveStatic } from '../../app/model/staticSolver.ts';
import { alignedError } from '../../app/model/kabsch.ts';
import { evaluate } from '../../app/model/forces.ts';
import { CpuIntegrator } from '../../app/model/cpuIntegrator.ts';
import { fireMethod, type FireMethod } from '../../app/model/fireSolver.ts';
import { relaxationStep } from '../../app/model/relaxation.ts';
import type { OrigamiModel } from '../../app/model/types.ts';
import { miuraOri } from '../../patterns/generators/miura.ts';
import { STIFF_PARAMS } from '../cpu.ts';
import { F32Forces, type Geometry } from './f32Forces.ts';

export const FIRE_F32_MODES = [
  'f64', 'store32', 'kahan-hi64', 'kahan-full64', 'gpu-hi', 'kahan-f32-hi', 'kahan-f32-lo', 'kahan-two-float',
  'kahan-two-float-all', 'kahan-two-float-facets',
] as const;
export type FireF32Mode = (typeof FIRE_F32_MODES)[number];

const f = Math.fround;

/**
 * CPU FIRE with the GPU's storage and (optionally) force arithmetic; `positions` is hi, `lo` the compensation. FIRE's
 * method (its step control, restart and fallback) with this class's forces and update in its step.
 */
export class EmulatedFire extends CpuIntegrator<FireMethod> {
  lo = new Float64Array(0);
  private full = new Float64Array(0);
  private f32: F32Forces | null = null;
  private readonly compensated: boolean;
  private readonly geometry: Geometry | null;
  private readonly forcesFrom: 'hi' | 'full';

  constructor(readonly mode: FireF32Mode, readonly dashpot = 0) {
    const fire = fireMethod();
    super(fire);
    fire.step = (h) => relaxationStep(h, (_, m) => this.integrate(m), fire.recover, (_, m) => this.computeForces(m));
    this.compensated = mode.startsWith('kahan');
    this.geometry = mode === 'gpu-hi' || mode === 'kahan-f32-hi' ? 'hi'
      : mode === 'kahan-f32-lo' ? 'lo' : mode === 'kahan-two-float' ? 'two-float'
      : mode === 'kahan-two-float-all' ? 'two-float-all' : mode === 'kahan-two-float-facets' ? 'two-float-facets' : null;
    this.forcesFrom = mode === 'kahan-full64' ? 'full' : 'hi';
  }

  override load(model: OrigamiModel): void {
    super.load(model);
    this.lo = new Float64Array(3 * model.nodeCount);
    this.full = new Float64Array(3 * model.nodeCount);
    this.f32 = this.geometry ? new F32Forces(model) : null;
    if (this.mode !== 'f64') for (let t = 0; t < this.x.length; t++) this.x[t] = f(this.x[t]);
  }

  private computeForces(m: OrigamiModel): boolean {
    if (!this.f32) {
      let x = this.x;
      if (this.forcesFrom === 'full') {
        for (let t = 0; t < x.length; t++) this.full[t] = x[t] + this.lo[t];
        x = this.full;
      }
      this.lastEnergy = evaluate(m, this.params, this.foldFraction, x, this.f, this.state);
    } else {
      this.f32.evaluate(this.params, this.foldFraction, this.x, this.lo, this.geometry as Geometry);
      this.f.set(this.f32.force);
    }
    let f2 = 0;
    for (let t = 0; t < this.f.length; t++) f2 += this.f[t] * this.f[t];
    this.lastForceNorm = Math.sqrt(f2);
    return Number.isFinite(f2);
  }

  // fireUpdate.frag.glsl's order: decisions from this step's sums, v ← 0 on restart, kick, mix, x += dt·v.
  private integrate(m: OrigamiModel): void {
    const { x, v, mass, lo } = this;
    const F = this.f;
    if (this.dashpot > 0) this.axialDashpot(m);
    const r = this.mode === 'f64' ? (a: number) => a : f;
    let P = 0, vm2 = 0, fm2 = 0;
    for (let node = 0; node < m.nodeCount; node++) {
      const mi = r(mass[node]);
      for (let d = 3 * node; d < 3 * node + 3; d++) {
        P += F[d] * v[d]; vm2 += mi * v[d] * v[d]; fm2 += (F[d] * F[d]) / mi;
      }
    }
    const reset = this.method.steer(this, P, vm2);
    if (reset) P = vm2 = 0;
    const dt = r(this.dt), a = this.method.alpha;
    const kicked = Math.max(vm2 + 2 * dt * P + dt * dt * fm2, 0);
    const keep = r(fm2 > 0 ? 1 - a : 1);
    const s = r(fm2 > 0 ? (a * Math.sqrt(kicked)) / Math.sqrt(fm2) : 0);
    for (let node = 0; node < m.nodeCount; node++) {
      const mi = r(mass[node]);
      const kick = r(dt / mi), mixF = r(s / mi);
      for (let d = 3 * node; d < 3 * node + 3; d++) {
        let vd = reset ? 0 : v[d];
        vd = r(vd + r(kick * F[d]));
        vd = r(r(keep * vd) + r(mixF * F[d]));
        v[d] = vd;
        const dx = r(dt * vd);
        if (this.mode === 'f64') x[d] += dx;
        else if (!this.compensated) x[d] = f(x[d] + dx);
        else {
          const y = f(dx + lo[d]);
          const x1 = f(x[d] + y);
          lo[d] = f(y - f(x1 - x[d]));
          x[d] = x1;
        }
      }
    }
  }

  // node.frag.glsl's axial dashpot (FIRE_FORCES, uAxialDamping): an impulse on v along each bar, before FIRE's sums.
  private axialDashpot(m: OrigamiModel): void {
    const { x, v, mass } = this;
    const dv = new Float64Array(v.length);
    for (let b = 0; b < m.beamCount; b++) {
      const p = m.beams[2 * b], q = m.beams[2 * b + 1];
      const dx = x[3 * q] - x[3 * p], dy = x[3 * q + 1] - x[3 * p + 1], dz = x[3 * q + 2] - x[3 * p + 2];
      const l = Math.hypot(dx, dy, dz);
      if (!(l > 0)) continue;
      const k = this.params.EA / m.beamRestLength[b];
      const c = 2 * this.dashpot * Math.sqrt(k * Math.min(mass[p], mass[q]));
      const rate = ((v[3 * q] - v[3 * p]) * dx + (v[3 * q + 1] - v[3 * p + 1]) * dy + (v[3 * q + 2] - v[3 * p + 2]) * dz) / l;
      for (let d = 0; d < 3; d++) {
        const imp = (c * rate * [dx, dy, dz][d]) / l;
        dv[3 * p + d] += imp; dv[3 * q + d] -= imp;
      }
    }
    for (let node = 0; node < m.nodeCount; node++) {
      for (let d = 3 * node; d < 3 * node + 3; d++) v[d] = f(v[d] + dv[d] / mass[node]);
    }
  }
}

export interface FireF32Row {
  mode: FireF32Mode;
  to1e2: number | null;
  to1e3: number | null;
  at25k: number | null;
  final: number;
  restarts: number;
}

/** Stiff Miura (γ 60°, 50 %) from flat in `mode` for `steps` steps, error sampled every `every` steps. */
export function runMode(
  model: OrigamiModel, ref: Float64Array, mode: FireF32Mode, steps: number, every = 250, dashpot = 0,
): FireF32Row {
  const s = new EmulatedFire(mode, dashpot);
  s.load(model); s.setParams(STIFF_PARAMS); s.setFoldPercent(50);
  const row: FireF32Row = { mode, to1e2: null, to1e3: null, at25k: null, final: NaN, restarts: 0 };
  // As bench/cpu.ts's thresholdsOf: the first sample from which the error STAYS below, not the first dip.
  for (let k = every; k <= steps; k += every) {
    s.step(every);
    const e = alignedError(s.positions, ref).max * model.scale;
    if (e > 1e-2) row.to1e2 = null; else row.to1e2 ??= k;
    if (e > 1e-3) row.to1e3 = null; else row.to1e3 ??= k;
    if (k === 25000) row.at25k = e;
    row.final = e;
  }
  row.restarts = s.restarts;
  return row;
}

if (process.argv[1]?.endsWith('f32Fire.ts')) {
  const modes = (process.argv[2] ?? FIRE_F32_MODES.join(',')).split(',') as FireF32Mode[];
  const steps = Number(process.argv[3] ?? 30000);
  const cells = Number(process.argv[4] ?? 10);
  const dashpot = Number(process.argv[5] ?? 0);
  for (const mode of modes) if (!FIRE_F32_MODES.includes(mode)) throw new Error(`unknown mode ${mode}`);
  const model = compileModel(miuraOri({ cellsX: cells, cellsY: cells, a: 1, b: 1, gamma: Math.PI / 3 }).pattern);
  const ref = solveStatic(model, STIFF_PARAMS, 50);
  if (!ref.converged) throw new Error('Newton reference did not converge');
  console.log(`| mode | to 1e-2 | to 1e-3 | error at 25,000 | error at ${steps} | restarts |`);
  console.log('|---|---|---|---|---|---|');
  for (const mode of modes) {
    const r = runMode(model, ref.positions, mode, steps, 250, dashpot);
    const g = (e: number | null) => (e === null ? '—' : e.toExponential(2));
    console.log(`| ${mode} | ${r.to1e2 ?? 'never'} | ${r.to1e3 ?? 'never'} | ${g(r.at25k)} | ${g(r.final)} | ${r.restarts} |`);
  }
}
