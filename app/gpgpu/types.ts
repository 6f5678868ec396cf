import type { Texture } from 'three';

/**
 * What the render mesh needs from a solver to draw without any CPU copy of positions: a float texture
 * holding one node per texel, node n at texel (n % width, floor(n / width)), xyz in the model's internal frame.
 * The GPU solver exposes its current ping-pong target; the CPU solver path uploads into a DataTexture of the
 * same layout, so the mesh has one shader for both.
 */
export interface PositionSource {
  readonly positionTexture: Texture;
  /** Per-node strain in .r (same layout), or null while strain is not being computed. */
  readonly strainTexture: Texture | null;
  readonly textureWidth: number;
  readonly textureHeight: number;
}
