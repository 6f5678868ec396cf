// "Patterns that fit are simulated with the smallest textures": what app/gpgpu/packModel.ts (layoutFor) picks for a
// model, texture by texture, and the bytes of the GPU explicit solver's float storage that follow from it (pure:
// node, no GPU). Compared with two other ways to size the same arrays: exactly count texels (no padding at all),
// and a square power-of-two texture per array (what a WebGL1-era layout would take).
import { packModel } from '../app/gpgpu/packModel.ts';
import type { OrigamiModel } from '../app/model/types.ts';

/** RGBA32F: every texture of the solver is one vec4 of float32 per texel. */
export const TEXEL_BYTES = 16;

export interface LayoutTexture {
  /** packModel's field, or the render target's role. */
  name: string;
  /** Items it holds (nodes, creases, CSR entries). */
  count: number;
  width: number;
  height: number;
  /** How many textures of this layout (ping-pong pairs, attachments, snapshots). */
  copies: number;
  bytes: number;
}

export interface LayoutRow {
  pattern: string;
  nodes: number;
  beams: number;
  creases: number;
  faces: number;
  /** Node texture side, e.g. "11×11". */
  nodeTexture: string;
  creaseTexture: string;
  textures: LayoutTexture[];
  /** Sum over `textures`. */
  bytes: number;
  /** The same arrays with no padding (count texels each). */
  exactBytes: number;
  /** The same arrays, each in a square power-of-two texture. */
  pow2Bytes: number;
}

/** Smallest power of two p with p² ≥ count (1 for an empty array). */
export function pow2Side(count: number): number {
  let p = 1;
  while (p * p < count) p *= 2;
  return p;
}

/**
 * The GPU explicit solver's float storage for `model` (app/gpgpu/GpuSolver.ts load(): packed inputs, the zero
 * textures, the state ping-pong of three attachments, the crease ping-pong of three, the health monitor's
 * snapshots of two and one). Not counted: the small reduction pyramids (health, rest metric) and the strain target
 * (only while strain is shown): the measured memory rows include them.
 */
export function layoutRow(pattern: string, model: OrigamiModel): LayoutRow {
  const p = packModel(model);
  const node = p.restPositions.layout, crease = p.creaseNodes.layout;
  const textures: LayoutTexture[] = [];
  const add = (name: string, l: { count: number; width: number; height: number }, copies = 1) =>
    textures.push({ name, count: l.count, width: l.width, height: l.height, copies, bytes: l.width * l.height * TEXEL_BYTES * copies });
  for (const [name, a] of Object.entries(p)) {
    if (typeof a === 'number') continue;
    add(name, a.layout);
  }
  add('zero (node)', node);
  add('creaseZero', crease);
  add('state ping-pong (2 targets × 3 attachments)', node, 6);
  add('crease ping-pong (2 × 3)', crease, 6);
  add('health snapshot, state (2 × 2)', node, 4);
  add('health snapshot, angle (2 × 1)', crease, 2);
  const bytes = textures.reduce((s, t) => s + t.bytes, 0);
  const exactBytes = textures.reduce((s, t) => s + t.count * TEXEL_BYTES * t.copies, 0);
  const pow2Bytes = textures.reduce((s, t) => s + pow2Side(t.count) ** 2 * TEXEL_BYTES * t.copies, 0);
  return {
    pattern,
    nodes: model.nodeCount,
    beams: model.beamCount,
    creases: model.creaseCount,
    faces: model.faceCount,
    nodeTexture: `${node.width}×${node.height}`,
    creaseTexture: `${crease.width}×${crease.height}`,
    textures,
    bytes,
    exactBytes,
    pow2Bytes,
  };
}
