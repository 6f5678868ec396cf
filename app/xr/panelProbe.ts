// What the mounted in-headset panel reports about itself (XrPanel.tsx fills `describe` while it is shown; the XR
// stats read it): where it is attached, the texts of its labels read from the uikit components, the world centres
// of its buttons and the fold slider's track (its end points on the centre line, and its front normal).
export interface PanelStats {
  attach: 'world' | 'wrist';
  labels: string[];
  buttons: Record<string, [number, number, number]>;
  slider: { left: [number, number, number]; right: [number, number, number]; normal: [number, number, number] } | null;
}

export const panelProbe: { describe: (() => PanelStats) | null } = { describe: null };
