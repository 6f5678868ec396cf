// The model's carried/scaled placement in XR: world ← world, applied on top of the sheet's world matrix
// (worldFrame.patternToWorld at the store's placement). Identity on the desktop; the grab logic changes it
// in place while the hands carry the model, and leaving XR resets it. Kept outside React (changed per frame);
// ModelTransformGroup copies it into the scene graph, sheetWorldMatrix gives the full pattern → world.
import { Matrix4 } from 'three';
import type { OrigamiModel } from '../model/types.ts';
import { patternToWorld } from '../display/worldFrame.ts';

export const modelTransform = new Matrix4();

/** Full pattern → world: modelTransform · patternToWorld(model, placement). */
export function sheetWorldMatrix(model: OrigamiModel, placement: readonly number[], out = new Matrix4()): Matrix4 {
  return patternToWorld(model, out, placement).premultiply(modelTransform);
}

export function resetModelTransform(): void {
  modelTransform.identity();
}
