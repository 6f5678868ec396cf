// The crease pattern as SVG in the conventions the importer (app/fold/svg.ts) reads: stroke colour is the
// assignment (black B, red M, blue V, green C, yellow F and J, magenta U) and stroke opacity is |fold angle|/180
// for M and V. SVG's y axis points down, the FOLD frame's up: we write (x, −y), as the importer reads it back.
import type { Assignment, CreasePattern } from '../fold/types.ts';

export const SVG_STROKE: Record<Assignment, string> = {
  B: '#000000',
  M: '#ff0000',
  V: '#0000ff',
  C: '#00ff00',
  F: '#ffff00',
  J: '#ffff00',
  U: '#ff00ff',
};

/** Draw order: faint facets first, boundary last, so the lines a person cares about sit on top. */
export const SVG_DRAW_ORDER: readonly Assignment[] = ['J', 'F', 'U', 'C', 'V', 'M', 'B'];

export interface CreasePatternSvgOptions {
  /** Leave out F/J lines (the triangulation the importer adds again). Default false. */
  omitFacets?: boolean;
}

/** SVG user units of a pattern drawn y-flipped: the view box (with a 2 % margin) and a stroke width to match. */
export function creasePatternViewBox(cp: CreasePattern, what = 'SVG export'): { viewBox: [number, number, number, number]; stroke: number } {
  const v = cp.vertices_coords;
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (let i = 0; i < v.length; i++) {
    const x = v[i][0];
    const y = -v[i][1];
    if (!Number.isFinite(x) || !Number.isFinite(y)) throw new Error(`${what}: vertices_coords[${i}] is not finite`);
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
  }
  if (v.length === 0) throw new Error(`${what}: the pattern has no vertices`);
  const size = Math.max(maxX - minX, maxY - minY) || 1;
  const margin = size * 0.02;
  return { viewBox: [minX - margin, minY - margin, maxX - minX + 2 * margin, maxY - minY + 2 * margin], stroke: size / 400 };
}

export function creasePatternToSvg(cp: CreasePattern, opts: CreasePatternSvgOptions = {}): string {
  const v = cp.vertices_coords;
  const { viewBox, stroke } = creasePatternViewBox(cp);
  const byType = new Map<Assignment, string[]>();
  cp.edges_vertices.forEach(([a, b], i) => {
    const asg = cp.edges_assignment[i];
    if (opts.omitFacets && (asg === 'F' || asg === 'J')) return;
    const pa = v[a];
    const pb = v[b];
    if (!pa || !pb) throw new Error(`SVG export: edges_vertices[${i}] names a missing vertex (${a}, ${b})`);
    let attrs = `x1="${n(pa[0])}" y1="${n(-pa[1])}" x2="${n(pb[0])}" y2="${n(-pb[1])}"`;
    if (asg === 'M' || asg === 'V') {
      const angle = cp.edges_foldAngle[i];
      const opacity = angle === null || !Number.isFinite(angle) ? 1 : Math.min(1, Math.abs(angle) / 180);
      if (opacity < 1) attrs += ` stroke-opacity="${n(opacity)}"`;
    }
    let list = byType.get(asg);
    if (!list) byType.set(asg, (list = []));
    list.push(`    <line ${attrs}/>`);
  });
  const vb = viewBox.map(n).join(' ');
  const out = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${vb}">`,
    `  <title>${escapeXml(cp.file_title ?? cp.frame_title ?? 'crease pattern')} (Origami XR)</title>`,
  ];
  for (const asg of SVG_DRAW_ORDER) {
    const lines = byType.get(asg);
    if (!lines) continue;
    out.push(`  <g stroke="${SVG_STROKE[asg]}" stroke-width="${n(stroke)}" fill="none" stroke-linecap="round">`);
    for (const l of lines) out.push(l); // one per edge: never spread into a call (argument-count limit)
    out.push('  </g>');
  }
  out.push('</svg>');
  return out.join('\n') + '\n';
}

/** Full double precision: the importer should get back exactly the coordinates we had. */
function n(x: number): string {
  return Object.is(x, -0) ? '0' : String(x);
}

function escapeXml(s: string): string {
  return s.replace(/[<>&"]/g, (c) => ({ '<': '&lt;', '>': '&gt;', '&': '&amp;', '"': '&quot;' })[c]!);
}
