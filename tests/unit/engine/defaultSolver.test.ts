// The starting solver (app/engine/defaultSolver.ts): `?solver=` wins, else the settle CPU worker on a software
// rasterizer, else GPU settle; an unknown query value is ignored with a warning.
import { describe, expect, test } from 'vitest';
import { decideSolver } from '../../../app/engine/defaultSolver.ts';
import type { SolverChoice } from '../../../app/store.ts';

const SWIFTSHADER = 'ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)';
const NVIDIA = 'ANGLE (NVIDIA, NVIDIA GeForce RTX 3080 (0x00002206) Direct3D11 vs_5_0 ps_5_0, D3D11)';
const QUEST = 'Adreno (TM) 650';
const KNOWN: SolverChoice[] = ['gpu', 'gpu-fire', 'gpu-heavy-ball', 'gpu-settle', 'cpu', 'cpu-worker', 'cpu-settle-worker'];

describe('decideSolver', () => {
  test('no query: the settle CPU worker on a software rasterizer, with the reason; GPU settle on a real one', () => {
    const sw = decideSolver('', SWIFTSHADER, KNOWN);
    expect(sw).toEqual({ solver: 'cpu-settle-worker', reason: 'software', hint: 'software WebGL (SwiftShader): CPU worker is faster', warning: null });
    expect(decideSolver('', 'llvmpipe (LLVM 15.0.6, 256 bits)', KNOWN).hint).toBe('software WebGL (llvmpipe): CPU worker is faster');
    // A name the list knows only as several words still gets the rule, without a short label.
    expect(decideSolver('', 'Microsoft Basic Render Driver', KNOWN)).toMatchObject({ solver: 'cpu-settle-worker', hint: 'software WebGL: CPU worker is faster' });
    for (const gpu of [NVIDIA, QUEST, '']) {
      expect(decideSolver('?pattern=crane', gpu, KNOWN)).toEqual({ solver: 'gpu-settle', reason: 'default', hint: null, warning: null });
    }
  });

  test('?solver=<known id> wins on either kind of renderer', () => {
    for (const id of KNOWN) {
      expect(decideSolver(`?solver=${id}`, SWIFTSHADER, KNOWN)).toEqual({ solver: id, reason: 'query', hint: null, warning: null });
      expect(decideSolver(`?xr=emulate&solver=${id}`, NVIDIA, KNOWN).solver).toBe(id);
    }
  });

  test('an unknown ?solver= is ignored with a warning naming it and the known ids', () => {
    const sw = decideSolver('?solver=bogus', SWIFTSHADER, KNOWN);
    expect(sw.solver).toBe('cpu-settle-worker');
    expect(sw.reason).toBe('software');
    expect(sw.warning).toContain('?solver=bogus');
    expect(sw.warning).toContain('cpu-worker');
    const hw = decideSolver('?solver=', NVIDIA, KNOWN);
    expect(hw.solver).toBe('gpu-settle');
    expect(hw.warning).toContain('?solver=');
    // Only ids in the list given count (the app passes SOLVERS' ids).
    expect(decideSolver('?solver=cpu-worker', NVIDIA, ['gpu', 'cpu']).solver).toBe('gpu-settle');
  });
});
