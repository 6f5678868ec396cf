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
    process.stderr.write(`origami: internal error: ${err instanceof Error ? err.stack ?? err.message : String(err)}\n`);
    process.exit(1);
  },
);
