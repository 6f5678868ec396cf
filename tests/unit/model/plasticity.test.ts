// Plastic creases (docs/NUMERICS.md §Plastic creases): a single hinge bent by a pin and released keeps the angle the
// return map predicts, θ_p = θ_max − θ_yield (θ_yield halved in hand mode's assigned direction); a bend under the
// yield springs back; bending back and forth shows the hysteresis. With plasticity off (or unable to yield) the
// solvers are bit-identical to the elastic ones.
import { describe, expect, it } from 'vitest';
import { compileModel } from '../../../app/model/compile.ts';
import { CpuSolver } from '../../../app/model/cpuSolver.ts';
import { FireSolver } from '../../../app/model/fireSolver.ts';
import { foldAngle } from '../../../app/model/creaseForces.ts';
import { createEvalState, evaluate, evaluateReference } from '../../../app/model/forces.ts';
import { checkPlasticity, createPlasticState, EASY_YIELD, type PlasticityOptions } from '../../../app/model/plasticity.ts';
import { SettleSolver } from '../../../app/model/settleSolver.ts';
import { DEFAULT_PARAMS, type OrigamiModel, type Pin } from '../../../app/model/types.ts';
import { miuraOri } from '../../../patterns/generators/miura.ts';
import { singleCrease } from './patterns.ts';

const DEG = Math.PI / 180;

/** Nodes 0, 1 (the hinge) and 3 (the lower flap) held at rest. */
function holds(model: OrigamiModel): Pin[] {
  return [0, 1, 3].map((node) => ({
    node, x: model.restPositions[3 * node], y: model.restPositions[3 * node + 1], z: model.restPositions[3 * node + 2],
  }));
}

/** The flap tip (node 2) pinned where a rigid rotation of the flap by `angle` about the hinge (the x axis) puts it. */
function tipAt(model: OrigamiModel, angle: number): Pin {
  const r = model.restPositions;
  const h = r[7] - r[1]; // hinge on y = r[1], z = 0; tip at height h above it
  return { node: 2, x: r[6], y: r[1] + h * Math.cos(angle), z: h * Math.sin(angle) };
}

const angleNow = (model: OrigamiModel, x: Float64Array) => {
  const c = model.creases;
  return foldAngle(x, c[0], c[1], c[2], c[3]);
};

/** Ramps the tip to each angle in turn (20 pin moves, 50 steps each), then releases it and lets the hinge settle. */
function bendAndRelease(s: CpuSolver | SettleSolver, model: OrigamiModel, angles: number[]): number {
  let from = 0;
  for (const to of angles) {
    for (let i = 1; i <= 20; i++) {
      s.setPins([...holds(model), tipAt(model, from + ((to - from) * i) / 20)]);
      s.step(50);
    }
    from = to;
  }
  s.setPins(holds(model));
  // Overdamped fold mode ~exp(−0.09 t) (singleCrease.test.ts), dt ≈ 0.036: 8000 steps leave ~1e-11 of the bend.
  s.step(8000);
  return angleNow(model, s.positions);
}

function hinge<S extends CpuSolver | SettleSolver = CpuSolver>(
  assignment: 'V' | 'M',
  plasticity: PlasticityOptions,
  percent = 0,
  make: () => S = () => new CpuSolver() as unknown as S,
) {
  const model = compileModel(singleCrease(assignment, assignment === 'V' ? 90 : -90), { scale: 1 });
  const s = make();
  s.load(model);
  s.setPlasticity(plasticity);
  s.setFoldPercent(percent);
  s.setPins(holds(model));
  return { model, s };
}

describe('plastic creases: single hinge', () => {
  it('hand mode: bent past the yield in the assigned direction, keeps θ_max − θ_yield/2', () => {
    const { model, s } = hinge('V', { mode: 'hand', yieldDeg: 20 });
    const kept = bendAndRelease(s, model, [60 * DEG]);
    const expected = 60 * DEG - EASY_YIELD * 20 * DEG; // 50°
    expect(Math.abs(kept - expected)).toBeLessThan(1e-3 * DEG);
    expect(Math.abs((s.plasticAngles as Float64Array)[0] - expected)).toBeLessThan(1e-9);
  });

  it('hand mode: against the assignment the full yield applies', () => {
    const { model, s } = hinge('M', { mode: 'hand', yieldDeg: 20 });
    const kept = bendAndRelease(s, model, [60 * DEG]); // a valley bend of a mountain crease
    expect(Math.abs(kept - 40 * DEG)).toBeLessThan(1e-3 * DEG);
  });

  it('a bend below the yield springs back to the rest angle', () => {
    const { model, s } = hinge('V', { mode: 'hand', yieldDeg: 20 });
    const kept = bendAndRelease(s, model, [8 * DEG]); // under the easy yield of 10°
    expect(Math.abs(kept)).toBeLessThan(1e-3 * DEG);
    expect((s.plasticAngles as Float64Array)[0]).toBe(0);
  });

  it('hysteresis: a bend back inside the elastic range keeps θ_p; past it, θ_p follows from the other side', () => {
    const { model, s } = hinge('V', { mode: 'hand', yieldDeg: 20 });
    // +60° (θ_p 50°), back to +35° (50° − 35° = 15° < 20°: elastic, θ_p stays 50°).
    expect(Math.abs(bendAndRelease(s, model, [60 * DEG, 35 * DEG]) - 50 * DEG)).toBeLessThan(1e-3 * DEG);
    // Then to −30°: past the full yield on the hard side, θ_p = −30° + 20° = −10°.
    expect(Math.abs(bendAndRelease(s, model, [-30 * DEG]) - -10 * DEG)).toBeLessThan(1e-3 * DEG);
  });

  it('pattern mode: the plastic set adds to the fold-percent drive (symmetric yield)', () => {
    const { model, s } = hinge('V', { mode: 'pattern', yieldDeg: 20 });
    const kept = bendAndRelease(s, model, [60 * DEG]);
    expect(Math.abs(kept - 40 * DEG)).toBeLessThan(1e-3 * DEG);
    // At 50 % the spring's target is the drive 45° plus the set 40°. The drive moves in 1 % steps: the lag behind
    // it (~0.45° per 200 steps × a relaxation time of ~300 steps) stays far inside the yield, so no new set.
    for (let p = 1; p <= 50; p++) {
      s.setFoldPercent(p);
      s.step(200);
    }
    s.step(8000);
    expect(Math.abs(angleNow(model, s.positions) - 85 * DEG)).toBeLessThan(1e-3 * DEG);
  });

  it('elastic without plasticity: the same bend springs back', () => {
    const { model, s } = hinge('V', { mode: 'off', yieldDeg: 20 });
    expect(Math.abs(bendAndRelease(s, model, [60 * DEG]))).toBeLessThan(1e-3 * DEG);
    expect(s.plasticAngles).toBeNull();
  });

  it('settle: the hand bend keeps its angle after the switch to FIRE (θ_p goes with the hand-over)', () => {
    const { model, s } = hinge('V', { mode: 'hand', yieldDeg: 20 }, 0, () => new SettleSolver(2));
    const expected = 60 * DEG - EASY_YIELD * 20 * DEG; // 50°, as the explicit solver alone keeps it
    expect(Math.abs(bendAndRelease(s, model, [60 * DEG]) - expected)).toBeLessThan(1e-3 * DEG);
    expect(s.method).toBe('explicit'); // the bend and the release were inputs: no polish yet
    for (let frame = 0; frame < 40; frame++) s.step(200);
    expect(s.method).toBe('polish');
    expect(Math.abs((s.fire.plasticAngles as Float64Array)[0] - expected)).toBeLessThan(1e-9);
    expect(Math.abs(angleNow(model, s.positions) - expected)).toBeLessThan(1e-3 * DEG);
  });

  it('reset puts θ_p back to the rest angle', () => {
    const { model, s } = hinge('V', { mode: 'hand', yieldDeg: 20 });
    bendAndRelease(s, model, [60 * DEG]);
    s.reset();
    expect((s.plasticAngles as Float64Array)[0]).toBe(0);
  });
});

describe('plastic creases: off is bit-identical', () => {
  const { pattern } = miuraOri({ cellsX: 3, cellsY: 3, a: 1, b: 1, gamma: 70 * DEG, theta: 60 * DEG });
  const model = compileModel(pattern);
  const run = (make: () => CpuSolver | FireSolver, plasticity?: PlasticityOptions) => {
    const s = make();
    s.load(model);
    if (plasticity) s.setPlasticity(plasticity);
    s.setFoldPercent(80);
    s.step(400);
    return Float64Array.from(s.positions);
  };
  for (const [name, make] of [['CpuSolver', () => new CpuSolver()], ['FireSolver', () => new FireSolver()]] as const) {
    it(`${name}: 'off' and a yield that is never reached (180°, pattern mode) give the elastic trajectory`, () => {
      const elastic = run(make);
      expect(run(make, { mode: 'off', yieldDeg: 5 })).toEqual(elastic);
      // θ_p stays exactly θ_rest, so the target is the drive + 0: the same floats.
      expect(run(make, { mode: 'pattern', yieldDeg: 180 })).toEqual(elastic);
      // A small yield does change it (the comparison can fail).
      expect(run(make, { mode: 'hand', yieldDeg: 1 })).not.toEqual(elastic);
    });
  }
});

describe('plastic creases: options', () => {
  it('rejects bad options with a message naming the field', () => {
    expect(() => checkPlasticity({ mode: 'soft' as never, yieldDeg: 5 })).toThrow(/plasticity\.mode/);
    expect(() => checkPlasticity({ mode: 'hand', yieldDeg: 0 })).toThrow(/plasticity\.yieldDeg/);
    expect(() => checkPlasticity({ mode: 'hand', yieldDeg: NaN })).toThrow(/plasticity\.yieldDeg/);
    expect(checkPlasticity({ mode: 'off', yieldDeg: NaN })).toBeNull();
  });
});

describe('plastic creases: energy and forces for a fixed θ_p', () => {
  const { pattern } = miuraOri({ cellsX: 2, cellsY: 2, a: 1, b: 1, gamma: 70 * DEG, theta: 60 * DEG });
  const model = compileModel(pattern);
  const s = new CpuSolver();
  s.load(model);
  s.setFoldPercent(60);
  s.step(300);
  const x = Float64Array.from(s.positions);
  for (const mode of ['pattern', 'hand'] as const) {
    it(`${mode}: the kernel equals the reference, and the forces are −∇E (central differences)`, () => {
      const params = { ...DEFAULT_PARAMS, kFace: 0 };
      const state = () => {
        const st = createEvalState(model);
        st.creaseAngle.set(s.creaseAngles);
        st.plastic = createPlasticState(model, { mode, yieldDeg: 5 });
        // A different θ_p per crease: a set of up to ±30°.
        for (let c = 0; c < model.creaseCount; c++) st.plastic.rest[c] = 30 * DEG * Math.sin(3.7 * c + 1);
        return st;
      };
      const fRef = new Float64Array(x.length), fFast = new Float64Array(x.length);
      const eRef = evaluateReference(model, params, 0.6, x, fRef, state());
      const eFast = evaluate(model, params, 0.6, x, fFast, state());
      expect(fFast).toEqual(fRef);
      expect(Math.abs(eFast - eRef)).toBeLessThanOrEqual(1e-13 * Math.abs(eRef));
      // The elastic energy differs: θ_p enters it.
      expect(Math.abs(evaluate(model, params, 0.6, x, null) - eRef)).toBeGreaterThan(1e-6);
      const h = 1e-6;
      let worst = 0, scale = 0;
      for (let d = 0; d < x.length; d++) {
        const xp = Float64Array.from(x), xm = Float64Array.from(x);
        xp[d] += h; xm[d] -= h;
        const g = (evaluate(model, params, 0.6, xp, null, state()) - evaluate(model, params, 0.6, xm, null, state())) / (2 * h);
        worst = Math.max(worst, Math.abs(g + fFast[d]));
        scale = Math.max(scale, Math.abs(fFast[d]));
      }
      // Central differences: O(h²) truncation and ~ε·E/h rounding, both ≪ 1e-6 of the largest force here.
      expect(worst).toBeLessThan(1e-6 * scale);
    });
  }
});
