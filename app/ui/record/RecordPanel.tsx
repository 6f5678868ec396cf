// The 'record' folder of the leva panel (format, frame rate, length, size, fold-percent range, steps per frame)
// and, while a recording runs, an indicator with its progress (frame i/N) and a Cancel button.
import { button, useControls } from 'leva';
import { useRef } from 'react';
import { framesForSeconds, type RecordFormat, type RecordSettings } from '../../export/recordPlan.ts';
import { appEngine } from '../../scene/engineContext.tsx';
import { baseName } from '../exportActions.ts';
import { PANEL_CARD } from '../panelStyle.ts';
import { recordFold } from './recorder.ts';
import { useRecord } from './recordStore.ts';

interface RecordControls {
  format: RecordFormat;
  fps: number;
  length: number;
  'length in': 'frames' | 'seconds';
  width: number;
  height: number;
  'fold % from': number;
  'fold % to': number;
  'steps / frame': number;
}

/** The panel's values as recorder settings; throws (plain words) on a bad length. */
export function settingsFrom(v: RecordControls): RecordSettings {
  const frames = v['length in'] === 'seconds' ? framesForSeconds(v.length, v.fps) : v.length;
  return {
    format: v.format,
    fps: v.fps,
    frames,
    width: v.width,
    height: v.height,
    fromPercent: v['fold % from'],
    toPercent: v['fold % to'],
    stepsPerFrame: v['steps / frame'],
  };
}

async function start(v: RecordControls): Promise<void> {
  try {
    await recordFold(settingsFrom(v), baseName());
  } catch (e) {
    appEngine().reportError(`Recording failed: ${(e as Error).message}`);
  }
}

export function RecordPanel() {
  const values = useRef<RecordControls | null>(null);
  values.current = useControls(
    'record',
    {
      format: { value: 'gif' as RecordFormat, options: { GIF: 'gif', WebM: 'webm' } },
      fps: { value: 24, min: 1, max: 60, step: 1 },
      length: { value: 48, min: 1, max: 2000, step: 1 },
      'length in': { value: 'frames' as 'frames' | 'seconds', options: ['frames', 'seconds'] },
      width: { value: 640, min: 16, max: 4096, step: 2 },
      height: { value: 480, min: 16, max: 4096, step: 2 },
      'fold % from': { value: 0, min: -100, max: 100, step: 1 },
      'fold % to': { value: 100, min: -100, max: 100, step: 1 },
      'steps / frame': { value: 200, min: 0, max: 100_000, step: 1 },
      'record fold': button(() => {
        if (values.current) void start(values.current);
      }),
    },
    { collapsed: true },
  ) as unknown as RecordControls;
  return <RecordIndicator />;
}

function RecordIndicator() {
  const { active, format, frame, frames, cancelRequested, cancel } = useRecord();
  if (!active) return null;
  return (
    <div data-testid="record-indicator" role="status" style={{ ...PANEL_CARD, left: 12, bottom: 12, padding: '8px 12px', display: 'flex', gap: 12, alignItems: 'center' }}>
      <span>
        ● Recording {format === 'gif' ? 'GIF' : 'WebM'}: frame {frame}/{frames}
      </span>
      <button type="button" onClick={cancel} disabled={cancelRequested}>
        {cancelRequested ? 'Cancelling…' : 'Cancel'}
      </button>
    </div>
  );
}
