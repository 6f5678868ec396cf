// Runs each browser test file in its own vitest process (a fresh Chromium each), with a time limit per file.
// Why: in some full-suite runs a page from an earlier file kept a renderer busy and starved the files after it on
// this 2-core machine; one process per file ends every browser with its file. A file that fails or hits the limit
// is run once more and reported as RETRIED, so flakiness stays visible instead of hidden.
import { spawnSync } from 'node:child_process';
import { readdirSync } from 'node:fs';

const LIMIT_S = 300;
const files = readdirSync('tests/browser').filter((f) => f.endsWith('.test.ts')).sort();
const run = (f) =>
  spawnSync('npx', ['vitest', 'run', '--project', 'browser', `tests/browser/${f}`], { stdio: 'inherit', timeout: LIMIT_S * 1000, killSignal: 'SIGKILL' });
let passed = 0;
const failed = [];
const retried = [];
for (const f of files) {
  let r = run(f);
  if (r.status !== 0) {
    retried.push(f);
    console.log(`\nbrowser: ${f} ${r.error ? `hit the ${LIMIT_S} s limit` : `failed (status ${r.status})`}; RETRIED once`);
    r = run(f);
  }
  if (r.status === 0) passed++;
  else failed.push(f);
}
if (retried.length) console.log(`browser: RETRIED files: ${retried.join(', ')}`);
if (failed.length) console.log(`browser: FAILED files: ${failed.join(', ')}`);
console.log(`browser: ${passed} passed, ${failed.length} failed`);
process.exit(failed.length ? 1 : 0);
