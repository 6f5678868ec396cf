// The solver registry (app/engine/solvers.ts): the app's choices and their rules as they were before the registry
// (ids, menu order, start choices, steps per frame), the id naming rule, and clear errors.
import { describe, expect, test } from 'vitest';
import {
  CLI_SOLVERS,
  DEFAULT_STEPS_PER_FRAME,
  HARDWARE_DEFAULT,
  isCliSolver,
  isSolverId,
  SOFTWARE_DEFAULT,
  SOLVER_IDS,
  SOLVERS,
  solverEntry,
  solverId,
} from '../../../app/engine/solvers.ts';
import { solverOptions } from '../../../app/ui/solverOptions.ts';

describe('solver registry', () => {
  test('the app runs the six earlier choices plus the three settle ones, each a backend × method', () => {
    expect(SOLVER_IDS).toEqual([
      'gpu', 'gpu-fire', 'gpu-heavy-ball', 'gpu-settle', 'cpu', 'cpu-settle', 'cpu-worker', 'cpu-fire-worker', 'cpu-settle-worker',
    ]);
    expect(SOLVERS.map((e) => [e.backend, e.method])).toEqual([
      ['gpu', 'explicit'],
      ['gpu', 'fire'],
      ['gpu', 'heavyBall'],
      ['gpu', 'settle'],
      ['cpu', 'explicit'],
      ['cpu', 'settle'],
      ['worker', 'explicit'],
      ['worker', 'fire'],
      ['worker', 'settle'],
    ]);
    expect(new Set(SOLVER_IDS).size).toBe(SOLVER_IDS.length);
    expect(solverOptions().map((o) => o.id)).toEqual(SOLVER_IDS);
    expect(solverOptions()[0].label).toBe('GPU explicit (paper)');
  });

  test('the id naming rule covers the lab ids too', () => {
    expect(solverId('gpu', 'explicit')).toBe('gpu');
    expect(solverId('cpu', 'fire')).toBe('cpu-fire');
    expect(solverId('gpu', 'heavyBall')).toBe('gpu-heavy-ball');
    expect(solverId('worker', 'fire')).toBe('cpu-fire-worker');
    expect(solverId('worker', 'heavyBall')).toBe('cpu-heavy-ball-worker');
  });

  test('start choices: the settle method on the GPU and in the worker (issue 19); steps per frame as before', () => {
    expect(HARDWARE_DEFAULT).toBe('gpu-settle');
    expect(SOFTWARE_DEFAULT).toBe('cpu-settle-worker');
    expect(DEFAULT_STEPS_PER_FRAME).toEqual({
      cpu: 50,
      gpu: 200,
      'gpu-fire': 200,
      'gpu-heavy-ball': 200,
      'gpu-settle': 200,
      'cpu-settle': 50,
      'cpu-worker': 1000,
      'cpu-fire-worker': 1000,
      'cpu-settle-worker': 1000,
    });
  });

  test('unknown ids are refused with the known ones named', () => {
    expect(() => solverEntry('gpu-magic')).toThrow(/unknown solver "gpu-magic"; known: gpu, gpu-fire/);
    expect(isSolverId('cpu-fire-worker')).toBe(true);
    expect(isSolverId('cpu-fire')).toBe(false);
    expect(Object.keys(CLI_SOLVERS)).toEqual(['explicit', 'static']);
    expect(isCliSolver('static')).toBe(true);
    expect(isCliSolver('fire')).toBe(false);
    expect(isCliSolver('toString')).toBe(false);
  });
});
