// "Enter VR": shown only when the browser (or the ?xr=emulate runtime) supports immersive-vr; hidden while
// in a session. Enters only after the canvas has drawn a frame (the XR store needs a connected renderer).
import { useEffect, useState } from 'react';
import { useStore } from 'zustand';
import { simulation } from '../scene/simulation';
import { useOrigami } from '../store';
import { xrStore } from './xrStore';

export function EnterVrButton() {
  const [supported, setSupported] = useState(false);
  const session = useStore(xrStore, (s) => s.session);
  useEffect(() => {
    let live = true;
    const xr = typeof navigator !== 'undefined' ? navigator.xr : undefined;
    xr?.isSessionSupported('immersive-vr').then(
      (ok) => live && setSupported(ok),
      () => undefined,
    );
    return () => {
      live = false;
    };
  }, []);
  if (!supported || session) return null;
  const enter = () => {
    simulation.ready
      .then(() => xrStore.enterVR())
      .catch((e: unknown) => useOrigami.getState().setError(`Could not enter VR: ${(e as Error).message}`));
  };
  return (
    <button
      type="button"
      data-testid="enter-vr"
      onClick={enter}
      style={{
        position: 'fixed',
        left: '50%',
        bottom: 20,
        transform: 'translateX(-50%)',
        padding: '10px 22px',
        fontSize: 16,
        borderRadius: 8,
        border: '1px solid #889',
        background: '#2b3340',
        color: '#fff',
        cursor: 'pointer',
        zIndex: 10,
      }}
    >
      Enter VR
    </button>
  );
}
