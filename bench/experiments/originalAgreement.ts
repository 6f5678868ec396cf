// The issue-20 table: this app's CLI (simulate --frames 50,90) against the original Origami Simulator's recorded
// equilibria (tests/fixtures/original-equilibria.json), as shipped before (conditioned triangulation, kFace in the
// old bounding-box units), with today's defaults (conditioned, kFace in the original's units) and with the
// original's settings (--triangulation original), the last also on the original's recorded triangles.
//
//   npx tsx bench/experiments/originalAgreement.ts [--solver static|explicit]
import { readFileSync } from 'node:fs';
import { compareWithOriginal, FIXTURE, type Agreement, type OriginalCase } from '../../tests/unit/model/originalCompare.ts';

async function main(): Promise<void> {
  const si = process.argv.indexOf('--solver');
  const solver = si >= 0 ? process.argv[si + 1] : 'static';
  const doc = JSON.parse(readFileSync(FIXTURE, 'utf8')) as { cases: OriginalCase[] };
  const fmt = (a: Agreement) => `${a.distanceError.toExponential(1)}, ${a.flipped} of ${a.folds} flipped, ≤ ${a.maxAngleDiffDeg.toFixed(3)}°`;
  console.log('| pattern, fold % | shipped before | default now | --triangulation original | the same on its recorded triangles |\n|---|---|---|---|---|');
  for (const c of doc.cases) {
    // As shipped: kFace 0.2 meant 0.2 in bounding-box units, i.e. 0.2 / faceStiffnessScale in the original's.
    const before = await compareWithOriginal(c, 'conditioned', (s) => 0.2 / s, solver);
    const now = await compareWithOriginal(c, 'conditioned', () => 0.2, solver);
    const after = await compareWithOriginal(c, 'original', () => 0.2, solver);
    const mesh = await compareWithOriginal(c, 'original', () => 0.2, solver, 'recorded');
    c.frames.forEach((f, k) => console.log(
      `| ${c.file.split('/').pop()} ${f.foldPercent}${f.lastMove > 2e-6 ? ' (original not at rest)' : ''} | ${fmt(before[k])} | ${fmt(now[k])} | ${fmt(after[k])} | ${fmt(mesh[k])} |`));
  }
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
