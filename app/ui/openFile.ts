// The "open file" button: a file picker for every supported format; the file is loaded like a dropped one.
import { appEngine } from '../scene/engineContext.tsx';
import { importUserText } from './importUserText.ts';

export const PATTERN_ACCEPT = '.fold,.svg,.cp,.opx,application/json,image/svg+xml';

export function openPatternFile(): void {
  const input = document.createElement('input');
  input.type = 'file';
  input.accept = PATTERN_ACCEPT;
  input.style.display = 'none';
  input.setAttribute('data-testid', 'open-file-input');
  input.addEventListener('change', () => {
    const file = input.files?.[0];
    input.remove();
    if (!file) return;
    file.text().then(
      (text) => void importUserText(text, { filename: file.name }),
      (err: Error) => appEngine().reportError(`${file.name}: could not be read (${err.message})`),
    );
  });
  document.body.appendChild(input);
  input.click();
}
