// Shows the last import or solver error in plain words, over the canvas, until dismissed or a good load.
import { LEGEND_CLEARANCE } from '../scene/StrainLegend.tsx';
import { useOrigami } from '../store.ts';
import { CloseButton } from './CloseButton.tsx';

export function ErrorBanner() {
  const error = useOrigami((s) => s.lastError);
  const dismiss = useOrigami((s) => s.setError);
  const legend = useOrigami((s) => s.strain); // the strain legend holds the bottom-left corner: stack above it
  if (!error) return null;
  return (
    <div
      role="alert"
      data-testid="error-banner"
      style={{
        position: 'fixed',
        left: 12,
        bottom: legend ? LEGEND_CLEARANCE : 12,
        maxWidth: 'min(640px, calc(100vw - 24px))',
        padding: '10px 36px 10px 14px',
        background: '#fff1f0',
        color: '#7a1111',
        border: '1px solid #e5a5a0',
        borderRadius: 6,
        font: '14px/1.4 system-ui, sans-serif',
        boxShadow: '0 2px 8px rgba(0,0,0,0.25)',
        whiteSpace: 'pre-wrap',
        zIndex: 1100, // above the leva panel (1000): the dismiss button must stay clickable
      }}
    >
      <strong>Could not do that: </strong>
      {error}
      <CloseButton label="Dismiss" color="#7a1111" onClick={() => dismiss(null)} />
    </div>
  );
}
