// patterns/CREDITS.md, made from the catalogue (patterns/tools/catalogue.ts writes it; a unit test compares).
import { CATEGORIES, EXAMPLES } from './index.ts';
import { ORIGAMI_SIMULATOR_COMMIT, ORIGAMI_SIMULATOR_LICENCE, SKIPPED } from './origamisimulator.ts';

const cell = (s: string) => s.replace(/\|/g, '\\|');

export function creditsMarkdown(): string {
  const out = [
    '# Credits of the example library',
    '',
    'Made by `npx tsx patterns/tools/catalogue.ts` from `patterns/index.ts` and `patterns/origamisimulator.ts`: edit those, not this file.',
    '',
    '- **Generated** examples (`patterns/library/*.fold`) are written by this repository’s generators',
    '  (`patterns/generators/`); the designs they draw are credited below.',
    `- **Origami Simulator** examples (\`patterns/library/origamisimulator/\`) are byte-for-byte copies of the example files of`,
    `  Amanda Ghassaei’s Origami Simulator (github.com/amandaghassaei/OrigamiSimulator, \`assets/\` at commit \`${ORIGAMI_SIMULATOR_COMMIT.slice(0, 12)}\`),`,
    `  licence ${ORIGAMI_SIMULATOR_LICENCE}. The designers are those the original app credits`,
    '  (its `index.html`, `#authorMoreInfo`); a file it credits to no one is listed as traditional where the design is, else',
    '  as Amanda Ghassaei’s.',
    '',
    `${EXAMPLES.length} examples.`,
    '',
  ];
  for (const cat of CATEGORIES) {
    const list = EXAMPLES.filter((e) => e.category === cat);
    if (list.length === 0) continue;
    out.push(`## ${cat} (${list.length})`, '', '| id | title | designer | credit | source | licence |', '|---|---|---|---|---|---|');
    for (const e of list) {
      out.push(`| \`${e.id}\` | ${cell(e.title)} | ${cell(e.designer)} | ${cell(e.credit)} | ${cell(e.source)} | ${cell(e.licence)} |`);
    }
    out.push('');
  }
  out.push('## Not shipped', '', 'Files of the original app left out, and why:', '', '| file | why |', '|---|---|');
  for (const s of SKIPPED) out.push(`| \`${s.file}\` | ${cell(s.reason)} |`);
  out.push('');
  return out.join('\n');
}
