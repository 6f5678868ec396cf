// Pulls in the explicit dt rule (app/model/dt.ts): a pull k on a node of mass m adds ω = √(k/m) to ω_max; a fixed
// pin adds nothing; a pull softer than the elements' bound leaves dt bit-identical (so are trajectories).
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { dtRule, pullTimeStep, timeStep } from '../../../app/model/dt.ts';
import { DEFAULT_PARAMS, type Pin } from '../../../app/model/types.ts';
import { singleCrease } from './patterns.ts';

const model = compileModel(singleCrease('V', 90), { scale: 1 });
const rest = model.restPositions;
const pull = (node: number, stiffness: number | undefined, dz = 0): Pin => ({
  node, x: rest[3 * node], y: rest[3 * node + 1], z: rest[3 * node + 2] + dz, ...(stiffness === undefined ? {} : { stiffness }),
});

describe('dt rule with pulls and pins', () => {
  for (const damping of [0, DEFAULT_PARAMS.damping]) {
    it(`a stiff pull sets dt = dtFactor / (2π √(k/m)) of its node (ζ ${damping})`, () => {
      const params = { ...DEFAULT_PARAMS, damping, dtFactor: 0.8 };
      for (const k of [1e4, 1e6, 1e9]) {
        const m = model.nodeMass[2];
        const expected = params.dtFactor * (1 / (2 * Math.PI * Math.sqrt(k / m)));
        expect(timeStep(model, params, [pull(2, k)])).toBe(expected);
        expect(expected).toBeLessThan(timeStep(model, params));
      }
    });
  }

  it('no pulls, soft pulls and fixed pins leave dt bit-identical', () => {
    const params = { ...DEFAULT_PARAMS };
    const base = timeStep(model, params);
    expect(timeStep(model, params, [])).toBe(base);
    expect(timeStep(model, params, [pull(0, undefined), pull(1, Infinity)])).toBe(base);
    expect(timeStep(model, params, [pull(2, 1e-3), pull(3, 0)])).toBe(base);
    const rule = dtRule(model, params);
    expect(pullTimeStep(rule, model, [pull(2, 1e-3)])).toBe(base);
  });

  it('the stiffest pull decides, wherever it sits in the list', () => {
    const params = { ...DEFAULT_PARAMS, damping: 0 };
    const a = timeStep(model, params, [pull(0, 1e8), pull(2, 1e6)]);
    const b = timeStep(model, params, [pull(2, 1e6), pull(0, 1e8)]);
    expect(a).toBe(b);
    expect(a).toBe(params.dtFactor * (1 / (2 * Math.PI * Math.sqrt(1e8 / model.nodeMass[0]))));
  });

  it('CpuSolver: a stiff pull shrinks dt and keeps the run bounded; removing it restores dt exactly', () => {
    const s = new CpuSolver();
    s.load(model);
    const base = s.timeStep;
    s.setPins([pull(2, 1e6, 0.2)]);
    expect(s.timeStep).toBe(timeStep(model, DEFAULT_PARAMS, [pull(2, 1e6)]));
    s.step(3000);
    let max = 0;
    for (const x of s.positions) max = Math.max(max, Math.abs(x));
    expect(max).toBeLessThan(3); // the sheet (extent ~1) stays in place; the old rule's dt diverged here
    expect(Math.abs(s.positions[8] - (rest[8] + 0.2))).toBeLessThan(0.2); // rings about the pull's target
    s.setPins([]);
    expect(s.timeStep).toBe(base);
    s.setParams({ dtFactor: 0.5 });
    s.setPins([pull(2, 1e6)]);
    expect(s.timeStep).toBe(timeStep(model, { ...DEFAULT_PARAMS, dtFactor: 0.5 }, [pull(2, 1e6)]));
  });
});
