// SVG path data (SVG 1.1 §8.3): parse to absolute, normalised commands, then flatten to polylines.
// Parsing follows the spec's error rule: on the first error, keep what came before it and report the error.
// Flattening samples each curve uniformly in its parameter with a count chosen from a bound on the second
// derivative, so every point of the true curve lies within `tolerance` of the polyline (see flattenPath).

import { scanNumber } from './number.ts';
import { FoldError } from './types.ts';

/** Normalised commands; their arguments (absolute coordinates) follow in `args`. */
export const OP_M = 0; // x y
export const OP_L = 1; // x y
export const OP_C = 2; // x1 y1 x2 y2 x y
export const OP_Q = 3; // x1 y1 x y
export const OP_A = 4; // rx ry xAxisRotationDeg largeArc sweep x y
export const OP_Z = 5; //

const ARITY = [2, 2, 6, 4, 7, 0];

export interface ParsedPath {
  ops: number[];
  args: number[];
  /** True when C, Q or A commands (after normalisation) are present. */
  curved: boolean;
  /** The first syntax error, if any; ops/args hold everything before it. */
  error: FoldError | null;
}

/** Argument count per command letter (lower case). */
const LETTER_ARITY: Record<string, number> = { m: 2, l: 2, h: 1, v: 1, c: 6, s: 4, q: 4, t: 2, a: 7, z: 0 };

function isWsp(c: number): boolean {
  return c === 0x20 || c === 0x09 || c === 0x0a || c === 0x0d || c === 0x0c;
}

/** Parses path data into absolute commands: H/V become L, S/T become C/Q with the reflected control point. */
export function parsePathData(d: string, where = 'd'): ParsedPath {
  const ops: number[] = [];
  const args: number[] = [];
  let curved = false;
  let error: FoldError | null = null;
  const s = d;
  const n = s.length;
  let i = 0;
  let cmd = '';
  let setsSinceLetter = 0;
  let letterAt = 0;
  let x = 0;
  let y = 0;
  let sx = 0;
  let sy = 0;
  // Last control point of the previous C/S (for S) or Q/T (for T), and which kind it was.
  let px = 0;
  let py = 0;
  let prevKind = '';
  const buf = [0, 0, 0, 0, 0, 0, 0];
  let openSubpath = false;

  const skip = (): void => {
    while (i < n && (isWsp(s.charCodeAt(i)) || s[i] === ',')) i++;
  };
  const stop = (problem: string): void => {
    const at = s.length > 60 ? '' : ` in "${s}"`;
    error = new FoldError(where, `${problem} at character ${i}${at}`);
  };
  const moveIfNeeded = (): void => {
    // A drawing command right after Z starts a new subpath at the old start point.
    if (!openSubpath) {
      ops.push(OP_M);
      args.push(x, y);
      openSubpath = true;
    }
  };

  skip();
  while (i < n) {
    const ch = s[i];
    const lower = ch.toLowerCase();
    if (/[a-z]/i.test(ch)) {
      if (!(lower in LETTER_ARITY)) {
        stop(`unknown path command "${ch}"`);
        break;
      }
      if (cmd && cmd.toLowerCase() !== 'z' && setsSinceLetter === 0) {
        i = letterAt;
        stop(`command "${cmd}" has no arguments`);
        break;
      }
      if (!cmd && lower !== 'm') {
        stop('path data must start with M or m');
        break;
      }
      cmd = ch;
      letterAt = i;
      setsSinceLetter = 0;
      i++;
      if (lower === 'z') {
        if (openSubpath) {
          ops.push(OP_Z);
          x = sx;
          y = sy;
          openSubpath = false;
        }
        prevKind = '';
      }
      skip();
      continue;
    }
    if (!cmd) {
      stop('path data must start with M or m');
      break;
    }
    const low = cmd.toLowerCase();
    if (low === 'z') {
      stop('numbers after Z need a command letter');
      break;
    }
    // Read one argument set.
    const k = LETTER_ARITY[low];
    let ok = true;
    for (let a = 0; a < k; a++) {
      if (a > 0) skip();
      if (i >= n) {
        stop(`command "${cmd}" needs ${k} numbers`);
        ok = false;
        break;
      }
      if (low === 'a' && (a === 3 || a === 4)) {
        // Arc flags are a single 0 or 1 and need no separator: "a1 1 0 00.5.5".
        const f = s[i];
        if (f !== '0' && f !== '1') {
          stop(`arc flag must be 0 or 1, not "${f}"`);
          ok = false;
          break;
        }
        buf[a] = f === '1' ? 1 : 0;
        i++;
        continue;
      }
      const e = scanNumber(s, i);
      if (e === -1) {
        stop(`expected a number for "${cmd}"`);
        ok = false;
        break;
      }
      const v = parseFloat(s.slice(i, e));
      if (!Number.isFinite(v)) {
        stop('number out of range');
        ok = false;
        break;
      }
      buf[a] = v;
      i = e;
    }
    if (!ok) break;
    const rel = cmd !== cmd.toUpperCase();
    const ox = rel ? x : 0;
    const oy = rel ? y : 0;
    let kind = '';
    switch (low) {
      case 'm':
        x = buf[0] + ox;
        y = buf[1] + oy;
        sx = x;
        sy = y;
        ops.push(OP_M);
        args.push(x, y);
        openSubpath = true;
        // Implicit repeats after a moveto are linetos (SVG 1.1 §8.3.2).
        cmd = rel ? 'l' : 'L';
        break;
      case 'l':
      case 'h':
      case 'v':
        moveIfNeeded();
        if (low === 'l') {
          x = buf[0] + ox;
          y = buf[1] + oy;
        } else if (low === 'h') x = buf[0] + ox;
        else y = buf[0] + oy;
        ops.push(OP_L);
        args.push(x, y);
        break;
      case 'c':
      case 's': {
        moveIfNeeded();
        let x1: number;
        let y1: number;
        let j = 0;
        if (low === 'c') {
          x1 = buf[0] + ox;
          y1 = buf[1] + oy;
          j = 2;
        } else {
          x1 = prevKind === 'c' ? 2 * x - px : x;
          y1 = prevKind === 'c' ? 2 * y - py : y;
        }
        const x2 = buf[j] + ox;
        const y2 = buf[j + 1] + oy;
        x = buf[j + 2] + ox;
        y = buf[j + 3] + oy;
        ops.push(OP_C);
        args.push(x1, y1, x2, y2, x, y);
        px = x2;
        py = y2;
        kind = 'c';
        curved = true;
        break;
      }
      case 'q':
      case 't': {
        moveIfNeeded();
        let x1: number;
        let y1: number;
        if (low === 'q') {
          x1 = buf[0] + ox;
          y1 = buf[1] + oy;
          x = buf[2] + ox;
          y = buf[3] + oy;
        } else {
          x1 = prevKind === 'q' ? 2 * x - px : x;
          y1 = prevKind === 'q' ? 2 * y - py : y;
          x = buf[0] + ox;
          y = buf[1] + oy;
        }
        ops.push(OP_Q);
        args.push(x1, y1, x, y);
        px = x1;
        py = y1;
        kind = 'q';
        curved = true;
        break;
      }
      default: {
        // 'a'
        moveIfNeeded();
        x = buf[5] + ox;
        y = buf[6] + oy;
        ops.push(OP_A);
        args.push(Math.abs(buf[0]), Math.abs(buf[1]), buf[2], buf[3], buf[4], x, y);
        curved = true;
      }
    }
    prevKind = kind;
    setsSinceLetter++;
    skip();
  }
  if (!error && cmd && cmd.toLowerCase() !== 'z' && setsSinceLetter === 0) {
    i = letterAt;
    stop(`command "${cmd}" has no arguments`);
  }
  return { ops, args, curved, error };
}

/** A flattened subpath: flat [x0, y0, x1, y1, …]; `closed` adds the segment from the last point to the first. */
export interface Polyline {
  pts: number[];
  closed: boolean;
}

/** Shared limits so hostile input cannot make flattening explode. */
export interface FlattenBudget {
  /** Points that may still be produced; exceeding it throws FoldError. */
  pointsLeft: number;
  /** Set when some curve needed more than MAX_SEGMENTS_PER_CURVE and was sampled more coarsely. */
  capped: boolean;
}

export const MAX_SEGMENTS_PER_CURVE = 4096;

function segmentsFor(bound2nd: number, paramLength: number, tol: number, budget: FlattenBudget): number {
  // Linear interpolation over a parameter step h deviates from a C² curve by at most h²/8 · max|B''|,
  // so n = L · sqrt(max|B''| / (8 tol)) steps keep the whole curve within tol of its polyline.
  let k = Math.ceil(paramLength * Math.sqrt(bound2nd / (8 * tol)));
  if (!Number.isFinite(k) || k < 1) k = 1;
  if (k > MAX_SEGMENTS_PER_CURVE) {
    k = MAX_SEGMENTS_PER_CURVE;
    budget.capped = true;
  }
  return k;
}

/** Center parameterisation of an SVG arc (SVG 1.1 implementation notes F.6.5–F.6.6), or null for a line. */
export function arcCenter(
  x1: number,
  y1: number,
  rxIn: number,
  ryIn: number,
  phiDeg: number,
  large: number,
  sweep: number,
  x2: number,
  y2: number,
): { cx: number; cy: number; rx: number; ry: number; cosPhi: number; sinPhi: number; theta1: number; dtheta: number } | null {
  let rx = Math.abs(rxIn);
  let ry = Math.abs(ryIn);
  if (rx === 0 || ry === 0 || (x1 === x2 && y1 === y2)) return null;
  const phi = (phiDeg * Math.PI) / 180;
  const cosPhi = Math.cos(phi);
  const sinPhi = Math.sin(phi);
  const dx = (x1 - x2) / 2;
  const dy = (y1 - y2) / 2;
  const xp = cosPhi * dx + sinPhi * dy;
  const yp = -sinPhi * dx + cosPhi * dy;
  const lambda = (xp * xp) / (rx * rx) + (yp * yp) / (ry * ry);
  if (lambda > 1) {
    const r = Math.sqrt(lambda);
    rx *= r;
    ry *= r;
  }
  const num = rx * rx * ry * ry - rx * rx * yp * yp - ry * ry * xp * xp;
  const den = rx * rx * yp * yp + ry * ry * xp * xp;
  let coef = Math.sqrt(Math.max(0, num / den));
  if (large === sweep) coef = -coef;
  const cxp = (coef * rx * yp) / ry;
  const cyp = (-coef * ry * xp) / rx;
  const cx = cosPhi * cxp - sinPhi * cyp + (x1 + x2) / 2;
  const cy = sinPhi * cxp + cosPhi * cyp + (y1 + y2) / 2;
  const ux = (xp - cxp) / rx;
  const uy = (yp - cyp) / ry;
  const vx = (-xp - cxp) / rx;
  const vy = (-yp - cyp) / ry;
  const theta1 = Math.atan2(uy, ux);
  let dtheta = Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  if (!sweep && dtheta > 0) dtheta -= 2 * Math.PI;
  else if (sweep && dtheta < 0) dtheta += 2 * Math.PI;
  return { cx, cy, rx, ry, cosPhi, sinPhi, theta1, dtheta };
}

/**
 * Flattens parsed path data to polylines so that every point of the true path is within `tolerance`
 * (same units as the path) of the result. Vertices are exact points of the curve.
 */
export function flattenPath(p: ParsedPath, tolerance: number, budget: FlattenBudget): Polyline[] {
  const out: Polyline[] = [];
  let cur: number[] | null = null;
  let x = 0;
  let y = 0;
  const { ops, args } = p;
  const tol = tolerance > 0 ? tolerance : 1e-9;
  const push = (px: number, py: number): void => {
    if (--budget.pointsLeft < 0) throw new FoldError('path', 'too many points after flattening curves');
    cur!.push(px, py);
  };
  let k = 0;
  for (const op of ops) {
    const a = k;
    k += ARITY[op];
    if (op === OP_M) {
      cur = [];
      out.push({ pts: cur, closed: false });
      x = args[a];
      y = args[a + 1];
      push(x, y);
      continue;
    }
    if (op === OP_Z) {
      const last = out[out.length - 1];
      last.closed = true;
      const q = last.pts;
      // Drop an explicit return to the start: the closing segment already draws it.
      if (q.length >= 4 && q[q.length - 2] === q[0] && q[q.length - 1] === q[1]) q.length -= 2;
      x = q[0];
      y = q[1];
      continue;
    }
    if (op === OP_L) {
      x = args[a];
      y = args[a + 1];
      push(x, y);
    } else if (op === OP_C) {
      const [x1, y1, x2, y2, x3, y3] = [args[a], args[a + 1], args[a + 2], args[a + 3], args[a + 4], args[a + 5]];
      // B''(t) = 6[(1−t)(P0−2P1+P2) + t(P1−2P2+P3)], so |B''| ≤ 6·max of the two second differences.
      const d1 = Math.hypot(x - 2 * x1 + x2, y - 2 * y1 + y2);
      const d2 = Math.hypot(x1 - 2 * x2 + x3, y1 - 2 * y2 + y3);
      const m = segmentsFor(6 * Math.max(d1, d2), 1, tol, budget);
      for (let s = 1; s < m; s++) {
        const t = s / m;
        const u = 1 - t;
        const b0 = u * u * u;
        const b1 = 3 * u * u * t;
        const b2 = 3 * u * t * t;
        const b3 = t * t * t;
        push(b0 * x + b1 * x1 + b2 * x2 + b3 * x3, b0 * y + b1 * y1 + b2 * y2 + b3 * y3);
      }
      push(x3, y3);
      x = x3;
      y = y3;
    } else if (op === OP_Q) {
      const [x1, y1, x2, y2] = [args[a], args[a + 1], args[a + 2], args[a + 3]];
      // B'' = 2(P0 − 2P1 + P2), constant.
      const m = segmentsFor(2 * Math.hypot(x - 2 * x1 + x2, y - 2 * y1 + y2), 1, tol, budget);
      for (let s = 1; s < m; s++) {
        const t = s / m;
        const u = 1 - t;
        push(u * u * x + 2 * u * t * x1 + t * t * x2, u * u * y + 2 * u * t * y1 + t * t * y2);
      }
      push(x2, y2);
      x = x2;
      y = y2;
    } else {
      const x2 = args[a + 5];
      const y2 = args[a + 6];
      const arc = arcCenter(x, y, args[a], args[a + 1], args[a + 2], args[a + 3], args[a + 4], x2, y2);
      if (arc) {
        const { cx, cy, rx, ry, cosPhi, sinPhi, theta1, dtheta } = arc;
        // For E(θ) = c + R(φ)(rx cos θ, ry sin θ), |E''(θ)| ≤ max(rx, ry).
        const m = segmentsFor(Math.max(rx, ry), Math.abs(dtheta), tol, budget);
        for (let s = 1; s < m; s++) {
          const th = theta1 + (dtheta * s) / m;
          const ex = rx * Math.cos(th);
          const ey = ry * Math.sin(th);
          push(cx + cosPhi * ex - sinPhi * ey, cy + sinPhi * ex + cosPhi * ey);
        }
      }
      push(x2, y2);
      x = x2;
      y = y2;
    }
  }
  return out;
}

/**
 * Visits points whose bounding box contains the path: end and control points, and for each arc the square
 * around its centre with half-side max(rx, ry) (after the spec's radius correction).
 */
export function pathExtentPoints(p: ParsedPath, visit: (x: number, y: number) => void): void {
  const { ops, args } = p;
  let k = 0;
  let x = 0;
  let y = 0;
  let sx = 0;
  let sy = 0;
  for (const op of ops) {
    const a = k;
    k += ARITY[op];
    if (op === OP_Z) {
      x = sx;
      y = sy;
      continue;
    }
    if (op === OP_A) {
      const c = arcCenter(x, y, args[a], args[a + 1], args[a + 2], args[a + 3], args[a + 4], args[a + 5], args[a + 6]);
      if (c) {
        const r = Math.max(c.rx, c.ry);
        visit(c.cx - r, c.cy - r);
        visit(c.cx + r, c.cy + r);
      }
    } else {
      for (let j = a; j + 1 < k - 2; j += 2) visit(args[j], args[j + 1]);
    }
    x = args[k - 2];
    y = args[k - 1];
    visit(x, y);
    if (op === OP_M) {
      sx = x;
      sy = y;
    }
  }
}
