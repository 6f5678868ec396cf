// Pins and pulls: checked input (named errors), converted from the pattern frame to the solver's internal frame,
// and the list and fixed-node mask forwarded to the backend when they change.
import type { OrigamiModel, Pin } from '../model/types.ts';

export function checkVertex(model: OrigamiModel, v: number, what: string): void {
  if (!Number.isInteger(v) || v < 0 || v >= model.nodeCount) {
    throw new Error(`${what}: vertex must be an integer index 0…${model.nodeCount - 1}, got ${String(v)}`);
  }
}

export class PinSet {
  /** Keyed by node, internal frame. */
  private readonly pins = new Map<number, Pin>();
  private list: Pin[] = [];
  /** Nodes held fixed (pins of infinite stiffness), for the CPU rest sample. */
  fixed = new Uint8Array(0);
  dirty = false;

  get size(): number {
    return this.pins.size;
  }

  /** A new model: no pins. */
  reset(nodeCount: number): void {
    this.pins.clear();
    this.dirty = true;
    this.fixed = new Uint8Array(nodeCount);
  }

  /** Pins (stiffness undefined) or pulls a FOLD vertex toward a target given in pattern coordinates. */
  set(model: OrigamiModel, vertex: number, target: readonly number[], stiffness?: number): void {
    checkVertex(model, vertex, 'pin');
    if (!Array.isArray(target) || target.length !== 3 || !target.every((v) => Number.isFinite(v))) {
      throw new Error(`pin: target must be [x, y, z] finite numbers, got ${JSON.stringify(target)}`);
    }
    if (stiffness !== undefined && !(stiffness > 0)) {
      throw new Error(`pull: stiffness must be a positive number, got ${String(stiffness)}`);
    }
    const { scale, center } = model;
    const pin: Pin = {
      node: vertex,
      x: (target[0] - center[0]) / scale,
      y: (target[1] - center[1]) / scale,
      z: (target[2] - center[2]) / scale,
    };
    if (stiffness !== undefined) pin.stiffness = stiffness;
    this.pins.set(vertex, pin);
    this.dirty = true;
  }

  delete(model: OrigamiModel, vertex: number): boolean {
    checkVertex(model, vertex, 'unpin');
    const had = this.pins.delete(vertex);
    this.dirty = true;
    return had;
  }

  /** The pins to forward (and the fixed mask refreshed) once after a change. */
  take(): Pin[] {
    this.list = Array.from(this.pins.values());
    this.dirty = false;
    this.fixed.fill(0);
    for (const p of this.list) if (!Number.isFinite(p.stiffness ?? Infinity)) this.fixed[p.node] = 1;
    return this.list;
  }
}
