// An unexpected exception inside an importer (a bug, simulated here by a mock) is exit 1 with one stderr line
// that names the file; the stack appears only with --debug. Both commands, since each runs importPattern.
import { describe, expect, it, vi } from 'vitest';
import { run as convert } from '../../../app/cli/convert.ts';
import { run as simulate } from '../../../app/cli/simulate.ts';
import { memoryIo } from './memoryIo.ts';

vi.mock('../../../app/fold/import.ts', () => ({
  importPattern: () => {
    throw new TypeError("Cannot read properties of undefined (reading 'x')");
  },
}));

describe('internal errors', () => {
  it('convert: exit 1, one line naming the file, nothing written', async () => {
    const { io, out } = memoryIo({ 'a.fold': '{}' });
    expect(await convert(['a.fold', '--out', 'o.fold'], io)).toBe(1);
    expect(out.stderr).toBe("convert: a.fold: internal error: Cannot read properties of undefined (reading 'x') (--debug shows the stack)\n");
    expect(out.written).toEqual({});
  });
  it('simulate: the same; with --debug the stack follows the line', async () => {
    const { io, out } = memoryIo({ 'a.fold': '{}' });
    expect(await simulate(['a.fold', '--fold-percent', '10', '--out', 'o.fold'], io)).toBe(1);
    expect(out.stderr.split('\n')).toEqual(["simulate: a.fold: internal error: Cannot read properties of undefined (reading 'x') (--debug shows the stack)", '']);
    out.stderr = '';
    expect(await simulate(['a.fold', '--fold-percent', '10', '--out', 'o.fold', '--debug'], io)).toBe(1);
    const lines = out.stderr.trimEnd().split('\n');
    expect(lines[0]).toBe("simulate: a.fold: internal error: Cannot read properties of undefined (reading 'x')");
    expect(lines[1]).toMatch(/^TypeError: /);
    expect(lines.length).toBeGreaterThan(2);
    expect(out.written).toEqual({});
  });
});
