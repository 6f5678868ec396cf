// The 2D crease-pattern view, a pane on the left of the 3D canvas: the loaded pattern's edges in the 3D view's
// colours (and its line-type toggles), the hovered crease or vertex highlighted here and in 3D (highlightStore),
// and an info box for a clicked crease: type, target and measured fold angle, stiffness. Toggled from the panel's
// "crease pattern" folder and from a tab on the pane's edge.
import { useControls } from 'leva';
import { useEffect, useMemo, useRef, useState, type CSSProperties, type PointerEvent as ReactPointerEvent } from 'react';
import { creasePatternViewBox, SVG_DRAW_ORDER } from '../export/creasePatternSvg.ts';
import type { Assignment, CreasePattern } from '../fold/types.ts';
import { creaseInfo, edgeCreaseIndex, type CreaseInfo } from '../model/creaseInfo.ts';
import type { OrigamiModel } from '../model/types.ts';
import { HIGHLIGHT_COLOR } from '../scene/CreaseHighlight.tsx';
import { CREASE_COLORS } from '../scene/CreaseLines.tsx';
import { pickNearest } from '../engine/hoverPick.ts';
import { useEngine } from '../scene/engineContext.tsx';
import { useOrigami } from '../store.ts';
import { LINE_LABELS } from './ControlPanel.tsx';
import { useHighlight } from './highlightStore.ts';
import { useView } from './viewStore.ts';

/** The pane's width; the canvas starts where it ends. */
export const CP_PANE_WIDTH = 'min(36vw, 520px)';
const FAINT: ReadonlySet<Assignment> = new Set(['F', 'J']);
const FAINT_OPACITY = 0.35;
/** Hover radii, CSS px: a vertex within VERTEX_PX wins over a crease within EDGE_PX. */
const VERTEX_PX = 8;
const EDGE_PX = 5;
const INFO_POLL_MS = 500;
const TYPE_NAME = Object.fromEntries(LINE_LABELS) as Record<Assignment, string>;
const PAPER = '#f4efe4';

/** The canvas's style: full window, or beside the pane while it is open. */
export function useCanvasStyle(): CSSProperties {
  const open = useHighlight((s) => s.viewOpen);
  // R3F's wrapper sets width 100 %: an explicit width, not `right`, keeps the canvas inside the window.
  return open
    ? { position: 'fixed', top: 0, bottom: 0, left: CP_PANE_WIDTH, width: `calc(100% - ${CP_PANE_WIDTH})`, height: '100%' }
    : { position: 'fixed', inset: 0 };
}

/** The panel folder (its own leva hook) and the pane, kept in step with the store both ways. */
export function CreasePatternView() {
  const open = useHighlight((s) => s.viewOpen);
  const [, set] = useControls('crease pattern', () => ({
    cpView: { label: '2D view', value: useHighlight.getState().viewOpen, onChange: (x: boolean) => useHighlight.getState().setViewOpen(x) },
  }));
  useEffect(() => set({ cpView: open }), [open, set]);
  const current = useOrigami((s) => s.current);
  return (
    <>
      <button
        type="button"
        data-testid="cp-toggle"
        aria-label={open ? 'hide crease pattern' : 'show crease pattern'}
        title={open ? 'hide the crease pattern' : 'show the crease pattern beside the 3D view'}
        onClick={() => useHighlight.getState().setViewOpen(!open)}
        style={{ ...TAB, left: open ? CP_PANE_WIDTH : 0 }}
      >
        {open ? '◂ 2D' : '2D ▸'}
      </button>
      {open && current ? <Pane pattern={current.pattern} model={current.model} /> : null}
    </>
  );
}

function Pane({ pattern, model }: { pattern: CreasePattern; model: OrigamiModel }) {
  const visible = useView((s) => s.lineVisible);
  const hover = useHighlight((s) => s.hover);
  const selected = useHighlight((s) => s.selected);
  const svgRef = useRef<SVGSVGElement>(null);
  const { viewBox } = useMemo(() => creasePatternViewBox(pattern, 'crease-pattern view'), [pattern]);
  // x, −y per vertex: SVG's y points down (as the SVG export).
  const xy = useMemo(() => {
    const out = new Float64Array(2 * pattern.vertices_coords.length);
    pattern.vertices_coords.forEach((p, i) => {
      out[2 * i] = p[0];
      out[2 * i + 1] = -p[1];
    });
    return out;
  }, [pattern]);
  const byType = useMemo(() => {
    const m = new Map<Assignment, number[]>();
    pattern.edges_assignment.forEach((a, e) => {
      let l = m.get(a);
      if (!l) m.set(a, (l = []));
      l.push(e);
    });
    return m;
  }, [pattern]);
  // Only the shown lines can be hovered: their indices, and their vertex pairs for the picker.
  const shown = useMemo(() => {
    const edges: number[] = [];
    for (const [a, list] of byType) if (visible[a]) for (const e of list) edges.push(e);
    return { edges, pairs: edges.map((e) => pattern.edges_vertices[e]) };
  }, [byType, visible, pattern]);
  useEffect(() => useHighlight.getState().select(null), [pattern]);

  const onMove = (e: ReactPointerEvent<SVGSVGElement>) => {
    const ctm = svgRef.current?.getScreenCTM();
    if (!ctm) return;
    const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(ctm.inverse());
    const perPx = 1 / Math.hypot(ctm.a, ctm.b);
    const hit = pickNearest(xy, xy.length / 2, shown.pairs, p.x, p.y, VERTEX_PX * perPx, EDGE_PX * perPx);
    const h = useHighlight.getState();
    if (!hit) h.clearHover('2d');
    else h.setHover({ kind: hit.kind, index: hit.kind === 'edge' ? shown.edges[hit.index] : hit.index, from: '2d' });
  };
  const onClick = () => {
    const h = useHighlight.getState().hover;
    if (h?.from === '2d' && h.kind === 'edge') useHighlight.getState().select(h.index);
  };

  const hoverEdge = hover?.kind === 'edge' ? hover.index : null;
  const markEdge = hoverEdge ?? selected;
  const markVertex = hover?.kind === 'vertex' ? hover.index : null;
  const line = (e: number) => {
    const [a, b] = pattern.edges_vertices[e];
    return { x1: xy[2 * a], y1: xy[2 * a + 1], x2: xy[2 * b], y2: xy[2 * b + 1] };
  };
  return (
    <div data-testid="cp-view" style={PANE}>
      <svg
        ref={svgRef}
        data-testid="cp-svg"
        viewBox={viewBox.join(' ')}
        style={{ width: '100%', maxHeight: 'calc(100vh - 320px)', background: PAPER, borderRadius: 4, cursor: hover ? 'pointer' : 'default', touchAction: 'none' }}
        onPointerMove={onMove}
        onPointerLeave={() => useHighlight.getState().clearHover('2d')}
        onClick={onClick}
      >
        {SVG_DRAW_ORDER.map((a) =>
          visible[a] && byType.has(a) ? (
            <g key={a} stroke={`#${CREASE_COLORS[a].getHexString()}`} strokeOpacity={FAINT.has(a) ? FAINT_OPACITY : 1} strokeWidth={1.5} strokeLinecap="round">
              {byType.get(a)!.map((e) => (
                <line key={e} data-edge={e} data-assignment={a} vectorEffect="non-scaling-stroke" {...line(e)} />
              ))}
            </g>
          ) : null,
        )}
        {markEdge !== null && markEdge < pattern.edges_vertices.length ? (
          <line data-testid="cp-highlight-edge" data-edge={markEdge} stroke={HIGHLIGHT_COLOR} strokeWidth={5} strokeLinecap="round" vectorEffect="non-scaling-stroke" pointerEvents="none" {...line(markEdge)} />
        ) : null}
        {markVertex !== null && markVertex < xy.length / 2 ? (
          <circle data-testid="cp-highlight-vertex" data-vertex={markVertex} cx={xy[2 * markVertex]} cy={xy[2 * markVertex + 1]} r={(VERTEX_PX * Math.max(viewBox[2], viewBox[3])) / 500} fill={HIGHLIGHT_COLOR} pointerEvents="none" />
        ) : null}
      </svg>
      {selected !== null && selected < pattern.edges_assignment.length ? <InfoBox pattern={pattern} model={model} edge={selected} /> : null}
    </div>
  );
}

/** The clicked crease's figures; the measured angle from an async positions read, polled while the box is open. */
function InfoBox({ pattern, model, edge }: { pattern: CreasePattern; model: OrigamiModel; edge: number }) {
  const simulation = useEngine();
  const crease = useMemo(() => edgeCreaseIndex(model, pattern.edges_vertices.length), [model, pattern])[edge];
  const [info, setInfo] = useState<CreaseInfo | null>(null);
  useEffect(() => {
    setInfo(null);
    if (crease < 0) return;
    let alive = true;
    let busy = false;
    const poll = async () => {
      if (busy) return;
      busy = true;
      try {
        const p = await simulation.positions();
        if (!alive || simulation.currentModel !== model) return;
        const s = useOrigami.getState();
        setInfo(creaseInfo(model, s.params, s.foldPercent / 100, p.flat(), crease));
      } catch {
        // No model or a solver switching: the next poll reads again.
      } finally {
        busy = false;
      }
    };
    void poll();
    const id = setInterval(() => void poll(), INFO_POLL_MS);
    return () => {
      alive = false;
      clearInterval(id);
    };
  }, [model, crease]);
  const a = pattern.edges_assignment[edge];
  const fileAngle = pattern.edges_foldAngle[edge];
  const percent = useOrigami((s) => s.foldPercent);
  const kName = info?.kind === 'facet' ? 'kFacet' : 'kFold';
  return (
    <div data-testid="cp-info" data-edge={edge} style={INFO}>
      <button type="button" aria-label="close crease info" onClick={() => useHighlight.getState().select(null)} style={CLOSE}>
        ×
      </button>
      <div>
        edge {edge}: <b data-testid="cp-info-type" data-value={a}>{TYPE_NAME[a] ?? a}</b>
        {fileAngle !== null && fileAngle !== undefined && (a === 'M' || a === 'V') ? ` (file: ${fmt(fileAngle)}°)` : ''}
      </div>
      {crease < 0 ? (
        <div>not a hinge (a border or cut side): no fold angle or stiffness</div>
      ) : !info ? (
        <div>reading…</div>
      ) : (
        <>
          <div data-testid="cp-info-target" data-value={info.targetDeg ?? ''}>
            target {info.targetDeg === null ? '– (free hinge)' : `${fmt(info.targetDeg)}° at ${fmt(percent)} % fold`}
          </div>
          <div data-testid="cp-info-measured" data-value={info.measuredDeg}>
            measured {fmt(info.measuredDeg)}°
          </div>
          <div data-testid="cp-info-stiffness" data-value={info.stiffness}>
            stiffness {info.kind === 'free' ? '0 (free hinge)' : `${info.stiffness.toPrecision(3)} = ${kName} ${fmt(info.perLength)} × L0 ${info.restLength.toPrecision(3)}`}
          </div>
          <div style={{ opacity: 0.7 }}>model units: force·length per radian, sheet ≈ 1 across</div>
        </>
      )}
    </div>
  );
}

const fmt = (x: number) => (Math.round(x * 10) / 10).toFixed(1).replace(/\.0$/, '');

const PANE: CSSProperties = {
  position: 'fixed',
  left: 0,
  top: 0,
  bottom: 0,
  width: CP_PANE_WIDTH,
  boxSizing: 'border-box',
  // The live figures (StatsOverlay, top left, ~125 px tall) float over the pane's top: keep the drawing below them.
  padding: '150px 12px 12px',
  display: 'flex',
  flexDirection: 'column',
  justifyContent: 'center',
  gap: 10,
  background: '#2a2f38',
  borderRight: '1px solid #3b414c',
  zIndex: 4,
};

const TAB: CSSProperties = {
  position: 'fixed',
  top: '50%',
  transform: 'translateY(-50%)',
  zIndex: 6,
  padding: '10px 6px',
  border: 0,
  borderRadius: '0 6px 6px 0',
  background: '#3b414c',
  color: '#eee',
  font: '12px system-ui, sans-serif',
  writingMode: 'vertical-rl',
  cursor: 'pointer',
};

const INFO: CSSProperties = {
  position: 'relative',
  padding: '8px 28px 8px 10px',
  background: '#1f242c',
  color: '#e8e6e1',
  borderRadius: 6,
  font: '12px/1.6 ui-monospace, Menlo, monospace',
};

const CLOSE: CSSProperties = { position: 'absolute', top: 2, right: 6, border: 0, background: 'none', color: '#eee', fontSize: 16, cursor: 'pointer' };
