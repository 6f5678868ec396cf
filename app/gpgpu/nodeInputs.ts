// The inputs every node.frag.glsl variant reads (the explicit update and FIRE_FORCES): declared and bound in one
// place, so that the explicit pass (GpuSolver) and the relaxations' force pass (GpuFireSolver) cannot drift apart.
import type { IUniform, Texture } from 'three';
import { faceStiffness } from '../model/creaseConstants.ts';
import type { SolverParams } from '../model/types.ts';
import type { Loaded } from './GpuSolver.ts';

const u = (): IUniform => ({ value: null as unknown });

/** Fresh uniforms for the shared inputs; a pass adds its own (uDt, uZeta, uMass, …) beside them. */
export function nodeInputUniforms(): Record<string, IUniform> {
  return {
    uPos: u(), uVel: u(), uLo: u(), uAdjacency: u(), uInfo: u(), uBeamEntries: u(), uCreaseEntries: u(),
    uCreaseFlapI: u(), uCreaseFlapL: u(), uFaceEntries: u(), uPins: u(),
    uCount: { value: 0 }, uEA: { value: 0 }, uKFace: { value: 0 }, uBound: { value: 0 },
  };
}

/** Binds the state (positions, `velocity`, lo where compensated), the model's tables, this step's crease pass and params. */
export function bindNodeInputs(uniforms: Record<string, IUniform>, l: Loaded, params: SolverParams, velocity: Texture): void {
  const m = l.model;
  uniforms.uPos.value = l.state.read.textures[0];
  uniforms.uVel.value = velocity;
  uniforms.uLo.value = l.state.read.textures.length > 2 ? l.state.read.textures[2] : null;
  uniforms.uAdjacency.value = l.textures.adjacency;
  uniforms.uInfo.value = l.textures.info;
  uniforms.uBeamEntries.value = l.textures.beamEntries;
  uniforms.uCreaseEntries.value = l.textures.creaseEntries;
  uniforms.uCreaseFlapI.value = l.crease.read.textures[1];
  uniforms.uCreaseFlapL.value = l.crease.read.textures[2];
  uniforms.uFaceEntries.value = l.textures.faceEntries;
  uniforms.uPins.value = l.pins.texture;
  uniforms.uCount.value = m.nodeCount;
  uniforms.uEA.value = params.EA;
  uniforms.uKFace.value = faceStiffness(m, params);
  uniforms.uBound.value = l.bound;
}
