// Pins and pulls on the GPU: a small list texture of (target xyz, stiffness) entries, one per pinned node, and the
// node's slot in that list in nodeInfo.w. Moving targets (every frame while dragging) rewrites only the list;
// the per-node slots are re-uploaded only when the set of pinned nodes changes.
import type { DataTexture } from 'three';
import type { Pin } from '../model/types.ts';
import { dataTexture } from './dataTexture.ts';

/** Stiffness stored for a fixed pin (the shader tests < 0). */
const FIXED = -1;

export class PinTable {
  texture: DataTexture;
  private data: Float32Array;
  private nodes: number[] = [];
  private fixedCount = 0;

  constructor(
    private readonly nodeInfo: Float32Array,
    private readonly infoTexture: DataTexture,
  ) {
    this.data = new Float32Array(4);
    this.texture = dataTexture(this.data, 1, 1);
  }

  get hasFixed(): boolean {
    return this.fixedCount > 0;
  }

  set(pins: readonly Pin[]): void {
    // One entry per node; when a node is listed twice the last entry wins.
    const byNode = new Map<number, Pin>();
    for (const p of pins) byNode.set(p.node, p);
    const nodes = [...byNode.keys()];
    const sameNodes = nodes.length === this.nodes.length && nodes.every((n, s) => this.nodes[s] === n);
    if (!sameNodes) {
      for (const n of this.nodes) this.nodeInfo[4 * n + 3] = -1;
      nodes.forEach((n, s) => (this.nodeInfo[4 * n + 3] = s));
      this.infoTexture.needsUpdate = true;
      this.nodes = nodes;
    }
    const capacity = Math.max(1, nodes.length);
    if (capacity * 4 > this.data.length) {
      this.texture.dispose();
      let size = this.data.length / 4;
      while (size < capacity) size *= 2;
      this.data = new Float32Array(4 * size);
      this.texture = dataTexture(this.data, size, 1);
    }
    this.fixedCount = 0;
    nodes.forEach((n, s) => {
      const p = byNode.get(n)!;
      const k = p.stiffness;
      const fixed = k === undefined || !Number.isFinite(k);
      if (!fixed && !(k >= 0)) throw new Error(`setPins: stiffness of node ${n} must be ≥ 0 (got ${k})`);
      if (fixed) this.fixedCount++;
      this.data.set([p.x, p.y, p.z, fixed ? FIXED : k], 4 * s);
    });
    this.texture.needsUpdate = true;
  }

  dispose(): void {
    this.texture.dispose();
  }
}
