// The synthetic room of ?xr=emulate (IWER's Synthetic Environment Module, @iwer/sem): a floor and one table,
// so immersive-ar, plane detection and hit-test work without a headset. SEM reads Meta's scene-capture JSON,
// where a plane is a `bounded2D_META` rectangle in its entity's frame; SEM's hit-test rays meet planes too.

/** The emulated table: top height above the floor (m), centre x/z, width along x, depth along z. */
const EMULATED_TABLE = { height: 0.72, x: 0, z: -0.6, width: 1.2, depth: 0.7 } as const;
const FLOOR_SIZE_M = 4;

/** A face-up horizontal plane: Meta's frame lays its rectangle flat with this orientation (as in SEM's captures). */
function plane(uuid: string, label: string, p: readonly [number, number, number], width: number, depth: number) {
  return {
    uuid,
    semanticLabel_META: label,
    locatable_META: { orientation: { x: 1, y: 0, z: 0, w: 0 }, position: { x: p[0], y: p[1], z: p[2] } },
    bounded2D_META: { offset: { x: -width / 2, y: -depth / 2 }, extent: { width, height: depth } },
  };
}

/** The room as SEM's `loadEnvironment` JSON. */
export function emulatedRoomJson(): { type: string; version: number; spatialEntities: unknown[] } {
  const t = EMULATED_TABLE;
  return {
    type: 'scene',
    version: 1,
    spatialEntities: [
      plane('origami-floor', 'FLOOR', [0, 0, 0], FLOOR_SIZE_M, FLOOR_SIZE_M),
      plane('origami-table', 'TABLE', [t.x, t.height, t.z], t.width, t.depth),
    ],
  };
}
