// The crease grab, pure (model arrays only): when the two hands hold nodes on either side of a crease, which
// crease that is, and which nodes each hand's grip holds so that turning the hands folds it (docs/decisions/crease-grab.md).
// Geometry is the model's rest state (internal frame, x–y: the flat crease pattern).
import { CREASE_FOLD, type OrigamiModel } from '../model/types.ts';

/** Relative tolerance (of the crease's length) for "on the crease line" and "within the crease segment". */
const ON_LINE = 1e-6;

/** Signed distance of rest node n from the line through crease c's hinge (j–k), in units of the hinge length. */
export function sideOfCrease(model: OrigamiModel, c: number, n: number): number {
  const r = model.restPositions;
  const j = model.creases[4 * c + 1];
  const k = model.creases[4 * c + 2];
  const ax = r[3 * j], ay = r[3 * j + 1];
  const dx = r[3 * k] - ax, dy = r[3 * k + 1] - ay;
  const l2 = dx * dx + dy * dy;
  if (l2 === 0) return 0;
  return (dx * (r[3 * n + 1] - ay) - dy * (r[3 * n] - ax)) / l2;
}

/** Distance (rest, internal units) of node n from crease c's hinge segment. */
function segmentDistance(model: OrigamiModel, c: number, n: number): number {
  const r = model.restPositions;
  const j = model.creases[4 * c + 1];
  const k = model.creases[4 * c + 2];
  const ax = r[3 * j], ay = r[3 * j + 1];
  const dx = r[3 * k] - ax, dy = r[3 * k + 1] - ay;
  const px = r[3 * n] - ax, py = r[3 * n + 1] - ay;
  const l2 = dx * dx + dy * dy;
  const t = l2 > 0 ? Math.max(0, Math.min(1, (px * dx + py * dy) / l2)) : 0;
  return Math.hypot(px - t * dx, py - t * dy);
}

/** Whether the path from rest node a to b crosses crease c's hinge segment (ends included), a and b strictly either side. */
function crosses(model: OrigamiModel, c: number, a: number, b: number): boolean {
  const sa = sideOfCrease(model, c, a);
  const sb = sideOfCrease(model, c, b);
  if (!(Math.abs(sa) > ON_LINE && Math.abs(sb) > ON_LINE && Math.sign(sa) !== Math.sign(sb))) return false;
  // Where a → b meets the line, as a fraction along the hinge j → k: inside [0, 1] or it passes beside the crease.
  const t = sa / (sa - sb);
  const r = model.restPositions;
  const j = model.creases[4 * c + 1];
  const k = model.creases[4 * c + 2];
  const px = r[3 * a] + t * (r[3 * b] - r[3 * a]) - r[3 * j];
  const py = r[3 * a + 1] + t * (r[3 * b + 1] - r[3 * a + 1]) - r[3 * j + 1];
  const dx = r[3 * k] - r[3 * j], dy = r[3 * k + 1] - r[3 * j + 1];
  const u = (px * dx + py * dy) / (dx * dx + dy * dy);
  return u >= -ON_LINE && u <= 1 + ON_LINE;
}

/**
 * The one M/V crease line between rest nodes a and b: the path a → b crosses its hinge segment, a and b strictly
 * either side (the segment nearest both when pieces of one straight crease qualify). −1 when the path crosses no
 * M/V crease, or more than one crease line (hands far apart hold the sheet, they do not fold one crease).
 */
export function separatingCrease(model: OrigamiModel, a: number, b: number): number {
  if (!(a >= 0 && a < model.nodeCount && b >= 0 && b < model.nodeCount)) {
    throw new Error(`crease grab: nodes must be in 0 … ${model.nodeCount - 1}, got ${a} and ${b}`);
  }
  let best = -1;
  let bestScore = Infinity;
  for (let c = 0; c < model.creaseCount; c++) {
    if (model.creaseKind[c] !== CREASE_FOLD || !crosses(model, c, a, b)) continue;
    const score = segmentDistance(model, c, a) + segmentDistance(model, c, b);
    if (score < bestScore) {
      bestScore = score;
      best = c;
    }
  }
  if (best < 0) return -1;
  for (let c = 0; c < model.creaseCount; c++) {
    if (c === best || model.creaseKind[c] !== CREASE_FOLD || !crosses(model, c, a, b)) continue;
    const onBestLine = (n: number) => Math.abs(sideOfCrease(model, best, n)) <= ON_LINE;
    if (!onBestLine(model.creases[4 * c + 1]) || !onBestLine(model.creases[4 * c + 2])) return -1;
  }
  return best;
}

/**
 * The nodes a grip at `node` holds besides itself: the corners of the triangles around it that lie strictly on its
 * side of crease c's line (the hinge stays free to turn). Writes them to `out`, returns how many.
 */
export function gripPatch(model: OrigamiModel, node: number, c: number, out: Int32Array): number {
  const side = Math.sign(sideOfCrease(model, c, node));
  let n = 0;
  for (let e = model.nodeFaceStart[node]; e < model.nodeFaceStart[node + 1]; e++) {
    const f = Math.floor(model.nodeFaces[e] / 3);
    for (let corner = 0; corner < 3; corner++) {
      const m = model.faces[3 * f + corner];
      if (m === node || side === 0) continue;
      const s = sideOfCrease(model, c, m);
      if (Math.abs(s) <= ON_LINE || Math.sign(s) !== side) continue;
      let seen = false;
      for (let q = 0; q < n; q++) if (out[q] === m) seen = true;
      if (!seen && n < out.length) out[n++] = m;
    }
  }
  return n;
}
