// Drop a crease pattern file (.fold .svg .cp .opx) anywhere on the window to load it (importUserText: off the main
// thread, with progress). Errors go to the banner; the previous model stays.
import { useEffect, useState } from 'react';
import { useEngine } from '../scene/engineContext.tsx';
import { importUserText } from './importUserText.ts';

export function FileDrop() {
  const simulation = useEngine();
  const [over, setOver] = useState(false);
  useEffect(() => {
    const onOver = (e: DragEvent) => {
      if (!e.dataTransfer?.types.includes('Files')) return;
      e.preventDefault();
      setOver(true);
    };
    const onLeave = () => setOver(false);
    const onDrop = (e: DragEvent) => {
      const file = e.dataTransfer?.files[0];
      if (!file) return;
      e.preventDefault();
      setOver(false);
      file.text().then(
        (text) => void importUserText(text, { filename: file.name }),
        (err: Error) => simulation.reportError(`${file.name}: could not be read (${err.message})`),
      );
    };
    window.addEventListener('dragover', onOver);
    window.addEventListener('dragleave', onLeave);
    window.addEventListener('drop', onDrop);
    return () => {
      window.removeEventListener('dragover', onOver);
      window.removeEventListener('dragleave', onLeave);
      window.removeEventListener('drop', onDrop);
    };
  }, []);
  if (!over) return null;
  return (
    <div
      style={{
        position: 'fixed',
        inset: 12,
        border: '3px dashed #f4efe4',
        borderRadius: 12,
        color: '#f4efe4',
        display: 'grid',
        placeItems: 'center',
        font: '20px system-ui, sans-serif',
        pointerEvents: 'none',
        background: 'rgba(0,0,0,0.25)',
        zIndex: 1300,
      }}
    >
      Drop a .fold, .svg, .cp or .opx file to fold it
    </div>
  );
}
