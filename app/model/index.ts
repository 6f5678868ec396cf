// The model layer's public surface: compile a crease pattern, evaluate energy and forces, solve.
export * from './types.ts';
export { compileModel, type CompileOptions } from './compile.ts';
export { foldAngle, unwrapAngle, MIN_FLAP_HEIGHT } from './creaseForces.ts';
export { beamLength } from './beamForces.ts';
export { cornerAngle } from './faceForces.ts';
export { evaluate, createEvalState, creaseStiffness, creaseTarget, type EvalState } from './forces.ts';
export { timeStep, maxStiffness } from './dt.ts';
export { CpuSolver } from './cpuSolver.ts';
export { solveStatic, type StaticOptions, type StaticResult } from './staticSolver.ts';
export {
  alignedError,
  beamStrain,
  creaseAngles,
  foldAngleErrors,
  kineticEnergy,
  maxMean,
  nodeStrain,
  residual,
  type AlignmentError,
  type Residual,
} from './metrics.ts';
