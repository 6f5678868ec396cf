// The desktop's DOM overlays over the canvas: live figures, the strain legend, import progress and warnings, the
// loaded example's credit, the paste dialog and example picker, the export-options and record panels, and the
// panel's 'view', 'contact' and 'history' folders (ViewPanel, ContactPanel, UndoPanel).
import { loadExampleById } from './loadExample.ts';
import { StrainLegend } from '../scene/StrainLegend.tsx';
import { ExampleCredit, ExamplePicker } from './ExamplePicker.tsx';
import { ExportOptionsPanel } from './ExportOptionsPanel.tsx';
import { ImportStatus } from './ImportStatus.tsx';
import { ImportWarnings } from './ImportWarnings.tsx';
import { PasteDialog } from './PasteDialog.tsx';
import { RecordPanel } from './record/RecordPanel.tsx';
import { StatsOverlay } from './StatsOverlay.tsx';
import { UndoPanel } from './UndoPanel.tsx';
import { useView } from './viewStore.ts';
import { ViewPanel } from './ViewPanel.tsx';
import { ContactPanel } from './ContactPanel.tsx';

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
