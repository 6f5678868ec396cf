// bench/progress.ts ETA arithmetic (by count and weighted by estimated cost) and bench/resultGuard.ts, the
// quick-over-full overwrite guard.
import { describe, expect, it } from 'vitest';
import { Progress, etaMs, formatDuration, progressLine, weightedEtaMs } from '../../../bench/progress.ts';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ResultOverwriteError, overwriteProblem, writeResultFile } from '../../../bench/resultGuard.ts';

describe('etaMs', () => {
  it('the mean time per finished unit times the units left', () => {
    // 3 units in 90 s: 30 s each, 7 left → 210 s.
    expect(etaMs(3, 10, 90_000)).toBe(210_000);
    expect(etaMs(10, 10, 5_000)).toBe(0);
    expect(etaMs(1, 4, 1_000)).toBe(3_000);
  });
  it('no estimate before the first unit', () => {
    expect(etaMs(0, 5, 12_000)).toBeNull();
  });
  it('names what is wrong with bad counts', () => {
    expect(() => etaMs(6, 5, 1)).toThrow(/done 6 of total 5/);
    expect(() => etaMs(-1, 5, 1)).toThrow(/done -1/);
    expect(() => etaMs(1.5, 5, 1)).toThrow(/not a count/);
    expect(() => etaMs(1, 5, -3)).toThrow(/elapsed time must be ≥ 0/);
  });
});

describe('weightedEtaMs', () => {
  it('scales elapsed time by the estimated work left over the work done, not by the count', () => {
    // Two cheap rows (weight 1 each) done in 10 s, 5 s per unit of weight, 8 left → 40 s (a count would say 5 s).
    expect(weightedEtaMs([1, 1, 8], 2, 10_000)).toBe(40_000);
    expect(etaMs(2, 3, 10_000)).toBe(5_000);
    // Equal weights give the count's answer; the unit of the weights cancels.
    expect(weightedEtaMs([3, 3, 3, 3], 1, 6_000)).toBe(etaMs(1, 4, 6_000));
    expect(weightedEtaMs([1000, 8000], 1, 2_000)).toBe(16_000);
    expect(weightedEtaMs([1, 2], 2, 7_000)).toBe(0);
    expect(weightedEtaMs([1, 2], 0, 7_000)).toBeNull();
  });
  it('refuses weights that are not positive numbers, and bad counts', () => {
    expect(() => weightedEtaMs([1, 0], 1, 1)).toThrow(/weight/);
    expect(() => weightedEtaMs([1, Number.NaN], 1, 1)).toThrow(/weight/);
    expect(() => weightedEtaMs([1, 2], 3, 1)).toThrow(/done 3 of total 2/);
  });
  it('Progress prints done/total and the weighted ETA, one line a unit in a log', () => {
    const lines: string[] = [];
    const p = new Progress([1, 1, 8], { write: (s: string) => lines.push(s) });
    p.tick('a');
    p.tick('b');
    expect(lines).toHaveLength(2);
    expect(lines[1]).toMatch(/^\[2\/3\] 67 %, \d+s elapsed, ETA \d+s: b \(load [\d.]+\)\n$/);
  });
});

describe('progressLine', () => {
  it('done/total, per cent, elapsed and the ETA', () => {
    expect(progressLine(3, 12, 65_000, 'miura10 FIRE')).toBe('[3/12] 25 %, 1m05s elapsed, ETA 3m15s: miura10 FIRE');
    expect(progressLine(0, 4, 0, 'start')).toBe('[0/4] 0 %, 0s elapsed, ETA ?: start');
    expect(progressLine(2, 3, 10_000, 'b', 40_000)).toBe('[2/3] 67 %, 10s elapsed, ETA 40s: b');
  });
  it('durations in s, m and h', () => {
    expect(formatDuration(42_400)).toBe('42s');
    expect(formatDuration(3_723_000)).toBe('1h02m');
  });
});

describe('overwriteProblem', () => {
  const full = JSON.stringify({ kind: 'origami-xr-bench', quick: false, date: '2026-12-15T00:46:54.764Z' });
  const quickOld = JSON.stringify({ kind: 'origami-xr-bench', quick: true, date: '2026-12-14T18:10:20.714Z' });
  it('refuses a quick result over a full one, naming the file and --force', () => {
    const p = overwriteProblem('bench/results/cpu-miura10-default.json', full, true, false);
    expect(p).toMatch(/^bench\/results\/cpu-miura10-default\.json holds a full-run result \(2026-12-15\)/);
    expect(p).toMatch(/--force/);
  });
  it('lets through: --force, a full run, a quick file over a quick one, a new file, unreadable content', () => {
    expect(overwriteProblem('f.json', full, true, true)).toBeNull();
    expect(overwriteProblem('f.json', full, false, false)).toBeNull();
    expect(overwriteProblem('f.json', quickOld, true, false)).toBeNull();
    expect(overwriteProblem('f.json', null, true, false)).toBeNull();
    expect(overwriteProblem('f.json', 'not json', true, false)).toBeNull();
  });
  it('stress.json dates itself with "generated"', () => {
    expect(overwriteProblem('s.json', JSON.stringify({ quick: false, generated: '2026-12-10T01:02:03Z' }), true, false)).toMatch(/\(2026-12-10\)/);
  });
});

describe('writeResultFile', () => {
  it('leaves a full run\'s file as it was when a quick result is refused, and writes with --force', () => {
    const dir = mkdtempSync(join(tmpdir(), 'origami-guard-'));
    try {
      const path = join(dir, 'cpu-x.json');
      const full = JSON.stringify({ kind: 'origami-xr-bench', quick: false, date: '2026-12-15T00:46:54.764Z' });
      writeFileSync(path, full);
      expect(() => writeResultFile(path, '{"quick":true}', true, false, dir)).toThrow(ResultOverwriteError);
      expect(() => writeResultFile(path, '{"quick":true}', true, false, dir)).toThrow(/^cpu-x\.json holds a full-run result/);
      expect(readFileSync(path, 'utf8')).toBe(full);
      writeResultFile(path, '{"quick":true}', true, true, dir);
      expect(readFileSync(path, 'utf8')).toBe('{"quick":true}');
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
