// The desktop panel (leva): pattern in (examples by category, open file, paste), folding (fold %, play/pause,
// step, reset), solver (choice, steps per frame or automatic), material parameters, view (strain and its clip,
// crease types, re-centre) and export. Two-way: panel edits go to the stores; store changes made elsewhere
// (API, XR) are pushed back into the panel.
import { button, folder, useControls } from 'leva';
import { useEffect } from 'react';
import type { Assignment } from '../fold/types';
import type { SolverParams } from '../model/types';
import { CATEGORIES } from '../../patterns/index';
import { EXAMPLES } from '../scene/deps';
import { simulation } from '../scene/simulation';
import { APP_DEFAULT_PARAMS, useOrigami } from '../store';
import { usePicker } from './ExamplePicker';
import { exportCurrent, exportScreenshot } from './exportActions';
import { openPatternFile } from './openFile';
import { solverOptions } from './solverOptions';
import { useView } from './viewStore';

/** Panel label per crease type, in the order shown. */
export const LINE_LABELS: readonly [Assignment, string][] = [
  ['M', 'mountain'],
  ['V', 'valley'],
  ['B', 'boundary'],
  ['C', 'cut'],
  ['U', 'undriven'],
  ['F', 'facet'],
  ['J', 'triangulation'],
];

/** Slider ranges for the material parameters (defaults from APP_DEFAULT_PARAMS sit well inside). */
const PARAM_RANGES: Record<keyof SolverParams, [number, number, number]> = {
  EA: [1, 200, 1],
  kFold: [0, 10, 0.05],
  kFacet: [0, 10, 0.05],
  kFace: [0, 5, 0.05],
  damping: [0.01, 1, 0.01],
  dtFactor: [0.05, 1, 0.05],
};

/** Examples menu: grouped by category in the catalogue's order (leva selects are flat, so the category leads the label). */
export function exampleOptions(): Record<string, string> {
  const out: Record<string, string> = {};
  for (const cat of CATEGORIES) for (const e of EXAMPLES) if (e.category === cat) out[`${cat}: ${e.title}`] = e.id;
  return out;
}

export function ControlPanel({ onPickExample }: { onPickExample: (id: string) => void }) {
  const s = useOrigami.getState();
  const v = useView.getState();
  const exampleIds = EXAMPLES.map((e) => e.id);
  const [, set] = useControls(() => ({
    ...(exampleIds.length > 0
      ? {
          pattern: {
            value: s.current?.id ?? exampleIds[0],
            options: exampleOptions(),
            onChange: (id: string, _path: string, ctx: { initial: boolean }) => {
              if (!ctx.initial && id !== useOrigami.getState().current?.id) onPickExample(id);
            },
          },
        }
      : {}),
    ...(exampleIds.length > 0 ? { 'browse examples…': button(() => usePicker.getState().setOpen(true)) } : {}),
    'open file…': button(() => openPatternFile()),
    'paste pattern…': button(() => useView.getState().setPasteOpen(true)),
    foldPercent: {
      label: 'fold %',
      value: s.foldPercent,
      min: -100,
      max: 100,
      step: 1,
      onChange: (x: number) => useOrigami.getState().setFoldPercent(x),
    },
    'play / pause': button(() => {
      const st = useOrigami.getState();
      st.setPaused(!st.paused);
    }),
    paused: { value: s.paused, onChange: (x: boolean) => useOrigami.getState().setPaused(x) },
    step: button(() => {
      // One frame's worth of steps, so a step is visible at any steps/frame setting.
      useOrigami.getState().setPaused(true);
      // The worker's steps settle later; a failure is already on the error banner (Simulation's worker hooks).
      simulation.step(Math.max(1, useOrigami.getState().stepsPerFrame)).catch(() => undefined);
    }),
    reset: button(() => simulation.reset()),
    strain: { value: s.strain, onChange: (x: boolean) => useOrigami.getState().setStrain(x) },
    strainClip: {
      label: 'strain clip %',
      value: v.strainClip * 100,
      min: 0.05,
      max: 20,
      step: 0.05,
      onChange: (x: number) => {
        if (x > 0) useView.getState().setStrainClip(x / 100);
      },
    },
    're-centre view': button(() => useView.getState().recenter()),
    mouse: {
      label: 'mouse drag',
      value: v.mouseMode,
      options: { 'pull paper (shift: camera)': 'pull', 'camera only': 'orbit' },
      onChange: (x: 'pull' | 'orbit') => useView.getState().setMouseMode(x),
    },
    solver: folder(
      {
        solver: {
          value: s.solver,
          options: Object.fromEntries(solverOptions().map((o) => [o.label, o.id])),
          onChange: (x: string) => {
            if (x !== useOrigami.getState().solver) useOrigami.getState().setSolver(x as typeof s.solver);
          },
        },
        autoSteps: { label: 'auto steps', value: v.autoSteps, onChange: (x: boolean) => useView.getState().setAutoSteps(x) },
        stepsPerFrame: {
          label: 'steps/frame',
          value: s.stepsPerFrame,
          min: 0,
          max: 5000,
          step: 1,
          onChange: (x: number) => useOrigami.getState().setStepsPerFrame(x),
        },
      },
      { collapsed: true },
    ),
    material: folder(
      Object.fromEntries(
        (Object.keys(PARAM_RANGES) as (keyof SolverParams)[]).map((k) => [
          k,
          {
            value: s.params[k],
            min: PARAM_RANGES[k][0],
            max: PARAM_RANGES[k][1],
            step: PARAM_RANGES[k][2],
            hint: `default ${APP_DEFAULT_PARAMS[k]}`,
            onChange: (x: number) => {
              if (x !== useOrigami.getState().params[k]) useOrigami.getState().setParams({ [k]: x });
            },
          },
        ]),
      ),
      { collapsed: true },
    ),
    'default material': button(() => useOrigami.getState().setParams({ ...APP_DEFAULT_PARAMS })),
    lines: folder(
      Object.fromEntries(
        LINE_LABELS.map(([a, label]) => [
          `line_${a}`,
          { label, value: v.lineVisible[a], onChange: (x: boolean) => useView.getState().setLineVisible(a, x) },
        ]),
      ),
      { collapsed: true },
    ),
    export: folder(
      {
        'folded FOLD': button(() => void exportCurrent('fold')),
        OBJ: button(() => void exportCurrent('obj')),
        STL: button(() => void exportCurrent('stl')),
        'glTF (GLB)': button(() => void exportCurrent('glb')),
        'crease pattern SVG': button(() => void exportCurrent('svg')),
        'PNG screenshot': button(() => void exportScreenshot()),
      },
      { collapsed: true },
    ),
  }));

  // Store → panel, for changes made by the API or other code.
  useEffect(() => {
    const unsubA = useOrigami.subscribe((st, prev) => {
      const patch: Record<string, unknown> = {};
      if (st.foldPercent !== prev.foldPercent) patch.foldPercent = st.foldPercent;
      if (st.paused !== prev.paused) patch.paused = st.paused;
      if (st.strain !== prev.strain) patch.strain = st.strain;
      if (st.solver !== prev.solver) patch.solver = st.solver;
      if (st.stepsPerFrame !== prev.stepsPerFrame) patch.stepsPerFrame = st.stepsPerFrame;
      if (st.params !== prev.params) {
        for (const k of Object.keys(PARAM_RANGES) as (keyof SolverParams)[]) if (st.params[k] !== prev.params[k]) patch[k] = st.params[k];
      }
      if (st.current?.id && st.current.id !== prev.current?.id && exampleIds.length > 0) patch.pattern = st.current.id;
      if (Object.keys(patch).length > 0) set(patch);
    });
    const unsubB = useView.subscribe((st, prev) => {
      const patch: Record<string, unknown> = {};
      if (st.strainClip !== prev.strainClip) patch.strainClip = st.strainClip * 100;
      if (st.autoSteps !== prev.autoSteps) patch.autoSteps = st.autoSteps;
      for (const [a] of LINE_LABELS) if (st.lineVisible[a] !== prev.lineVisible[a]) patch[`line_${a}`] = st.lineVisible[a];
      if (Object.keys(patch).length > 0) set(patch);
    });
    return () => {
      unsubA();
      unsubB();
    };
  }, [set, exampleIds.length]);
  return null;
}
