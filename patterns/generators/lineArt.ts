// Whole crease lines → a clean planar FOLD: the generators draw lines (crossing freely, ending on other lines),
// this splits them at every crossing and touching point and merges coincident vertices, so the shipped files are
// already clean (the importer then keeps their vertex indices). O(n²) in the number of lines: fine for the
// library's sizes (a few thousand lines at most).
import type { Assignment, FoldFile } from '../../app/fold/types.ts';

export type Point = readonly [number, number];

export interface Line {
  a: Point;
  b: Point;
  assignment: Assignment;
  /** Degrees, valley positive; default ±180 for V/M, 0 otherwise (null for U). */
  foldAngle?: number | null;
}

export interface Credit {
  title: string;
  author: string;
  description: string;
  classes?: string[];
}

/** Library files carry coordinates rounded to this many decimals: readable, and far below any tolerance. */
const DECIMALS = 12;

function defaultAngle(asg: Assignment): number | null {
  if (asg === 'V') return 180;
  if (asg === 'M') return -180;
  if (asg === 'U') return null;
  return 0;
}

/** Which of two coincident pieces survives: a boundary wins (a crease along the edge is meaningless), then cuts. */
function rank(asg: Assignment): number {
  return asg === 'B' ? 4 : asg === 'C' ? 3 : asg === 'M' || asg === 'V' ? 2 : 1;
}

export function line(a: Point, b: Point, assignment: Assignment, foldAngle?: number | null): Line {
  return { a, b, assignment, foldAngle };
}

/** The boundary of a polygon (CCW or not) as B lines. */
export function polygonBoundary(pts: readonly Point[]): Line[] {
  return pts.map((p, i) => line(p, pts[(i + 1) % pts.length], 'B'));
}

export function rectBoundary(x0: number, y0: number, x1: number, y1: number): Line[] {
  return polygonBoundary([[x0, y0], [x1, y0], [x1, y1], [x0, y1]]);
}

/** Clips a segment to an axis-aligned rectangle (Liang–Barsky); null when nothing of it is inside. */
export function clipToRect(l: Line, x0: number, y0: number, x1: number, y1: number): Line | null {
  const [ax, ay] = l.a, dx = l.b[0] - ax, dy = l.b[1] - ay;
  let t0 = 0, t1 = 1;
  const edges: [number, number][] = [[-dx, ax - x0], [dx, x1 - ax], [-dy, ay - y0], [dy, y1 - ay]];
  for (const [p, q] of edges) {
    if (p === 0) {
      if (q < 0) return null;
      continue;
    }
    const r = q / p;
    if (p < 0) t0 = Math.max(t0, r);
    else t1 = Math.min(t1, r);
    if (t0 > t1) return null;
  }
  if ((t1 - t0) * Math.hypot(dx, dy) < 1e-12) return null;
  return { ...l, a: [ax + t0 * dx, ay + t0 * dy], b: [ax + t1 * dx, ay + t1 * dy] };
}

/**
 * Splits lines at every intersection, merges vertices closer than `tol` × the drawing's size, and returns a FOLD
 * (vertices_coords, edges_vertices, edges_assignment, edges_foldAngle; no faces: the import pipeline builds them).
 * Throws when two coincident pieces disagree (M against V, or different angles): that is a generator bug.
 */
export function linesToFold(lines: readonly Line[], credit: Credit, tol = 1e-9): FoldFile {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const l of lines) {
    for (const p of [l.a, l.b]) {
      if (!Number.isFinite(p[0]) || !Number.isFinite(p[1])) throw new Error(`linesToFold: non-finite point ${p}`);
      minX = Math.min(minX, p[0]); maxX = Math.max(maxX, p[0]);
      minY = Math.min(minY, p[1]); maxY = Math.max(maxY, p[1]);
    }
  }
  const size = Math.max(maxX - minX, maxY - minY, 1e-300);
  const eps = tol * size;

  // Vertices, merged through a hash grid of cell 4·eps (a point is compared with its 3×3 neighbourhood).
  const xs: number[] = [], ys: number[] = [];
  const grid = new Map<string, number[]>();
  const cell = 4 * eps;
  const vertexAt = (x: number, y: number): number => {
    const cx = Math.floor(x / cell), cy = Math.floor(y / cell);
    for (let dx = -1; dx <= 1; dx++) {
      for (let dy = -1; dy <= 1; dy++) {
        const bucket = grid.get(`${cx + dx},${cy + dy}`);
        if (!bucket) continue;
        for (const v of bucket) if (Math.hypot(xs[v] - x, ys[v] - y) <= eps) return v;
      }
    }
    const v = xs.length;
    xs.push(x); ys.push(y);
    const key = `${cx},${cy}`;
    const bucket = grid.get(key);
    if (bucket) bucket.push(v); else grid.set(key, [v]);
    return v;
  };

  // Parameters along each line where it must be split.
  const cuts: number[][] = lines.map(() => [0, 1]);
  for (let i = 0; i < lines.length; i++) {
    const { a: p, b: q } = lines[i];
    const dx = q[0] - p[0], dy = q[1] - p[1];
    const len2 = dx * dx + dy * dy;
    if (len2 <= eps * eps) continue;
    const len = Math.sqrt(len2);
    for (let j = 0; j < lines.length; j++) {
      if (j === i) continue;
      const { a: r, b: s } = lines[j];
      const ex = s[0] - r[0], ey = s[1] - r[1];
      const den = dx * ey - dy * ex;
      // Endpoints of j lying on i (T-junctions, collinear overlaps).
      for (const e of [r, s]) {
        const t = ((e[0] - p[0]) * dx + (e[1] - p[1]) * dy) / len2;
        const dist = Math.abs((e[0] - p[0]) * dy - (e[1] - p[1]) * dx) / len;
        if (dist <= eps && t > 0 && t < 1) cuts[i].push(t);
      }
      if (Math.abs(den) <= 1e-15 * len * Math.hypot(ex, ey)) continue; // parallel
      const t = ((r[0] - p[0]) * ey - (r[1] - p[1]) * ex) / den;
      const u = ((r[0] - p[0]) * dy - (r[1] - p[1]) * dx) / den;
      const tolT = eps / len, tolU = eps / Math.hypot(ex, ey);
      if (t > tolT && t < 1 - tolT && u >= -tolU && u <= 1 + tolU) cuts[i].push(t);
    }
  }

  const pieces = new Map<string, { u: number; v: number; asg: Assignment; angle: number | null; from: number }>();
  for (let i = 0; i < lines.length; i++) {
    const { a: p, b: q, assignment } = lines[i];
    const angle = lines[i].foldAngle === undefined ? defaultAngle(assignment) : lines[i].foldAngle!;
    const ts = cuts[i].sort((x, y) => x - y);
    let prev = vertexAt(p[0], p[1]);
    for (let k = 1; k < ts.length; k++) {
      const t = ts[k];
      const v = k === ts.length - 1 ? vertexAt(q[0], q[1]) : vertexAt(p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]));
      if (v !== prev) {
        const key = prev < v ? `${prev},${v}` : `${v},${prev}`;
        const old = pieces.get(key);
        if (!old || rank(assignment) > rank(old.asg)) {
          pieces.set(key, { u: prev, v, asg: assignment, angle, from: i });
        } else if (rank(assignment) === rank(old.asg) && (old.asg !== assignment || old.angle !== angle)) {
          throw new Error(`linesToFold: line ${i} (${assignment} ${angle}) overlaps line ${old.from} (${old.asg} ${old.angle})`);
        }
      }
      prev = v;
    }
  }

  const round = (x: number) => {
    const r = Number(x.toFixed(DECIMALS));
    return r === 0 ? 0 : r; // no -0 in the files
  };
  const edges = [...pieces.values()];
  return {
    file_spec: 1.2,
    file_creator: 'Origami XR (patterns/build.ts)',
    file_author: credit.author,
    file_title: credit.title,
    file_description: credit.description,
    file_classes: ['singleModel'],
    frame_classes: ['creasePattern', ...(credit.classes ?? [])],
    frame_attributes: ['2D'],
    vertices_coords: xs.map((x, i) => [round(x), round(ys[i])]),
    edges_vertices: edges.map((e) => [e.u, e.v] as [number, number]),
    edges_assignment: edges.map((e) => e.asg),
    edges_foldAngle: edges.map((e) => e.angle),
  };
}
