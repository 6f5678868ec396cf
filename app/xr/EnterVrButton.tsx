// "Enter VR" / "Enter AR": each shown only when the browser (or the ?xr=emulate runtime) supports that mode
// (AR: passthrough, e.g. Quest 3); hidden while in a session. Enters only after the canvas has drawn a frame
// (the XR store needs a connected renderer).
import { useEffect, useState } from 'react';
import { useStore } from 'zustand';
import { useEngine } from '../scene/engineContext.tsx';
import { useOrigami } from '../store.ts';
import { xrStore } from './xrStore.ts';

type Mode = 'immersive-vr' | 'immersive-ar';
const MODES: readonly Mode[] = ['immersive-vr', 'immersive-ar'];

const BUTTON = {
  padding: '10px 22px',
  fontSize: 16,
  borderRadius: 8,
  border: '1px solid #889',
  background: '#2b3340',
  color: '#fff',
  cursor: 'pointer',
} as const;

export function EnterVrButton() {
  const simulation = useEngine();
  const [supported, setSupported] = useState<readonly Mode[]>([]);
  const session = useStore(xrStore, (s) => s.session);
  useEffect(() => {
    let live = true;
    const xr = typeof navigator !== 'undefined' ? navigator.xr : undefined;
    if (!xr) return;
    Promise.all(MODES.map((m) => xr.isSessionSupported(m).catch(() => false))).then(
      (ok) => live && setSupported(MODES.filter((_, i) => ok[i])),
      () => undefined,
    );
    return () => {
      live = false;
    };
  }, []);
  if (supported.length === 0 || session) return null;
  const enter = (mode: Mode) => {
    const name = mode === 'immersive-ar' ? 'AR' : 'VR';
    simulation.ready
      .then(() => (mode === 'immersive-ar' ? xrStore.enterAR() : xrStore.enterVR()))
      .catch((e: unknown) => useOrigami.getState().setError(`Could not enter ${name}: ${(e as Error).message}`));
  };
  return (
    <div style={{ position: 'fixed', left: '50%', bottom: 20, transform: 'translateX(-50%)', display: 'flex', gap: 12, zIndex: 10 }}>
      {supported.includes('immersive-vr') && (
        <button type="button" data-testid="enter-vr" onClick={() => enter('immersive-vr')} style={BUTTON}>
          Enter VR
        </button>
      )}
      {supported.includes('immersive-ar') && (
        <button type="button" data-testid="enter-ar" onClick={() => enter('immersive-ar')} style={BUTTON}>
          Enter AR
        </button>
      )}
    </div>
  );
}
