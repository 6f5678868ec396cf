// `npm run cli -- <command> …`: runs from source through tsx, no build step.
// Each command module exports `run(args): Promise<number>` returning the exit status
// (0 ok, 2 bad input or arguments, with one line on stderr saying what and where).

const commands: Record<string, () => Promise<{ run(args: string[]): Promise<number> }>> = {
  convert: () => import('./convert.ts'),
  simulate: () => import('./simulate.ts'),
};

const usage = `usage: npm run cli -- <command> [options]
commands:
  convert IN [--out OUT.fold]            any supported pattern → clean, triangulated FOLD 1.2
  simulate IN --fold-percent P [...]     fold it with the CPU solver; --help for the options`;

async function main(argv: string[]): Promise<number> {
  const [name, ...rest] = argv;
  if (!name || name === '--help' || name === '-h') {
    process.stdout.write(usage + '\n');
    return name ? 0 : 2;
  }
  const load = commands[name];
  if (!load) {
    process.stderr.write(`origami: unknown command "${name}"\n${usage}\n`);
    return 2;
  }
  return (await load()).run(rest);
}

main(process.argv.slice(2)).then(
  (code) => process.exit(code),
  (err: unknown) => {
    // Commands report their own errors; this is a failure to load one. One line, the stack only with --debug.
    const debug = process.argv.includes('--debug');
    const text = err instanceof Error ? (debug ? err.stack ?? err.message : err.message) : String(err);
    process.stderr.write(`origami: internal error: ${debug ? text : text.replace(/\s*\n\s*/g, ' ')}\n`);
    process.exit(1);
  },
);
