// The strain colour scale, bottom left while strain is shown: the same ramp as the paper shader
// (pale blue-white at 0 to red at the clip value), with numeric ticks in per cent. Bottom left because the leva panel
// fills the right side's full height once its folders are open (it hid the legend at 800×600), and the middle of the
// bottom edge is the Enter VR button's; the error banner stacks above the legend (LEGEND_CLEARANCE).
import { useOrigami } from '../store.ts';
import { useView } from '../ui/viewStore.ts';

/** Ramp ends of the paper shader's strain colouring (app/display/paperMaterial.ts), as CSS. */
const LOW = 'rgb(217, 224, 242)';
const HIGH = 'rgb(217, 26, 26)';

const MARGIN = 12;
const HEIGHT = 62;
/** Bottom offset (CSS px) that keeps another bottom-left overlay clear of the legend while it shows. */
export const LEGEND_CLEARANCE = MARGIN + HEIGHT + 8;

export function StrainLegend() {
  const on = useOrigami((s) => s.strain);
  const clip = useView((s) => s.strainClip);
  if (!on) return null;
  const ticks = [0, 0.25, 0.5, 0.75, 1];
  return (
    <div
      data-testid="strain-legend"
      style={{
        position: 'fixed',
        left: MARGIN,
        bottom: MARGIN,
        height: HEIGHT,
        boxSizing: 'border-box',
        padding: '8px 10px',
        background: 'rgba(24,28,34,0.82)',
        color: '#e8e6e1',
        borderRadius: 6,
        font: '12px system-ui, sans-serif',
        zIndex: 5,
        pointerEvents: 'none',
      }}
    >
      <div style={{ marginBottom: 4 }}>strain |Δl|/l₀</div>
      <div style={{ width: 200, height: 12, background: `linear-gradient(to right, ${LOW}, ${HIGH})`, borderRadius: 2 }} />
      <div style={{ position: 'relative', width: 200, height: 16 }}>
        {ticks.map((t) => (
          // End labels align to the ramp's ends so they stay inside the box.
          <span key={t} style={{ position: 'absolute', left: `${t * 100}%`, transform: `translateX(${t === 0 ? 0 : t === 1 ? -100 : -50}%)`, top: 2 }}>
            {`${+(t * clip * 100).toPrecision(3)}${t === 1 ? '%+' : ''}`}
          </span>
        ))}
      </div>
    </div>
  );
}
