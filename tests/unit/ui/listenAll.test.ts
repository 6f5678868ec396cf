import { describe, expect, test } from 'vitest';
import { listenAll } from '../../../app/ui/listenAll.ts';

describe('listenAll', () => {
  test('adds every listener, and the clean-up removes each one, capture-phase ones included', () => {
    const a = new EventTarget();
    const b = new EventTarget();
    const seen: string[] = [];
    const unlisten = listenAll([
      [a, 'x', () => seen.push('a.x'), { capture: true }],
      [a, 'y', (e: Event) => seen.push(`a.${e.type}`)],
      [b, 'x', () => seen.push('b.x')],
    ]);
    for (const [t, type] of [[a, 'x'], [a, 'y'], [b, 'x']] as const) t.dispatchEvent(new Event(type));
    expect(seen).toEqual(['a.x', 'a.y', 'b.x']);
    unlisten();
    for (const [t, type] of [[a, 'x'], [a, 'y'], [b, 'x']] as const) t.dispatchEvent(new Event(type));
    expect(seen).toHaveLength(3);
  });
});
