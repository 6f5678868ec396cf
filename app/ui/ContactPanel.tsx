// The panel's 'contact' folder (its own leva hook): self-contact on/off and the paper thickness in % of the sheet's
// largest side (each load starts it at the model's default: store.ts setCurrent); every solver has the contact term.
// Store changes made elsewhere (the API) are pushed back.
import { useControls } from 'leva';
import { useEffect } from 'react';
import { THICKNESS_RANGE, useOrigami } from '../store.ts';

export function ContactPanel() {
  const c = useOrigami.getState().contact;
  const [, set] = useControls('contact', () => ({
    contactOn: {
      label: 'self-contact',
      value: c.enabled,
      hint: 'the paper never passes through itself (CPU solvers)',
      onChange: (x: boolean) => useOrigami.getState().setContact({ enabled: x }),
    },
    thickness: {
      label: 'thickness %',
      value: c.thickness * 100,
      min: THICKNESS_RANGE[0] * 100,
      max: THICKNESS_RANGE[1] * 100,
      step: 0.01,
      hint: "paper thickness, % of the sheet's largest side",
      // Only a person's edit sets the thickness: the initial value and the store's own pushes (set below) are echoes.
      onChange: (x: number, _path: string, ctx: { initial: boolean; fromPanel: boolean }) => {
        if (ctx.initial || !ctx.fromPanel) return;
        const t = x / 100;
        if (t >= THICKNESS_RANGE[0] && t <= THICKNESS_RANGE[1]) useOrigami.getState().setContact({ thickness: t });
      },
    },
  }), { collapsed: true });
  useEffect(
    () =>
      useOrigami.subscribe((st, prev) => {
        if (st.contact !== prev.contact) set({ contactOn: st.contact.enabled, thickness: st.contact.thickness * 100 });
      }),
    [set],
  );
  return null;
}
