// The solver the app starts on, as a pure decision (App.tsx applies it once, before the first solver is built).
// On a software rasterizer (SwiftShader, llvmpipe: no GPU driver, a VM, a headless browser) the GPU solver is a CPU
// emulating a GPU, and the float64 CPU solver beats it at every size measured (app/worker/README.md); in a worker it
// also leaves the page responsive. On a real GPU the GPU solver is the default (the store's own, HARDWARE_DEFAULT).
// Both start choices are the settle method (docs/decisions/settle-policy.md).
import { HARDWARE_DEFAULT, SOFTWARE_DEFAULT, type SolverId } from './solvers.ts';
import { isSoftwareRenderer } from './softwareRenderer.ts';

export interface SolverDecision {
  solver: SolverId;
  /** 'query': `?solver=` named it; 'software': the software-rasterizer rule; 'default': the store's default. */
  reason: 'query' | 'software' | 'default';
  /** The panel's one-line why, for the software rule only (null otherwise). */
  hint: string | null;
  /** An unknown `?solver=` value, in words for console.warn (null when there was none). */
  warning: string | null;
}

/**
 * `?solver=<id>` wins when `id` is one of `known` (app/engine/solvers.ts SOLVER_IDS); an unknown one is ignored
 * (with a warning to log). Otherwise the registry's start choices: SOFTWARE_DEFAULT on a software rasterizer, else
 * HARDWARE_DEFAULT.
 */
export function decideSolver(search: string, rendererName: string, known: readonly SolverId[]): SolverDecision {
  const asked = new URLSearchParams(search).get('solver');
  const hit = known.find((id) => id === asked);
  if (hit) return { solver: hit, reason: 'query', hint: null, warning: null };
  const warning =
    asked === null ? null : `?solver=${asked} is not a solver (known: ${known.join(', ')}); using the default`;
  if (!isSoftwareRenderer(rendererName)) return { solver: HARDWARE_DEFAULT, reason: 'default', hint: null, warning };
  const label = softwareLabel(rendererName);
  return {
    solver: SOFTWARE_DEFAULT,
    reason: 'software',
    hint: `software WebGL${label ? ` (${label})` : ''}: CPU worker is faster`,
    warning,
  };
}

/**
 * The rasterizer's short name ("SwiftShader", "llvmpipe") out of a long renderer string: the first word that alone
 * passes isSoftwareRenderer (so the one list of names stays in softwareRenderer.ts); '' when it takes several words.
 */
function softwareLabel(rendererName: string): string {
  for (const w of rendererName.split(/[^A-Za-z0-9]+/)) if (w && isSoftwareRenderer(w)) return w;
  return '';
}
