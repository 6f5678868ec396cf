// The app shell: a full-window WebGL2 canvas with the folding sheet, orbit controls, the panel and the
// error banner. The sheet's world placement is worldFrame.ts's, the stepping is useSolverDriver's.
import { OrbitControls } from '@react-three/drei';
import { Canvas } from '@react-three/fiber';
import { useMemo, useRef } from 'react';
import { probeRendererName, wantAntialias } from './display/antialias.ts';
import { AutoRotate } from './scene/AutoRotate.tsx';
import { CameraFraming } from './scene/CameraFraming.tsx';
import { CreaseHighlight } from './scene/CreaseHighlight.tsx';
import { CreaseLayers } from './scene/CreaseLayers.tsx';
import { decideSolver } from './engine/defaultSolver.ts';
import { SOLVER_IDS } from './engine/solvers.ts';
import { DesktopDrag } from './scene/DesktopDrag.tsx';
import { EngineProvider, type AppEngine } from './scene/engineContext.tsx';
import { loadExampleById } from './ui/loadExample.ts';
import { OrigamiMesh } from './scene/OrigamiMesh.tsx';
import { SolverDriver } from './scene/useSolverDriver.ts';
import { internalToWorld } from './display/worldFrame.ts';
import { useOrigami } from './store.ts';
import { ControlPanel } from './ui/ControlPanel.tsx';
import { CreasePatternView, useCanvasStyle } from './ui/CreasePatternView.tsx';
import { ErrorBanner } from './ui/ErrorBanner.tsx';
import { FileDrop } from './ui/FileDrop.tsx';
import { DesktopOverlays } from './ui/DesktopOverlays.tsx';
import { useView } from './ui/viewStore.ts';
import { ViewSettings } from './scene/ViewSettings.tsx';
import { XR } from '@react-three/xr';
import { ArPlacement } from './xr/ArPlacement.tsx';
import { EnterVrButton } from './xr/EnterVrButton.tsx';
import { ModelTransformGroup } from './xr/ModelTransformGroup.tsx';
import { XrInteraction } from './xr/XrInteraction.tsx';
import { XrEnvironment } from './xr/XrEnvironment.tsx';
import { XrPanel } from './xr/XrPanel.tsx';
import { xrStore } from './xr/xrStore.ts';

export const BACKGROUND = '#1f242c';

function Sheet() {
  const current = useOrigami((s) => s.current);
  const placement = useOrigami((s) => s.placement);
  const recenterTick = useView((s) => s.recenterTick);
  const matrix = useMemo(() => (current ? internalToWorld(current.model, undefined, placement) : null), [current, placement]);
  // The re-centre count when this model loaded: a later count means the user asked to re-centre on it.
  const loadTick = useRef<{ model: unknown; tick: number }>({ model: null, tick: 0 });
  if (current && loadTick.current.model !== current.model) loadTick.current = { model: current.model, tick: recenterTick };
  if (!current || !matrix) return null;
  return (
    <>
      <ModelTransformGroup>
        <group name="origami" matrixAutoUpdate={false} matrix={matrix}>
          <OrigamiMesh model={current.model} />
          <CreaseLayers pattern={current.pattern} />
          <CreaseHighlight pattern={current.pattern} />
        </group>
      </ModelTransformGroup>
      {/* Re-centre: a new key remounts the framing, which frames the model's current shape. */}
      <CameraFraming
        key={recenterTick}
        model={current.model}
        center={placement}
        recentre={recenterTick !== loadTick.current.tick}
      />
    </>
  );
}

let started: { antialias: boolean } | null = null;

/**
 * Once per page, before the canvas exists (so before the engine's attach builds the first solver: none is built and
 * thrown away): one renderer probe decides MSAA (antialias.ts) and the starting solver (defaultSolver.ts), which is
 * set through setSolver, so its steps per frame are that solver's default too.
 */
function startup(): { antialias: boolean } {
  if (started) return started;
  const search = window.location.search;
  const renderer = probeRendererName();
  const d = decideSolver(search, renderer, SOLVER_IDS);
  if (d.warning) console.warn(d.warning);
  useOrigami.getState().setSolver(d.solver);
  if (d.hint) useView.getState().setSolverHint({ solver: d.solver, text: d.hint });
  started = { antialias: wantAntialias(search, renderer) };
  return started;
}

/** `app`: the page's engine (app/main.tsx startAppEngine), handed to the scene and panels by context. */
export function App({ app }: { app: AppEngine }) {
  // Read once: the canvas's context attributes are fixed at creation.
  const { antialias } = useMemo(startup, []);
  const canvasStyle = useCanvasStyle();
  return (
    <EngineProvider value={app}>
      {/* 'demand': frames only while the solver steps or something changes (app/engine/sleep.ts); XR always draws. */}
      <Canvas
        frameloop="demand"
        gl={{ antialias }}
        dpr={[1, 2]}
        camera={{ fov: 45, position: [0, 0.4, 0.55], near: 0.01, far: 100 }}
        onCreated={({ gl }) => app.attach(gl)}
        style={canvasStyle}
      >
        <color attach="background" args={[BACKGROUND]} />
        <ViewSettings />
        <XR store={xrStore}>
          <SolverDriver />
          <Sheet />
          <OrbitControls makeDefault enableDamping={false} />
          <AutoRotate />
          <DesktopDrag />
          <XrInteraction />
          <XrEnvironment />
          <ArPlacement />
          <XrPanel />
        </XR>
      </Canvas>
      <EnterVrButton />
      <ControlPanel onPickExample={(id) => void loadExampleById(id).catch(() => undefined)} />
      <CreasePatternView />
      <ErrorBanner />
      <DesktopOverlays />
      <FileDrop />
    </EngineProvider>
  );
}
