// A tiny argv parser shared by the CLI commands: `--name value`, `--name=value`, boolean `--flag`, repeatable
// `--name a --name b`, positionals, `--` ending the flags, `-h` as `--help`. Mistakes are ArgError, one line.

import { isNumber } from '../fold/number.ts';

export type FlagType = 'string' | 'number' | 'boolean' | 'strings';
export type FlagSpec = Record<string, FlagType>;

type Value<T extends FlagType> = T extends 'string' ? string : T extends 'number' ? number : T extends 'boolean' ? boolean : string[];
export type FlagValues<S extends FlagSpec> = { [K in keyof S]?: Value<S[K]> };

export interface ParsedArgs<S extends FlagSpec> {
  flags: FlagValues<S>;
  positional: string[];
}

export class ArgError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'ArgError';
  }
}


export function parseArgs<S extends FlagSpec>(argv: readonly string[], spec: S): ParsedArgs<S> {
  const flags: Record<string, unknown> = {};
  const positional: string[] = [];
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--') {
      for (let k = i + 1; k < argv.length; k++) positional.push(argv[k]);
      break;
    }
    if (arg === '-h' && Object.hasOwn(spec, 'help')) {
      flags.help = true;
      continue;
    }
    if (!arg.startsWith('-') || arg === '-') {
      positional.push(arg); // '-' conventionally means stdin/stdout
      continue;
    }
    if (!arg.startsWith('--')) throw new ArgError(`unknown option "${arg}" (options are written --name)`);
    const eq = arg.indexOf('=');
    const name = arg.slice(2, eq < 0 ? undefined : eq);
    if (!Object.hasOwn(spec, name)) throw new ArgError(`unknown option "--${name}"`);
    const type = spec[name];
    if (type === 'boolean') {
      if (eq >= 0) throw new ArgError(`option --${name} takes no value`);
      flags[name] = true;
      continue;
    }
    let raw: string | undefined;
    if (eq >= 0) raw = arg.slice(eq + 1);
    else {
      const next = argv[i + 1];
      // The value may be a negative number (`--z -1`); anything else starting with '--' is the next flag.
      if (next !== undefined && (!next.startsWith('--') || (type === 'number' && isNumber(next)))) {
        raw = next;
        i++;
      }
    }
    if (raw === undefined) throw new ArgError(`option --${name} needs a value`);
    if (type !== 'strings' && flags[name] !== undefined) throw new ArgError(`option --${name} given twice`);
    if (type === 'number') {
      if (!isNumber(raw.trim()) || !Number.isFinite(Number(raw))) throw new ArgError(`option --${name} needs a number, got "${raw}"`);
      flags[name] = Number(raw);
    } else if (type === 'strings') {
      ((flags[name] ??= []) as string[]).push(raw);
    } else flags[name] = raw;
  }
  return { flags: flags as FlagValues<S>, positional };
}

/** Where a command reads and writes; tests pass their own to capture output without spawning. */
export interface CliIo {
  stdout(text: string): void;
  stderr(text: string): void;
  /** '-' reads standard input. */
  readText(path: string): Promise<string>;
  /** Throws (a one-line reason) unless `path` can be written: its folder exists and it is not a folder. */
  checkWritable(path: string): Promise<void>;
  /** Replaces `path` atomically: the old file stays whole until the new one is complete. */
  writeText(path: string, text: string): Promise<void>;
  /** Where a long command reports how far it is (one line, rewritten in place); absent when no one watches. */
  progress?(line: string): void;
}

type Fs = typeof import('node:fs/promises');
const fs = (): Promise<Fs> => import('node:fs/promises');
const errno = (e: unknown): string | undefined => (e as { code?: string }).code;

/** The file a path names once symlinks are followed (a rename must replace the target, not the link). */
async function target(f: Fs, path: string): Promise<string> {
  try {
    return await f.realpath(path);
  } catch (e) {
    if (errno(e) === 'ENOENT') return path;
    throw e;
  }
}

export const processIo: CliIo = {
  stdout: (t) => void process.stdout.write(t),
  stderr: (t) => void process.stderr.write(t),
  // Only to a terminal: a log or a pipe gets the final summary alone.
  ...(process.stderr.isTTY ? { progress: (line: string) => void process.stderr.write(`\r${line}\x1b[K`) } : {}),
  async readText(path) {
    const { readFile } = await fs();
    if (path !== '-') return readFile(path, 'utf8');
    const chunks: Buffer[] = [];
    for await (const c of process.stdin) chunks.push(c as Buffer);
    return Buffer.concat(chunks).toString('utf8');
  },
  async checkWritable(path) {
    const f = await fs();
    const { dirname } = await import('node:path');
    const { constants } = await import('node:fs');
    if (path === '') throw new Error('empty path');
    const real = await target(f, path);
    const st = await f.stat(real).catch((e: unknown) => (errno(e) === 'ENOENT' ? null : Promise.reject(e)));
    if (st?.isDirectory()) throw new Error('it is a directory');
    if (st && !st.isFile()) return f.access(real, constants.W_OK); // a device or pipe is written in place
    const dir = dirname(real);
    const ds = await f.stat(dir).catch((e: unknown) => Promise.reject(errno(e) === 'ENOENT' ? new Error(`folder ${dir} does not exist`) : e));
    if (!ds.isDirectory()) throw new Error(`${dir} is not a folder`);
    // The temporary file is created next to the target, so the folder must be writable, not only the file.
    await f.access(dir, constants.W_OK);
    if (st) await f.access(real, constants.W_OK);
  },
  async writeText(path, text) {
    const f = await fs();
    const { basename, dirname, join } = await import('node:path');
    const real = await target(f, path);
    const st = await f.stat(real).catch(() => null);
    if (st && !st.isFile() && !st.isDirectory()) return f.writeFile(real, text, 'utf8'); // /dev/stdout, a pipe
    // Write a temporary file in the same folder (same file system), flush it, then rename it over the target:
    // readers see the old file or the new one, never a partial one, and a failure leaves the old file as it was.
    const tmp = join(dirname(real), `.${basename(real)}.${process.pid}.${Date.now().toString(36)}${Math.random().toString(36).slice(2, 8)}.tmp`);
    let handle: Awaited<ReturnType<Fs['open']>> | undefined;
    try {
      handle = await f.open(tmp, 'wx', 0o666);
      if (st) await handle.chmod(st.mode & 0o7777); // keep the replaced file's permissions
      await handle.writeFile(text, 'utf8');
      await handle.sync();
      await handle.close();
      handle = undefined;
      await f.rename(tmp, real);
    } catch (e) {
      await handle?.close().catch(() => {});
      await f.rm(tmp, { force: true }).catch(() => {});
      throw e;
    }
  },
};
