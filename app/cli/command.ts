// What every CLI command does around its own work: argv parsed against its spec with --help, the input file
// read ('-' is standard input), outputs written, and any failure turned into one stderr line that starts with
// the command's name, with its exit status (2 bad input or arguments unless said otherwise).
import { ArgError, parseArgs, type CliIo, type FlagSpec, type ParsedArgs } from './args.ts';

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

/** Runs a command's body; a CliFailure becomes `name: message` (on one line) on stderr and its exit code. */
export async function runCommand(name: string, io: CliIo, body: () => Promise<number>): Promise<number> {
  try {
    return await body();
  } catch (e) {
    if (!(e instanceof CliFailure)) throw e;
    io.stderr(`${name}: ${e.message.replace(/\s*\n\s*/g, ' ')}\n`);
    return e.code;
  }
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

/** Reads the input file; `filename` is what messages call it ('stdin' for '-'). */
export async function readInput(io: CliIo, input: string): Promise<{ filename: string; text: string }> {
  const filename = input === '-' ? 'stdin' : input;
  try {
    return { filename, text: await io.readText(input) };
  } catch (e) {
    fail(`cannot read ${filename}: ${errorText(e)}`);
  }
}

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
