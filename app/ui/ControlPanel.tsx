// The desktop panel (leva): pattern in (examples by category, open file, paste), folding (fold %, play/pause,
// step, reset), solver (choice, steps per frame or automatic), material parameters, view (strain and its clip,
// crease types, re-centre) and export. Two-way: panel edits go to the stores; store changes made elsewhere
// (API, XR) are pushed back into the panel.
import { button, folder, useControls } from 'leva';
import { useEffect } from 'react';
import { dimensionsText, patternDimensions } from '../fold/dimensions.ts';
import type { ImportSettings } from '../fold/import.ts';
import type { Assignment } from '../fold/types.ts';
import { labelWithUnit, MAX_STEPS_PER_FRAME, PARAM_SPECS, rangeText, UNIT_SYMBOLS, type ParamSpec } from '../model/paramSpec.ts';
import { CATEGORIES } from '../../patterns/index.ts';
import { EXAMPLES } from '../../patterns/exampleLibrary.ts';
import { appEngine } from '../scene/engineContext.tsx';
import { APP_DEFAULT_PARAMS, useOrigami, type LoadedPattern } from '../store.ts';
import { usePicker } from './ExamplePicker.tsx';
import { CURVE_TOLERANCE_PERCENT, TRIANGULATION_OPTIONS, curveToleranceFraction, parseMergeTolerance } from './importSettings.ts';
import type { TriangulationRule } from '../fold/triangulate.ts';
import { exportCurrent, exportScreenshot } from './exportActions.ts';
import { openPatternFile } from './openFile.ts';
import { solverOptions } from './solverOptions.ts';
import { useView } from './viewStore.ts';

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

/** Decimals the panel shows for a step (leva's own guess stops at 2, which would show kFold 0.001 as 0.00). */
function decimals(step: number): number {
  return Math.max(0, Math.ceil(-Math.log10(step) - 1e-9));
}

/** Hover help of a material row: what it does, its unit, range and the app's default. */
function paramHint(p: ParamSpec): string {
  const unit = p.unit ? ` Unit: ${p.unit}${p.symbol ? ` (${p.symbol}; ${UNIT_SYMBOLS})` : ''}.` : '';
  return `${p.help}${unit} Range ${rangeText(p)}; app default ${APP_DEFAULT_PARAMS[p.key]}.`;
}

/** The pattern's size row: width × height in its file's units, vertex and crease counts. */
function sizeText(c: LoadedPattern | null): string {
  return c ? dimensionsText(patternDimensions(c.pattern, c.format)) : '–';
}

/** New import settings re-import the pattern shown; a bad entry or a failed import goes to the error banner. */
function changeImport(patch: () => ImportSettings): void {
  let next: ImportSettings;
  try {
    next = { ...appEngine().currentImportSettings, ...patch() };
  } catch (e) {
    useOrigami.getState().setError((e as Error).message);
    return;
  }
  appEngine().setImportSettings(next).catch(() => undefined); // an import failure is on the banner already
}

/** An import-settings control's leva onChange: each change by the user (not leva's initial call) re-imports. */
function onImportChange<T>(patch: (x: T) => ImportSettings) {
  return (x: T, _path: string, ctx: { initial: boolean }) => {
    if (!ctx.initial) changeImport(() => patch(x));
  };
}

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
    size: {
      label: 'size',
      value: sizeText(s.current),
      editable: false,
      hint: 'Width × height of the crease pattern in its file units (FOLD frame_unit, SVG px, ORIPA units), its vertices and creases (M, V, F, U).',
    },
    import: folder(
      {
        mergeTolerance: {
          label: 'merge tolerance',
          value: 'auto',
          hint:
            'Vertices closer than this (file units) become one when a file is imported. auto: 0.35 % of the size, at most 3 px, ' +
            'for SVG; one millionth of the size otherwise. Changing it imports the pattern again.',
          onChange: onImportChange((x: string) => ({ epsilon: parseMergeTolerance(x) })),
        },
        curveTolerance: {
          label: 'curve tolerance %',
          value: CURVE_TOLERANCE_PERCENT.default,
          min: CURVE_TOLERANCE_PERCENT.min,
          max: CURVE_TOLERANCE_PERCENT.max,
          step: CURVE_TOLERANCE_PERCENT.step,
          pad: decimals(CURVE_TOLERANCE_PERCENT.step),
          hint:
            "SVG curves and arcs become straight segments within this distance, in percent of the drawing's size (detail " +
            'below the merge tolerance is merged again). Changing it imports the pattern again.',
          onChange: onImportChange((x: number) => ({ curveTolerance: curveToleranceFraction(x) })),
        },
        triangulation: {
          label: 'triangulation',
          value: TRIANGULATION_OPTIONS[0],
          options: TRIANGULATION_OPTIONS as string[],
          hint:
            "How faces of 4+ corners become triangles: conditioned (best-conditioned facets) or original (Origami Simulator's " +
            'rule, to reproduce its results). Facet lines the file draws are always kept. Changing it imports the pattern again.',
          onChange: onImportChange((x: string) => ({ triangulation: x as TriangulationRule })),
        },
      },
      { collapsed: true },
    ),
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
      // The worker's steps settle later; a failure is already on the error banner (the engine's backend hooks).
      appEngine().step(Math.max(1, useOrigami.getState().stepsPerFrame)).catch(() => undefined);
    }),
    reset: button(() => appEngine().reset()),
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
        autoSteps: {
          label: 'auto steps',
          hint: 'Adjust steps per frame to the measured frame time (not the worker solvers), for about 50–60 frames per second.',
          value: v.autoSteps,
          onChange: (x: boolean) => useView.getState().setAutoSteps(x),
        },
        stepsPerFrame: {
          label: 'steps per frame',
          hint: `Solver steps per drawn frame, 0 … ${MAX_STEPS_PER_FRAME} (the app sets it while "auto steps" is on). More settles in fewer frames, at more work per frame.`,
          value: s.stepsPerFrame,
          min: 0,
          max: MAX_STEPS_PER_FRAME,
          step: 1,
          onChange: (x: number) => useOrigami.getState().setStepsPerFrame(x),
        },
      },
      { collapsed: true },
    ),
    // The ranges are the API's (app/model/paramSpec.ts): every value setParams accepts shows unchanged here.
    material: folder(
      Object.fromEntries(
        PARAM_SPECS.map((p) => [
          p.key,
          {
            label: labelWithUnit(p),
            value: s.params[p.key],
            min: p.min,
            max: p.max,
            step: p.step,
            pad: decimals(p.step),
            hint: paramHint(p),
            onChange: (x: number) => {
              if (x !== useOrigami.getState().params[p.key]) useOrigami.getState().setParams({ [p.key]: x });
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
        for (const { key } of PARAM_SPECS) if (st.params[key] !== prev.params[key]) patch[key] = st.params[key];
      }
      if (st.current?.id && st.current.id !== prev.current?.id && exampleIds.length > 0) patch.pattern = st.current.id;
      if (st.current !== prev.current) patch.size = sizeText(st.current);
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
