// The health monitor's dt-scale state machine (app/gpgpu/dtAdaptation.ts): halve on a bad check, double after
// RESTORE_AFTER clean ones (never above 1), halt at the floor, and the hysteresis that bounds the recoveries.
import { describe, expect, it } from 'vitest';
import { DT_SCALE_FLOOR, DtAdaptation, MAX_STRIKES, RESTORE_AFTER } from '../../../app/gpgpu/dtAdaptation.ts';

/** Drives the machine for `checks` checks: a check is bad when `fails(scale)`; counts the verdicts. */
function drive(a: DtAdaptation, checks: number, fails: (scale: number) => boolean) {
  let recoveries = 0, halts = 0;
  for (let i = 0; i < checks; i++) {
    if (!fails(a.scale)) a.clean();
    else if (a.bad() === 'halt') halts++;
    else recoveries++;
  }
  return { recoveries, halts };
}

describe('DtAdaptation', () => {
  it('halves on a bad check and doubles back after RESTORE_AFTER clean ones, never above 1', () => {
    const a = new DtAdaptation();
    expect(a.bad()).toBe('recover');
    expect(a.scale).toBe(0.5);
    for (let i = 1; i < RESTORE_AFTER; i++) expect(a.clean()).toBe(false);
    expect(a.scale).toBe(0.5);
    // Back to the scale that failed: the first climb there costs the plain run (no strike yet).
    expect(a.clean()).toBe(true);
    expect(a.scale).toBe(1);
    for (let i = 0; i < 100; i++) a.clean();
    expect(a.scale).toBe(1);
  });

  it('a bad check resets the clean run', () => {
    const a = new DtAdaptation();
    a.bad();
    a.bad(); // 1/4
    for (let i = 1; i < RESTORE_AFTER; i++) a.clean();
    a.bad(); // 1/8, the run so far is lost
    for (let i = 1; i < RESTORE_AFTER; i++) a.clean();
    expect(a.scale).toBe(1 / 8);
    a.clean();
    expect(a.scale).toBe(1 / 4);
  });

  it('always bad: 10 recoveries down to 1/1024, then a halt at the floor (not another recovery)', () => {
    const a = new DtAdaptation();
    const r = drive(a, 11, () => true);
    expect(r).toEqual({ recoveries: 10, halts: 1 });
    expect(a.scale).toBe(DT_SCALE_FLOOR);
    // Every further bad check halts again (the caller reset to rest and paused).
    expect(a.bad()).toBe('halt');
    expect(a.scale).toBe(DT_SCALE_FLOOR);
  });

  it('from the floor, clean checks alone bring the scale back to 1 in 10 × RESTORE_AFTER checks', () => {
    const a = new DtAdaptation();
    drive(a, 11, () => true);
    let n = 0;
    while (a.scale < 1) {
      a.clean();
      n++;
    }
    expect(n).toBe(10 * RESTORE_AFTER);
  });

  it('hysteresis: unstable above a threshold, the climb back costs twice as long after each failure there', () => {
    const a = new DtAdaptation();
    const fails = (s: number) => s > 1 / 8; // stable only at 1/8 and below
    drive(a, 3, () => true); // 1 → 1/8, ceilings at 1, 1/2, 1/4
    expect(a.scale).toBe(1 / 8);
    expect(a.ceiling).toBe(1 / 4);
    // Climbing to the known-bad 1/4 takes RESTORE_AFTER · 2^strikes clean checks, then fails there (a strike).
    for (let strike = 0; strike < MAX_STRIKES; strike++) {
      expect(a.needed).toBe(RESTORE_AFTER * 2 ** strike);
      drive(a, a.needed, fails);
      expect(a.scale).toBe(1 / 4);
      expect(drive(a, 1, fails)).toEqual({ recoveries: 1, halts: 0 });
      expect(a.strikes).toBe(strike + 1);
    }
    // After MAX_STRIKES it stays below the ceiling: no more recoveries, however long it runs.
    expect(a.needed).toBe(Infinity);
    expect(drive(a, 100_000, fails)).toEqual({ recoveries: 0, halts: 0 });
    expect(a.scale).toBe(1 / 8);
  });

  it('no recovery loop runs forever: any failure pattern gives at most 10 + MAX_STRIKES recoveries per halt', () => {
    // A deterministic pseudo-random threshold that moves (the worst case for a fixed rule: failures at any scale).
    let seed = 7;
    const rand = () => ((seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
    let most = 0;
    for (let trial = 0; trial < 50; trial++) {
      const a = new DtAdaptation();
      let threshold = 2 ** -Math.floor(rand() * 11);
      let recoveries = 0;
      for (let i = 0; i < 20_000; i++) {
        if (rand() < 0.001) threshold = 2 ** -Math.floor(rand() * 11);
        const bad = a.scale > threshold || rand() < 0.002;
        if (!bad) a.clean();
        else if (a.bad() === 'halt') recoveries = 0; // the caller resets to rest: a fresh budget
        else most = Math.max(most, ++recoveries);
      }
    }
    expect(most).toBeLessThanOrEqual(10 + MAX_STRIKES);
    expect(most).toBeGreaterThan(10); // the patterns did reach the strikes
  });

  it('unlock() forgets the failures and keeps the scale; clear() starts afresh', () => {
    const a = new DtAdaptation();
    drive(a, 2, () => true); // 1/4
    a.strikes = MAX_STRIKES;
    a.unlock();
    expect(a.scale).toBe(1 / 4);
    expect(a.needed).toBe(RESTORE_AFTER);
    a.clear();
    expect(a.scale).toBe(1);
    expect(a.needed).toBe(Infinity);
  });
});
