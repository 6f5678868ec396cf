// A small SVG picture of a crease pattern for the example picker: mountains red, valleys blue, border black, cuts
// green (facet, triangulation and undriven lines left out). Coordinates are rounded to a 200-unit grid and the
// lines chained into simplified polylines, so a 10k-edge pattern still makes a file of a few kB.
import type { Assignment, CreasePattern } from '../app/fold/types.ts';

/** Longer side of the drawing, in SVG units (shown at ~100 px: a unit is half a pixel). */
export const THUMB_GRID = 200;
const MARGIN = 4;
const DRAWN: readonly [Assignment, string, number][] = [
  ['C', '#1a9a1a', 1.6],
  ['V', '#1f4fe0', 1.6],
  ['M', '#e0201f', 1.6],
  ['B', '#000', 2.4],
];
/** Polyline points closer than this (SVG units) to the line through their neighbours are dropped. */
const SIMPLIFY = 0.6;

type P = [number, number];

export function thumbnailSvg(cp: CreasePattern): string {
  const v = cp.vertices_coords;
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const [x, y] of v) {
    minX = Math.min(minX, x);
    maxX = Math.max(maxX, x);
    minY = Math.min(minY, -y);
    maxY = Math.max(maxY, -y);
  }
  const size = Math.max(maxX - minX, maxY - minY) || 1;
  const k = (THUMB_GRID - 2 * MARGIN) / size;
  // SVG's y points down, the pattern's up.
  const pt = (i: number): P => [Math.round((v[i][0] - minX) * k) + MARGIN, Math.round((-v[i][1] - minY) * k) + MARGIN];
  const w = Math.round((maxX - minX) * k) + 2 * MARGIN;
  const h = Math.round((maxY - minY) * k) + 2 * MARGIN;
  const out = [`<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${w} ${h}" width="${w}" height="${h}">`];
  out.push(`<rect width="${w}" height="${h}" fill="#fff"/>`);
  for (const [asg, colour, width] of DRAWN) {
    const segs: [P, P][] = [];
    cp.edges_vertices.forEach(([a, b], e) => {
      if (cp.edges_assignment[e] === asg) segs.push([pt(a), pt(b)]);
    });
    const d = polylines(segs).map(simplify).map(pathData).join('');
    if (d) out.push(`<path d="${d}" stroke="${colour}" stroke-width="${width}" fill="none" stroke-linecap="round" stroke-linejoin="round"/>`);
  }
  out.push('</svg>');
  return out.join('\n') + '\n';
}

/** Segments (deduplicated, zero-length ones dropped) chained into polylines through points of degree 2. */
function polylines(segs: [P, P][]): P[][] {
  const key = (p: P) => `${p[0]},${p[1]}`;
  const adj = new Map<string, { p: P; next: string[] }>();
  const seen = new Set<string>();
  for (const [a, b] of segs) {
    const ka = key(a), kb = key(b);
    if (ka === kb) continue;
    const ek = ka < kb ? `${ka} ${kb}` : `${kb} ${ka}`;
    if (seen.has(ek)) continue;
    seen.add(ek);
    if (!adj.has(ka)) adj.set(ka, { p: a, next: [] });
    if (!adj.has(kb)) adj.set(kb, { p: b, next: [] });
    adj.get(ka)!.next.push(kb);
    adj.get(kb)!.next.push(ka);
  }
  const used = new Set<string>();
  const edgeKey = (x: string, y: string) => (x < y ? `${x} ${y}` : `${y} ${x}`);
  const walk = (start: string, first: string): P[] => {
    const line: P[] = [adj.get(start)!.p];
    let prev = start, cur = first;
    used.add(edgeKey(prev, cur));
    for (;;) {
      line.push(adj.get(cur)!.p);
      const n = adj.get(cur)!.next;
      if (n.length !== 2) break;
      const nxt = n[0] === prev ? n[1] : n[0];
      if (used.has(edgeKey(cur, nxt))) break;
      used.add(edgeKey(cur, nxt));
      prev = cur;
      cur = nxt;
    }
    return line;
  };
  const out: P[][] = [];
  // Open chains from their ends first, then what is left (closed loops).
  const keys = [...adj.keys()].sort();
  for (const pass of [true, false]) {
    for (const k of keys) {
      const node = adj.get(k)!;
      if (pass && node.next.length === 2) continue;
      for (const n of node.next) if (!used.has(edgeKey(k, n))) out.push(walk(k, n));
    }
  }
  return out;
}

/** Drops points that lie within SIMPLIFY of the line between the kept point before and the next one. */
function simplify(line: P[]): P[] {
  if (line.length < 3) return line;
  const out: P[] = [line[0]];
  for (let i = 1; i < line.length - 1; i++) {
    const a = out[out.length - 1], b = line[i], c = line[i + 1];
    const dx = c[0] - a[0], dy = c[1] - a[1];
    const len = Math.hypot(dx, dy);
    const off = len === 0 ? Math.hypot(b[0] - a[0], b[1] - a[1]) : Math.abs(dx * (b[1] - a[1]) - dy * (b[0] - a[0])) / len;
    // Also keep a point the line turns back at (collinear, but not between its neighbours).
    const between = (b[0] - a[0]) * dx + (b[1] - a[1]) * dy >= 0 && (c[0] - b[0]) * dx + (c[1] - b[1]) * dy >= 0;
    if (off > SIMPLIFY || !between) out.push(b);
  }
  out.push(line[line.length - 1]);
  return out;
}

function pathData(line: P[]): string {
  let d = `M${line[0][0]} ${line[0][1]}`;
  for (let i = 1; i < line.length; i++) {
    const dx = line[i][0] - line[i - 1][0], dy = line[i][1] - line[i - 1][1];
    d += `${i === 1 ? 'l' : ' '}${dx} ${dy}`;
  }
  return d;
}
