// Charts for docs/DAMPING.md and docs/STRESS.md from their committed JSON (bench/results/damping.json,
// stress.json), drawn with bench/chart.ts: pure functions of the saved results, so `--report` redraws them.
import { lineChart } from './chart.ts';

/** What damping.json holds per case (bench/dampingSweep.ts). */
export interface DampingCaseResult {
  c: { name: string };
  rows: readonly { zeta: number; dt: number; steps1e2: number | null; steps1e3: number | null; overshoot: number | null }[];
}

/** Simulated time (steps × dt) to error 1e-2 and 1e-3 against ζ, one pair of series per case. */
export function dampingTimeChart(results: readonly DampingCaseResult[]): string {
  return lineChart({
    title: 'Explicit mode: simulated time to converge vs damping ζ',
    xLabel: 'damping ratio ζ',
    yLabel: 'time to error (steps × dt, model units)',
    series: results.flatMap(({ c, rows }) =>
      (['steps1e2', 'steps1e3'] as const).map((k) => ({
        label: `${c.name}: to ${k === 'steps1e2' ? '1e-2' : '1e-3'}`,
        points: rows.filter((r) => r[k] !== null).map((r) => [r.zeta, (r[k] as number) * r.dt] as const),
        dashed: k === 'steps1e2',
      })),
    ),
  });
}

/** Largest error after the run first reached 1e-2 (the visible ringing) against ζ; the 1e-2 line drawn. */
export function dampingOvershootChart(results: readonly DampingCaseResult[]): string {
  return lineChart({
    title: 'Explicit mode: ringing after first reaching 1e-2 vs damping ζ',
    xLabel: 'damping ratio ζ',
    yLabel: 'largest error after first ≤ 1e-2',
    yGuides: [1e-2],
    series: results.map(({ c, rows }) => ({
      label: c.name,
      points: rows.filter((r) => r.overshoot !== null).map((r) => [r.zeta, r.overshoot as number] as const),
    })),
  });
}

/** What stress.json holds per material (bench/stress.ts): a label such as "EA=100" or "EA=1,kFace=5". */
export interface StressMaterial {
  material: string;
  stable: number;
}

/**
 * Largest stable dtFactor against the one parameter each single-parameter material varies (EA, kFace, ζ; the
 * others at the sweep's defaults), one series per parameter; the corner materials (two parameters) are left out,
 * and so are values a log axis cannot show (kFace 0). The paper's rule, dtFactor 1, is the guide line.
 */
export function stressDtChart(materials: readonly StressMaterial[]): string {
  const byParam = new Map<string, [number, number][]>();
  for (const m of materials) {
    const parts = m.material.split(',');
    if (parts.length !== 1) continue;
    const [name, value] = parts[0].split('=');
    const v = Number(value);
    if (!name || !Number.isFinite(v)) throw new Error(`stress chart: material label "${m.material}" is not name=value`);
    byParam.set(name, [...(byParam.get(name) ?? []), [v, m.stable]]);
  }
  return lineChart({
    title: 'Largest stable dtFactor (explicit f64, 2×2 Miura) vs one material parameter',
    xLabel: 'the parameter swept (the others at the defaults)',
    yLabel: 'largest stable dtFactor',
    yGuides: [1],
    series: [...byParam].map(([name, pts]) => ({ label: `${name} swept`, points: pts.sort((a, b) => a[0] - b[0]) })),
  });
}
