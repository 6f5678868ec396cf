// Placing the sheet on a real surface in immersive-ar, outside React: the last hit-test point of each
// controller's ray (the reticle) and the place decision on select. ArPlacement.tsx feeds it per frame.
import { Matrix4, Vector3 } from 'three';
import { useOrigami } from '../store.ts';
import { HAND_IDS, type HandId } from './grabLogic.ts';
import { resetModelTransform } from './modelTransform.ts';

export interface ArHit {
  valid: boolean;
  /** World pose of the hit (WebXR: its y axis is the surface normal). */
  readonly matrix: Matrix4;
  readonly point: Vector3;
}

class ArPlacementState {
  readonly hits: Record<HandId, ArHit> = {
    left: { valid: false, matrix: new Matrix4(), point: new Vector3() },
    right: { valid: false, matrix: new Matrix4(), point: new Vector3() },
  };
  placed = 0;

  setHit(hand: HandId, world: Matrix4 | null): void {
    const h = this.hits[hand];
    h.valid = world !== null;
    if (world) {
      h.matrix.copy(world);
      h.point.setFromMatrixPosition(world);
    }
  }

  /**
   * A select (trigger) of `hand`: puts the sheet's centre at its reticle, unless that hand is busy with the paper
   * (`busy`: it hovers or holds a node, so the trigger pulls instead). The carried model transform is dropped, so
   * the centre lands exactly on the surface. Returns whether it placed.
   */
  select(hand: HandId, busy: boolean): boolean {
    const h = this.hits[hand];
    if (busy || !h.valid) return false;
    resetModelTransform();
    useOrigami.getState().setPlacement([h.point.x, h.point.y, h.point.z]);
    this.placed++;
    return true;
  }

  reset(): void {
    for (const id of HAND_IDS) this.hits[id].valid = false;
  }

  stats(): { placed: number; reticle: Record<HandId, [number, number, number] | null> } {
    const r = (id: HandId): [number, number, number] | null => {
      const h = this.hits[id];
      return h.valid ? [h.point.x, h.point.y, h.point.z] : null;
    };
    return { placed: this.placed, reticle: { left: r('left'), right: r('right') } };
  }
}

export const arPlacement = new ArPlacementState();
