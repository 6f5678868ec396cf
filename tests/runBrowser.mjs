// Runs each browser test file in its own vitest process (a fresh Chromium each), with a time limit per file.
// Why one process per file: a page left busy by one file must not starve the files after it on a 2-core machine.
// A file that hits the limit FAILS at once, named, without a retry: the intermittent wedge that once looked like
// flakiness was a real bug (a health-read wait that spun forever after a load; tests/browser/loadWhileBusy.test.ts),
// and a hang is never something to run again. A file that fails is still run once more and reported as RETRIED, so
// flakiness stays visible, until full-suite runs have shown there is none left to absorb (then drop the retry).
// BROWSER_FILE_LIMIT_S overrides the limit (e.g. a tiny one to see the limit path fail).
import { spawn } from 'node:child_process';
import { readdirSync } from 'node:fs';

const LIMIT_S = Number(process.env.BROWSER_FILE_LIMIT_S ?? 300);
const files = readdirSync('tests/browser').filter((f) => f.endsWith('.test.ts')).sort();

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
const hitLimit = (r) => r.timedOut;
let passed = 0;
const failed = [];
const retried = [];
for (const f of files) {
  let r = await run(f);
  if (r.status !== 0 && hitLimit(r)) {
    console.log(`\nbrowser: FAIL ${f} HIT THE ${LIMIT_S} s LIMIT: its process tree was killed; not retried`);
    failed.push(`${f} (time limit)`);
    continue;
  }
  if (r.status !== 0) {
    retried.push(f);
    console.log(`\nbrowser: ${f} failed (status ${r.status}); RETRIED once`);
    r = await run(f);
  }
  if (r.status === 0) passed++;
  else failed.push(hitLimit(r) ? `${f} (time limit on retry)` : f);
}
if (retried.length) console.log(`browser: RETRIED files: ${retried.join(', ')}`);
if (failed.length) console.log(`browser: FAILED files: ${failed.join(', ')}`);
console.log(`browser: ${passed} passed, ${failed.length} failed`);
process.exit(failed.length ? 1 : 0);
