import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { ArgError, parseArgs } from '../../../app/cli/args.ts';
import { run } from '../../../app/cli/convert.ts';
import { parseFold } from '../../../app/fold/parseFold.ts';
import { memoryIo } from './memoryIo.ts';
import { GAP_FOLD } from '../../fixtures/gapFold.ts';
import { REFERENCE_DIR } from '../../fixtures/reference.ts';

const ROOT = join(__dirname, '../../..');
const REFERENCE = REFERENCE_DIR;

const square = JSON.stringify({
  vertices_coords: [[0, 0], [1, 0], [1, 1], [0, 1]],
  edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
  edges_assignment: ['B', 'B', 'B', 'B', 'm'],
});

describe('parseArgs', () => {
  const spec = { out: 'string', n: 'number', quiet: 'boolean', pin: 'strings', help: 'boolean' } as const;
  it('reads flags, values, positionals, --name=value, repeats, negative numbers and --', () => {
    const r = parseArgs(['a', '--out', 'o.fold', '--n=-2.5', '--quiet', '--pin', '1', 'b', '--pin=2', '--', '--out'], spec);
    expect(r.flags).toEqual({ out: 'o.fold', n: -2.5, quiet: true, pin: ['1', '2'] });
    expect(r.positional).toEqual(['a', 'b', '--out']);
    expect(parseArgs(['--n', '-1e3', '-'], spec)).toEqual({ flags: { n: -1000 }, positional: ['-'] });
    expect(parseArgs(['-h'], spec).flags.help).toBe(true);
  });
  it.each([
    [['--bogus'], 'unknown option "--bogus"'],
    [['-x'], 'unknown option "-x" (options are written --name)'],
    [['--out'], 'option --out needs a value'],
    [['--out', '--quiet'], 'option --out needs a value'],
    [['--n', 'abc'], 'option --n needs a number, got "abc"'],
    [['--n', '1e999'], 'option --n needs a number, got "1e999"'],
    [['--quiet=yes'], 'option --quiet takes no value'],
    [['--out', 'a', '--out', 'b'], 'option --out given twice'],
  ])('%j → %s', (argv, message) => {
    expect(() => parseArgs(argv, spec)).toThrow(ArgError);
    expect(() => parseArgs(argv, spec)).toThrow(message);
  });
});

describe('convert run()', () => {
  it('--out writes triangulated FOLD and prints a one-line summary on stdout', async () => {
    const { io, out } = memoryIo({ 'sq.fold': square });
    expect(await run(['sq.fold', '--out', 'o.fold'], io)).toBe(0);
    expect(out.stderr).toBe('');
    expect(out.stdout.endsWith('\n')).toBe(true);
    expect(out.stdout.trim().split('\n')).toHaveLength(1);
    const summary = JSON.parse(out.stdout);
    expect(summary).toEqual({
      file: 'sq.fold',
      out: 'o.fold',
      vertices: 4,
      edges: 5,
      faces: 2,
      assignments: { B: 4, M: 1, V: 0, F: 0, U: 0, C: 0, J: 0 },
      warnings: [],
    });
    // The written file is FOLD 1.2 that our own parser reads back, consistent with the summary.
    const { fold } = parseFold(out.written['o.fold'], 'o.fold');
    expect(fold.file_spec).toBe(1.2);
    expect(fold.faces_vertices).toHaveLength(summary.faces);
    expect(fold.edges_foldAngle[4]).toBe(-180);
  });
  it('without --out: FOLD on stdout, summary on stderr', async () => {
    const { io, out } = memoryIo({ 'sq.fold': square });
    expect(await run(['sq.fold'], io)).toBe(0);
    expect(parseFold(out.stdout).fold.vertices_coords).toHaveLength(4);
    expect(JSON.parse(out.stderr).file).toBe('sq.fold');
  });
  it.each<[string, string[], Record<string, string>, RegExp]>([
    ['invalid FOLD', ['bad.fold'], { 'bad.fold': '{"vertices_coords": [[0,0],[1,0]], "edges_vertices": [[0,5]]}' },
      /^convert: bad\.fold: edges_vertices\[0\]\[1\]: refers to vertex 5 of 2/],
    ['truncated JSON', ['t.fold'], { 't.fold': '{"vertices_coords": [[0,0],\n[1,' }, /^convert: t\.fold:2:4: invalid JSON/],
    ['unknown format', ['x.txt'], { 'x.txt': 'hello' }, /^convert: x\.txt: unknown pattern format/],
    ['missing file', ['nope.fold'], {}, /^convert: cannot read nope\.fold: ENOENT/],
    ['unknown flag', ['sq.fold', '--frobnicate'], { 'sq.fold': square }, /^convert: unknown option "--frobnicate"/],
    ['no input', [], {}, /^convert: expected one input file, got 0/],
    ['two inputs', ['a', 'b'], {}, /^convert: expected one input file, got 2/],
    ['bad --format', ['sq.fold', '--format', 'pdf'], { 'sq.fold': square }, /^convert: --format must be one of/],
    ['negative --epsilon', ['sq.fold', '--epsilon', '-1'], { 'sq.fold': square }, /^convert: --epsilon must be ≥ 0/],
    ['zero --curve-tolerance', ['sq.fold', '--curve-tolerance', '0'], { 'sq.fold': square }, /^convert: --curve-tolerance must be > 0, got 0/],
    ['bad --triangulation', ['sq.fold', '--triangulation', 'delaunay'], { 'sq.fold': square },
      /^convert: --triangulation must be one of conditioned, original, got "delaunay"\n$/],
    ['unwritable --out', ['sq.fold', '--out', '/nonexistent/o.fold'], { 'sq.fold': square }, /^convert: cannot write --out \/nonexistent\/o\.fold: folder \/nonexistent does not exist\n$/],
  ])('%s → exit 2, one line on stderr, nothing on stdout', async (_what, args, files, line) => {
    const { io, out } = memoryIo(files);
    expect(await run(args, io)).toBe(2);
    expect(out.stderr).toMatch(line);
    expect(out.stderr.split('\n')).toEqual([expect.any(String), '']);
    expect(out.stdout).toBe('');
  });
  it('--triangulation reaches the importer', async () => {
    // The quad of tests/unit/fold/triangulate.test.ts: shorter diagonal 1–3, better-conditioned 0–2.
    const quad = JSON.stringify({ vertices_coords: [[0, 0], [3, 0], [3, 3], [-1, 1]], edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0]], edges_assignment: ['B', 'B', 'B', 'B'] });
    const join = async (args: string[]) => {
      const { io, out } = memoryIo({ 'q.fold': quad });
      expect(await run(['q.fold', ...args, '--out', 'o.fold'], io)).toBe(0);
      const fold = parseFold(out.written['o.fold']).fold;
      return fold.edges_vertices.filter((_, e) => fold.edges_assignment![e] === 'J').map((p) => [...p].sort().join('–'));
    };
    expect(await join([])).toEqual(['0–2']);
    expect(await join(['--triangulation', 'original'])).toEqual(['1–3']);
    expect(await join(['--triangulation', 'conditioned'])).toEqual(['0–2']);
  });
  it('--epsilon and --curve-tolerance reach the importer', async () => {
    // GAP_FOLD: two vertices 0.2 apart; a circle of radius 100 flattens to more rim points at a finer tolerance.
    const circle = '<svg xmlns="http://www.w3.org/2000/svg"><circle cx="0" cy="0" r="100" stroke="#000" fill="none"/></svg>';
    const vertices = async (args: string[]) => {
      const { io, out } = memoryIo({ 'gap.fold': GAP_FOLD, 'c.svg': circle });
      expect(await run([...args, '--out', 'o.fold'], io)).toBe(0);
      return JSON.parse(out.stdout).vertices as number;
    };
    expect(await vertices(['gap.fold', '--epsilon', '0.1'])).toBe(6);
    expect(await vertices(['gap.fold', '--epsilon', '0.3'])).toBe(5);
    expect(await vertices(['c.svg', '--curve-tolerance', '1e-4'])).toBeGreaterThan(await vertices(['c.svg', '--curve-tolerance', '1e-2']));
  });
  it('--format overrides detection', async () => {
    const cp = '1 0 0 1 0\n1 1 0 1 1\n1 1 1 0 1\n1 0 1 0 0\n3 0 0 1 1\n';
    const { io, out } = memoryIo({ 'lines.dat': cp });
    expect(await run(['lines.dat', '--format', 'cp', '--out', 'o.fold'], io)).toBe(0);
    expect(JSON.parse(out.stdout).assignments.V).toBe(1);
  });
  it('--help prints the usage and exits 0', async () => {
    const { io, out } = memoryIo();
    expect(await run(['--help'], io)).toBe(0);
    expect(out.stdout).toMatch(/^usage: npm run cli -- convert IN/);
  });
});

describe('convert through the real CLI (spawned, slow: two cases)', () => {
  const cli = (args: string[]) =>
    spawnSync('npx', ['tsx', 'app/cli/main.ts', 'convert', ...args], { cwd: ROOT, encoding: 'utf8', timeout: 60_000 });
  it('converts a reference SVG to a file', { timeout: 90_000 }, () => {
    const dir = mkdtempSync(join(tmpdir(), 'convert-'));
    const outFile = join(dir, 'bird.fold');
    const r = cli([join(REFERENCE, 'origamisimulator/Bases/birdBase.svg'), '--out', outFile]);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    const summary = JSON.parse(r.stdout);
    const { fold } = parseFold(readFileSync(outFile, 'utf8'));
    expect(fold.vertices_coords).toHaveLength(summary.vertices);
    expect(fold.edges_vertices).toHaveLength(summary.edges);
    expect(summary.assignments.M + summary.assignments.V).toBeGreaterThan(0);
  });
  it('bad input: exit 2, one line on stderr naming the file', { timeout: 90_000 }, () => {
    const dir = mkdtempSync(join(tmpdir(), 'convert-'));
    const bad = join(dir, 'bad.fold');
    writeFileSync(bad, '{"vertices_coords": [[0, "x"]]}');
    const r = cli([bad]);
    expect(r.status).toBe(2);
    expect(r.stdout).toBe('');
    expect(r.stderr).toBe(`convert: ${bad}: vertices_coords[0][1]: "x" is not a finite number\n`);
  });
});
