// A tiny argv parser shared by the CLI commands: `--name value`, `--name=value`, boolean `--flag`, repeatable
// `--name a --name b`, positionals, `--` ending the flags, `-h` as `--help`. Mistakes are ArgError, one line.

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

/** A numeric value may start with '-' (`--z -1`), anything else starting with '--' is the next flag. */
const NUMBER = /^[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?$/;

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
      if (next !== undefined && (!next.startsWith('--') || (type === 'number' && NUMBER.test(next)))) {
        raw = next;
        i++;
      }
    }
    if (raw === undefined) throw new ArgError(`option --${name} needs a value`);
    if (type !== 'strings' && flags[name] !== undefined) throw new ArgError(`option --${name} given twice`);
    if (type === 'number') {
      if (!NUMBER.test(raw.trim()) || !Number.isFinite(Number(raw))) throw new ArgError(`option --${name} needs a number, got "${raw}"`);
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
  writeText(path: string, text: string): Promise<void>;
}

export const processIo: CliIo = {
  stdout: (t) => void process.stdout.write(t),
  stderr: (t) => void process.stderr.write(t),
  async readText(path) {
    const { readFile } = await import('node:fs/promises');
    if (path !== '-') return readFile(path, 'utf8');
    const chunks: Buffer[] = [];
    for await (const c of process.stdin) chunks.push(c as Buffer);
    return Buffer.concat(chunks).toString('utf8');
  },
  async writeText(path, text) {
    const { writeFile } = await import('node:fs/promises');
    await writeFile(path, text, 'utf8');
  },
};
