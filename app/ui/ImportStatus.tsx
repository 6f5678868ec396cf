// While a pattern imports off the main thread: its name, stage and progress, and a Cancel. Before a file over the
// size limit starts: how large it is, "Import anyway" or Cancel.
import type { CSSProperties } from 'react';
import { MAX_IMPORT_CHARS } from '../engine/loading.ts';
import { useEngine } from '../scene/engineContext.tsx';
import { useOrigami } from '../store.ts';
import { confirmLargeImport, dismissLargeImport, useLargeImport } from './importUserText.ts';
import { PANEL_CARD } from './panelStyle.ts';

const STAGE_WORDS: Record<string, string> = { parse: 'reading', clean: 'cleaning and triangulating', compile: 'building the model' };

const boxStyle: CSSProperties = {
  ...PANEL_CARD,
  left: '50%',
  top: 16,
  transform: 'translateX(-50%)',
  padding: '10px 14px',
  display: 'flex',
  gap: 10,
  alignItems: 'center',
};

const megabytes = (chars: number) => `${(chars / (1024 * 1024)).toFixed(1)} MB`;

export function ImportStatus() {
  const simulation = useEngine();
  const importing = useOrigami((s) => s.importing);
  const large = useLargeImport();
  if (large.name !== null) {
    return (
      <div role="dialog" aria-label="Large file" data-testid="import-large" style={boxStyle}>
        <span>{`${large.name} is ${megabytes(large.chars)}, over the ${megabytes(MAX_IMPORT_CHARS)} limit; importing it may take minutes.`}</span>
        <button type="button" onClick={() => void confirmLargeImport()}>
          Import anyway
        </button>
        <button type="button" onClick={dismissLargeImport}>
          Cancel
        </button>
      </div>
    );
  }
  if (!importing) return null;
  return (
    <div role="status" data-testid="import-progress" style={boxStyle}>
      <span>{`Importing ${importing.name}: ${STAGE_WORDS[importing.stage] ?? importing.stage} (${Math.round(importing.percent)} %)`}</span>
      <progress max={100} value={importing.percent} style={{ width: 120 }} />
      <button type="button" onClick={() => simulation.cancelImport()}>
        Cancel
      </button>
    </div>
  );
}
