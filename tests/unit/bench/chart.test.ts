// bench/chart.ts layout: every legend line (and the title) lies inside the SVG's viewBox, measured with an
// independent oracle (Adobe's Helvetica metrics, 15 % wider for DejaVu Sans, the usual Linux sans-serif), and every
// plotted point carries a marker at the polyline's vertex.
import { describe, expect, it } from 'vitest';
import { lineChart, wrapText } from '../../../bench/chart.ts';

/** Helvetica advance widths, 1/1000 em, for ASCII 32–126 (Adobe's AFM); anything else counts a full em. */
const HELVETICA = [
  278, 278, 355, 556, 556, 889, 667, 191, 333, 333, 389, 584, 278, 333, 278, 278, 556, 556, 556, 556, 556, 556, 556, 556,
  556, 556, 278, 278, 584, 584, 584, 556, 1015, 667, 667, 722, 722, 667, 611, 778, 722, 278, 500, 667, 556, 833, 722,
  778, 667, 778, 722, 667, 611, 722, 667, 944, 667, 667, 611, 278, 278, 278, 469, 556, 333, 556, 556, 500, 556, 556, 278,
  556, 556, 222, 222, 500, 222, 833, 556, 556, 556, 556, 333, 500, 278, 556, 500, 722, 500, 500, 500, 334, 260, 334, 584,
];

function oracleWidth(s: string, size: number): number {
  let em = 0;
  for (const ch of s) {
    const c = ch.codePointAt(0)!;
    em += c >= 32 && c <= 126 ? HELVETICA[c - 32] / 1000 : 1;
  }
  return 1.15 * em * size;
}

function unesc(s: string): string {
  return s.replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&amp;/g, '&');
}

function viewBox(svg: string): { w: number; h: number } {
  const m = /viewBox="0 0 ([\d.]+) ([\d.]+)"/.exec(svg);
  if (!m) throw new Error('no viewBox');
  return { w: Number(m[1]), h: Number(m[2]) };
}

const RENDERER = 'ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)';
const LABELS = [
  'paper explicit, ζ 0.45 [cpu-f64]',
  'FIRE, Gershgorin masses, dt_max 1 [cpu-f64]',
  `paper explicit, ζ 0.45 [gpu-f32 (${RENDERER})]`,
  `FIRE, Gershgorin masses, dt_max 1, axial ζ 0.3 [gpu-f32 (${RENDERER})]`,
  `heavy ball β 0.99, Gershgorin masses, dt 1 [gpu-f32 (${RENDERER})]`,
  'WWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWWW', // one word, too wide
];

function chart(labels: readonly string[], width?: number) {
  const series = labels.map((label, t) => ({
    label,
    // t + 2 points, one skipped (non-positive) so markers follow the plotted points, not the input.
    points: [...Array.from({ length: t + 2 }, (_, k) => [10 ** k, 10 ** -(k + t / 3)] as const), [0, 1] as const],
  }));
  return { series, svg: lineChart({ title: 'miura10-default: error vs wall time', xLabel: 'x', yLabel: 'y', series, width }) };
}

describe('lineChart legend', () => {
  for (const [what, labels, width] of [
    ['long GPU labels, one column', LABELS, undefined],
    ['short labels, two columns', ['cpu', 'gpu', 'legacy', 'fire', 'heavy ball'], undefined],
    ['a narrow chart', LABELS.slice(0, 3), 360],
  ] as const) {
    it(`${what}: every legend line and the title inside the viewBox`, () => {
      const { svg } = chart(labels, width);
      const box = viewBox(svg);
      const texts = [...svg.matchAll(/<text class="legend" x="([\d.]+)" y="([\d.]+)"[^>]*>([^<]*)<\/text>/g)];
      // Every label's words are all there, in order, across its lines.
      const shown = texts.map((m) => unesc(m[3]));
      expect(shown.join('').replace(/ /g, '')).toBe(labels.join('').replace(/ /g, ''));
      for (const m of texts) {
        const x = Number(m[1]), y = Number(m[2]), w = oracleWidth(unesc(m[3]), 12);
        expect(x, m[3]).toBeGreaterThanOrEqual(0);
        expect(x + w, m[3]).toBeLessThanOrEqual(box.w);
        // dominant-baseline middle: the glyphs reach about 0.6 em above and below y.
        expect(y - 7.2).toBeGreaterThanOrEqual(0);
        expect(y + 7.2).toBeLessThanOrEqual(box.h);
      }
      const title = /<text x="([\d.]+)" y="20" text-anchor="middle" font-size="14">([^<]*)<\/text>/.exec(svg)!;
      const tw = oracleWidth(unesc(title[2]), 14);
      expect(Number(title[1]) - tw / 2).toBeGreaterThanOrEqual(0);
      expect(Number(title[1]) + tw / 2).toBeLessThanOrEqual(box.w);
    });
  }

  it('legend lines never overlap one another', () => {
    const { svg } = chart(LABELS);
    const ys = [...svg.matchAll(/<text class="legend" x="[\d.]+" y="([\d.]+)"/g)].map((m) => Number(m[1]));
    const sorted = [...ys].sort((a, b) => a - b);
    for (let i = 1; i < sorted.length; i++) expect(sorted[i] - sorted[i - 1]).toBeGreaterThanOrEqual(14);
  });
});

describe('lineChart markers', () => {
  it('one marker per plotted point of each series, centred on the polyline vertex', () => {
    const { series, svg } = chart(LABELS.slice(0, 5));
    const lines = [...svg.matchAll(/<polyline [^>]*points="([^"]*)"/g)].map((m) => m[1].split(' ').map((p) => p.split(',').map(Number)));
    series.forEach((s, t) => {
      const group = new RegExp(`<g class="markers" data-series="${t}"[^>]*>([\\s\\S]*?)</g>`).exec(svg);
      expect(group, `series ${t}`).not.toBeNull();
      const marks = [...group![1].matchAll(/class="marker" ([^/]*)\/>/g)].map((m) => m[1]);
      // Every input point but the skipped (0, 1).
      expect(marks).toHaveLength(s.points.length - 1);
      marks.forEach((attrs, k) => {
        const num = (re: RegExp) => Number(re.exec(attrs)![1]);
        // Centre from the shape: circle cx/cy, square x + r, polygons the mean of their vertices' extremes.
        let c: [number, number];
        if (attrs.startsWith('cx')) c = [num(/cx="([-\d.]+)"/), num(/cy="([-\d.]+)"/)];
        else if (attrs.startsWith('x=')) c = [num(/x="([-\d.]+)"/) + num(/width="([-\d.]+)"/) / 2, num(/y="([-\d.]+)"/) + num(/height="([-\d.]+)"/) / 2];
        else {
          const v = /points="([^"]*)"/.exec(attrs)![1].split(' ').map((p) => p.split(',').map(Number));
          const xs = v.map((p) => p[0]), ys = v.map((p) => p[1]);
          c = [(Math.min(...xs) + Math.max(...xs)) / 2, ys.length === 3 ? v[0][1] + (1.2 * 2.6) : (Math.min(...ys) + Math.max(...ys)) / 2];
        }
        // Rounded to 0.1 px on both sides.
        expect(Math.abs(c[0] - lines[t][k][0])).toBeLessThan(0.2);
        expect(Math.abs(c[1] - lines[t][k][1])).toBeLessThan(0.2);
      });
    });
  });
});

describe('wrapText', () => {
  it('keeps words whole where they fit and never loses a character', () => {
    const text = `heavy ball β 0.99, Gershgorin masses, dt 1 [gpu-f32 (${RENDERER})]`;
    const lines = wrapText(text, 200);
    expect(lines.length).toBeGreaterThan(1);
    expect(lines.join(' ')).toBe(text);
  });
});
