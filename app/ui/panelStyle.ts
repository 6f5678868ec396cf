// The look shared by the desktop's floating panels (paste dialog, example picker, import status): dark card above
// the leva panel (z-index 1000), which may overlap it in a narrow window.
import type { CSSProperties } from 'react';

export const PANEL_CARD: CSSProperties = {
  position: 'fixed',
  background: '#2a2f38',
  color: '#eee',
  borderRadius: 8,
  boxShadow: '0 6px 24px rgba(0,0,0,0.5)',
  font: '13px system-ui, sans-serif',
  zIndex: 1200,
};
