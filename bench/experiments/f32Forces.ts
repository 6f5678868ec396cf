// The GPU FIRE force pass in emulated float32 (Math.fround after every operation): what crease.frag.glsl and
// node.frag.glsl (FIRE_FORCES) compute, from positions stored as float32 hi (+ optional float32 lo, the Kahan
// compensation). For bench/experiments/f32Fire.ts, to find which precision the stiff 10×10 Miura needs before porting it.
// Emulated: beams and creases, float32 storage and arithmetic, force sums per node in float32. Not emulated:
// the GPU's own atan/sqrt error (Math.atan2/sqrt rounded once), FMA contraction, summation order of the gather;
// faces are evaluated in float64 from hi + lo (kFace 0.2 against EA 1e5: their rounding noise is ~1e-4 of the
// beams'). Geometry modes:
//   hi:        edge vectors from hi only (the GPU FIRE before the compensated state)
//   lo:        edge vectors (x_j.hi − x_i.hi) + (x_j.lo − x_i.lo), float32 arithmetic after that
//   two-float: as lo, and the beam stretch |d| − L0 in two-float arithmetic (bench/experiments/twoFloat.ts)
//   two-float-all: as two-float, and the crease's sin and cos parts ((m × n)·ê, m·n) in two-float, so that the
//              fold angle has float32 RELATIVE precision (a flat facet's θ ≈ 0 no longer carries ~1e-7 rad noise)
//   two-float-facets: as two-float-all for the facet (F/J) creases only (GpuSolver's needsTwoFloatHinge choice
//              at stiff material)
import { CREASE_FACET, CREASE_FOLD, type OrigamiModel, type SolverParams } from '../../app/model/types.ts';
import { cornerAngle } from '../../app/model/faceForces.ts';
import { add, mul, quickTwoSum, square, sub, twoProd, twoSum, type TwoFloat } from './twoFloat.ts';

export type Geometry = 'hi' | 'lo' | 'two-float' | 'two-float-all' | 'two-float-facets';

const f = Math.fround;

/** |d| − L0 of the two-float edge vector d (components hi + lo), in two-float arithmetic, rounded once. */
export function stretchTwoFloat(d: readonly TwoFloat[], l0: number, l: number): number {
  const l2 = add(add(square(d[0]), square(d[1])), square(d[2]));
  const r = twoProd(l0, l0);
  const diff = add(l2, { hi: -r.hi, lo: -r.lo });
  // |d|² − L0² = (|d| − L0)(|d| + L0): the denominator needs only float32 precision.
  return f(f(diff.hi + diff.lo) / f(l + l0));
}

export class F32Forces {
  private readonly g9 = new Float64Array(9);
  private readonly full: Float64Array;
  /** Force accumulators: a Float32Array rounds every += as the shader's vec3 does. */
  readonly force: Float32Array;
  /** Unwrapped fold angle per crease (the crease state texture, float32). */
  readonly angle: Float32Array;

  constructor(private readonly model: OrigamiModel) {
    this.full = new Float64Array(3 * model.nodeCount);
    this.force = new Float32Array(3 * model.nodeCount);
    this.angle = Float32Array.from(model.creaseRestAngle);
  }

  evaluate(params: SolverParams, foldFraction: number, hi: Float64Array, lo: Float64Array, geometry: Geometry): void {
    const m = this.model, F = this.force;
    F.fill(0);
    const useLo = geometry !== 'hi';
    // Edge component x_a − x_b as the shader forms it.
    const dc = (a: number, b: number, c: number): number => {
      const h = f(hi[3 * a + c] - hi[3 * b + c]);
      return useLo ? f(h + f(lo[3 * a + c] - lo[3 * b + c])) : h;
    };
    const dTwo = (a: number, b: number, c: number): TwoFloat => {
      const s = twoSum(hi[3 * a + c], -hi[3 * b + c]);
      return quickTwoSum(s.hi, f(s.lo + f(lo[3 * a + c] - lo[3 * b + c])));
    };
    const ea = f(params.EA);
    for (let b = 0; b < m.beamCount; b++) {
      const p = m.beams[2 * b], q = m.beams[2 * b + 1];
      const l0 = f(m.beamRestLength[b]);
      const k = f(ea / l0);
      const dx = dc(q, p, 0), dy = dc(q, p, 1), dz = dc(q, p, 2);
      const l = f(Math.sqrt(f(f(f(dx * dx) + f(dy * dy)) + f(dz * dz))));
      if (!(l > 0)) continue;
      const stretch = geometry !== 'hi' && geometry !== 'lo'
        ? stretchTwoFloat([dTwo(q, p, 0), dTwo(q, p, 1), dTwo(q, p, 2)], l0, l)
        : f(l - l0);
      const s = f(f(k * stretch) / l);
      const fx = f(s * dx), fy = f(s * dy), fz = f(s * dz);
      F[3 * p] += fx; F[3 * p + 1] += fy; F[3 * p + 2] += fz;
      F[3 * q] -= fx; F[3 * q + 1] -= fy; F[3 * q + 2] -= fz;
    }
    this.creases(params, foldFraction, dc, geometry === 'two-float-all' || geometry === 'two-float-facets' ? dTwo : null, geometry === 'two-float-facets');
    if (params.kFace !== 0) this.faces(params, hi, lo);
  }

  private creases(
    params: SolverParams, ff: number, dc: (a: number, b: number, c: number) => number,
    dTwo: ((a: number, b: number, c: number) => TwoFloat) | null, facetsOnly = false,
  ): void {
    const m = this.model, F = this.force;
    const cross = (ax: number, ay: number, az: number, bx: number, by: number, bz: number): [number, number, number] => [
      f(f(ay * bz) - f(az * by)), f(f(az * bx) - f(ax * bz)), f(f(ax * by) - f(ay * bx)),
    ];
    const dot = (a: number[], b: number[]) => f(f(f(a[0] * b[0]) + f(a[1] * b[1])) + f(a[2] * b[2]));
    for (let c = 0; c < m.creaseCount; c++) {
      const i = m.creases[4 * c], j = m.creases[4 * c + 1], kk = m.creases[4 * c + 2], l = m.creases[4 * c + 3];
      const rij = [dc(i, j, 0), dc(i, j, 1), dc(i, j, 2)];
      const e = [dc(kk, j, 0), dc(kk, j, 1), dc(kk, j, 2)];
      const rkl = [dc(kk, l, 0), dc(kk, l, 1), dc(kk, l, 2)];
      const mv = cross(rij[0], rij[1], rij[2], e[0], e[1], e[2]);
      const nv = cross(rkl[0], rkl[1], rkl[2], e[0], e[1], e[2]);
      const e2 = dot(e, e), el = f(Math.sqrt(e2));
      const cmn = cross(mv[0], mv[1], mv[2], nv[0], nv[1], nv[2]);
      let sinPart = el > 0 ? f(dot(cmn, e) / el) : 0;
      let cosPart = dot(mv, nv);
      if (dTwo && (!facetsOnly || m.creaseKind[c] === CREASE_FACET)) [sinPart, cosPart] = sinCosTwoFloat(dTwo, i, j, kk, l, el);
      const rho = f(Math.atan2(sinPart, cosPart));
      const prev = this.angle[c];
      let d = f(rho - prev);
      d = f(d - f(2 * Math.PI * Math.floor((d + Math.PI) / (2 * Math.PI))));
      const theta = f(prev + d);
      this.angle[c] = theta;
      const kind = m.creaseKind[c];
      const k = kind === CREASE_FOLD ? f(f(m.creaseRestLength[c]) * f(params.kFold))
        : kind === CREASE_FACET ? f(f(m.creaseRestLength[c]) * f(params.kFacet)) : 0;
      if (k === 0) continue;
      const target = kind === CREASE_FOLD ? f(f(ff) * f(m.creaseTargetAngle[c])) : f(m.creaseTargetAngle[c]);
      const tau = f(-k * f(theta - target));
      const floorH = f(1e-8 * e2), fl2 = f(floorH * floorH);
      const m2 = Math.max(dot(mv, mv), fl2), n2 = Math.max(dot(nv, nv), fl2);
      const si = f(tau * f(el / m2)), sl = f(tau * f(el / n2));
      const a = f(dot(rij, e) / e2), bb = f(dot(rkl, e) / e2);
      for (let t = 0; t < 3; t++) {
        const gi = f(si * mv[t]), gl = f(sl * nv[t]);
        F[3 * i + t] += gi;
        F[3 * j + t] += f(f(f(a - 1) * gi) - f(bb * gl));
        F[3 * kk + t] += f(f(f(bb - 1) * gl) - f(a * gi));
        F[3 * l + t] += gl;
      }
    }
  }

  private faces(params: SolverParams, hi: Float64Array, lo: Float64Array): void {
    const m = this.model, F = this.force, g = this.g9, x = this.full;
    for (let t = 0; t < x.length; t++) x[t] = hi[t] + lo[t];
    for (let t = 0; t < m.faceCount; t++) {
      for (let corner = 0; corner < 3; corner++) {
        const a = m.faces[3 * t + corner], b = m.faces[3 * t + ((corner + 1) % 3)], c = m.faces[3 * t + ((corner + 2) % 3)];
        const s = -params.kFace * (cornerAngle(x, a, b, c, g) - m.faceRestAngles[3 * t + corner]);
        const nodes = [a, b, c];
        for (let r = 0; r < 3; r++) for (let d = 0; d < 3; d++) F[3 * nodes[r] + d] += s * g[3 * r + d];
      }
    }
  }
}

/** (m × n)·e / |e| and m·n of the hinge in two-float (m = r_ij × e, n = r_kl × e), each rounded once to float32. */
export function sinCosTwoFloat(
  d: (a: number, b: number, c: number) => TwoFloat, i: number, j: number, k: number, l: number, el: number,
): [number, number] {
  const rij = [d(i, j, 0), d(i, j, 1), d(i, j, 2)];
  const e = [d(k, j, 0), d(k, j, 1), d(k, j, 2)];
  const rkl = [d(k, l, 0), d(k, l, 1), d(k, l, 2)];
  const m = crossTwo(rij, e), n = crossTwo(rkl, e);
  const c = crossTwo(m, n);
  const sinNum = add(add(mul(c[0], e[0]), mul(c[1], e[1])), mul(c[2], e[2]));
  const cos = add(add(mul(m[0], n[0]), mul(m[1], n[1])), mul(m[2], n[2]));
  return [el > 0 ? f(f(sinNum.hi + sinNum.lo) / el) : 0, f(cos.hi + cos.lo)];
}

function crossTwo(a: TwoFloat[], b: TwoFloat[]): TwoFloat[] {
  return [
    sub(mul(a[1], b[2]), mul(a[2], b[1])),
    sub(mul(a[2], b[0]), mul(a[0], b[2])),
    sub(mul(a[0], b[1]), mul(a[1], b[0])),
  ];
}
