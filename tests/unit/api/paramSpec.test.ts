// The one parameter table (app/model/paramSpec.ts) and the API's setParams validation that reads it.
import { describe, expect, it } from 'vitest';
import { createOrigamiApi } from '../../../app/api/origamiApi.ts';
import { labelWithUnit, PARAM_SPEC, PARAM_SPECS, paramProblem } from '../../../app/model/paramSpec.ts';
import { DEFAULT_PARAMS, type SolverParams } from '../../../app/model/types.ts';
import type { Engine } from '../../../app/engine/engine.ts';
import { APP_DEFAULT_PARAMS, useOrigami } from '../../../app/store.ts';

describe('PARAM_SPECS', () => {
  it('has one row per solver parameter, each with words, a valid range and its default inside', () => {
    expect(PARAM_SPECS.map((s) => s.key).sort()).toEqual(Object.keys(DEFAULT_PARAMS).sort());
    for (const s of PARAM_SPECS) {
      expect(s.label.length).toBeGreaterThan(3);
      expect(s.help.length).toBeGreaterThan(20);
      expect(s.min).toBeLessThan(s.max);
      expect(s.step).toBeGreaterThan(0);
      expect(s.step).toBeLessThanOrEqual(s.max - s.min);
      expect(s.default).toBe(DEFAULT_PARAMS[s.key]);
      expect(paramProblem(s.key, DEFAULT_PARAMS[s.key])).toBeNull();
      expect(paramProblem(s.key, APP_DEFAULT_PARAMS[s.key])).toBeNull();
    }
    expect(new Set(PARAM_SPECS.map((s) => s.flag)).size).toBe(PARAM_SPECS.length);
  });

  it('unit symbols follow from the force laws (docs/NUMERICS.md), in force F and length R', () => {
    // Bar: F = EA/L0 · ΔL, so EA is a force. Crease: torque L0·k·Δθ (F·R), so k is F·R / (R·rad). Face corner:
    // F = kFace · Δα · |∇α| with |∇α| ~ 1/R, so kFace is F·R/rad. ζ and dtFactor are pure numbers.
    const want: Record<string, string> = { EA: 'F', kFold: 'F/rad', kFacet: 'F/rad', kFace: 'F·R/rad', damping: '', dtFactor: '' };
    for (const s of PARAM_SPECS) {
      expect(s.symbol, s.key).toBe(want[s.key]);
      expect(labelWithUnit(s)).toBe(s.symbol ? `${s.label} [${s.symbol}]` : s.label);
    }
  });

  it('accepts the documented materials (docs/NUMERICS.md stiff sheet, the Kresling tower, the divergence tests)', () => {
    const uses: Partial<SolverParams>[] = [{ EA: 1e5, kFold: 0.1, kFacet: 1e4 }, { kFold: 0.001 }, { dtFactor: 50 }, { damping: 0 }, { damping: 1 }];
    for (const u of uses) for (const [k, v] of Object.entries(u)) expect(paramProblem(k, v)).toBeNull();
  });

  it('accepts both ends and refuses just outside them, naming the parameter and the range', () => {
    for (const s of PARAM_SPECS) {
      expect(paramProblem(s.key, s.min)).toBeNull();
      expect(paramProblem(s.key, s.max)).toBeNull();
      const span = s.max - s.min;
      for (const bad of [s.min - span * 1e-3, s.max + span * 1e-3]) {
        const msg = paramProblem(s.key, bad);
        expect(msg).toContain(s.key);
        expect(msg).toContain(s.label);
        expect(msg).toContain(`${s.min} … ${s.max}`);
        expect(msg).toContain(String(bad));
      }
    }
    expect(paramProblem('EA', Number.NaN)).toMatch(/EA .* must be a number in 0\.1 … 1000000, got NaN/);
    expect(paramProblem('EA', '20')).toMatch(/got "20"/);
    expect(paramProblem('stiffness', 1)).toMatch(/unknown parameter "stiffness"; known: EA, kFold/);
    expect(paramProblem('EA', 0, '--ea')).toMatch(/^--ea \(axial stiffness \(EA\)\)/);
  });
});

describe('API setParams', () => {
  // setParams talks only to the store; the simulation is never reached.
  const api = createOrigamiApi({} as Engine, async () => undefined);

  it('applies the range ends exactly', async () => {
    for (const s of PARAM_SPECS) {
      for (const v of [s.min, s.max]) {
        const out = await api.setParams({ [s.key]: v });
        expect(out[s.key]).toBe(v);
        expect(useOrigami.getState().params[s.key]).toBe(v);
      }
    }
  });

  it('rejects a value outside the range with the parameter and range named, and applies nothing of that call', async () => {
    await api.setParams({ ...APP_DEFAULT_PARAMS });
    await expect(api.setParams({ kFold: 2, EA: 500 })).resolves.toMatchObject({ kFold: 2, EA: 500 });
    const before = { ...useOrigami.getState().params };
    await expect(api.setParams({ kFold: 3, EA: PARAM_SPEC.EA.max * 2 })).rejects.toThrow(
      'setParams: EA (axial stiffness (EA)) must be a number in 0.1 … 1000000, got 2000000',
    );
    await expect(api.setParams({ damping: -0.1 })).rejects.toThrow(/damping \(damping ratio ζ\) must be a number in 0 … 2, got -0\.1/);
    expect(useOrigami.getState().params).toEqual(before);
  });

  it('rejects steps per frame outside 0 … MAX_STEPS_PER_FRAME instead of clamping', async () => {
    await expect(api.setStepsPerFrame(100_001)).rejects.toThrow('setStepsPerFrame: expected a number in 0 … 100000, got 100001');
    await api.setStepsPerFrame(100_000);
    expect(useOrigami.getState().stepsPerFrame).toBe(100_000);
  });
});
