// The fast form of forces.ts's evaluateReference: the same energy and forces, written for speed. Every CPU solver
// steps through it, so on a machine without a real GPU it sets how fast the app folds. What makes it fast:
// - per-parameter constants (EA/L0 per beam, k·L0 and the target split per crease) in typed arrays, computed
//   once per model and refreshed only when EA, kFold or kFacet change (forceTables.ts);
// - beam, hinge and face maths inlined in one loop per element kind, no helpers with optional gradient arrays;
// - one cross product and norm per face: the three corner springs reduce to one vector per edge (faceTerms);
// - no Math.atan2 for face corners near rest: the atan2 form rotated into the face's rest frame is a small angle,
//   summed by its series (Math.atan2 was a third of the kernel);
// - the unwrap's fmod only when the angle moved by more than π (rare), which gives the same result.
// Beam and hinge forces and the unwrapped angles are bit-identical to the reference (same operations, same order);
// faces differ from it by rounding only, and the energy by summation order (each kind is summed on its own).
import type { OrigamiModel, SolverParams } from './types.ts';
import type { EvalState, ForceEvaluator } from './forces.ts';
import { MIN_FLAP_HEIGHT } from './creaseForces.ts';
import { faceStiffness } from './creaseConstants.ts';
import { cornerAngle } from './faceForces.ts';
import { forceTables, type ForceTables } from './forceTables.ts';
import type { PlasticState } from './plasticity.ts';
import { CREASE_FOLD } from './types.ts';

const TWO_PI = 2 * Math.PI;
// Read once: an imported binding can cost a getter call per read under some loaders (tsx).
const FLAP = MIN_FLAP_HEIGHT;
const g9 = new Float64Array(9);
const delta = new Float64Array(3);
/**
 * The face series' range, |u| ≤ 0.1 (5.7° from rest). Its last term is u¹⁵/15; the first one left out, u¹⁷/17,
 * is below 0.1¹⁶/17 ≈ 6e-18 of the result: under a twentieth of an ulp.
 */
const SMALL_ATAN = 0.1;
/**
 * Below this (radians), the kernel's rest angle of a corner and faceRestAngles differ by rounding only: the normal
 * from another pair of sides moves a sliver's angle by ~ε·(long side)²/(|u||v|), far under 1e-12 for any sane mesh.
 */
const REST_ROUNDING = 1e-12;

/** Same contract as evaluateReference (forces.ts' ForceEvaluator): energy; forces (−∇E) into `outForces` when given. */
export const evaluateFast: ForceEvaluator = (model, params, foldFraction, positions, outForces, state) => {
  const tables = forceTables(model, params);
  const f = outForces;
  if (f) f.fill(0);
  let energy = beamTerms(model.beamCount, model.beams, model.beamRestLength, tables.beamK, positions, f);
  energy += creaseTerms(
    model.creaseCount, model.creases, tables.creaseK, tables.targetDriven, tables.targetFixed, foldFraction,
    state ? state.creaseAngle : null, model.creaseRestAngle, positions, f, state?.plastic ?? null, model.creaseKind,
  );
  const kFace = faceStiffness(model, params);
  if (kFace !== 0) {
    if (!tables.framed) frameFaces(model, tables);
    energy += faceTerms(
      model.faceCount, model.faces, model.faceRestAngles, tables.restNormal, tables.restDot, tables.restOffset,
      kFace, positions, f, false,
    );
  }
  return energy;
};

function beamTerms(
  count: number, beams: Uint32Array, restLength: Float64Array, beamK: Float64Array,
  x: Float64Array, f: Float64Array | null,
): number {
  let energy = 0;
  for (let b = 0; b < count; b++) {
    const p = 3 * beams[2 * b], q = 3 * beams[2 * b + 1];
    const dx = x[p] - x[q], dy = x[p + 1] - x[q + 1], dz = x[p + 2] - x[q + 2];
    const l = Math.sqrt(dx * dx + dy * dy + dz * dz);
    const k = beamK[b];
    const d = l - restLength[b];
    energy += 0.5 * k * d * d;
    if (f === null) continue;
    const inv = l > 0 ? 1 / l : 0;
    const s = -k * d;
    const fx = s * (dx * inv), fy = s * (dy * inv), fz = s * (dz * inv);
    f[p] += fx; f[p + 1] += fy; f[p + 2] += fz;
    f[q] -= fx; f[q + 1] -= fy; f[q + 2] -= fz;
  }
  return energy;
}

function creaseTerms(
  count: number, creases: Uint32Array, creaseK: Float64Array, targetDriven: Float64Array, targetFixed: Float64Array,
  foldFraction: number, angles: Float64Array | null, restAngles: Float64Array, x: Float64Array, f: Float64Array | null,
  plastic: PlasticState | null, kinds: Uint8Array,
): number {
  let energy = 0;
  for (let c = 0; c < count; c++) {
    const i3 = 3 * creases[4 * c], j3 = 3 * creases[4 * c + 1], k3 = 3 * creases[4 * c + 2], l3 = 3 * creases[4 * c + 3];
    const xj = x[j3], yj = x[j3 + 1], zj = x[j3 + 2];
    const xk = x[k3], yk = x[k3 + 1], zk = x[k3 + 2];
    const aix = x[i3] - xj, aiy = x[i3 + 1] - yj, aiz = x[i3 + 2] - zj;
    const ex = xk - xj, ey = yk - yj, ez = zk - zj;
    const blx = xk - x[l3], bly = yk - x[l3 + 1], blz = zk - x[l3 + 2];
    const mx = aiy * ez - aiz * ey, my = aiz * ex - aix * ez, mz = aix * ey - aiy * ex;
    const nx = bly * ez - blz * ey, ny = blz * ex - blx * ez, nz = blx * ey - bly * ex;
    const e2 = ex * ex + ey * ey + ez * ez;
    const e = Math.sqrt(e2);
    const cx = my * nz - mz * ny, cy = mz * nx - mx * nz, cz = mx * ny - my * nx;
    const sinPart = e > 0 ? (cx * ex + cy * ey + cz * ez) / e : 0;
    const cosPart = mx * nx + my * ny + mz * nz;
    const rho = Math.atan2(sinPart, cosPart);
    // unwrapAngle (creaseForces.ts) without its fmod when |ρ − prev| ≤ π, where fmod returns its argument.
    const prev = angles !== null ? angles[c] : restAngles[c];
    let dr = rho - prev;
    if (dr > Math.PI || dr <= -Math.PI) {
      dr %= TWO_PI;
      if (dr > Math.PI) dr -= TWO_PI;
      else if (dr <= -Math.PI) dr += TWO_PI;
    }
    const theta = prev + dr;
    if (angles !== null) angles[c] = theta;
    const k = creaseK[c];
    if (k === 0) continue;
    let target = targetDriven[c] * foldFraction + targetFixed[c];
    // plasticity.ts plasticTarget, inlined (M/V only; F/J stay elastic).
    if (plastic !== null && kinds[c] === CREASE_FOLD) {
      target = plastic.hand ? plastic.rest[c] : target + (plastic.rest[c] - restAngles[c]);
    }
    const d = theta - target;
    energy += 0.5 * k * d * d;
    if (f === null) continue;
    const floor = FLAP * e2 * (FLAP * e2);
    const m2 = Math.max(mx * mx + my * my + mz * mz, floor);
    const n2 = Math.max(nx * nx + ny * ny + nz * nz, floor);
    const si = e2 > 0 ? e / m2 : 0, sl = e2 > 0 ? e / n2 : 0;
    const gix = si * mx, giy = si * my, giz = si * mz;
    const glx = sl * nx, gly = sl * ny, glz = sl * nz;
    const a = e2 > 0 ? (aix * ex + aiy * ey + aiz * ez) / e2 : 0;
    const b = e2 > 0 ? (blx * ex + bly * ey + blz * ez) / e2 : 0;
    const s = -k * d;
    f[i3] += s * gix; f[i3 + 1] += s * giy; f[i3 + 2] += s * giz;
    f[j3] += s * ((a - 1) * gix - b * glx);
    f[j3 + 1] += s * ((a - 1) * giy - b * gly);
    f[j3 + 2] += s * ((a - 1) * giz - b * glz);
    f[k3] += s * ((b - 1) * glx - a * gix);
    f[k3 + 1] += s * ((b - 1) * gly - a * giy);
    f[k3 + 2] += s * ((b - 1) * glz - a * giz);
    f[l3] += s * glx; f[l3 + 1] += s * gly; f[l3 + 2] += s * glz;
  }
  return energy;
}

/**
 * Face-angle springs, fused per triangle (p0, p1, p2) with edges e0 = p1 − p0, e1 = p2 − p1, e2 = p0 − p2 and
 * normal N = e2 × e0 (= (p1 − p0) × (p2 − p0), the one every corner's cross product equals). Corner c's angle is
 * atan2(|N|, −e_c·e_{c+2}). With w_e = (N × e)/(|N| |e|²), faceForces.ts's corner gradient is
 * ∂α0/∂(p0, p1, p2) = (w0 + w2, −w0, −w2) and cyclically, so Σ_c s_c ∇α_c (s_c = −kFace (α_c − α_c⁰)) is
 * p0: q0 − q2, p1: q1 − q0, p2: q2 − q1 with q_e = (s_e − s_{e+1}) w_e: three edge vectors instead of nine.
 * A face with a degenerate corner (faceForces.ts's guard) goes through the per-corner path instead.
 */
function faceTerms(
  count: number, faces: Uint32Array, restAngles: Float64Array, restNormal: Float64Array, restDot: Float64Array,
  restOffset: Float64Array, kFace: number, x: Float64Array, f: Float64Array | null, capture: boolean,
): number {
  let energy = 0;
  for (let t = 0; t < count; t++) {
    const a = 3 * faces[3 * t], b = 3 * faces[3 * t + 1], c = 3 * faces[3 * t + 2];
    const x0 = x[a], y0 = x[a + 1], z0 = x[a + 2];
    const x1 = x[b], y1 = x[b + 1], z1 = x[b + 2];
    const x2 = x[c], y2 = x[c + 1], z2 = x[c + 2];
    const e0x = x1 - x0, e0y = y1 - y0, e0z = z1 - z0;
    const e1x = x2 - x1, e1y = y2 - y1, e1z = z2 - z1;
    const e2x = x0 - x2, e2y = y0 - y2, e2z = z0 - z2;
    const nx = e2y * e0z - e2z * e0y, ny = e2z * e0x - e2x * e0z, nz = e2x * e0y - e2y * e0x;
    const nl = Math.sqrt(nx * nx + ny * ny + nz * nz);
    const l0 = e0x * e0x + e0y * e0y + e0z * e0z;
    const l1 = e1x * e1x + e1y * e1y + e1z * e1z;
    const l2 = e2x * e2x + e2y * e2y + e2z * e2z;
    // u·v per corner with v as the reference forms it (p2 − p0, not −e2): the same value and the same sign of zero,
    // which decides atan2(0, ±0) = 0 or π at a degenerate corner.
    delta[0] = e0x * (x2 - x0) + e0y * (y2 - y0) + e0z * (z2 - z0);
    delta[1] = e1x * (x0 - x1) + e1y * (y0 - y1) + e1z * (z0 - z1);
    delta[2] = e2x * (x1 - x2) + e2y * (y1 - y2) + e2z * (z1 - z2);
    if (capture) {
      restNormal[t] = nl;
      restDot.set(delta, 3 * t);
      continue;
    }
    // α − α0 per corner (u·v in delta[k] on entry): the atan2 form rotated by the kernel's own rest frame (|N0|,
    // u0·v0), atan2(|N| u0·v0 − u·v |N0|, u·v u0·v0 + |N| |N0|), which is exactly 0 at rest and as accurate as
    // atan2(|N|, u·v) near 0 and π. Within SMALL_ATAN of rest (nearly always: 5.7° of shear) the series of that
    // ratio, else the reference's form. A loop, not three copies: one inline site for V8.
    const q = restNormal[t];
    for (let k = 0; k < 3; k++) {
      const o = 3 * t + k, dot = delta[k], p = restDot[o];
      const ry = nl * p - dot * q, rx = dot * p + nl * q;
      let d: number;
      if (rx > 0 && ry <= SMALL_ATAN * rx && ry >= -SMALL_ATAN * rx) {
        const u = ry / rx, w = u * u;
        d = u + u * w * (-1 / 3 + w * (1 / 5 + w * (-1 / 7 + w * (1 / 9 + w * (-1 / 11 + w * (1 / 13 - w / 15))))));
        d += restOffset[o];
      } else d = Math.atan2(nl, dot) - restAngles[o];
      delta[k] = d;
      energy += 0.5 * kFace * d * d;
    }
    const d0 = delta[0], d1 = delta[1], d2 = delta[2];
    if (f === null) continue;
    // faceForces.ts's guard, corner by corner: |N| ≤ 1e-14 |u| |v| or a zero-length side.
    if (
      nl <= 1e-14 * Math.sqrt(l0 * l2) || nl <= 1e-14 * Math.sqrt(l1 * l0) || nl <= 1e-14 * Math.sqrt(l2 * l1) ||
      l0 === 0 || l1 === 0 || l2 === 0
    ) {
      degenerateFace(x, a / 3, b / 3, c / 3, restAngles, 3 * t, kFace, f);
      continue;
    }
    const s0 = -kFace * d0, s1 = -kFace * d1, s2 = -kFace * d2;
    const c0 = (s0 - s1) / (nl * l0), c1 = (s1 - s2) / (nl * l1), c2 = (s2 - s0) / (nl * l2);
    const q0x = c0 * (ny * e0z - nz * e0y), q0y = c0 * (nz * e0x - nx * e0z), q0z = c0 * (nx * e0y - ny * e0x);
    const q1x = c1 * (ny * e1z - nz * e1y), q1y = c1 * (nz * e1x - nx * e1z), q1z = c1 * (nx * e1y - ny * e1x);
    const q2x = c2 * (ny * e2z - nz * e2y), q2y = c2 * (nz * e2x - nx * e2z), q2z = c2 * (nx * e2y - ny * e2x);
    f[a] += q0x - q2x; f[a + 1] += q0y - q2y; f[a + 2] += q0z - q2z;
    f[b] += q1x - q0x; f[b + 1] += q1y - q0y; f[b + 2] += q1z - q0z;
    f[c] += q2x - q1x; f[c + 1] += q2y - q1y; f[c + 2] += q2z - q1z;
  }
  return energy;
}

/**
 * The rest frames of the faces (ForceTables.restNormal …), by faceTerms' own arithmetic at the rest positions.
 * The offset is the frame's angle minus faceRestAngles, kept only past REST_ROUNDING: a model whose rest angles are
 * not those of its rest positions still gets its own rest angles, and the rest state gives exactly zero forces.
 */
function frameFaces(model: OrigamiModel, tables: ForceTables): void {
  const { restNormal, restDot, restOffset } = tables;
  faceTerms(model.faceCount, model.faces, model.faceRestAngles, restNormal, restDot, restOffset, 0, model.restPositions, null, true);
  for (let o = 0; o < 3 * model.faceCount; o++) {
    const rest = model.faceRestAngles[o];
    const off = Math.atan2(restNormal[Math.floor(o / 3)], restDot[o]) - rest;
    restOffset[o] = Math.abs(off) <= REST_ROUNDING ? 0 : off;
  }
  tables.framed = true;
}

/** Forces of a face with a degenerate corner, corner by corner as the reference does (energy is already counted). */
function degenerateFace(
  x: Float64Array, p0: number, p1: number, p2: number, restAngles: Float64Array, o: number, kFace: number,
  f: Float64Array,
): void {
  for (let corner = 0; corner < 3; corner++) {
    const a = corner === 0 ? p0 : corner === 1 ? p1 : p2;
    const b = corner === 0 ? p1 : corner === 1 ? p2 : p0;
    const c = corner === 0 ? p2 : corner === 1 ? p0 : p1;
    const s = -kFace * (cornerAngle(x, a, b, c, g9) - restAngles[o + corner]);
    for (let d = 0; d < 3; d++) {
      f[3 * a + d] += s * g9[d];
      f[3 * b + d] += s * g9[3 + d];
      f[3 * c + d] += s * g9[6 + d];
    }
  }
}
