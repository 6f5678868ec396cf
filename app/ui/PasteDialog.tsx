// A small dialog to paste crease pattern text (SVG, FOLD, .cp, .opx); the format is detected unless chosen.
// A bad paste shows its error on the banner and the dialog stays open with the text, the model stays.
import { useState } from 'react';
import type { PatternFormat } from '../fold/types.ts';
import { importUserText } from './importUserText.ts';
import { PANEL_CARD } from './panelStyle.ts';

export function PasteDialog({ open, onClose }: { open: boolean; onClose: () => void }) {
  const [text, setText] = useState('');
  const [format, setFormat] = useState<PatternFormat | 'auto'>('auto');
  if (!open) return null;
  const load = () => {
    const opts = format === 'auto' ? { filename: 'pasted pattern' } : { format, filename: `pasted.${format}` };
    // Closes once the pattern shows; on failure the banner says why and the text stays here.
    void importUserText(text, opts).then((shown) => shown && onClose());
  };
  return (
    <div
      role="dialog"
      aria-label="Paste a crease pattern"
      data-testid="paste-dialog"
      style={{
        ...PANEL_CARD,
        left: '50%',
        top: '50%',
        transform: 'translate(-50%, -50%)',
        width: 'min(560px, calc(100vw - 24px))',
        padding: 14,
      }}
    >
      <div style={{ marginBottom: 8 }}>Paste SVG, FOLD, ORIPA (.opx) or .cp text:</div>
      <textarea
        aria-label="pattern text"
        value={text}
        onChange={(e) => setText(e.target.value)}
        spellCheck={false}
        style={{ width: '100%', height: 220, boxSizing: 'border-box', font: '12px ui-monospace, monospace' }}
      />
      <div style={{ display: 'flex', gap: 8, marginTop: 8, alignItems: 'center' }}>
        <label>
          format{' '}
          <select aria-label="format" value={format} onChange={(e) => setFormat(e.target.value as PatternFormat | 'auto')}>
            {['auto', 'svg', 'fold', 'cp', 'opx'].map((f) => (
              <option key={f} value={f}>
                {f}
              </option>
            ))}
          </select>
        </label>
        <span style={{ flex: 1 }} />
        <button type="button" onClick={onClose}>
          Cancel
        </button>
        <button type="button" onClick={load} disabled={text.trim() === ''}>
          Load
        </button>
      </div>
    </div>
  );
}
