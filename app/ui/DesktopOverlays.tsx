// The desktop's DOM overlays over the canvas: live figures, the strain legend, import progress and warnings, and the paste dialog.
import { StrainLegend } from '../scene/StrainLegend';
import { ImportStatus } from './ImportStatus';
import { ImportWarnings } from './ImportWarnings';
import { PasteDialog } from './PasteDialog';
import { StatsOverlay } from './StatsOverlay';
import { useView } from './viewStore';

export function DesktopOverlays() {
  const pasteOpen = useView((s) => s.pasteOpen);
  const setPasteOpen = useView((s) => s.setPasteOpen);
  return (
    <>
      <StatsOverlay />
      <StrainLegend />
      <ImportWarnings />
      <ImportStatus />
      <PasteDialog open={pasteOpen} onClose={() => setPasteOpen(false)} />
    </>
  );
}
