// The app's one XR store (@react-three/xr v6). Never emulates by itself (`emulate: false`): emulation is
// ours to install (emulate.ts, ?xr=emulate and the tests), because Chromium's native navigator.xr on
// localhost would otherwise make IWER stand down. Input profiles come from the app's own xr-profiles/
// folder (profilesPlugin.ts) via an absolute URL, since the default CDN is unreachable offline.
import { createXRStore } from '@react-three/xr';
import { PROFILES_URL_DIR } from './profilesConstants.ts';

function profilesBase(): string {
  const base = typeof document !== 'undefined' ? document.baseURI : 'http://localhost/';
  return new URL(`./${PROFILES_URL_DIR}/`, base).href;
}

export const xrStore = createXRStore({
  emulate: false,
  baseAssetPath: profilesBase(),
  frameRate: 'high',
  // Only what folding and placing need: fewer features, fewer ways for a session request to fail on some runtime.
  handTracking: true,
  // No grab pointer on a tracked hand: it sits on the index tip like the touch (poke) pointer, and pointer-events'
  // CombinedPointer gives a distance tie to the first registered, the grab pointer, so within its 7 cm a fingertip
  // could never press the panel. Grabbing the paper is ours (xrRuntime.ts), not a pointer's. docs/decisions/xr-poke.md.
  hand: { grabPointer: false },
  anchors: false,
  layers: false,
  meshDetection: false,
  planeDetection: false,
  hitTest: true, // optional: immersive-ar places the sheet on a real surface (ArPlacement.tsx)
  domOverlay: false,
  offerSession: false,
});
