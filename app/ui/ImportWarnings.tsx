// Non-fatal import problems (skipped elements, merged vertices, …) of the loaded pattern, in plain words, until
// dismissed or another pattern loads. Errors proper are on the error banner.
import { useEffect, useState } from 'react';
import { useOrigami } from '../store.ts';
import { CloseButton } from './CloseButton.tsx';

const SHOWN = 4;

export function ImportWarnings() {
  const current = useOrigami((s) => s.current);
  const [dismissed, setDismissed] = useState<unknown>(null);
  useEffect(() => setDismissed(null), [current]);
  const warnings = current?.warnings ?? [];
  if (warnings.length === 0 || dismissed === current) return null;
  return (
    <div
      role="status"
      data-testid="import-warnings"
      style={{
        position: 'fixed',
        left: 12,
        top: 150,
        maxWidth: 'min(460px, calc(100vw - 320px))',
        padding: '8px 32px 8px 12px',
        background: '#fff8e1',
        color: '#5d4300',
        border: '1px solid #e6c66a',
        borderRadius: 6,
        font: '13px/1.4 system-ui, sans-serif',
        zIndex: 1100,
      }}
    >
      <strong>{`${current!.name} loaded with ${warnings.length} warning${warnings.length === 1 ? '' : 's'}:`}</strong>
      <ul style={{ margin: '4px 0 0', paddingLeft: 18 }}>
        {warnings.slice(0, SHOWN).map((w, i) => (
          <li key={i}>{w}</li>
        ))}
        {warnings.length > SHOWN ? <li>{`and ${warnings.length - SHOWN} more`}</li> : null}
      </ul>
      <CloseButton label="Dismiss warnings" color="#5d4300" onClick={() => setDismissed(current)} />
    </div>
  );
}
