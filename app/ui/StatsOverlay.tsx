// Live figures, top left: nodes, steps/s, frame time, max strain, convergence. Polled twice a second; the
// positions for strain and convergence come from one async readback per poll (never a per-frame readback), and only
// when they can have changed: a poll that finds the same model, solver step count and wake count as the last read
// (the scene asleep or paused, nothing changed) keeps the last strain and reads nothing back.
import { useEffect, useRef, useState } from 'react';
import { simulation } from '../scene/simulation';
import { useOrigami } from '../store';
import { liveFigures, SETTLED_FRACTION, StrainProbe, type Convergence } from './liveFigures';
import { useView } from './viewStore';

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
        let convergence: Convergence = 'unknown';
        const paused = useOrigami.getState().paused;
        if (model && last && last.model === model && last.solver === s.solver && last.steps === s.stepsTotal && last.wakes === s.rest.wakes) {
          // Nothing moved since the last read: the figures a read would give (same strain, moved 0), without one.
          maxStrain = last.maxStrain;
          convergence = paused ? 'paused' : 'settled';
        } else if (model) {
          const p = await simulation.positions();
          if (model === simulation.currentModel) {
            const m = probe.current.measure(model, p);
            maxStrain = m.maxStrain;
            convergence = useOrigami.getState().paused ? 'paused' : m.moved < SETTLED_FRACTION ? 'settled' : 'moving';
            // The key as it was when the read was issued: steps taken while it was in flight make the next poll read.
            last = { model, solver: s.solver, steps: s.stepsTotal, wakes: s.rest.wakes, maxStrain };
          }
        }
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
