// The frame every CLI command runs in (app/cli/command.ts): failures as one stderr line with the command's name
// and exit code, --help, the input's name in messages, unwritable outputs.
import { describe, expect, it } from 'vitest';
import { CliFailure, checkOutputs, fail, parseCommandArgs, readInput, runCommand, writeOutput, type RunContext } from '../../../app/cli/command.ts';
import { memoryIo } from './memoryIo.ts';

const SPEC = { out: 'string', help: 'boolean' } as const;

describe('runCommand', () => {
  it('returns the body’s exit status and prints nothing of its own', async () => {
    const { io, out } = memoryIo();
    expect(await runCommand('cmd', io, [], async () => 0)).toBe(0);
    expect(out.stderr + out.stdout).toBe('');
  });
  it('turns a failure into one line `name: message` and its code (2 unless given)', async () => {
    const { io, out } = memoryIo();
    expect(await runCommand('cmd', io, [], async () => fail('bad thing\n  at line 3'))).toBe(2);
    expect(out.stderr).toBe('cmd: bad thing at line 3\n');
    expect(await runCommand('cmd', io, [], async () => fail('diverged', 1))).toBe(1);
  });
  it('an internal error (a bug) is exit 1 and one line naming the file; the stack only with --debug', async () => {
    const { io, out } = memoryIo({ 'in.fold': '{}' });
    const body = async (ctx: RunContext) => {
      await readInput(io, 'in.fold', ctx);
      throw new TypeError('oops\n  more');
    };
    expect(await runCommand('cmd', io, ['in.fold'], body)).toBe(1);
    expect(out.stderr).toBe('cmd: in.fold: internal error: oops more (--debug shows the stack)\n');
    expect(out.stderr.split('\n')).toHaveLength(2);
    out.stderr = '';
    expect(await runCommand('cmd', io, ['in.fold', '--debug'], body)).toBe(1);
    const lines = out.stderr.trimEnd().split('\n');
    expect(lines[0]).toBe('cmd: in.fold: internal error: oops more');
    expect(lines[1]).toMatch(/^TypeError: oops/);
    expect(lines.some((l) => /^\s+at /.test(l))).toBe(true);
  });
  it('before the input is read, an internal error names no file', async () => {
    const { io, out } = memoryIo();
    expect(await runCommand('cmd', io, [], async () => { throw new RangeError('x'); })).toBe(1);
    expect(out.stderr).toBe('cmd: internal error: x (--debug shows the stack)\n');
  });
});

describe('parseCommandArgs', () => {
  it('parses, or prints the help and gives null', () => {
    const { io, out } = memoryIo();
    expect(parseCommandArgs('cmd', ['in', '--out', 'o'], SPEC, 'HELP', io)).toEqual({ flags: { out: 'o' }, positional: ['in'] });
    expect(out.stdout).toBe('');
    expect(parseCommandArgs('cmd', ['-h'], SPEC, 'HELP', io)).toBeNull();
    expect(out.stdout).toBe('HELP\n');
  });
  it('a bad argument fails and points at --help', () => {
    const { io } = memoryIo();
    expect(() => parseCommandArgs('cmd', ['--nope'], SPEC, 'HELP', io)).toThrow(CliFailure);
    expect(() => parseCommandArgs('cmd', ['--nope'], SPEC, 'HELP', io)).toThrow('unknown option "--nope" (see cmd --help)');
  });
});

describe('readInput / writeOutput', () => {
  it('reads a file by name; standard input is called stdin', async () => {
    const { io } = memoryIo({ 'a.fold': 'A', '-': 'S' });
    expect(await readInput(io, 'a.fold')).toEqual({ filename: 'a.fold', text: 'A' });
    expect(await readInput(io, '-')).toEqual({ filename: 'stdin', text: 'S' });
    await expect(readInput(memoryIo().io, '-')).rejects.toThrow(/^cannot read stdin: ENOENT/);
  });
  it('writes, or fails naming the path', async () => {
    const { io, out } = memoryIo();
    await writeOutput(io, 'o.json', '{}');
    expect(out.written).toEqual({ 'o.json': '{}' });
    await expect(writeOutput(io, '/nonexistent/o.json', '{}')).rejects.toThrow(/^cannot write \/nonexistent\/o\.json: ENOENT/);
  });
});

describe('checkOutputs', () => {
  it('checks every output path and refuses two options naming one file', async () => {
    const { io, out } = memoryIo();
    await checkOutputs(io, [['--out', 'o.fold'], ['--report', undefined]]);
    expect(out.events).toEqual(['check o.fold']);
    await expect(checkOutputs(io, [['--out', 'o.fold'], ['--report', '/nonexistent/r.json']])).rejects.toThrow(
      'cannot write --report /nonexistent/r.json: folder /nonexistent does not exist',
    );
    await expect(checkOutputs(io, [['--out', 'x'], ['--report', 'x']])).rejects.toThrow('--report and --out name the same file x');
    expect(out.written).toEqual({});
  });
});
