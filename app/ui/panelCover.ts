// How much of the canvas the leva panel covers on its right, and the view shift that centres the model in the rest.
// Shared by the view offset (ViewSettings) and the camera framing (CameraFraming), so both agree on the free part.

export interface CanvasBox {
  left: number;
  width: number;
  height: number;
}

/**
 * `covered`: CSS px of the canvas's right side under the panel; `shift`: the projection's horizontal offset (half of
 * `covered`, only when the window is wide enough to keep room beside the panel, else 0); `freeWidth`: the width the
 * model is framed into (the canvas less the panel when shifted, the whole canvas otherwise).
 */
export function panelCover(size: CanvasBox): { covered: number; shift: number; freeWidth: number } {
  const panel = typeof document === 'undefined' ? undefined : document.getElementById('leva__root')?.firstElementChild?.getBoundingClientRect();
  const covered = panel && panel.width > 0 ? Math.max(0, size.left + size.width - panel.left) : 0;
  // Only when there is room beside the panel; a narrow window keeps the plain centred view.
  const shift = covered > 0 && size.width > 2.5 * covered ? covered / 2 : 0;
  return { covered, shift, freeWidth: shift > 0 ? size.width - covered : size.width };
}
