// A quick run must not replace a committed full run's result: the guard reads what the target file holds first.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { relative } from 'node:path';

/**
 * Why writing a result of a quick run (`quick`) over `existingText` (the file's content, null when absent) is
 * refused, or null when it may go ahead: refused when the file holds a full run's result (JSON with quick false)
 * and `force` is not set. Unreadable or non-result content is not guarded (nothing of value to keep).
 */
export function overwriteProblem(file: string, existingText: string | null, quick: boolean, force: boolean): string | null {
  if (!quick || force || existingText === null) return null;
  let old: { quick?: unknown; date?: unknown; generated?: unknown };
  try {
    old = JSON.parse(existingText) as typeof old;
  } catch {
    return null;
  }
  if (typeof old !== 'object' || old === null || old.quick !== false) return null;
  const when = typeof old.date === 'string' ? old.date : typeof old.generated === 'string' ? old.generated : 'an earlier run';
  return `${file} holds a full-run result (${when.slice(0, 10)}); a --quick run does not replace it. Pass --force to overwrite it anyway.`;
}

/** The guard's refusal: the CLIs print its message alone (it says what to do), not a stack. */
export class ResultOverwriteError extends Error {}

/** Writes `text` to `path` unless overwriteProblem refuses it (then throws, naming the file relative to `root`). */
export function writeResultFile(path: string, text: string, quick: boolean, force: boolean, root = process.cwd()): void {
  const problem = overwriteProblem(relative(root, path), existsSync(path) ? readFileSync(path, 'utf8') : null, quick, force);
  if (problem) throw new ResultOverwriteError(problem);
  writeFileSync(path, text);
}
