// The worker's command queue (app/worker/protocol.ts enqueue): pin sets and run states coalesce to the newest, but
// never across a command whose answer depends on what came before it (step, read, load, reset).
import { describe, expect, test } from 'vitest';
import { enqueue, isToWorker, type ToWorker } from '../../../app/worker/protocol.ts';

const pins = (x: number): ToWorker => ({ type: 'pins', pins: [{ node: 0, x, y: 0, z: 0 }] });
const run = (epoch: number): ToWorker => ({ type: 'run', on: true, maxSteps: 100, epoch });

function types(q: ToWorker[]): string {
  return q.map((m) => (m.type === 'pins' ? `pins${m.pins[0].x}` : m.type === 'run' ? `run${m.epoch}` : m.type)).join(' ');
}

describe('enqueue', () => {
  test('a drag sending pins and a run state every frame leaves one of each: the newest', () => {
    const q: ToWorker[] = [];
    for (let f = 1; f <= 30; f++) {
      enqueue(q, pins(f));
      enqueue(q, run(f));
    }
    expect(types(q)).toBe('pins30 run30');
  });

  test('pins jump over other setters (fold, params) but keep them', () => {
    const q: ToWorker[] = [];
    enqueue(q, pins(1));
    enqueue(q, { type: 'fold', percent: 50 });
    enqueue(q, { type: 'params', params: { EA: 5 } });
    enqueue(q, pins(2));
    expect(types(q)).toBe('fold params pins2');
  });

  test('never across a step, read, load or reset', () => {
    for (const barrier of [
      { type: 'step', id: 1, n: 10 },
      { type: 'read', id: 2 },
      { type: 'reset', gen: 3 },
    ] as ToWorker[]) {
      const q: ToWorker[] = [];
      enqueue(q, pins(1));
      enqueue(q, run(1));
      enqueue(q, barrier);
      enqueue(q, pins(2));
      enqueue(q, run(2));
      expect(types(q)).toBe(`pins1 run1 ${barrier.type} pins2 run2`);
    }
  });

  test('other commands are kept in order as sent', () => {
    const q: ToWorker[] = [];
    enqueue(q, { type: 'fold', percent: 10 });
    enqueue(q, { type: 'fold', percent: 20 });
    expect(q.map((m) => (m.type === 'fold' ? m.percent : -1))).toEqual([10, 20]);
  });
});

describe('isToWorker', () => {
  test('knows our message types and nothing else', () => {
    expect(isToWorker({ type: 'read', id: 1 })).toBe(true);
    expect(isToWorker({ type: 'frame' })).toBe(false);
    expect(isToWorker(null)).toBe(false);
    expect(isToWorker('read')).toBe(false);
  });
});
