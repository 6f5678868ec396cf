// The examples menu's catalogue: 60 or more examples, each with its file in the build's folder, a category, a
// designer, a thumbnail; the original Origami Simulator's files unchanged; CREDITS.md lists every one.
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { importPattern } from '../../../app/fold/import.ts';
import { ORIGAMI_SIMULATOR_DIR } from '../../fixtures/reference.ts';
import { creditsMarkdown } from '../../../patterns/credits.ts';
import { CATEGORIES, EXAMPLES } from '../../../patterns/index.ts';
import { ORIGAMI_SIMULATOR_EXAMPLES, SKIPPED } from '../../../patterns/origamisimulator.ts';
import { thumbnailSvg } from '../../../patterns/thumbnail.ts';

const PATTERNS = join(dirname(fileURLToPath(import.meta.url)), '../../../patterns');
const LIB = join(PATTERNS, 'library');

function walk(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => (statSync(join(dir, f)).isDirectory() ? walk(join(dir, f)) : [join(dir, f)]));
}

describe('catalogue', () => {
  it('has 60 or more examples, unique ids, each in a known category with a designer and a full credit', () => {
    expect(EXAMPLES.length).toBeGreaterThanOrEqual(60);
    expect(new Set(EXAMPLES.map((e) => e.id)).size).toBe(EXAMPLES.length);
    for (const e of EXAMPLES) {
      expect(CATEGORIES, e.id).toContain(e.category);
      // A designer's name (a capital letter starts it) or "traditional", and the credit names them.
      expect(e.designer, e.id).toMatch(/^(traditional|after )|^[A-Z]/);
      expect(e.credit, e.id).toContain(e.designer.replace(/^after /, '').split(/[ ,(]/)[0]);
      expect(e.source.length, e.id).toBeGreaterThan(10);
      expect(e.licence.length, e.id).toBeGreaterThan(2);
      expect(e.defaultFoldPercent, e.id).toBeDefined();
      expect(Math.abs(e.defaultFoldPercent!), e.id).toBeLessThanOrEqual(100);
    }
    // Every category the menu shows has examples.
    for (const c of CATEGORIES) expect(EXAMPLES.some((e) => e.category === c), c).toBe(true);
  });

  it('every entry has its file in patterns/library (what the app build bundles), and every file there is listed', () => {
    const shipped = walk(LIB).map((p) => relative(LIB, p)).filter((f) => /\.(fold|svg)$/.test(f)).sort();
    expect(EXAMPLES.map((e) => e.file).sort()).toEqual(shipped);
    // The build's glob (patterns/exampleLibrary.ts) takes top-level .fold files and origamisimulator/**/*.{svg,fold}.
    for (const f of shipped) expect(/^[^/]+\.fold$|^origamisimulator\/.+\.(svg|fold)$/.test(f), f).toBe(true);
    const deps = readFileSync(join(PATTERNS, 'exampleLibrary.ts'), 'utf8');
    expect(deps).toContain("'./library/*.fold', './library/origamisimulator/**/*.{svg,fold}'");
  });

  it('the original Origami Simulator files are byte-for-byte copies of the reference files, with the licence', () => {
    for (const e of ORIGAMI_SIMULATOR_EXAMPLES) {
      const rel = e.file.replace(/^origamisimulator\//, '');
      expect(readFileSync(join(LIB, e.file)).equals(readFileSync(join(ORIGAMI_SIMULATOR_DIR, rel))), e.file).toBe(true);
    }
    expect(readFileSync(join(LIB, 'origamisimulator/LICENSE.OrigamiSimulator.txt'), 'utf8')).toMatch(/MIT License[\s\S]*Amanda Ghassaei/);
    // Every reference file is either shipped or listed as skipped with a reason.
    const refs = walk(ORIGAMI_SIMULATOR_DIR).map((p) => relative(ORIGAMI_SIMULATOR_DIR, p)).filter((f) => /\.(svg|fold)$/.test(f));
    const accounted = new Set([...ORIGAMI_SIMULATOR_EXAMPLES.map((e) => e.file.replace(/^origamisimulator\//, '')), ...SKIPPED.map((s) => s.file)]);
    for (const f of refs) expect(accounted.has(f), f).toBe(true);
  });

  it('CREDITS.md is what the catalogue makes and lists every example with its designer, and every skipped file', () => {
    const md = readFileSync(join(PATTERNS, 'CREDITS.md'), 'utf8');
    expect(md).toBe(creditsMarkdown());
    for (const e of EXAMPLES) expect(md, e.id).toMatch(new RegExp(`\\| \`${e.id}\` \\|[^\\n]*\\| ${e.designer.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')} \\|`));
    for (const s of SKIPPED) expect(md).toContain(s.file);
  });

  it('every example has a thumbnail; small ones are exactly what the thumbnail maker draws today', () => {
    const thumbs = readdirSync(join(PATTERNS, 'thumbnails')).sort();
    expect(thumbs).toEqual(EXAMPLES.map((e) => `${e.id}.svg`).sort());
    for (const id of ['valley-fold', 'bird-base', 'os-bird-base', 'os-flapping-bird', 'os-miyamoto-tower']) {
      const e = EXAMPLES.find((x) => x.id === id)!;
      const { fold } = importPattern(readFileSync(join(LIB, e.file), 'utf8'), { filename: e.file });
      expect(readFileSync(join(PATTERNS, 'thumbnails', `${id}.svg`), 'utf8'), id).toBe(thumbnailSvg(fold));
    }
  });
});
