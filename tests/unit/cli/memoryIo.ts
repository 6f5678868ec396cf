// In-memory CliIo for the command tests: input files from a map, output captured; a path under /nonexistent/
// cannot be written (checkWritable says so too), and `events` records checks and writes in order.
import type { CliIo } from '../../../app/cli/args.ts';

export function memoryIo(files: Record<string, string> = {}) {
  const out = { stdout: '', stderr: '', written: {} as Record<string, string>, events: [] as string[] };
  const io: CliIo = {
    stdout: (t) => void (out.stdout += t),
    stderr: (t) => void (out.stderr += t),
    readText: async (p) => {
      if (p in files) return files[p];
      throw new Error(`ENOENT: no such file or directory, open '${p}'`);
    },
    checkWritable: async (p) => {
      out.events.push(`check ${p}`);
      if (p.startsWith('/nonexistent/')) throw new Error('folder /nonexistent does not exist');
    },
    writeText: async (p, t) => {
      out.events.push(`write ${p}`);
      if (p.startsWith('/nonexistent/')) throw new Error(`ENOENT: no such file or directory, open '${p}'`);
      out.written[p] = t;
    },
  };
  return { io, out };
}
