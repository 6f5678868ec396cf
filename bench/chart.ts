// A tiny dependency-free SVG line chart: log–log axes with decade ticks, one polyline per series, a legend.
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
  height?: number;
  /** Horizontal guide lines (e.g. error thresholds), drawn thin and grey. */
  yGuides?: readonly number[];
}

/** Colour-blind-safe palette (Okabe & Ito 2008), then repeats with dashes. */
const COLORS = ['#0072B2', '#D55E00', '#009E73', '#CC79A7', '#E69F00', '#56B4E9', '#000000', '#F0E442'];

export function lineChart(opts: ChartOptions): string {
  const width = opts.width ?? 720, height = opts.height ?? 440;
  const margin = { left: 70, right: 20, top: 36, bottom: 52 };
  const legendLine = 18;
  const legendHeight = legendLine * opts.series.length + 8;
  const plotW = width - margin.left - margin.right;
  const plotH = height - margin.top - margin.bottom - legendHeight;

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
  // Series.
  usable.forEach((pts, t) => {
    const s = opts.series[t];
    const color = COLORS[t % COLORS.length];
    const dash = s.dashed || t >= COLORS.length ? ' stroke-dasharray="6 4"' : '';
    if (pts.length > 0) {
      const d = pts.map(([x, y]) => `${px(x).toFixed(1)},${py(y).toFixed(1)}`).join(' ');
      out.push(`<polyline fill="none" stroke="${color}" stroke-width="1.8"${dash} points="${d}"/>`);
    }
    const ly = height - legendHeight + t * legendLine + 8;
    out.push(`<line x1="${margin.left}" y1="${ly}" x2="${margin.left + 28}" y2="${ly}" stroke="${color}" stroke-width="2"${dash}/>`);
    out.push(`<text x="${margin.left + 36}" y="${ly}" dominant-baseline="middle">${esc(s.label)}</text>`);
  });
  out.push('</svg>');
  return out.join('\n') + '\n';
}

function decade(d: number): string {
  if (d >= 0 && d <= 3) return String(10 ** d);
  return `1e${d}`;
}

function esc(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}
