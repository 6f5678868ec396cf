// The original Origami Simulator's embed messages, for pages written against it: `{ op: 'importFold', fold }` (a FOLD
// object) and `{ op: 'importSVG', svg, filename? }` push a pattern; the app announces itself with READY_MESSAGE.
// There is no reply channel: problems go to the error banner. Pure, DOM-free (app/api/README.md).
import type { PatternFormat } from '../fold/types.ts';
import { MAX_MESSAGE_TEXT } from './embedPolicy.ts';

/** What the original posts to its parent (or opener) once it listens; embedders wait for it before sending. */
export const READY_MESSAGE = Object.freeze({ from: 'OrigamiSimulator', status: 'ready' });

/** The API method a legacy message stands for, for the origin policy: pushing a pattern is a `load`. */
export const LEGACY_METHOD = 'load';

export type LegacyImport = { text: string; format: PatternFormat; filename: string } | { error: string };

/** Null when `data` is no legacy message (then the `{ id, method, args }` protocol or nothing reads it). */
export function parseLegacyMessage(data: unknown): LegacyImport | null {
  if (typeof data !== 'object' || data === null || 'id' in data) return null;
  const op = (data as { op?: unknown }).op;
  if (op !== 'importFold' && op !== 'importSVG') return null;
  const d = data as { fold?: unknown; svg?: unknown; filename?: unknown };
  let text: string;
  let format: PatternFormat;
  let name: string;
  if (op === 'importFold') {
    if (typeof d.fold !== 'object' || d.fold === null || Array.isArray(d.fold)) {
      return { error: 'importFold message: "fold" must be a FOLD object ({ vertices_coords, edges_vertices, … })' };
    }
    text = JSON.stringify(d.fold);
    format = 'fold';
    const title = (d.fold as { file_title?: unknown }).file_title;
    name = typeof title === 'string' && title.trim() ? title.trim() : 'message';
  } else {
    if (typeof d.svg !== 'string' || d.svg.length === 0) return { error: 'importSVG message: "svg" must be the SVG file as a non-empty string' };
    text = d.svg;
    format = 'svg';
    name = typeof d.filename === 'string' && d.filename.trim() ? d.filename.trim() : 'message';
  }
  if (text.length > MAX_MESSAGE_TEXT) {
    return { error: `${op} message: the pattern is ${text.length} characters; a message may carry at most ${MAX_MESSAGE_TEXT}` };
  }
  const filename = name.toLowerCase().endsWith(`.${format}`) ? name : `${name}.${format}`;
  return { text, format, filename };
}
