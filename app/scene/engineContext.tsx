// How the React side reaches the engine: one AppEngine (the engine, its display and backends) made at start-up
// (app/main.tsx startAppEngine) and handed down by <EngineProvider>, as @react-three/xr's createXRStore + <XR>.
// Modules outside React (file open, export, undo, XR runtime) read the same instance through appEngine().
import type { WebGLRenderer } from 'three';
import { createContext, useContext, type ReactNode } from 'react';
import { cpuBackend } from '../engine/cpuBackend.ts';
import { createEngine, type Engine } from '../engine/engine.ts';
import type { SettingsStore } from '../engine/settings.ts';
import { gpuBackend, type GpuBackendOptions } from '../gpgpu/gpuBackend.ts';
import { useOrigami } from '../store.ts';
import { workerBackend } from '../worker/workerBackend.ts';
import { SceneDisplay, type PositionUniforms } from '../display/engineDisplay.ts';

export interface AppEngine {
  readonly engine: Engine;
  readonly display: SceneDisplay;
  /** The WebGL renderer exists (Canvas onCreated): the first backend is built on it. */
  attach(renderer: WebGLRenderer): void;
}

/** An engine on the app's backends (GPU on the attached renderer, main-thread CPU, worker where there is one). */
export function createAppEngine(settings: SettingsStore = useOrigami, gpu: GpuBackendOptions = {}): AppEngine {
  const display = new SceneDisplay();
  const engine = createEngine({
    backends: { cpu: cpuBackend, gpu: gpuBackend(() => display.renderer, gpu), worker: workerBackend },
    settings,
    display,
  });
  return {
    engine,
    display,
    attach(renderer) {
      display.setRenderer(renderer);
      engine.attach();
    },
  };
}

let started: AppEngine | null = null;

/** Makes the page's AppEngine, once (app/main.tsx). */
export function startAppEngine(gpu: GpuBackendOptions = {}): AppEngine {
  if (started) throw new Error('startAppEngine: the app engine is already started');
  started = createAppEngine(useOrigami, gpu);
  return started;
}

/** The page's engine, for modules outside React; throws before startAppEngine. */
export function appEngine(): Engine {
  if (!started) throw new Error('the app engine is not started yet (app/main.tsx calls startAppEngine)');
  return started.engine;
}

const EngineContext = createContext<AppEngine | null>(null);

export function EngineProvider({ value, children }: { value: AppEngine; children?: ReactNode }) {
  return <EngineContext.Provider value={value}>{children}</EngineContext.Provider>;
}

function useAppEngine(): AppEngine {
  const app = useContext(EngineContext);
  if (!app) throw new Error('useEngine: no <EngineProvider> above this component');
  return app;
}

/** The engine of the nearest <EngineProvider>. */
export function useEngine(): Engine {
  return useAppEngine().engine;
}

/** The position uniforms the materials share (the display's). */
export function usePositionUniforms(): PositionUniforms {
  return useAppEngine().display.uniforms;
}
