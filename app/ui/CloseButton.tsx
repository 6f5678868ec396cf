// The × in a notice's top-right corner (the notice is `position: fixed` or relative, so this sits inside it).
export function CloseButton({ label, color, onClick }: { label: string; color: string; onClick: () => void }) {
  return (
    <button
      type="button"
      aria-label={label}
      onClick={onClick}
      style={{ position: 'absolute', top: 5, right: 7, border: 0, background: 'none', fontSize: 18, cursor: 'pointer', color }}
    >
      ×
    </button>
  );
}
