import { describe, expect, test } from 'vitest';
import { History } from '../../../app/ui/history.ts';

describe('History', () => {
  test('undo walks back through pushed states, redo forward again, both stop at the ends', () => {
    const h = new History<string>();
    h.clear('a');
    h.push('b');
    h.push('c');
    expect(h.current).toBe('c');
    expect(h.undo()).toBe('b');
    expect(h.undo()).toBe('a');
    expect(h.canUndo).toBe(false);
    expect(h.undo()).toBeNull();
    expect(h.current).toBe('a');
    expect(h.redo()).toBe('b');
    expect(h.redo()).toBe('c');
    expect(h.canRedo).toBe(false);
    expect(h.redo()).toBeNull();
    expect(h.current).toBe('c');
  });

  test('a push after undo starts a new branch: the undone states cannot be redone', () => {
    const h = new History<number>();
    h.clear(0);
    h.push(1);
    h.push(2);
    h.undo(); // at 1
    h.push(3);
    expect(h.canRedo).toBe(false);
    expect(h.redo()).toBeNull();
    expect(h.size).toBe(3);
    expect(h.undo()).toBe(1);
    expect(h.undo()).toBe(0);
    expect(h.redo()).toBe(1);
    expect(h.redo()).toBe(3);
  });

  test('returns the very objects pushed (a restore gets the saved snapshot, not a copy)', () => {
    const h = new History<{ p: Float64Array }>();
    const a = { p: new Float64Array([1, 2, 3]) };
    h.clear(a);
    h.push({ p: new Float64Array([4, 5, 6]) });
    expect(h.undo()).toBe(a);
  });

  test('clear forgets everything; with no state there is nothing to undo or redo', () => {
    const h = new History<number>();
    expect(h.current).toBeNull();
    expect(h.undo()).toBeNull();
    h.clear(7);
    h.push(8);
    h.clear();
    expect(h.current).toBeNull();
    expect(h.size).toBe(0);
    expect(h.canUndo || h.canRedo).toBe(false);
  });

  test('over the limit the oldest entries go; undo stops at the oldest kept', () => {
    const h = new History<number>(3);
    h.clear(0);
    for (let i = 1; i <= 5; i++) h.push(i);
    expect(h.size).toBe(3);
    expect(h.undo()).toBe(4);
    expect(h.undo()).toBe(3);
    expect(h.undo()).toBeNull();
  });

  test('a bad limit is refused with a message naming it', () => {
    expect(() => new History(1)).toThrow(/history limit must be an integer ≥ 2, got 1/);
    expect(() => new History(2.5)).toThrow(/history limit/);
  });
});
