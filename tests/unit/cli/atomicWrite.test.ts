// The CLI's real file I/O (processIo): outputs checked before the first write, every write a temporary file
// renamed over the target, so a failure leaves no partial or clobbered file; and simulate end to end on disk.
import { chmodSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, statSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { processIo, type CliIo } from '../../../app/cli/args.ts';
import { run as simulate } from '../../../app/cli/simulate.ts';
import { run as convert } from '../../../app/cli/convert.ts';

const square = JSON.stringify({
  vertices_coords: [[0, 0], [1, 0], [1, 1], [0, 1]],
  edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
  edges_assignment: ['B', 'B', 'B', 'B', 'V'],
});

/** processIo with the console captured. */
function diskIo() {
  const out = { stdout: '', stderr: '' };
  const io: CliIo = { ...processIo, stdout: (t) => void (out.stdout += t), stderr: (t) => void (out.stderr += t) };
  return { io, out };
}

describe('processIo.writeText', () => {
  it('creates, then replaces whole, keeping the permissions and leaving no temporary file', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'atomic-'));
    const p = join(dir, 'o.txt');
    await processIo.writeText(p, 'one');
    expect(readFileSync(p, 'utf8')).toBe('one');
    chmodSync(p, 0o640);
    await processIo.writeText(p, 'two');
    expect(readFileSync(p, 'utf8')).toBe('two');
    expect(statSync(p).mode & 0o777).toBe(0o640);
    expect(readdirSync(dir)).toEqual(['o.txt']);
  });
  it('writes through a symlink to its target (the link stays a link)', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'atomic-'));
    writeFileSync(join(dir, 'real.txt'), 'old');
    symlinkSync('real.txt', join(dir, 'link.txt'));
    await processIo.writeText(join(dir, 'link.txt'), 'new');
    expect(readFileSync(join(dir, 'real.txt'), 'utf8')).toBe('new');
    expect(readdirSync(dir).sort()).toEqual(['link.txt', 'real.txt']);
  });
  it('a failed rename (the target is a folder) throws and leaves nothing behind', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'atomic-'));
    mkdirSync(join(dir, 'sub'));
    writeFileSync(join(dir, 'sub', 'keep'), 'k');
    await expect(processIo.writeText(join(dir, 'sub'), 'x')).rejects.toThrow();
    expect(readdirSync(dir)).toEqual(['sub']);
    expect(readdirSync(join(dir, 'sub'))).toEqual(['keep']);
  });
});

describe('processIo.checkWritable', () => {
  it('accepts a new or existing file, refuses a missing folder or a folder', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'atomic-'));
    await processIo.checkWritable(join(dir, 'new.fold'));
    writeFileSync(join(dir, 'old.fold'), 'x');
    await processIo.checkWritable(join(dir, 'old.fold'));
    await expect(processIo.checkWritable(join(dir, 'no', 'o.fold'))).rejects.toThrow(`folder ${join(dir, 'no')} does not exist`);
    await expect(processIo.checkWritable(dir)).rejects.toThrow('it is a directory');
    expect(readdirSync(dir)).toEqual(['old.fold']); // checking writes nothing
  });
});

describe('simulate and convert on disk', () => {
  it('simulate --report /nonexistent/r.json exits 2 before writing OUT: a new OUT is absent, an old one unchanged', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'sim-'));
    const input = join(dir, 'sq.fold');
    writeFileSync(input, square);
    const outFile = join(dir, 'o.fold');
    const args = [input, '--fold-percent', '10', '--steps', '3', '--out', outFile, '--report', '/nonexistent/r.json'];
    const a = diskIo();
    expect(await simulate(args, a.io)).toBe(2);
    expect(a.out.stderr).toBe('simulate: cannot write --report /nonexistent/r.json: folder /nonexistent does not exist\n');
    expect(readdirSync(dir)).toEqual(['sq.fold']);
    writeFileSync(outFile, 'previous result');
    const b = diskIo();
    expect(await simulate(args, b.io)).toBe(2);
    expect(readFileSync(outFile, 'utf8')).toBe('previous result');
    expect(readdirSync(dir).sort()).toEqual(['o.fold', 'sq.fold']);
  });
  it('simulate writes OUT and the report when both can be written', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'sim-'));
    const input = join(dir, 'sq.fold');
    writeFileSync(input, square);
    const { io, out } = diskIo();
    expect(await simulate([input, '--fold-percent', '10', '--steps', '3', '--out', join(dir, 'o.fold'), '--report', join(dir, 'r.json')], io)).toBe(0);
    expect(out.stderr).toBe('');
    expect(JSON.parse(readFileSync(join(dir, 'r.json'), 'utf8')).steps).toBe(3);
    expect(JSON.parse(readFileSync(join(dir, 'o.fold'), 'utf8')).file_frames).toHaveLength(1);
    expect(readdirSync(dir).sort()).toEqual(['o.fold', 'r.json', 'sq.fold']);
  });
  it('convert with bad input leaves an existing OUT as it was', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'conv-'));
    writeFileSync(join(dir, 'bad.fold'), '{"vertices_coords": [[0, 0], [1e308, 0], [-1e308, 1]], "edges_vertices": [[0, 1], [1, 2], [2, 0]]}');
    writeFileSync(join(dir, 'o.fold'), 'previous');
    const { io, out } = diskIo();
    expect(await convert([join(dir, 'bad.fold'), '--out', join(dir, 'o.fold')], io)).toBe(2);
    expect(out.stderr).toMatch(/^convert: .*bad\.fold: vertices_coords: coordinates reach 1\.00e\+308/);
    expect(readFileSync(join(dir, 'o.fold'), 'utf8')).toBe('previous');
    expect(readdirSync(dir).sort()).toEqual(['bad.fold', 'o.fold']);
  });
});
