// The 'export options' folder of the leva panel: scale, units (and the real sheet size they refer to) and file
// name for the OBJ, STL and GLB exports (app/export/exportOptions.ts defines them); exportCurrent reads them here.
import { useControls } from 'leva';
import { useEffect } from 'react';
import { create } from 'zustand';
import { DEFAULT_SHEET_SIZE_MM, type ExportOptions, type ExportUnits } from '../export/exportOptions.ts';

export const useExportOptions = create<{ options: ExportOptions; set(o: ExportOptions): void }>((set) => ({
  options: {},
  set: (options) => set({ options }),
}));

export function ExportOptionsPanel() {
  const v = useControls(
    'export options',
    {
      scale: { value: 1, min: 1e-6, step: 0.1 },
      units: { value: 'pattern' as ExportUnits, options: { 'pattern units': 'pattern', mm: 'mm', m: 'm' } },
      'sheet size (mm)': { value: DEFAULT_SHEET_SIZE_MM, min: 1, step: 1, render: (get) => get('export options.units') !== 'pattern' },
      filename: { value: '' },
    },
    { collapsed: true },
  );
  const units = v.units as ExportUnits;
  const sheet = v['sheet size (mm)'];
  useEffect(() => {
    useExportOptions.getState().set({ scale: v.scale, units, sheetSizeMm: sheet, filename: v.filename });
  }, [v.scale, units, sheet, v.filename]);
  return null;
}
