// The GPU methods' pass tables (app/gpgpu/passTable.ts, app/gpgpu/methods/): each method's step order, and the
// dependency check (every source read is held by the host or the method, or written by an earlier pass; every
// shader variant has every uniform the table binds), on the real tables and on broken ones it must reject.
import { describe, expect, it } from 'vitest';
import { checkPassTable, describePasses, type PassTableOwner } from '../../../app/gpgpu/passTable.ts';
import { ExplicitMethod } from '../../../app/gpgpu/methods/explicit.ts';
import { FireMethod } from '../../../app/gpgpu/methods/fire.ts';
import { HeavyBallMethod } from '../../../app/gpgpu/methods/heavyBall.ts';
import { SettleMethod } from '../../../app/gpgpu/methods/settle.ts';

const names = (m: Pick<PassTableOwner, 'passes'>) => m.passes.map((p) => p.name);

describe('GPU pass tables', () => {
  const explicit = new ExplicitMethod();
  const fire = new FireMethod();
  const heavyBall = new HeavyBallMethod();
  const settle = new SettleMethod({ quietFrames: 2 });

  it('each method steps in its order: the crease and contact passes first, then its own', () => {
    expect(names(explicit)).toEqual(['crease', 'contact', 'node']);
    expect(names(fire)).toEqual(['crease', 'contact', 'forces', 'sums', 'fireState', 'update']);
    expect(names(heavyBall)).toEqual(['crease', 'contact', 'forces', 'mix', 'update']);
  });

  it('heavy ball and FIRE share the relaxation passes as entries, not through inheritance', () => {
    expect(heavyBall).not.toBeInstanceOf(FireMethod);
    const entry = (m: FireMethod | HeavyBallMethod, n: string) => m.passes.find((p) => p.name === n)!;
    // Same declaration (inputs, writes), each method with its own materials.
    expect(entry(heavyBall, 'forces').inputs).toEqual(entry(fire, 'forces').inputs);
    expect(entry(heavyBall, 'update').inputs).toEqual(entry(fire, 'update').inputs);
    expect(entry(heavyBall, 'update').variants![0]).not.toBe(entry(fire, 'update').variants![0]);
  });

  it('settle runs the explicit table while the input moves and FIRE\'s once it is still', () => {
    expect(settle.passes).toBe(settle.explicit.passes);
    expect(settle.restChecks).toBe(false);
    while (!settle.policy.frame()) { /* quiet frames */ }
    expect(settle.phase).toBe('polish');
    expect(settle.passes).toBe(settle.fire.passes);
    expect(settle.restChecks).toBe(true);
    settle.policy.input();
    expect(names(settle)).toEqual(['crease', 'contact', 'node']);
  });

  it('every table passes the dependency check', () => {
    for (const m of [explicit, fire, heavyBall, settle.explicit, settle.fire]) expect(checkPassTable(m), m.id).toEqual([]);
  });

  it('the check rejects a pass reading what only a later pass writes', () => {
    const [crease, contact, forces, sums, state, update] = fire.passes;
    const swapped = { id: 'fire', resources: fire.resources, passes: [crease, contact, forces, state, sums, update] };
    expect(checkPassTable(swapped)).toEqual(['fire: pass "fireState" reads "sums", which no earlier pass writes and no one holds']);
    const noForces = { id: 'hb', resources: heavyBall.resources, passes: heavyBall.passes.filter((p) => p.name !== 'forces') };
    expect(checkPassTable(noForces).filter((s) => s.startsWith('hb: pass "update" reads'))).toEqual([
      'hb: pass "update" reads "filteredVel", which no earlier pass writes and no one holds',
      'hb: pass "update" reads "force", which no earlier pass writes and no one holds',
    ]);
  });

  it('the check rejects an unknown source, a uniform a variant lacks, a double write and a repeated name', () => {
    const node = explicit.passes[2];
    const typo = { ...node, inputs: [...node.inputs, ['uMass', 'mas'] as const] };
    const contact = explicit.passes[1]; // the node pass reads its contactForces
    const problems = checkPassTable({ id: 'x', resources: ['mas'], passes: [contact, typo] });
    // 'mas' is held (a resource) but the node pass's variants have no uMass: one problem per variant.
    expect(problems).toHaveLength(node.variants!.length);
    expect(problems[0]).toBe('x: pass "node": variant 0 has no uniform uMass');
    expect(checkPassTable({ id: 'x', resources: [], passes: [contact, typo] })).toContain(
      'x: pass "node" reads "mas", which no earlier pass writes and no one holds',
    );
    const forces = fire.passes[2];
    expect(checkPassTable({ id: 'x', resources: fire.resources, passes: [contact, forces, forces] })).toEqual([
      'x: pass "forces" appears twice',
      'x: pass "forces" writes "force" again',
      'x: pass "forces" writes "forceTerms" again',
      'x: pass "forces" writes "filteredVel" again',
    ]);
  });

  it('prints as one line per pass', () => {
    expect(describePasses(heavyBall)[3]).toBe('mix: dt → mix');
    expect(describePasses(fire)[4]).toBe('fireState: sums, fireScalar, restart, dtStart, dtMax, dtMin → fireScalar, mix');
  });
});
