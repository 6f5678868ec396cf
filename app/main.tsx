// Entry point: render the app, install window.origami (and its postMessage bridge), load the start pattern.
import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { createOrigamiApi, installOrigamiApi } from './api/origamiApi.ts';
import { App } from './App.tsx';
import { loadExampleById, loadStartPattern } from './ui/loadExample.ts';
import { startAppEngine } from './scene/engineContext.tsx';
import { maybeInstallEmulator } from './xr/emulate.ts';

const root = document.getElementById('root');
if (!root) throw new Error('index.html has no #root element');

// The page's one engine, made here (not at import): the React tree and window.origami share it. `?finish=0`: the
// GPU settle without its float64 finish (app/gpgpu/gpuBackend.ts).
const app = startAppEngine({ finish: new URLSearchParams(window.location.search).get('finish') !== '0' });
installOrigamiApi(createOrigamiApi(app.engine, loadExampleById));
// ?xr=emulate installs an emulated Quest 3 (app/xr/emulate.ts) before the app asks whether VR is supported.
maybeInstallEmulator(window.location.search).then(() => {
  createRoot(root).render(
    <StrictMode>
      <App app={app} />
    </StrictMode>,
  );
  // Failures are already on the error banner (store.lastError); nothing more to do here.
  loadStartPattern(window.location.search).catch(() => undefined);
});
