// The desktop's undo/redo: a 'history' folder of its own in the leva panel (two buttons and the step count) and
// the keyboard (Ctrl+Z, Ctrl+Shift+Z / Ctrl+Y; ⌘ on a Mac). Keys typed into a text field are left alone.
import { button, useControls } from 'leva';
import { useEffect } from 'react';
import { redo, undo, undoKey, useUndo } from './undo.ts';

export function UndoPanel() {
  const index = useUndo((s) => s.index);
  const size = useUndo((s) => s.size);
  useControls(
    'history',
    () => ({
      undo: button(() => undo()),
      redo: button(() => redo()),
    }),
    { collapsed: false },
  );
  useControls('history', { step: { value: `${Math.max(0, index)} / ${Math.max(0, size - 1)}`, editable: false } }, [index, size]);
  useEffect(() => {
    const onKey = (e: KeyboardEvent) => {
      const t = e.target as HTMLElement | null;
      if (t && (t.tagName === 'INPUT' || t.tagName === 'TEXTAREA' || t.isContentEditable)) return;
      const k = undoKey(e);
      if (!k) return;
      e.preventDefault();
      if (k === 'undo') undo();
      else redo();
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, []);
  return null;
}
