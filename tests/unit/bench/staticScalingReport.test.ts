// docs/BENCHMARKS.md §Static solvers at scale: rows rendered from a hand-written result file.
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { staticScalingMarkdown } from '../../../bench/staticScalingReport.ts';

describe('static scaling report', () => {
  it('renders one row per result, the reference named, and nothing without a file', () => {
    const dir = mkdtempSync(join(tmpdir(), 'static-scaling-'));
    const file = join(dir, 'r.json');
    const row = { case: 'box-50', nodes: 2704, iterations: 31, residual: 5e-13, converged: true, reference: 'cholesky', loadAverage: 16.2 };
    writeFileSync(file, JSON.stringify({
      kind: 'origami-xr-static-scaling', date: '2026-12-18T07:00:00Z', tol: 1e-9, fireBudgetMs: 60000,
      machine: { cpu: 'CPU', cores: 2, memoryGiB: 8, os: 'linux', node: 'v20', loadAverage: 13.6, loadAverageEnd: 14 },
      rows: [
        { ...row, solver: 'cholesky', ms: 171400, distance: null, distanceToFire: 0.27 },
        { ...row, solver: 'cg', ms: 100098, iterations: 60, linearIterations: 12781, distance: 0.2674, distanceToFire: 1e-7 },
      ],
    }));
    const md = staticScalingMarkdown(file).join('\n');
    expect(md).toContain('| box-50 | 2,704 | Newton, envelope Cholesky | 171.4 | 31 | 5.0e-13 | yes | (reference: cholesky) | 2.7e-1 | 16.2 |');
    expect(md).toContain('| box-50 | 2,704 | Newton–Krylov (CG) | 100.1 | 60 (12781) | 5.0e-13 | yes | 2.7e-1 | 1.0e-7 | 16.2 |');
    expect(md).toContain('load average 13.6 at start, 14 at end');
    expect(staticScalingMarkdown(join(dir, 'missing.json'))).toEqual([]);
  });
});
