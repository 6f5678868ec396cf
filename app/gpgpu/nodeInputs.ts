// The inputs every node.frag.glsl variant reads (the explicit update and the relaxations' FIRE_FORCES), declared
// once as pass-table bindings (passTable.ts), so that the explicit pass and the force pass cannot drift apart.
import type { IUniform } from 'three';
import type { Binding } from './passTable.ts';

const u = (): IUniform => ({ value: null as unknown });

/** Uniform ← source for node.frag.glsl: the state (lo is null on a two-attachment one), the model, this step's crease pass. */
export const NODE_INPUTS: readonly Binding[] = [
  ['uPos', 'pos'], ['uVel', 'vel'], ['uLo', 'lo'], ['uAdjacency', 'adjacency'], ['uInfo', 'info'],
  ['uBeamEntries', 'beamEntries'], ['uCreaseEntries', 'creaseEntries'], ['uCreaseFlapI', 'creaseFlapI'],
  ['uCreaseFlapL', 'creaseFlapL'], ['uFaceEntries', 'faceEntries'], ['uPins', 'pins'],
  ['uCount', 'nodeCount'], ['uEA', 'EA'], ['uKFace', 'kFace'], ['uBound', 'bound'],
];

/** Fresh uniforms for NODE_INPUTS; a pass adds its own (uDt, uZeta, uMass, …) beside them. */
export function nodeInputUniforms(): Record<string, IUniform> {
  return {
    uPos: u(), uVel: u(), uLo: u(), uAdjacency: u(), uInfo: u(), uBeamEntries: u(), uCreaseEntries: u(),
    uCreaseFlapI: u(), uCreaseFlapL: u(), uFaceEntries: u(), uPins: u(),
    uCount: { value: 0 }, uEA: { value: 0 }, uKFace: { value: 0 }, uBound: { value: 0 },
  };
}
