// What every CLI command does around its own work: argv parsed against its spec with --help, the input file
// read ('-' is standard input), output paths checked before anything is written, outputs written atomically,
// and any failure turned into one stderr line that starts with the command's name, with its exit status
// (2 bad input or arguments unless said otherwise; 1 for an internal error, whose stack only --debug prints).
import { ArgError, parseArgs, processIo, type CliIo, type FlagSpec, type ParsedArgs } from './args.ts';

export class CliFailure extends Error {
  constructor(message: string, readonly code = 2) {
    super(message);
    this.name = 'CliFailure';
  }
}

/** Ends the command: runCommand prints the message and returns the code. */
export function fail(message: string, code = 2): never {
  throw new CliFailure(message, code);
}

/** What runCommand knows of the run: the input's name once read (for internal-error messages) and --debug. */
export interface RunContext {
  file?: string;
  debug: boolean;
}

/**
 * Runs a command's body; a CliFailure becomes `name: message` (on one line) on stderr and its exit code. Any
 * other exception is a bug: one line naming the file and the error, exit 1, and the stack only with --debug.
 */
export async function runCommand(
  name: string, io: CliIo, args: readonly string[], body: (ctx: RunContext) => Promise<number>,
): Promise<number> {
  const end = args.indexOf('--');
  const ctx: RunContext = { debug: (end < 0 ? args : args.slice(0, end)).includes('--debug') };
  try {
    return await body(ctx);
  } catch (e) {
    if (e instanceof CliFailure) {
      io.stderr(`${name}: ${oneLine(e.message)}\n`);
      return e.code;
    }
    const where = ctx.file !== undefined ? `${ctx.file}: ` : '';
    io.stderr(`${name}: ${where}internal error: ${oneLine(errorText(e))}${ctx.debug ? '' : ' (--debug shows the stack)'}\n`);
    if (ctx.debug && e instanceof Error && e.stack) io.stderr(e.stack + '\n');
    return 1;
  }
}

function oneLine(s: string): string {
  return s.replace(/\s*\n\s*/g, ' ');
}

/** The parsed argv, or null once --help has printed the help text (the command then exits 0). */
export function parseCommandArgs<S extends FlagSpec & { help: 'boolean' }>(
  name: string, args: readonly string[], spec: S, help: string, io: CliIo,
): ParsedArgs<S> | null {
  let parsed: ParsedArgs<S>;
  try {
    parsed = parseArgs(args, spec);
  } catch (e) {
    if (e instanceof ArgError) fail(`${e.message} (see ${name} --help)`);
    throw e;
  }
  if (!parsed.flags.help) return parsed;
  io.stdout(help + '\n');
  return null;
}

/**
 * A command that reads one input file: its `run(args, io)` parses argv against `spec` (--help prints `help`; exactly
 * one positional, the input) and runs `body` under runCommand.
 */
export function inputCommand<S extends FlagSpec & { help: 'boolean' }>(
  name: string, spec: S, help: string,
  body: (flags: ParsedArgs<S>['flags'], input: string, io: CliIo, ctx: RunContext) => Promise<number>,
): (args: string[], io?: CliIo) => Promise<number> {
  return (args, io = processIo) => runCommand(name, io, args, async (ctx) => {
    const parsed = parseCommandArgs(name, args, spec, help, io);
    if (!parsed) return 0;
    const { flags, positional } = parsed;
    if (positional.length !== 1) fail(`expected one input file, got ${positional.length} (see ${name} --help)`);
    return body(flags, positional[0], io, ctx);
  });
}

/** Reads the input file; `filename` is what messages call it ('stdin' for '-'). */
export async function readInput(io: CliIo, input: string, ctx?: RunContext): Promise<{ filename: string; text: string }> {
  const filename = input === '-' ? 'stdin' : input;
  if (ctx) ctx.file = filename;
  try {
    return { filename, text: await io.readText(input) };
  } catch (e) {
    fail(`cannot read ${filename}: ${errorText(e)}`);
  }
}

/**
 * Checks every output path before the command writes anything (and before it does its work): each must be
 * writable, and no two may be the same file. Fails with exit 2 naming the option.
 */
export async function checkOutputs(io: CliIo, outputs: readonly [option: string, path: string | undefined][]): Promise<void> {
  const seen = new Map<string, string>();
  for (const [option, path] of outputs) {
    if (path === undefined) continue;
    const other = seen.get(path);
    if (other !== undefined) fail(`${option} and ${other} name the same file ${path}`);
    seen.set(path, option);
    try {
      await io.checkWritable(path);
    } catch (e) {
      fail(`cannot write ${option} ${path}: ${errorText(e)}`);
    }
  }
}

/** Writes one output (atomically: see CliIo.writeText); a failure is exit 2 naming the path. */
export async function writeOutput(io: CliIo, path: string, text: string): Promise<void> {
  try {
    await io.writeText(path, text);
  } catch (e) {
    fail(`cannot write ${path}: ${errorText(e)}`);
  }
}

export function errorText(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}
