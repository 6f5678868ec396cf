// The minimal desktop panel (leva): fold percent, play/pause, reset, strain, solver and steps per frame.
// Two-way: panel edits go to the store; store changes from elsewhere (API, XR) are pushed back into the panel.
import { button, folder, useControls } from 'leva';
import { useEffect } from 'react';
import { EXAMPLES, hasGpuSolver } from '../scene/deps';
import { simulation } from '../scene/simulation';
import { useOrigami, type SolverChoice } from '../store';

export function ControlPanel({ onPickExample }: { onPickExample: (id: string) => void }) {
  const s = useOrigami.getState();
  const exampleIds = EXAMPLES.map((e) => e.id);
  const [, set] = useControls(() => ({
    ...(exampleIds.length > 0
      ? {
          pattern: {
            value: s.current?.id ?? exampleIds[0],
            options: Object.fromEntries(EXAMPLES.map((e) => [e.title, e.id])),
            onChange: (id: string, _path: string, ctx: { initial: boolean }) => {
              if (!ctx.initial && id !== useOrigami.getState().current?.id) onPickExample(id);
            },
          },
        }
      : {}),
    foldPercent: {
      label: 'fold %',
      value: s.foldPercent,
      min: -100,
      max: 100,
      step: 1,
      onChange: (v: number) => useOrigami.getState().setFoldPercent(v),
    },
    'play / pause': button(() => {
      const st = useOrigami.getState();
      st.setPaused(!st.paused);
    }),
    paused: { value: s.paused, onChange: (v: boolean) => useOrigami.getState().setPaused(v) },
    reset: button(() => simulation.reset()),
    strain: { value: s.strain, onChange: (v: boolean) => useOrigami.getState().setStrain(v) },
    solver: folder(
      {
        solver: {
          value: s.solver,
          options: hasGpuSolver ? ['gpu', 'cpu'] : ['cpu'],
          onChange: (v: SolverChoice) => useOrigami.getState().setSolver(v),
        },
        stepsPerFrame: {
          label: 'steps/frame',
          value: s.stepsPerFrame,
          min: 0,
          max: 2000,
          step: 1,
          onChange: (v: number) => useOrigami.getState().setStepsPerFrame(v),
        },
      },
      { collapsed: true },
    ),
  }));

  // Store → panel, for changes made by the API or other code.
  useEffect(
    () =>
      useOrigami.subscribe((st, prev) => {
        const patch: Record<string, unknown> = {};
        if (st.foldPercent !== prev.foldPercent) patch.foldPercent = st.foldPercent;
        if (st.paused !== prev.paused) patch.paused = st.paused;
        if (st.strain !== prev.strain) patch.strain = st.strain;
        if (st.solver !== prev.solver) patch.solver = st.solver;
        if (st.stepsPerFrame !== prev.stepsPerFrame) patch.stepsPerFrame = st.stepsPerFrame;
        if (st.current?.id && st.current.id !== prev.current?.id && exampleIds.length > 0) patch.pattern = st.current.id;
        if (Object.keys(patch).length > 0) set(patch);
      }),
    [set, exampleIds.length],
  );
  return null;
}
