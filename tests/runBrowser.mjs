// Runs each browser test file in its own vitest process (a fresh Chromium each), with a time limit per file.
// Why one process per file: a page left busy by one file must not starve the files after it on a 2-core machine.
// A failing file fails the run: there is no second try. Hangs fail fast inside a file (harness.ts bounds every
// page.evaluate); the per-file limit is a backstop that kills the file's whole process tree and names the file.
// BROWSER_FILE_LIMIT_S overrides the limit (e.g. a tiny one to see the limit path fail); arguments name files to run.
import { spawn } from 'node:child_process';
import { readdirSync } from 'node:fs';

const LIMIT_S = Number(process.env.BROWSER_FILE_LIMIT_S ?? 300);
const all = readdirSync('tests/browser').filter((f) => f.endsWith('.test.ts')).sort();
const asked = process.argv.slice(2).map((a) => a.replace(/^tests\/browser\//, ''));
for (const a of asked) if (!all.includes(a)) throw new Error(`runBrowser: no tests/browser/${a}; files: ${all.join(', ')}`);
const files = asked.length ? asked : all;

/**
 * One file in its own process group, so that a hit limit kills the whole tree (npx, vitest, Chromium and its
 * renderers): killing npx alone would leave an orphaned busy renderer to starve the files after it.
 */
function run(f) {
  return new Promise((resolve) => {
    const child = spawn('npx', ['vitest', 'run', '--project', 'browser', `tests/browser/${f}`], { stdio: 'inherit', detached: true });
    let timedOut = false;
    const timer = setTimeout(() => {
      timedOut = true;
      try {
        process.kill(-child.pid, 'SIGKILL');
      } catch {
        // already gone
      }
    }, LIMIT_S * 1000);
    child.on('exit', (status, signal) => {
      clearTimeout(timer);
      resolve({ status, signal, timedOut });
    });
  });
}
let passed = 0;
const failed = [];
const t0 = Date.now();
for (const f of files) {
  const t = Date.now();
  const r = await run(f);
  const took = `${((Date.now() - t) / 1000).toFixed(1)} s`;
  if (r.timedOut) {
    console.log(`\nbrowser: FAIL ${f} HIT THE ${LIMIT_S} s LIMIT after ${took}: its process tree was killed`);
    failed.push(`${f} (time limit)`);
  } else if (r.status !== 0) {
    console.log(`\nbrowser: FAIL ${f} (status ${r.status ?? r.signal}) after ${took}`);
    failed.push(f);
  } else {
    console.log(`browser: ok ${f} in ${took}`);
    passed++;
  }
}
if (failed.length) console.log(`browser: FAILED files: ${failed.join(', ')}`);
console.log(`browser: ${files.length} files in ${((Date.now() - t0) / 1000).toFixed(0)} s`);
console.log(`browser: ${passed} passed, ${failed.length} failed`);
process.exit(failed.length ? 1 : 0);
