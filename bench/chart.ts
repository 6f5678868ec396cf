// A tiny dependency-free SVG line chart: log–log axes with decade ticks, one polyline per series with a marker on
// every point, and a legend laid out inside the frame below the axes (text widths estimated, long labels wrapped).
// Enough for "error vs time" plots in docs; not a plotting library.

export interface ChartSeries {
  label: string;
  /** [x, y] pairs; points with a non-positive or non-finite coordinate are skipped (log axes). */
  points: readonly (readonly [number, number])[];
  /** Dashed line (e.g. a reference or a run that hit its budget). */
  dashed?: boolean;
}

export interface ChartOptions {
  title: string;
  xLabel: string;
  yLabel: string;
  series: readonly ChartSeries[];
  width?: number;
  /** Height of the axes part; the legend adds its own height below. */
  height?: number;
  /** Horizontal guide lines (e.g. error thresholds), drawn thin and grey. */
  yGuides?: readonly number[];
}

/** Colour-blind-safe palette (Okabe & Ito 2008), then repeats with dashes. */
const COLORS = ['#0072B2', '#D55E00', '#009E73', '#CC79A7', '#E69F00', '#56B4E9', '#000000', '#F0E442'];

/** Legend text size, px, and the height of one legend line. */
const LEGEND_FONT = 12;
const LEGEND_LINE = 15;
/** Legend entry: swatch (line and marker) width, then a gap before the text. */
const SWATCH = 28, SWATCH_GAP = 8;
/** Clear space kept inside the frame's edges. */
const PAD = 10;

export function lineChart(opts: ChartOptions): string {
  const width = opts.width ?? 720, plotHeight = opts.height ?? 440;
  const margin = { left: 70, right: 20, top: 36, bottom: 52 };
  const legend = layoutLegend(opts.series.map((s) => s.label), width - 2 * PAD);
  // The legend sits below the axes, inside the frame: the image grows by the legend's height.
  const height = plotHeight + legend.height;
  const plotW = width - margin.left - margin.right;
  const plotH = plotHeight - margin.top - margin.bottom;

  const usable = opts.series.map((s) =>
    s.points.filter(([x, y]) => x > 0 && y > 0 && Number.isFinite(x) && Number.isFinite(y)),
  );
  let xMin = Infinity, xMax = -Infinity, yMin = Infinity, yMax = -Infinity;
  for (const pts of usable) {
    for (const [x, y] of pts) {
      xMin = Math.min(xMin, x); xMax = Math.max(xMax, x);
      yMin = Math.min(yMin, y); yMax = Math.max(yMax, y);
    }
  }
  for (const g of opts.yGuides ?? []) if (g > 0) { yMin = Math.min(yMin, g); yMax = Math.max(yMax, g); }
  if (!Number.isFinite(xMin)) { xMin = 1; xMax = 10; yMin = 1; yMax = 10; }
  // Whole decades, at least one wide.
  const lx0 = Math.floor(Math.log10(xMin)), lx1 = Math.max(Math.ceil(Math.log10(xMax)), lx0 + 1);
  const ly0 = Math.floor(Math.log10(yMin)), ly1 = Math.max(Math.ceil(Math.log10(yMax)), ly0 + 1);
  const px = (x: number) => margin.left + ((Math.log10(x) - lx0) / (lx1 - lx0)) * plotW;
  const py = (y: number) => margin.top + (1 - (Math.log10(y) - ly0) / (ly1 - ly0)) * plotH;

  const out: string[] = [];
  out.push(
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" ` +
      `font-family="sans-serif" font-size="12">`,
    `<rect width="${width}" height="${height}" fill="white"/>`,
    `<text x="${width / 2}" y="20" text-anchor="middle" font-size="14">${esc(opts.title)}</text>`,
  );
  // Grid and decade labels.
  for (let d = lx0; d <= lx1; d++) {
    const x = px(10 ** d).toFixed(1);
    out.push(`<line x1="${x}" y1="${margin.top}" x2="${x}" y2="${margin.top + plotH}" stroke="#ddd"/>`);
    out.push(`<text x="${x}" y="${margin.top + plotH + 16}" text-anchor="middle">${decade(d)}</text>`);
  }
  for (let d = ly0; d <= ly1; d++) {
    const y = py(10 ** d).toFixed(1);
    out.push(`<line x1="${margin.left}" y1="${y}" x2="${margin.left + plotW}" y2="${y}" stroke="#ddd"/>`);
    out.push(`<text x="${margin.left - 6}" y="${y}" text-anchor="end" dominant-baseline="middle">${decade(d)}</text>`);
  }
  for (const g of opts.yGuides ?? []) {
    if (!(g > 0)) continue;
    const y = py(g).toFixed(1);
    out.push(`<line x1="${margin.left}" y1="${y}" x2="${margin.left + plotW}" y2="${y}" stroke="#999" stroke-dasharray="2 3"/>`);
  }
  out.push(`<rect x="${margin.left}" y="${margin.top}" width="${plotW}" height="${plotH}" fill="none" stroke="#333"/>`);
  out.push(`<text x="${margin.left + plotW / 2}" y="${margin.top + plotH + 36}" text-anchor="middle">${esc(opts.xLabel)}</text>`);
  out.push(
    `<text transform="translate(16 ${margin.top + plotH / 2}) rotate(-90)" text-anchor="middle">${esc(opts.yLabel)}</text>`,
  );
  // Series: the line, then a marker on every data point (shape by series, so they read apart without colour).
  usable.forEach((pts, t) => {
    const s = opts.series[t];
    const color = COLORS[t % COLORS.length];
    const dash = s.dashed || t >= COLORS.length ? ' stroke-dasharray="6 4"' : '';
    if (pts.length > 0) {
      const d = pts.map(([x, y]) => `${px(x).toFixed(1)},${py(y).toFixed(1)}`).join(' ');
      out.push(`<polyline fill="none" stroke="${color}" stroke-width="1.8"${dash} points="${d}"/>`);
    }
    out.push(`<g class="markers" data-series="${t}" fill="${color}">`);
    for (const [x, y] of pts) out.push(marker(t, px(x), py(y)));
    out.push('</g>');
    const e = legend.entries[t];
    const x0 = PAD + e.x, ly = plotHeight + e.y + LEGEND_LINE / 2;
    out.push(`<line x1="${x0}" y1="${ly}" x2="${x0 + SWATCH}" y2="${ly}" stroke="${color}" stroke-width="2"${dash}/>`);
    out.push(`<g fill="${color}">${marker(t, x0 + SWATCH / 2, ly)}</g>`);
    e.lines.forEach((line, k) => {
      out.push(`<text class="legend" x="${x0 + SWATCH + SWATCH_GAP}" y="${ly + k * LEGEND_LINE}" dominant-baseline="middle">${esc(line)}</text>`);
    });
  });
  out.push('</svg>');
  return out.join('\n') + '\n';
}

/** Marker of series `t` centred on (x, y): circle, square, triangle, diamond, in turn. */
function marker(t: number, x: number, y: number): string {
  const r = 2.6, f = (v: number) => v.toFixed(1);
  switch (t % 4) {
    case 0: return `<circle class="marker" cx="${f(x)}" cy="${f(y)}" r="${r}"/>`;
    case 1: return `<rect class="marker" x="${f(x - r)}" y="${f(y - r)}" width="${2 * r}" height="${2 * r}"/>`;
    case 2: return `<polygon class="marker" points="${f(x)},${f(y - 1.2 * r)} ${f(x + 1.2 * r)},${f(y + r)} ${f(x - 1.2 * r)},${f(y + r)}"/>`;
    default: return `<polygon class="marker" points="${f(x)},${f(y - 1.3 * r)} ${f(x + 1.3 * r)},${f(y)} ${f(x)},${f(y + 1.3 * r)} ${f(x - 1.3 * r)},${f(y)}"/>`;
  }
}

/**
 * Approximate advance width of `s` in px at `size` px in a sans-serif face: per-character classes at about the
 * widths of DejaVu Sans (the usual Linux sans-serif, wider than Helvetica and Arial), rounded up, so the text a
 * viewer renders is no wider than this.
 */
export function textWidth(s: string, size = LEGEND_FONT): number {
  let em = 0;
  for (const ch of s) {
    if (' .,:;\'|!ijl'.includes(ch)) em += 0.33;
    else if ('()[]{}ftr-/'.includes(ch)) em += 0.42;
    else if ('mwMW%@—'.includes(ch)) em += 1.1;
    else if (/[A-Z]/.test(ch)) em += 0.78;
    else if (/[a-z0-9]/.test(ch)) em += 0.65;
    else em += 0.85; // other symbols and non-ASCII (ζ, β, ×, …)
  }
  return em * size;
}

/**
 * Wraps `text` at spaces (a single word too long for the width is cut) into lines no wider than `max` px.
 */
export function wrapText(text: string, max: number, size = LEGEND_FONT): string[] {
  const lines: string[] = [];
  let line = '';
  for (const word of text.split(' ')) {
    const next = line ? `${line} ${word}` : word;
    if (textWidth(next, size) <= max) { line = next; continue; }
    if (line) lines.push(line);
    line = word;
    // A word wider than a whole line: cut it.
    while (textWidth(line, size) > max && line.length > 1) {
      let k = line.length - 1;
      while (k > 1 && textWidth(line.slice(0, k), size) > max) k--;
      lines.push(line.slice(0, k));
      line = line.slice(k);
    }
  }
  if (line || lines.length === 0) lines.push(line);
  return lines;
}

export interface LegendLayout {
  /** Per entry: offset of its swatch from the legend's top left, and its text lines. */
  entries: { x: number; y: number; lines: string[] }[];
  height: number;
}

/**
 * Legend entries in two columns when every label fits in half of `width` (px), else one column, long labels
 * wrapped to the width: rows take the height of their taller entry.
 */
export function layoutLegend(labels: readonly string[], width: number, size = LEGEND_FONT): LegendLayout {
  const text = (w: number) => w - SWATCH - SWATCH_GAP;
  const colGap = 16;
  const half = (width - colGap) / 2;
  const cols = labels.length > 1 && labels.every((l) => textWidth(l, size) <= text(half)) ? 2 : 1;
  const colW = cols === 2 ? half : width;
  const entries: LegendLayout['entries'] = [];
  let y = 4;
  for (let i = 0; i < labels.length; i += cols) {
    let rowLines = 1;
    for (let c = 0; c < cols && i + c < labels.length; c++) {
      const lines = wrapText(labels[i + c], text(colW), size);
      entries.push({ x: c * (colW + colGap), y, lines });
      rowLines = Math.max(rowLines, lines.length);
    }
    y += rowLines * LEGEND_LINE + 3;
  }
  return { entries, height: labels.length ? y + 6 : 0 };
}

function decade(d: number): string {
  if (d >= 0 && d <= 3) return String(10 ** d);
  return `1e${d}`;
}

function esc(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}
