// bench/progress.ts ETA arithmetic and bench/resultGuard.ts, the quick-over-full overwrite guard: pure functions.
import { describe, expect, it } from 'vitest';
import { etaMs, formatDuration, progressLine } from '../../../bench/progress.ts';
import { overwriteProblem } from '../../../bench/resultGuard.ts';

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

describe('progressLine', () => {
  it('done/total, per cent, elapsed and the ETA', () => {
    expect(progressLine(3, 12, 65_000, 'miura10 FIRE')).toBe('[3/12] 25 %, 1m05s elapsed, ETA 3m15s: miura10 FIRE');
    expect(progressLine(0, 4, 0, 'start')).toBe('[0/4] 0 %, 0s elapsed, ETA ?: start');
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
