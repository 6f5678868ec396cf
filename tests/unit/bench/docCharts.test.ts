// bench/docCharts.ts: the doc charts plot what the saved results say, one series per case or parameter.
import { describe, expect, it } from 'vitest';
import { dampingOvershootChart, dampingTimeChart, stressDtChart } from '../../../bench/docCharts.ts';

const polylines = (svg: string) => [...svg.matchAll(/<polyline [^>]*points="([^"]*)"/g)].map((m) => m[1].split(' '));
const legend = (svg: string) => [...svg.matchAll(/<text class="legend"[^>]*>([^<]*)<\/text>/g)].map((m) => m[1]);

describe('doc charts', () => {
  const damping = [
    { c: { name: 'a' }, rows: [{ zeta: 0.1, dt: 0.01, steps1e2: 100, steps1e3: 200, overshoot: 0.02 }, { zeta: 0.45, dt: 0.01, steps1e2: 300, steps1e3: null, overshoot: null }] },
    { c: { name: 'b' }, rows: [{ zeta: 0.1, dt: 0.02, steps1e2: 50, steps1e3: 80, overshoot: 0.005 }] },
  ];
  it('damping time: a series per case and threshold, rows that never got there left out', () => {
    const svg = dampingTimeChart(damping);
    expect(legend(svg)).toEqual(['a: to 1e-2', 'a: to 1e-3', 'b: to 1e-2', 'b: to 1e-3']);
    expect(polylines(svg).map((p) => p.length)).toEqual([2, 1, 1, 1]);
  });
  it('damping overshoot: a series per case with the 1e-2 guide', () => {
    const svg = dampingOvershootChart(damping);
    expect(legend(svg)).toEqual(['a', 'b']);
    expect(polylines(svg).map((p) => p.length)).toEqual([1, 1]);
    expect(svg).toContain('stroke-dasharray="2 3"');
  });
  it('stress: one series per single-parameter sweep; corners and kFace 0 left out; bad labels named', () => {
    const svg = stressDtChart([
      { material: 'EA=1', stable: 1.4 }, { material: 'EA=100', stable: 1.6 }, { material: 'kFace=0', stable: 1.59 },
      { material: 'kFace=5', stable: 1.5 }, { material: 'EA=1,kFace=5', stable: 1.38 },
    ]);
    expect(legend(svg)).toEqual(['EA swept', 'kFace swept']);
    expect(polylines(svg).map((p) => p.length)).toEqual([2, 1]);
    expect(() => stressDtChart([{ material: 'EA', stable: 1 }])).toThrow(/"EA" is not name=value/);
  });
});
