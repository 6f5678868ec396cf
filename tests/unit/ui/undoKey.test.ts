import { describe, expect, test } from 'vitest';
import { undoKey } from '../../../app/ui/undo.ts';

const key = (key: string, mods: { ctrl?: boolean; meta?: boolean; shift?: boolean } = {}) =>
  undoKey({ key, ctrlKey: !!mods.ctrl, metaKey: !!mods.meta, shiftKey: !!mods.shift });

describe('undoKey', () => {
  test('Ctrl+Z undoes; Ctrl+Shift+Z and Ctrl+Y redo; ⌘ works as Ctrl', () => {
    expect(key('z', { ctrl: true })).toBe('undo');
    expect(key('Z', { ctrl: true, shift: true })).toBe('redo');
    expect(key('y', { ctrl: true })).toBe('redo');
    expect(key('z', { meta: true })).toBe('undo');
    expect(key('z', { meta: true, shift: true })).toBe('redo');
  });
  test('other keys and unmodified letters are not undo', () => {
    expect(key('z')).toBeNull();
    expect(key('y', { shift: true })).toBeNull();
    expect(key('x', { ctrl: true })).toBeNull();
    expect(key('y', { ctrl: true, shift: true })).toBeNull();
  });
});
