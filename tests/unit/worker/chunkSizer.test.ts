// Chunk sizing and pacing of the solver worker (app/worker/chunkSizer.ts), with made-up timings.
import { describe, expect, test } from 'vitest';
import { ChunkSizer, PERIOD_MS, pauseBeforeNext, SLICE_MS } from '../../../app/worker/chunkSizer.ts';

describe('ChunkSizer', () => {
  test('starts with one step, then fits the slice at the measured rate, never past the cap', () => {
    const s = new ChunkSizer(12);
    expect(s.next(1000)).toBe(1);
    s.record(1, 0.5); // 0.5 ms a step → 24 fit in 12 ms
    expect(s.next(1000)).toBe(24);
    expect(s.next(10)).toBe(10);
    expect(s.next(0)).toBe(0); // no steps wanted: none
  });

  test('a step slower than the slice still makes progress: one step a chunk', () => {
    const s = new ChunkSizer(12);
    s.record(1, 40);
    expect(s.next(1000)).toBe(1);
  });

  test('one slow chunk moves the rate halfway, not all the way', () => {
    const s = new ChunkSizer(12);
    s.record(24, 12); // 0.5 ms/step
    s.record(24, 36); // one chunk at 1.5 ms/step (a GC pause, another process)
    expect(s.msPerStep).toBeCloseTo(1, 12);
    expect(s.next(1000)).toBe(12);
  });

  test('forget() (a new model) starts over from one step', () => {
    const s = new ChunkSizer();
    s.record(10, 1);
    s.forget();
    expect(s.next(1000)).toBe(1);
    expect(SLICE_MS).toBeLessThan(PERIOD_MS); // a chunk fits inside one 60 Hz frame
  });

  test('ignores nonsense timings (0 steps, negative ms)', () => {
    const s = new ChunkSizer(12);
    s.record(0, 5);
    s.record(5, -1);
    expect(Number.isNaN(s.msPerStep)).toBe(true);
  });
});

describe('pauseBeforeNext', () => {
  test('a chunk owns steps/cap of the period from its start: a slow chunk goes on at once', () => {
    expect(pauseBeforeNext(40, 100, 0, 12, 16)).toBe(0); // owned 6.4 ms, took 12
  });
  test('a chunk that took its full cap waits out the period', () => {
    expect(pauseBeforeNext(100, 100, 1000, 1004, 16)).toBe(12);
    expect(pauseBeforeNext(100, 100, 1000, 1020, 16)).toBe(0); // already past the period
  });
  test('a fast chunk under the cap waits its share: never more than cap steps a period on average', () => {
    expect(pauseBeforeNext(80, 100, 0, 10, 16)).toBeCloseTo(2.8, 12); // owned 12.8 ms, took 10
    // A run of such chunks: steps per elapsed period stays at the cap.
    let t = 0;
    let steps = 0;
    for (let i = 0; i < 100; i++) {
      const start = t;
      t += 10; // 80 steps in 10 ms
      steps += 80;
      t += pauseBeforeNext(80, 100, start, t, 16);
    }
    expect((steps / t) * 16).toBeCloseTo(100, 9);
  });
  test('no steps or no cap: no wait', () => {
    expect(pauseBeforeNext(0, 100, 0, 0)).toBe(0);
    expect(pauseBeforeNext(5, 0, 0, 0)).toBe(0);
  });
});
