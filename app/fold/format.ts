// Which importer a file needs: by its extension when it has a known one, else by sniffing the content.

import { FoldError } from './types.ts';
import type { PatternFormat } from './types.ts';
import { isInteger, isNumber } from './number.ts';

const BY_EXTENSION: Record<string, PatternFormat> = { fold: 'fold', svg: 'svg', cp: 'cp', opx: 'opx' };
/** Enough text to get past an XML prolog, a DOCTYPE and a licence comment to the root element. */
const SNIFF_CHARS = 65536;
/** One ORIPA .cp line: type x1 y1 x2 y2 (tokens checked by hand: linear in the line's length). */
function isCpLine(line: string): boolean {
  const tok = line.trim().split(/\s+/);
  return tok.length === 5 && isInteger(tok[0], true) && tok.slice(1).every(isNumber);
}

/** The format of a pattern file. Throws FoldError naming the file when neither its name nor its content tells. */
export function detectFormat(text: string, filename?: string): PatternFormat {
  const ext = filename?.match(/\.([A-Za-z0-9]+)$/)?.[1]?.toLowerCase();
  if (ext !== undefined && Object.hasOwn(BY_EXTENSION, ext)) return BY_EXTENSION[ext];
  const head = text.slice(0, SNIFF_CHARS).replace(/^\uFEFF/, '').trimStart();
  if (head.startsWith('{')) return 'fold';
  if (head.startsWith('<')) {
    if (/<svg[\s>/]/i.test(head)) return 'svg';
    // ORIPA writes its document with java.beans.XMLEncoder: <java …><object class="oripa.DataSet">.
    if (/oripa/i.test(head) || /<java[\s>]/.test(head)) return 'opx';
  } else {
    const firstLine = head.split(/\r?\n/, 1)[0];
    if (isCpLine(firstLine)) return 'cp';
  }
  throw new FoldError(
    filename ?? 'input',
    'unknown pattern format: expected a .fold, .svg, .cp or .opx file (FOLD JSON, SVG, ORIPA lines or ORIPA XML)',
  );
}
