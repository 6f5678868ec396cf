// The issue-20 table: this app's CLI (simulate --frames 50,90) against the original Origami Simulator's recorded
// equilibria (tests/fixtures/original-equilibria.json), as shipped before (conditioned triangulation, kFace in the
// old bounding-box units) and with the original's settings (--triangulation original, kFace in its units).
//
//   npx tsx bench/experiments/originalAgreement.ts [--solver static|explicit]
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { run } from '../../app/cli/simulate.ts';
import { importPattern } from '../../app/fold/import.ts';
import type { TriangulationRule } from '../../app/fold/triangulate.ts';
import { compileModel } from '../../app/model/compile.ts';
import { memoryIo } from '../../tests/unit/cli/memoryIo.ts';
import { agreement, type Agreement, type OriginalCase } from './originalCompare.ts';

export const FIXTURE = 'tests/fixtures/original-equilibria.json';
export const REFERENCE_DIR = 'tests/fixtures/reference/origamisimulator';

/** Folds `file` with the CLI at the original's material and compares every frame with the original's. */
export async function compareWithOriginal(
  c: OriginalCase, rule: TriangulationRule, kFace: (faceStiffnessScale: number) => number, solver = 'static',
): Promise<Agreement[]> {
  const name = c.file.split('/').pop()!;
  const text = readFileSync(join(REFERENCE_DIR, c.file), 'utf8');
  const cp = importPattern(text, { filename: name, triangulation: rule }).fold;
  const model = compileModel(cp);
  const percents = c.frames.map((f) => f.foldPercent).join(',');
  const { io, out } = memoryIo({ [name]: text });
  const args = [name, '--frames', percents, '--solver', solver, '--out', 'o.fold', '--ea', '20', '--k-fold', '0.7',
    '--k-facet', '0.7', '--k-face', String(kFace(model.faceStiffnessScale)), '--triangulation', rule];
  const code = await run(args, io);
  if (code !== 0) throw new Error(`simulate ${args.join(' ')}: exit ${code}: ${out.stderr}`);
  const fold = JSON.parse(out.written['o.fold']);
  return c.frames.map((_, k) =>
    agreement(model, fold.vertices_coords, Float64Array.from(fold.file_frames[k].vertices_coords.flat()), c, k));
}

async function main(): Promise<void> {
  const si = process.argv.indexOf('--solver');
  const solver = si >= 0 ? process.argv[si + 1] : 'static';
  const doc = JSON.parse(readFileSync(FIXTURE, 'utf8')) as { cases: OriginalCase[] };
  const fmt = (a: Agreement) => `${a.distanceError.toExponential(1)}, ${a.flipped} of ${a.folds} flipped, ≤ ${a.maxAngleDiffDeg.toFixed(3)}°`;
  console.log('| pattern, fold % | as shipped | --triangulation original, kFace in its units |\n|---|---|---|');
  for (const c of doc.cases) {
    // As shipped: kFace 0.2 meant 0.2 in bounding-box units, i.e. 0.2 / faceStiffnessScale in the original's.
    const before = await compareWithOriginal(c, 'conditioned', (s) => 0.2 / s, solver);
    const after = await compareWithOriginal(c, 'original', () => 0.2, solver);
    c.frames.forEach((f, k) => console.log(`| ${c.file.split('/').pop()} ${f.foldPercent} | ${fmt(before[k])} | ${fmt(after[k])} |`));
  }
}

if (process.argv[1]?.endsWith('originalAgreement.ts')) {
  main().catch((e) => {
    console.error(e);
    process.exit(1);
  });
}
