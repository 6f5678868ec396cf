// DisjointSets against a plain oracle: groups found by graph search over the same unions.
import { expect, test } from 'vitest';
import { DisjointSets } from '../../../app/fold/disjointSets.ts';

test('random unions: same groups as a graph search, each rooted at its lowest member', () => {
  const n = 200;
  let seed = 7;
  const rand = () => ((seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
  const sets = new DisjointSets(n);
  const adj: number[][] = Array.from({ length: n }, () => []);
  for (let k = 0; k < 150; k++) {
    const a = Math.floor(rand() * n), b = Math.floor(rand() * n);
    sets.union(a, b);
    adj[a].push(b);
    adj[b].push(a);
  }
  const lowest = new Int32Array(n).fill(-1);
  for (let s = 0; s < n; s++) {
    if (lowest[s] >= 0) continue;
    const stack = [s];
    lowest[s] = s; // s is the lowest unvisited vertex, so the lowest of its group
    while (stack.length) for (const w of adj[stack.pop()!]) if (lowest[w] < 0) { lowest[w] = s; stack.push(w); }
  }
  for (let v = 0; v < n; v++) expect(sets.find(v)).toBe(lowest[v]);
  expect(new Set(lowest).size).toBeGreaterThan(1); // the case has several groups, not one
  expect(new Set(lowest).size).toBeLessThan(n);
});
