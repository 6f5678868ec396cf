// `npm run cli -- convert IN [--out OUT.fold]`: any supported pattern → clean, triangulated FOLD 1.2.

import { ASSIGNMENTS, FoldError } from '../fold/types.ts';
import type { PatternFormat } from '../fold/types.ts';
import { importPattern } from '../fold/import.ts';
import { triangulationProblem, type TriangulationRule } from '../fold/triangulate.ts';
import { creasePatternToFold, stringifyFold } from '../fold/exportFold.ts';
import type { CliIo, ParsedArgs } from './args.ts';
import { checkOutputs, fail, inputCommand, readInput, writeOutput, type RunContext } from './command.ts';

const HELP = `usage: npm run cli -- convert IN [--out OUT.fold] [--format fold|svg|cp|opx] [--epsilon E]
                              [--curve-tolerance T] [--triangulation conditioned|original]
  Reads IN (.fold, .svg, .cp or .opx; '-' reads standard input), planarizes, builds faces and triangulates,
  and writes FOLD 1.2.
  --out OUT.fold   write the FOLD file there and print a one-line JSON summary on stdout:
                   {"file","out","vertices","edges","faces","assignments":{"B","M","V","F","U","C","J"},"warnings"}
                   without --out the FOLD goes to stdout and the summary to stderr
  --format F       skip format detection (by extension, else by content)
  --epsilon E      merge distance for the cleaning stage, in the file's units
  --curve-tolerance T   SVG: curves and arcs become segments within T × the drawing's diagonal (default 0.001)
  --triangulation R   how faces of 4+ corners become triangles: conditioned (default: earcut, then diagonals
                   flipped to the largest smallest angle) or original (Origami Simulator's: a quad along its
                   shorter diagonal, other polygons earcut as is); facet lines the file draws are always kept
  --debug          print the stack of an internal error
OUT is checked before anything is done and replaced atomically (never left partial).
Exit status: 0 ok, 2 bad input or arguments (one line on stderr naming the file and the problem),
1 internal error (one line naming the file).`;

const SPEC = { out: 'string', format: 'string', epsilon: 'number', 'curve-tolerance': 'number', triangulation: 'string', debug: 'boolean', help: 'boolean' } as const;
const FORMATS: readonly PatternFormat[] = ['fold', 'svg', 'cp', 'opx'];

export const run = inputCommand('convert', SPEC, HELP, convert);

async function convert(flags: ParsedArgs<typeof SPEC>['flags'], input: string, io: CliIo, ctx: RunContext): Promise<number> {
  const format = flags.format as PatternFormat | undefined;
  if (format !== undefined && !FORMATS.includes(format)) fail(`--format must be one of ${FORMATS.join(', ')}, got "${format}"`);
  if (flags.epsilon !== undefined && !(flags.epsilon >= 0)) fail(`--epsilon must be ≥ 0, got ${flags.epsilon}`);
  const curveTolerance = flags['curve-tolerance'];
  if (curveTolerance !== undefined && !(curveTolerance > 0)) fail(`--curve-tolerance must be > 0, got ${curveTolerance}`);

  const triangulation = cliTriangulation(flags.triangulation);
  await checkOutputs(io, [['--out', flags.out]]);

  const { filename, text } = await readInput(io, input, ctx);
  let result;
  try {
    result = importPattern(text, { filename, format, epsilon: flags.epsilon, curveTolerance, triangulation });
  } catch (e) {
    // Anything else is a bug in an importer: runCommand reports it on one line naming the file, exit 1.
    if (e instanceof FoldError) fail(e.message.startsWith(filename) ? e.message : `${filename}: ${e.message}`);
    throw e;
  }
  const cp = result.fold;
  const assignments = Object.fromEntries(ASSIGNMENTS.map((a) => [a, 0])) as Record<string, number>;
  for (const a of cp.edges_assignment) assignments[a]++;
  const summary: Record<string, unknown> = { file: filename };
  if (flags.out !== undefined) summary.out = flags.out;
  Object.assign(summary, {
    vertices: cp.vertices_coords.length,
    edges: cp.edges_vertices.length,
    faces: cp.faces_vertices.length,
    assignments,
    warnings: result.warnings,
  });
  const fold = stringifyFold(creasePatternToFold(cp));
  if (flags.out === undefined) {
    io.stdout(fold);
    io.stderr(JSON.stringify(summary) + '\n');
    return 0;
  }
  await writeOutput(io, flags.out, fold);
  io.stdout(JSON.stringify(summary) + '\n');
  return 0;
}

/** The --triangulation flag of convert and simulate: undefined (the default rule) or a known rule; else exit 2. */
export function cliTriangulation(value: string | undefined): TriangulationRule | undefined {
  if (value === undefined) return undefined;
  const problem = triangulationProblem(value, '--triangulation');
  if (problem) fail(problem);
  return value as TriangulationRule;
}
