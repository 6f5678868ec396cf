// The frame every CLI command runs in (app/cli/command.ts): failures as one stderr line with the command's name
// and exit code, --help, the input's name in messages, unwritable outputs.
import { describe, expect, it } from 'vitest';
import { CliFailure, fail, parseCommandArgs, readInput, runCommand, writeOutput } from '../../../app/cli/command.ts';
import { memoryIo } from './memoryIo.ts';

const SPEC = { out: 'string', help: 'boolean' } as const;

describe('runCommand', () => {
  it('returns the body’s exit status and prints nothing of its own', async () => {
    const { io, out } = memoryIo();
    expect(await runCommand('cmd', io, async () => 0)).toBe(0);
    expect(out.stderr + out.stdout).toBe('');
  });
  it('turns a failure into one line `name: message` and its code (2 unless given)', async () => {
    const { io, out } = memoryIo();
    expect(await runCommand('cmd', io, async () => fail('bad thing\n  at line 3'))).toBe(2);
    expect(out.stderr).toBe('cmd: bad thing at line 3\n');
    expect(await runCommand('cmd', io, async () => fail('diverged', 1))).toBe(1);
  });
  it('lets any other error through (a bug, not a user mistake)', async () => {
    const { io } = memoryIo();
    await expect(runCommand('cmd', io, async () => { throw new TypeError('oops'); })).rejects.toThrow(TypeError);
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
