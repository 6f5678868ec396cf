// What the mounted in-headset panel reports about itself (XrPanel.tsx fills `describe` while it is shown; the XR
// stats read it): where it is attached, the texts of its labels read from the uikit components, the world centres
// of its buttons and the fold slider's track (its end points on the centre line, and its front normal), and the
// background colour each control shows now (uikit's resolved style: idle, hover or pressed).
export interface PanelStats {
  attach: 'world' | 'wrist';
  labels: string[];
  buttons: Record<string, [number, number, number]>;
  /** Control name (a button's action, or 'slider') → its background colour as drawn this frame. */
  colors: Record<string, string>;
  slider: { left: [number, number, number]; right: [number, number, number]; normal: [number, number, number] } | null;
}

export const panelProbe: { describe: (() => PanelStats) | null } = { describe: null };
