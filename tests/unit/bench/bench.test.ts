// The pure parts of `npm run bench`: threshold detection, the SVG chart writer, the speedup rule, rates and the
// build-freshness decision. No timing is asserted anywhere: inputs are made-up numbers with known answers.
import { describe, expect, it } from 'vitest';
import { lineChart } from '../../../bench/chart.ts';
import { THRESHOLDS, thresholdsOf } from '../../../bench/cpu.ts';
import { buildIsFresh, isEmulatedRenderer } from '../../../bench/gpu.ts';
import type { BenchPoint, BenchSeries, CaseResult, Machine } from '../../../bench/run.ts';
import { markdown, speedup, speedupLine } from '../../../bench/run.ts';
import { ISSUE_FIGURES, type ScalingResult, rateRow, scalingChart, scalingMarkdown, stepsFor } from '../../../bench/scaling.ts';

const sample = (steps: number, error: number, ms = steps / 10, cpuMs: number | null = steps / 20) => ({ steps, ms, cpuMs, error });

describe('thresholdsOf', () => {
  it('takes the first sample from which the error stays below, not the first dip', () => {
    // Dips below 1e-2 at 100, climbs back at 150, stays below from 200; below 1e-3 only at the last sample.
    const s = [sample(50, 0.5), sample(100, 5e-3), sample(150, 2e-2), sample(200, 8e-3), sample(250, 4e-3), sample(300, 5e-4)];
    const t = thresholdsOf(s);
    expect(t.map((x) => x.tol)).toEqual([...THRESHOLDS]);
    expect(t[0]).toEqual({ tol: 1e-2, steps: 200, ms: 20, cpuMs: 10 });
    expect(t[1]).toEqual({ tol: 1e-3, steps: 300, ms: 30, cpuMs: 15 });
    expect(t[2]).toEqual({ tol: 1e-4, steps: null, ms: null, cpuMs: null });
  });

  it('counts an error equal to the tolerance as reached, keeps a null CPU time null', () => {
    const t = thresholdsOf([sample(10, 1), sample(20, 1e-2, 2, null)]);
    expect(t[0]).toEqual({ tol: 1e-2, steps: 20, ms: 2, cpuMs: null });
  });

  it('a run that ends above every tolerance reaches none', () => {
    expect(thresholdsOf([sample(10, 1e-6), sample(20, 1)]).every((x) => x.steps === null)).toBe(true);
  });
});

/** Tag balance of an SVG (no DOM in node): every opened element closes in order; returns element names seen. */
function checkXml(svg: string): string[] {
  const stack: string[] = [];
  const seen: string[] = [];
  const re = /<(\/?)([a-zA-Z]+)((?:\s+[\w:-]+="[^"<]*")*)\s*(\/?)>/g;
  let last = 0;
  for (let m = re.exec(svg); m; m = re.exec(svg)) {
    const between = svg.slice(last, m.index);
    if (between.includes('<') || between.includes('>')) throw new Error(`stray markup before offset ${m.index}`);
    last = re.lastIndex;
    const [, close, name, , self] = m;
    if (close) {
      if (stack.pop() !== name) throw new Error(`</${name}> closes the wrong element`);
    } else {
      seen.push(name);
      if (!self) stack.push(name);
    }
  }
  if (stack.length) throw new Error(`unclosed: ${stack.join(', ')}`);
  if (/[<>]/.test(svg.slice(last))) throw new Error('stray markup at the end');
  return seen;
}

function polylines(svg: string): [number, number][][] {
  return [...svg.matchAll(/<polyline [^>]*points="([^"]*)"/g)].map((m) =>
    m[1].split(' ').map((p) => p.split(',').map(Number) as [number, number]),
  );
}

describe('lineChart', () => {
  const series = [
    { label: 'a < b & "c"', points: [[1, 1], [10, 0.1], [100, 0.01]] as const },
    { label: 'b', points: [[2, 5], [20, 0.5]] as const, dashed: true },
    { label: 'c', points: [[0, 1], [5, -1], [50, 2e-4]] as const },
  ];
  const svg = lineChart({ title: 't', xLabel: 'x', yLabel: 'y', series, yGuides: [1e-3] });

  it('is well-formed SVG with one polyline per series and one legend entry each', () => {
    const names = checkXml(svg);
    expect(names[0]).toBe('svg');
    expect(svg).toContain('xmlns="http://www.w3.org/2000/svg"');
    expect(names.filter((n) => n === 'polyline')).toHaveLength(series.length);
    expect(svg).toContain('a &lt; b &amp; &quot;c&quot;');
  });

  it('skips points a log axis cannot show, keeps the order and the direction of the data', () => {
    const p = polylines(svg);
    expect(p.map((l) => l.length)).toEqual([3, 2, 1]);
    // x grows to the right, a falling y goes down the page (SVG y grows downwards).
    expect(p[0][0][0]).toBeLessThan(p[0][1][0]);
    expect(p[0][0][1]).toBeLessThan(p[0][1][1]);
    // Equal log steps (one decade each) are equal distances: log–log.
    expect(p[0][1][0] - p[0][0][0]).toBeCloseTo(p[0][2][0] - p[0][1][0], 0);
    expect(p[0][1][1] - p[0][0][1]).toBeCloseTo(p[0][2][1] - p[0][1][1], 0);
  });

  it('dashes the series asked to be dashed', () => {
    const lines = [...svg.matchAll(/<polyline [^>]*>/g)].map((m) => m[0]);
    expect(lines.map((l) => l.includes('stroke-dasharray'))).toEqual([false, true, false]);
  });
});

function series(solver: string, t1e3: { steps: number | null; ms: number | null; cpuMs: number | null }, final: Partial<BenchPoint>): BenchSeries {
  const f: BenchPoint = { steps: 0, ms: 0, cpuMs: null, error: 1, angleErrorDeg: null, maxStrain: null, residual: null, ...final };
  return {
    solver, label: solver, source: 'test', settings: {}, sampleEvery: 50, diverged: false, budget: { steps: f.steps },
    thresholds: THRESHOLDS.map((tol) => (tol === 1e-3 ? { tol, ...t1e3 } : { tol, steps: null, ms: null, cpuMs: null })),
    final: f, points: [f],
  };
}

describe('speedup', () => {
  it('CPU: paper time to 1e-3 over FIRE time to 1e-3, CPU ms, wall beside it', () => {
    const s = speedup([
      series('paper-zeta0.45', { steps: 9000, ms: 900, cpuMs: 600 }, { steps: 9000, ms: 900, cpuMs: 600 }),
      series('fire', { steps: 300, ms: 45, cpuMs: 30 }, { steps: 400, ms: 60, cpuMs: 40 }),
    ]);
    expect(s).toMatchObject({ paperMs: 600, fireMs: 30, value: 20, paperReached: true, wall: { paperMs: 900, fireMs: 45, value: 20 } });
    expect(s?.basis).toMatch(/^CPU ms/);
  });

  it('a paper scheme that never gets there stands in with its whole run: a lower bound', () => {
    const s = speedup([
      series('paper-zeta0.45', { steps: null, ms: null, cpuMs: null }, { steps: 400_000, ms: 8000, cpuMs: 5000 }),
      series('fire', { steps: 300, ms: 40, cpuMs: 25 }, { steps: 400, ms: 60, cpuMs: 40 }),
    ]);
    expect(s).toMatchObject({ paperMs: 5000, fireMs: 25, value: 200, paperReached: false, wall: { value: 200 } });
  });

  it('GPU rows (no CPU time) use wall time, with the ids given', () => {
    const s = speedup(
      [
        series('gpu-paper-zeta0.45', { steps: null, ms: null, cpuMs: null }, { steps: 60_000, ms: 60_000 }),
        series('gpu-fire', { steps: 14_500, ms: 20_000, cpuMs: null }, { steps: 14_500, ms: 20_000 }),
      ],
      { paper: 'gpu-paper-zeta0.45', fire: 'gpu-fire' },
    );
    expect(s).toMatchObject({ paperMs: 60_000, fireMs: 20_000, value: 3, paperReached: false });
    expect(s?.basis).toMatch(/^wall ms/);
  });

  // The stiff Miura on the GPU: the paper scheme's budget (8,432 wall ms) ended before FIRE reached 1e-3 (13,440 ms),
  // so 8,432 / 13,440 = 0.627 bounds nothing useful: the line says so instead of "≥ 0.627×".
  it('a lower bound under 1 (the paper budget ended before FIRE got there) prints as not reached within the budget', () => {
    const gpu = speedup(
      [
        series('gpu-paper-zeta0.45', { steps: null, ms: null, cpuMs: null }, { steps: 120_000, ms: 8432 }),
        series('gpu-fire', { steps: 20_000, ms: 13_440, cpuMs: null }, { steps: 20_000, ms: 13_440 }),
      ],
      { paper: 'gpu-paper-zeta0.45', fire: 'gpu-fire' },
    );
    expect(gpu).toMatchObject({ paperMs: 8432, fireMs: 13_440, value: 0.627, paperReached: false });
    const line = speedupLine('gpu', gpu)!;
    expect(line).toContain('not reached within the budget');
    expect(line).toContain('8,432 ms');
    expect(line).toContain('(13,440 ms)');
    expect(line).not.toContain('≥');
    expect(line).not.toContain('0.627');
    // A bound of 2.5 (10,000 / 4,000) still prints as one; a reached ratio under 1 (500 / 1,000) prints as it is.
    const bound = { basis: 'wall ms', paperMs: 10_000, paperReached: false, fireMs: 4000, value: 2.5, wall: { paperMs: 10_000, fireMs: 4000, value: 2.5 } };
    expect(speedupLine('gpu', bound)).toContain('**≥ 2.5×**');
    expect(speedupLine('gpu', { ...bound, paperMs: 500, fireMs: 1000, value: 0.5, paperReached: true })).toContain('**0.5×**');
    expect(speedupLine('gpu', undefined)).toBeNull();
  });

  it('no FIRE time to 1e-3, or a missing series: no speedup', () => {
    const paperRun = series('paper-zeta0.45', { steps: null, ms: null, cpuMs: null }, { steps: 10, ms: 10, cpuMs: 10 });
    expect(speedup([paperRun, series('fire', { steps: null, ms: null, cpuMs: null }, { steps: 10 })])).toBeNull();
    expect(speedup([paperRun])).toBeNull();
  });
});

describe('rates', () => {
  const base = { solver: 'gpu', label: 'GPU', source: 's', pattern: 'p', nodes: 100 };

  it('reports the fastest repeat; ms/step and steps/s are reciprocal', () => {
    const r = rateRow(base, 500, [1250, 1000, 1100]);
    expect(r.ms).toBe(1000);
    expect(r.msPerStep).toBe(2);
    expect(r.stepsPerSecond).toBe(500);
    expect(r.repeatsMsPerStep).toEqual([2.5, 2, 2.2]);
  });

  it('refuses a row without a timed run', () => {
    expect(() => rateRow(base, 10, [])).toThrow(/gpu on p/);
  });

  it('stepsFor aims at the target time, clamps, and rounds up to whole frames', () => {
    expect(stepsFor(1000, 50, 100, 1, 1e6)).toBe(500); // 2 ms/step → 500 steps in 1 s
    expect(stepsFor(1000, 50, 1e5, 20, 1e6)).toBe(20); // slower than the target: the minimum
    expect(stepsFor(1000, 50, 0, 1, 5000)).toBe(5000); // a zero-time calibration: the maximum
    expect(stepsFor(1000, 100, 330, 100, 1e6, 100)).toBe(400); // 303 steps → 4 frames of 100
  });
});

describe('build and renderer', () => {
  it('dist/ is fresh only when every output is strictly newer than the newest input', () => {
    expect(buildIsFresh([200, 300], 100)).toBe(true);
    expect(buildIsFresh([200, 300], 250)).toBe(false);
    expect(buildIsFresh([200, 100], 100)).toBe(false); // a tie is stale
    expect(buildIsFresh([200, null], 100)).toBe(false); // a missing page
    expect(buildIsFresh([], 0)).toBe(false);
  });

  it('SwiftShader and other software rasterisers count as emulated, a hardware renderer does not', () => {
    expect(isEmulatedRenderer('ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)')).toBe(true);
    expect(isEmulatedRenderer('llvmpipe (LLVM 15.0.6, 256 bits)')).toBe(true);
    expect(isEmulatedRenderer('ANGLE (NVIDIA, NVIDIA H100 80GB HBM3 (0x00002330) Direct3D11 vs_5_0 ps_5_0, D3D11)')).toBe(false);
  });
});

describe('scaling report', () => {
  const machine: Machine = { cpu: 'c', cores: 2, memoryGiB: 1, os: 'o', node: 'v', loadAverage: 1, webglRenderer: 'SwiftShader', gpuEmulated: true };
  const row = (solver: string, pattern: string, nodes: number, msPerStep: number) =>
    rateRow({ solver, label: solver, source: 's', pattern, nodes }, 100, [100 * msPerStep]);
  const r: ScalingResult = {
    kind: 'origami-xr-scaling', version: 1, date: '2026-01-01T00:00:00Z', quick: true, machine, method: 'm',
    rows: [row('gpu', 'Miura 5×5', 121, 1), row('cpu', 'Miura 5×5', 121, 2), row('gpu', 'Miura 20×20', 1681, 4), row('cpu', 'Miura 20×20', 1681, 16)],
    legacy: { rows: [row('gpu', "miura-ori.svg (the original app's)", 182, 1), row('gpu-legacy-readback', "miura-ori.svg (the original app's)", 182, 1.25)], issueFigures: ISSUE_FIGURES, note: 'n' },
  };

  it('charts one polyline per solver, points in node order', () => {
    const svg = scalingChart(r);
    checkXml(svg);
    const p = polylines(svg);
    expect(p).toHaveLength(2);
    for (const l of p) expect(l[0][0]).toBeLessThan(l[1][0]);
  });

  it('labels the issue figures as measured elsewhere and states the emulated GPU', () => {
    const md = scalingMarkdown(r, 'scaling-quick.svg').join('\n');
    expect(md.match(/figures from the issue, measured elsewhere/g)).toHaveLength(ISSUE_FIGURES.length);
    expect(md).toContain('emulated GPU');
    expect(md).toContain('GPU explicit over CPU explicit, steps/s: Miura 5×5 2×, Miura 20×20 4×');
    // 1 → 1.25 ms/step: the readback costs 1 − 800/1000 = 20 % of the steps/s.
    expect(md).toContain('costs 20 %');
  });
});

describe('the report\'s Speedup lines (the quick stiff Miura: one per source)', () => {
  const machine: Machine = { cpu: 'test', cores: 2, memoryGiB: 1, os: 'linux', node: 'v20', loadAverage: 1 };
  const result = (source: string, ids: { paper: string; fire: string }, fireT: { steps: number | null; ms: number | null; cpuMs: number | null }): CaseResult => {
    const s = [
      series(ids.paper, { steps: null, ms: null, cpuMs: null }, { steps: 300_000, ms: 10_000, cpuMs: source === 'cpu' ? 5000 : null }),
      series(ids.fire, fireT, { steps: 7450, ms: 340, cpuMs: source === 'cpu' ? 120 : null }),
    ];
    return {
      kind: 'origami-xr-bench', version: 1, case: 'miura3-stiff', source, description: 'stiff', errorUnit: 'panel lengths',
      pattern: { generator: 'miura', cells: 3, foldPercent: 50, nodes: 16 }, reference: { solver: 'Newton', iterations: 5, residual: 1e-10, ms: 1 },
      params: { EA: 1e5, kFold: 0.1, kFacet: 1e4, kFace: 0.2 }, machine, date: '2026-12-18T00:00:00Z', quick: true, series: s,
      speedup: speedup(s, ids),
    };
  };

  it('writes a Speedup line for the CPU and the GPU result, and "none" where FIRE never got to 1e-3', () => {
    const cpu = result('cpu', { paper: 'paper-zeta0.45', fire: 'fire' }, { steps: 3850, ms: 180, cpuMs: 60 });
    const gpu = result('gpu', { paper: 'gpu-paper-zeta0.45', fire: 'gpu-fire' }, { steps: 4500, ms: 4000, cpuMs: null });
    const md = markdown([['miura3-stiff', [cpu, gpu]]], []).split('\n');
    const lines = md.filter((l) => l.startsWith('**Speedup**'));
    // 5,000 CPU ms of the paper scheme's whole run over FIRE's 60 to 1e-3; on the GPU 10,000 wall ms over 4,000.
    expect(lines).toHaveLength(2);
    expect(lines[0]).toContain('(`cpu`');
    expect(lines[0]).toContain('**≥ 83.333×**');
    expect(lines[1]).toContain('(`gpu`');
    expect(lines[1]).toContain('**≥ 2.5×**');
    const none = result('cpu', { paper: 'paper-zeta0.45', fire: 'fire' }, { steps: null, ms: null, cpuMs: null });
    expect(none.speedup).toBeNull();
    expect(markdown([['miura3-stiff', [none]]], []).split('\n').filter((l) => l.startsWith('**Speedup**'))).toEqual([
      '**Speedup** (`cpu`): none — FIRE (dt_max 1) did not reach error 1e-3 within its budget, so there is no time to divide by.',
    ]);
  });
});
