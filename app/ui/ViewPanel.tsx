// The panel's 'view' folder (its own leva hook, beside ControlPanel's): camera presets (frame the current shape
// from the top, the bottom, the front edge-on or an isometric corner), auto-rotation and its speed, and the
// paper's front and back colours; collapsed at start (the panel stays short). Edits go to viewStore; store changes
// made elsewhere are pushed back.
import { button, useControls } from 'leva';
import { useEffect } from 'react';
import { useView } from './viewStore.ts';

export function ViewPanel() {
  const v = useView.getState();
  const preset = (p: Parameters<typeof v.setViewPreset>[0]) => button(() => useView.getState().setViewPreset(p));
  const [, set] = useControls('view', () => ({
    top: preset('top'),
    bottom: preset('bottom'),
    front: preset('front'),
    iso: preset('iso'),
    autoRotate: { label: 'rotate', value: v.autoRotate, onChange: (x: boolean) => useView.getState().setAutoRotate(x) },
    autoRotateSpeed: {
      label: 'speed',
      value: v.autoRotateSpeed,
      min: -20,
      max: 20,
      step: 0.5,
      onChange: (x: number) => useView.getState().setAutoRotateSpeed(x),
    },
    paperFront: { label: 'front side', value: v.paperFront, onChange: (x: string) => applyColor('front', x) },
    paperBack: { label: 'back side', value: v.paperBack, onChange: (x: string) => applyColor('back', x) },
  }), { collapsed: true });
  useEffect(
    () =>
      useView.subscribe((st, prev) => {
        const patch: Record<string, unknown> = {};
        if (st.autoRotate !== prev.autoRotate) patch.autoRotate = st.autoRotate;
        if (st.autoRotateSpeed !== prev.autoRotateSpeed) patch.autoRotateSpeed = st.autoRotateSpeed;
        if (st.paperFront !== prev.paperFront) patch.paperFront = st.paperFront;
        if (st.paperBack !== prev.paperBack) patch.paperBack = st.paperBack;
        if (Object.keys(patch).length > 0) set(patch);
      }),
    [set],
  );
  return null;
}

/** Leva's colour field passes what is typed, complete or not: only a whole '#rrggbb' reaches the store. */
function applyColor(side: 'front' | 'back', x: string): void {
  if (/^#[0-9a-f]{6}$/i.test(x)) useView.getState().setPaperColors({ [side]: x });
}
