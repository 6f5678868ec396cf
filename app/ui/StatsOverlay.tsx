// Live figures, top left: nodes, steps/s, frame time, max strain, convergence. Polled twice a second. The max strain
// is a GPU reduction read back as one texel (simulation.gpuMaxStrain; on the CPU paths it comes from positions
// already on the CPU), and only when it can have changed: a poll that finds the same model, solver, step count and
// wake count as the last read (asleep, paused, nothing changed) keeps the last value and reads nothing. Convergence
// is the rest detector's verdict (app/engine/sleep.ts): settled once the model sleeps.
import { useEffect, useRef, useState } from 'react';
import { useEngine } from '../scene/engineContext.tsx';
import { useOrigami } from '../store.ts';
import { liveFigures, StrainProbe, type Convergence } from './liveFigures.ts';
import { useView } from './viewStore.ts';

interface Figures {
  nodes: number;
  faces: number;
  solver: string;
  stepsPerSecond: number;
  frameMs: number;
  maxStrain: number | null;
  convergence: Convergence;
}

const POLL_MS = 500;

export function StatsOverlay() {
  const simulation = useEngine();
  const [f, setF] = useState<Figures | null>(null);
  const probe = useRef(new StrainProbe());
  // Why the app started on this solver (App.tsx startup), shown only while that solver still runs.
  const hint = useView((v) => v.solverHint);
  const choice = useOrigami((s) => s.solver);
  useEffect(() => {
    let alive = true;
    let busy = false;
    // What the last readback saw. Positions change only through solver steps (stepsTotal) or something that wakes
    // the solver (reset, load, solver switch, pins: rest.wakes), so an unchanged key means unchanged positions.
    let last: { model: unknown; solver: string; steps: number; wakes: number; maxStrain: number } | null = null;
    const poll = async () => {
      if (busy) return;
      busy = true;
      try {
        const s = simulation.stats();
        const model = simulation.currentModel;
        let maxStrain: number | null = null;
        const unchanged = !!model && !!last && last.model === model && last.solver === s.solver && last.steps === s.stepsTotal && last.wakes === s.rest.wakes;
        if (unchanged) {
          // Nothing moved since the last read: the figure a read would give, without one.
          maxStrain = last!.maxStrain;
        } else if (model) {
          const gpu = simulation.gpuMaxStrain();
          const m = gpu ? await gpu : probe.current.measure(model, await simulation.positions());
          if (model === simulation.currentModel) {
            maxStrain = m;
            // The key as it was when the read was issued: steps taken while it was in flight make the next poll read.
            last = { model, solver: s.solver, steps: s.stepsTotal, wakes: s.rest.wakes, maxStrain };
          }
        }
        const paused = useOrigami.getState().paused;
        const convergence: Convergence = !model ? 'unknown' : paused ? 'paused' : simulation.asleep || unchanged ? 'settled' : 'moving';
        if (alive) {
          setF({ nodes: s.nodes, faces: s.faces, solver: s.solver, stepsPerSecond: s.stepsPerSecond, frameMs: liveFigures.frameMs, maxStrain, convergence });
        }
      } catch {
        // No model or solver yet: try again at the next poll.
      } finally {
        busy = false;
      }
    };
    const id = setInterval(() => void poll(), POLL_MS);
    return () => {
      alive = false;
      clearInterval(id);
    };
  }, []);
  if (!f) return null;
  return (
    <div
      data-testid="stats"
      style={{
        position: 'fixed',
        left: 12,
        top: 12,
        padding: '8px 10px',
        background: 'rgba(24,28,34,0.82)',
        color: '#e8e6e1',
        borderRadius: 6,
        font: '12px/1.5 ui-monospace, Menlo, monospace',
        pointerEvents: 'none',
        zIndex: 5,
        whiteSpace: 'pre',
      }}
    >
      {`nodes        ${f.nodes} (${f.faces} triangles)
solver       ${f.solver}
steps/s      ${f.stepsPerSecond}
frame        ${f.frameMs.toFixed(1)} ms
max strain   ${f.maxStrain === null ? '–' : `${(100 * f.maxStrain).toFixed(3)} %`}
state        `}
      <span data-testid="convergence">{f.convergence}</span>
      {hint && hint.solver === choice ? (
        <>
          {'\n'}
          <span data-testid="solver-hint">{hint.text}</span>
        </>
      ) : null}
    </div>
  );
}
