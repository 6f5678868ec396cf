// `npx tsx patterns/build.ts` (or `npm run patterns`): regenerates every file in patterns/library from its
// generator (patterns/generators/library.ts). Deterministic: running it twice changes nothing.
import { writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildLibrary } from './generators/library.ts';

const dir = join(dirname(fileURLToPath(import.meta.url)), 'library');
for (const [file, text] of buildLibrary()) {
  writeFileSync(join(dir, file), text);
  process.stdout.write(`patterns/library/${file}  ${text.length} bytes\n`);
}
