// `npx tsx patterns/tools/catalogue.ts`: writes patterns/CREDITS.md and a thumbnail per example
// (patterns/thumbnails/<id>.svg, from the pattern as the importer cleans it). Deterministic.
import { readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { importPattern } from '../../app/fold/import.ts';
import { creditsMarkdown } from '../credits.ts';
import { EXAMPLES } from '../index.ts';
import { thumbnailSvg } from '../thumbnail.ts';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
writeFileSync(join(root, 'CREDITS.md'), creditsMarkdown());
const only = process.argv.slice(2);
let bytes = 0;
for (const e of EXAMPLES) {
  if (only.length && !only.includes(e.id)) continue;
  const { fold } = importPattern(readFileSync(join(root, 'library', e.file), 'utf8'), { filename: e.file });
  const svg = thumbnailSvg(fold);
  bytes += svg.length;
  writeFileSync(join(root, 'thumbnails', `${e.id}.svg`), svg);
  process.stdout.write(`patterns/thumbnails/${e.id}.svg  ${svg.length} bytes\n`);
}
// Thumbnails of examples no longer in the catalogue go.
if (!only.length) {
  const ids = new Set(EXAMPLES.map((e) => e.id));
  for (const f of readdirSync(join(root, 'thumbnails'))) if (!ids.has(f.replace(/\.svg$/, ''))) rmSync(join(root, 'thumbnails', f));
}
process.stdout.write(`${bytes} bytes of thumbnails\n`);
