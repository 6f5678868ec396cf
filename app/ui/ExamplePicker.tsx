// The example picker: every example of the library as a crease-pattern thumbnail with its title and designer,
// in the catalogue's categories, with a filter box; a click loads it. Plus the "Design: …" line that credits the
// loaded example. Thumbnails are patterns/thumbnails/<id>.svg (made by patterns/tools/catalogue.ts).
import { useEffect, useMemo, useRef, useState } from 'react';
import { create } from 'zustand';
import { CATEGORIES } from '../../patterns/index.ts';
import { EXAMPLES, type ExampleEntry } from '../../patterns/exampleLibrary.ts';
import { LEGEND_CLEARANCE } from '../scene/StrainLegend.tsx';
import { useOrigami } from '../store.ts';
import { PANEL_CARD } from './panelStyle.ts';

/** Thumbnail URLs by example id (vite inlines the small ones as data URLs, emits the rest as files). */
const thumbFiles = import.meta.glob<string>('../../patterns/thumbnails/*.svg', { query: '?url', import: 'default', eager: true });
export const THUMBNAILS: Readonly<Record<string, string>> = Object.fromEntries(
  Object.entries(thumbFiles).map(([k, url]) => [k.slice(k.lastIndexOf('/') + 1, -'.svg'.length), url]),
);

export const usePicker = create<{ open: boolean; setOpen(open: boolean): void }>()((set) => ({
  open: false,
  setOpen: (open) => set({ open }),
}));

/** The tooltip of an example: its full credit, source and licence. */
export function creditTooltip(e: ExampleEntry): string {
  return `${e.title}\nDesign: ${e.credit}\nSource: ${e.source}\nLicence: ${e.licence}`;
}

const matches = (e: ExampleEntry, q: string) =>
  q === '' || `${e.title} ${e.designer} ${e.category}`.toLowerCase().includes(q.toLowerCase());

export function ExamplePicker({ onPick }: { onPick: (id: string) => void }) {
  const open = usePicker((s) => s.open);
  const setOpen = usePicker((s) => s.setOpen);
  const currentId = useOrigami((s) => s.current?.id ?? null);
  const [query, setQuery] = useState('');
  const list = useRef<HTMLDivElement>(null);
  const groups = useMemo(
    () => CATEGORIES.map((c) => ({ category: c, items: EXAMPLES.filter((e) => e.category === c && matches(e, query)) })).filter((g) => g.items.length > 0),
    [query],
  );
  useEffect(() => {
    if (!open) return;
    const onKey = (ev: KeyboardEvent) => ev.key === 'Escape' && setOpen(false);
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [open, setOpen]);
  if (!open) return null;
  const jump = (c: string) => list.current?.querySelector(`[data-category="${c}"]`)?.scrollIntoView({ block: 'start' });
  return (
    <div role="dialog" aria-label="Examples" data-testid="example-picker" style={dialogStyle}>
      <div style={{ display: 'flex', alignItems: 'center', gap: 8, marginBottom: 8 }}>
        <b style={{ fontSize: 14 }}>Examples ({EXAMPLES.length})</b>
        <input
          aria-label="filter examples"
          placeholder="filter: title, designer…"
          value={query}
          onChange={(ev) => setQuery(ev.target.value)}
          style={{ flex: 1, minWidth: 80, font: 'inherit', padding: '3px 6px', background: '#1f242c', color: '#eee', border: '1px solid #555', borderRadius: 4 }}
        />
        <button type="button" aria-label="close examples" onClick={() => setOpen(false)} style={closeStyle}>
          ×
        </button>
      </div>
      <div style={{ display: 'flex', flexWrap: 'wrap', gap: 4, marginBottom: 8 }}>
        {groups.map((g) => (
          <button key={g.category} type="button" onClick={() => jump(g.category)} style={chipStyle}>
            {g.category} <span style={{ opacity: 0.6 }}>{g.items.length}</span>
          </button>
        ))}
      </div>
      <div ref={list} style={{ overflowY: 'auto', flex: 1, minHeight: 0 }}>
        {groups.map((g) => (
          <section key={g.category} data-category={g.category}>
            <div style={{ margin: '6px 0 4px', fontWeight: 600, color: '#cfd6e0' }}>{g.category}</div>
            <div style={{ display: 'grid', gridTemplateColumns: 'repeat(auto-fill, minmax(112px, 1fr))', gap: 6 }}>
              {g.items.map((e) => (
                <button
                  key={e.id}
                  type="button"
                  data-example={e.id}
                  title={creditTooltip(e)}
                  aria-current={e.id === currentId ? 'true' : undefined}
                  onClick={() => {
                    setOpen(false);
                    onPick(e.id);
                  }}
                  style={{ ...cardStyle, outline: e.id === currentId ? '2px solid #6ea8ff' : 'none' }}
                >
                  <img src={THUMBNAILS[e.id]} alt={`crease pattern of ${e.title}`} loading="lazy" style={thumbStyle} />
                  <span style={{ fontSize: 12, lineHeight: 1.2 }}>{e.title}</span>
                  <span style={{ fontSize: 11, lineHeight: 1.2, color: '#aab3c0' }}>{e.designer}</span>
                </button>
              ))}
            </div>
          </section>
        ))}
        {groups.length === 0 && <div style={{ opacity: 0.7 }}>No example matches “{query}”.</div>}
      </div>
    </div>
  );
}

/**
 * "Design: …" for the loaded example (nothing for a user's own file); hover for the full credit. Bottom left, as
 * the leva panel can fill the right side's full height; above the strain legend while it shows.
 */
export function ExampleCredit() {
  const id = useOrigami((s) => s.current?.id ?? null);
  const legend = useOrigami((s) => s.strain);
  const entry = id ? EXAMPLES.find((e) => e.id === id) : undefined;
  if (!entry) return null;
  return (
    <div data-testid="example-credit" title={creditTooltip(entry)} style={{ ...creditStyle, bottom: legend ? LEGEND_CLEARANCE : 12 }}>
      <span style={{ color: '#fff' }}>{entry.title}</span> · Design: {entry.designer}
    </div>
  );
}

const dialogStyle: React.CSSProperties = {
  ...PANEL_CARD,
  left: '50%',
  top: '50%',
  transform: 'translate(-50%, -50%)',
  width: 'min(760px, calc(100vw - 24px))',
  height: 'min(640px, calc(100vh - 24px))',
  boxSizing: 'border-box',
  display: 'flex',
  flexDirection: 'column',
  padding: 12,
};
const closeStyle: React.CSSProperties = { border: 0, background: 'none', color: '#eee', fontSize: 20, cursor: 'pointer', lineHeight: 1 };
const chipStyle: React.CSSProperties = {
  font: '12px system-ui, sans-serif',
  padding: '2px 8px',
  borderRadius: 10,
  border: '1px solid #4a5160',
  background: '#343a45',
  color: '#dde',
  cursor: 'pointer',
};
const cardStyle: React.CSSProperties = {
  display: 'flex',
  flexDirection: 'column',
  alignItems: 'center',
  gap: 2,
  padding: 5,
  border: '1px solid #3d4450',
  borderRadius: 6,
  background: '#323843',
  color: '#eee',
  cursor: 'pointer',
  textAlign: 'center',
  font: 'inherit',
};
const thumbStyle: React.CSSProperties = { width: 96, height: 96, objectFit: 'contain', background: '#fff', borderRadius: 3 };
const creditStyle: React.CSSProperties = {
  position: 'fixed',
  left: 12,
  // Clear of the panel (about 280 px wide, right).
  maxWidth: 'min(460px, calc(100vw - 330px))',
  padding: '3px 8px',
  borderRadius: 4,
  background: 'rgba(20, 24, 30, 0.7)',
  color: '#cfd6e0',
  font: '12px system-ui, sans-serif',
  whiteSpace: 'nowrap',
  overflow: 'hidden',
  textOverflow: 'ellipsis',
  pointerEvents: 'auto',
};
