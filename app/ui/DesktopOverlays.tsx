// The desktop's DOM overlays over the canvas: live figures, the strain legend, import progress and warnings, the
// loaded example's credit, the paste dialog and example picker, the export-options and record panels, and the
// panel's 'view', 'contact' and 'history' folders (ViewPanel, ContactPanel, UndoPanel).
import { loadExampleById } from '../scene/loadExample';
import { StrainLegend } from '../scene/StrainLegend';
import { ExampleCredit, ExamplePicker } from './ExamplePicker';
import { ExportOptionsPanel } from './ExportOptionsPanel';
import { ImportStatus } from './ImportStatus';
import { ImportWarnings } from './ImportWarnings';
import { PasteDialog } from './PasteDialog';
import { RecordPanel } from './record/RecordPanel';
import { StatsOverlay } from './StatsOverlay';
import { UndoPanel } from './UndoPanel';
import { useView } from './viewStore';
import { ViewPanel } from './ViewPanel';
import { ContactPanel } from './ContactPanel';

export function DesktopOverlays() {
  const pasteOpen = useView((s) => s.pasteOpen);
  const setPasteOpen = useView((s) => s.setPasteOpen);
  return (
    <>
      <ViewPanel />
      <ContactPanel />
      <UndoPanel />
      <StatsOverlay />
      <StrainLegend />
      <ImportWarnings />
      <ImportStatus />
      <ExampleCredit />
      <PasteDialog open={pasteOpen} onClose={() => setPasteOpen(false)} />
      <ExportOptionsPanel />
      <RecordPanel />
      <ExamplePicker onPick={(id) => void loadExampleById(id).catch(() => undefined)} />
    </>
  );
}
